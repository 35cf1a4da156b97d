# SPDX-License-Identifier: MIT
"""`python -m ffe savings [ROOM.json]`: what each saving of the batch API buys
on a scene of many lights seen from many points (default examples/room.json).

The scene holds "observers" (a list of points) and "lights" (ellipses with
center, axis_x, axis_y, len_x, len_y). Every (observer, light) pair is one
ellipse, relative to the observer. Each configuration is one C call
(ffe.front_facing_many) over all pairs, timed once per round for `repeat`
rounds (round-robin, after a warm-up round); the table gives the median wall
time per pair (min-max) and the median over rounds of the ratio to the full
result on one thread in the same round.
"""
import json
import statistics
import time

import numpy as np

from . import front_facing_many
from ._numbers import describe as _describe, loads as _loads, number as _number, vector as _vector


def load_pairs(path):
    """The room's (observer, light) pairs as arrays. Numbers follow the scene
    files' rule (JSON numbers or hex-float strings, ffe._numbers); a bad
    file is a ValueError naming the path in it (observers[3][1], lights[2].len_x)."""
    with open(path, encoding="utf-8-sig") as f:
        scene = _loads(f.read())
    if not isinstance(scene, dict) or not isinstance(scene.get("observers"), list) \
            or not isinstance(scene.get("lights"), list):
        raise ValueError("observers, lights: a room file needs both lists (see examples/room.json)")
    obs = np.array([_vector(o, "observers[%d]" % i) for i, o in enumerate(scene["observers"])],
                   dtype=np.float64).reshape(-1, 3)
    cols = {k: [] for k in ("center", "axis_x", "axis_y", "len_x", "len_y")}
    for i, light in enumerate(scene["lights"]):
        where = "lights[%d]" % i
        if not isinstance(light, dict):
            raise ValueError("%s: expected an object, got %s" % (where, _describe(light)))
        for k, vals in cols.items():
            if k not in light:
                raise ValueError("lights: every light needs '%s' (%s has none)" % (k, where))
            conv = _vector if k.startswith(("center", "axis")) else _number
            vals.append(conv(light[k], "%s.%s" % (where, k)))
    c, ax, ay = (np.array(cols[k], dtype=np.float64).reshape(-1, 3) for k in ("center", "axis_x", "axis_y"))
    lx, ly = (np.array(cols[k], dtype=np.float64) for k in ("len_x", "len_y"))
    n_obs, n_l = obs.shape[0], c.shape[0]
    centers = (c[None, :, :] - obs[:, None, :]).reshape(-1, 3)
    rep = lambda a: np.tile(a, (n_obs, 1)) if a.ndim == 2 else np.tile(a, n_obs)
    return centers, rep(ax), rep(ay), rep(lx), rep(ly), n_obs, n_l


def run(path, threshold=1e-3, repeat=7, out=None):
    centers, ax, ay, lx, ly, n_obs, n_l = load_pairs(path)
    n = centers.shape[0]
    configs = [
        ("full result (want='all'), 1 thread", dict(want="all")),
        ("tangents + solid angle (sampling pdf, form factor)", dict(want=["tangents", "solid_angle"])),
        ("solid angle only", dict(want="solid_angle")),
        ("full result, culling below %g sr" % threshold, dict(want="all", min_solid_angle=threshold)),
        ("solid angle only, culling below %g sr" % threshold,
         dict(want="solid_angle", min_solid_angle=threshold)),
        ("full result, 2 threads", dict(want="all", threads=2)),
        ("solid angle only, culling, 2 threads",
         dict(want="solid_angle", min_solid_angle=threshold, threads=2)),
    ]
    # round-robin: every configuration once per round (the first round a warm-up), so drift
    # of a shared machine hits them alike; the ratio to the full result is taken per round
    times = [[] for _ in configs]
    culled_count = [0] * len(configs)
    for round_ in range(repeat + 1):
        for k, (_, kw) in enumerate(configs):
            t0 = time.perf_counter()
            res = front_facing_many(centers, ax, ay, lx, ly, **kw)
            if round_ > 0:
                times[k].append(time.perf_counter() - t0)
            culled_count[k] = int(res.culled.sum())
    rows = []
    for k, (label, _) in enumerate(configs):
        ratio = statistics.median(t / t0 for t, t0 in zip(times[k], times[0]))
        rows.append((label, statistics.median(times[k]), min(times[k]), max(times[k]), culled_count[k], ratio))
    full = front_facing_many(centers, ax, ay, lx, ly)
    visible = full.solid_angle
    culled = front_facing_many(centers, ax, ay, lx, ly, want="solid_angle", min_solid_angle=threshold)
    skipped_energy = float(visible[culled.culled].sum())
    lines = ["Scene %s: %d observers x %d lights = %d ellipses; %d rounds, each timing every "
             "configuration once (median wall time per ellipse, min-max; relative to full: the median "
             "over rounds of the ratio within a round)." % (path, n_obs, n_l, n, repeat), ""]
    lines.append("| configuration | ns per ellipse (min-max) | relative to full | culled |")
    lines.append("|---|---|---|---|")
    for label, med, lo, hi, nc, ratio in rows:
        lines.append("| %s | %.0f (%.0f-%.0f) | %.2f | %s |" % (
            label, med / n * 1e9, lo / n * 1e9, hi / n * 1e9, ratio,
            "%d (%.1f%%)" % (nc, 100.0 * nc / n) if nc else "-"))
    lines.append("")
    lines.append("Culling at %g sr skipped %d of %d ellipses; their true solid angles (computed in full "
                 "for this check) add up to %.3g sr, %.2g%% of the %.4g sr total, and the largest of them "
                 "is %.3g sr < %g (the bound is conservative)." % (
                     threshold, int(culled.culled.sum()), n, skipped_energy,
                     100 * skipped_energy / float(visible.sum()), float(visible.sum()),
                     float(visible[culled.culled].max()) if culled.culled.any() else 0.0, threshold))
    text = "\n".join(lines) + "\n"
    if out is not None:
        out.write(text)
    return rows, text
