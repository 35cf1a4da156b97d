# SPDX-License-Identifier: MIT
"""Errors against the reference, tables and the Pareto plot of `make bench`.

Reads OUTDIR/timing.tsv and OUTDIR/sample-SCENE.tsv written by bench_ffe;
computes, for every sampled input, the reference with the independent mpmath
oracle (tests/python/oracle.py: the dual matrix formed exactly from the float
input, diagonalized at 220 digits; the solid angle by mpmath's elliprj) and
the condition numbers; writes OUTDIR/results.json, OUTDIR/results.md and
OUTDIR/pareto.png.

Error of one output: |got - ref| / ulp(ref) (ulp = spacing of binary64 at the
reference). A method that returns no result (a breakdown status) or a
non-finite value among its outputs on a case (tangents, solid angle, dir and
major for the full result; tangents and dir for tangents + dir) is charged
2^52 ulp there (no correct digit), and errors above 2^52 ulp are capped at
that value. Errors are measured on the tangents and the solid angle (full
result) or the tangents (tangents + dir).

References are cached in OUTDIR/reference-cache.json (keyed by the input's
hex floats), so a rerun on the same inputs skips the oracle.
"""
import argparse
import json
import math
import multiprocessing
import os
import platform
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "python"))

import mpmath as mp  # noqa: E402

import oracle  # noqa: E402

NO_DIGIT = 2.0 ** 52
SCENES = ["generic", "far", "near_edge_on", "disks", "near_circles", "thin"]
# Methods whose outputs are sampled, by output set: "full" errors are taken
# over tan_major, tan_minor and the solid angle; "tangents_dir" (methods that
# return no solid angle) over the two tangents only.
SAMPLED_FULL = ["robust", "certified", "seed_analytic", "seed_jacobi", "seed_dsyevr", "ltc_blinn_guarded",
                "tight_published_full", "tight_ltc_full", "exact"]
SAMPLED_TD = ["robust_tangents_dir", "tight_published_tangents_dir", "tight_ltc_tangents_dir"]
# the tolerance entry (issue 19) at tol = 2^-k, full result: a curve per scene on the plot
TOL_EXPONENTS = [3, 10, 20, 30, 40, 52]
TOL_FULL = ["tol_%d" % k for k in TOL_EXPONENTS]
SAMPLED = SAMPLED_FULL + SAMPLED_TD + TOL_FULL
OUTPUTS = {m: "full" for m in SAMPLED_FULL + TOL_FULL}
OUTPUTS.update({m: "tangents_dir" for m in SAMPLED_TD})
OUTPUT_INDICES = {"full": [0, 1, 2], "tangents_dir": [0, 1]}
# the outputs that must be finite for a result to count (sample fields: 0, 1
# tangents, 2 solid angle, 3-5 dir, 6-8 major): a method that cannot produce
# dir or major (NaN) has no result there, although only the tangents and the
# solid angle are compared with the reference
FINITE_INDICES = {"full": list(range(9)), "tangents_dir": [0, 1, 3, 4, 5]}
OUTPUT_NAMES = {"full": "full result", "tangents_dir": "tangents + dir"}
# the robust path and the tight baselines (the honest peers) per output set
ROBUST = {"full": "robust", "tangents_dir": "robust_tangents_dir"}
# rows timed on 4 segments at a time (bench.c, BATCH_SEGMENTS)
SEGMENT_ROWS = {"batch_1_thread", "batch_2_threads", "control_1_thread", "control_2_threads"}
TIGHT = {"full": ["tight_published_full", "tight_ltc_full"],
         "tangents_dir": ["tight_published_tangents_dir", "tight_ltc_tangents_dir"]}
LABELS = {
    "robust": "robust (this library), full result",
    "robust_tangents": "robust, tangents only",
    "robust_tangents_solid_angle": "robust, tangents + solid angle",
    "robust_tangents_dir": "robust, tangents + dir",
    "robust_tangents_solid_angle_dir": "robust, tangents + solid angle + dir",
    "bounds_only": "ffe_solid_angle_bounds (culling test)",
    "seed_analytic": "published, analytic cubic, guarded (library's seed)",
    "seed_jacobi": "published, cyclic Jacobi, guarded",
    "seed_dsyevr": "published, LAPACK dsyevr, guarded",
    "ltc_blinn_guarded": "LTC shaders, Blinn cubic, guarded",
    "tight_published_full": "published, tight, full",
    "tight_published_tangents_dir": "published, tight, tangents + dir",
    "tight_ltc_full": "LTC Blinn cubic, tight, full",
    "tight_ltc_tangents_dir": "LTC Blinn cubic, tight, tangents + dir",
    "exact": "exact path (libffe_exact, CGAL)",
    "certified": "certified (bound, else exact)",
    "bounded": "robust + a-posteriori bound",
    "batch_1_thread": "robust batch (all outputs), 1 thread",
    "batch_2_threads": "robust batch (all outputs), 2 threads",
    "control_1_thread": "control loop, 1 thread",
    "control_2_threads": "control loop, 2 threads",
}
LABELS.update({"tol_%d" % k: "ffe_front_facing_tol, tol = 2^-%d, full result" % k for k in TOL_EXPONENTS})


def read_timing(path):
    rows = []
    for line in open(path):
        if line.startswith("#"):
            continue
        m, s, med, lo, hi, reps, n = line.split("\t")
        rows.append({"method": m, "scene": s, "median_ns": float(med), "min_ns": float(lo),
                     "max_ns": float(hi), "reps": int(reps), "n": int(n)})
    return rows


def read_rounds(path, column=3):
    """{(method, scene): [ns of round 0, 1, ...]} from rounds.tsv: column 3 is
    the round's time per element (all its inputs), column 4 the round's
    fastest segment (absent in older files: the round's time)."""
    rounds = {}
    for line in open(path):
        if line.startswith("#"):
            continue
        f = line.rstrip("\n").split("\t")
        ns = float(f[column] if len(f) > column else f[3])
        rounds.setdefault((f[0], f[1]), []).append((int(f[2]), ns))
    return {k: [ns for _, ns in sorted(v)] for k, v in rounds.items()}


def round_ratio(num, den):
    """Median (min, max) over rounds of num[r] / den[r]: methods timed back to
    back in a round see the same state of a shared machine."""
    q = [a / b for a, b in zip(num, den)]
    return {"median": statistics.median(q), "min": min(q), "max": max(q), "rounds": len(q)}


def read_sample(path):
    cases = []
    for line in open(path):
        if line.startswith("#"):
            continue
        fields = line.rstrip("\n").split("\t")
        x = [float.fromhex(t) for t in fields[0].split()]
        case = (tuple(x[0:3]), tuple(x[3:6]), tuple(x[6:9]), x[9], x[10])
        outs = {}
        for f in fields[1:]:
            p = f.split()
            outs[p[0]] = {"status": int(p[1]), "kind": int(p[2]),
                          "values": [float.fromhex(t) for t in p[3:]]}
        cases.append((fields[0], case, outs))
    return cases


def reference(item):
    key, case = item
    try:
        ref = oracle.reference(*case)
    except ValueError:
        return key, None  # exactly in the plane: not a finite cone, skipped
    om = oracle.cone_solid_angle(ref.tan_major, ref.tan_minor)
    k_om = oracle.solid_angle_kappa(ref)
    return key, [mp.nstr(ref.tan_major, 40), mp.nstr(ref.tan_minor, 40), mp.nstr(om, 40),
                 ref.kappa_major, ref.kappa_minor, k_om]


def ulp_error(got, ref):
    return oracle.ulp_error(got, ref, cap=NO_DIGIT)


def errors(cases, refs, method):
    """Per case: (max error over the method's outputs (OUTPUTS), the same
    divided by max(1, kappa) output by output, failed)."""
    idx = OUTPUT_INDICES[OUTPUTS[method]]
    out = []
    for key, _, outs in cases:
        ref = refs.get(key)
        if ref is None:
            continue
        o = outs[method]
        if o["status"] != 0 or not all(math.isfinite(o["values"][i]) for i in FINITE_INDICES[OUTPUTS[method]]):
            out.append((NO_DIGIT, NO_DIGIT, True))
            continue
        errs = [ulp_error(o["values"][i], ref[i]) for i in idx]
        scaled = [e / max(1.0, ref[3 + i]) for e, i in zip(errs, idx)]
        out.append((max(errs), max(scaled), False))
    return out


def machine():
    info = {"platform": platform.platform(), "python": platform.python_version()}
    try:
        cpu = [ln.split(":", 1)[1].strip() for ln in open("/proc/cpuinfo") if ln.startswith("model name")]
        info["cpu"] = cpu[0] if cpu else "?"
        info["cores"] = len(cpu)
    except OSError:
        pass
    try:
        info["cc"] = subprocess.run(["cc", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    except (OSError, IndexError):
        pass
    return info


def fmt_ulp(v):
    if v >= NO_DIGIT:
        return "no digit"
    if v >= 1e4:
        return "%.1e" % v
    return "%.2f" % v


MARKERS = {"robust": "o", "certified": "P", "seed_analytic": "s", "seed_jacobi": "^", "seed_dsyevr": "D",
           "ltc_blinn_guarded": "v", "tight_published_full": "X", "tight_ltc_full": "<", "exact": "*",
           "robust_tangents_dir": "o", "tight_published_tangents_dir": "X", "tight_ltc_tangents_dir": "<"}
SCENE_COLORS = dict(zip(SCENES, ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"]))


def plot(results, path):
    """Two panels, time against error, one point per (method, scene): the
    full result (errors over the tangents and the solid angle), and tangents
    + dir (errors over the tangents)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.ticker import FuncFormatter, LogLocator

    def _ns(v, _):
        return "%g ns" % v if v < 1e3 else ("%g µs" % (v / 1e3) if v < 1e6 else "%g ms" % (v / 1e6))

    eindex = {(r["method"], r["scene"]): r for r in results["errors"]}
    fig, axes = plt.subplots(1, 2, figsize=(15, 6.8), gridspec_kw={"width_ratios": [1.6, 1.0]})
    for ax, oset, methods in ((axes[0], "full", SAMPLED_FULL), (axes[1], "tangents_dir", SAMPLED_TD)):
        ts = []
        for r in results["errors"]:
            m, sc = r["method"], r["scene"]
            if m not in methods:
                continue
            t = r["median_ns"]
            ts += [r["min_ns"], r["max_ns"]]
            filled = m in ("robust", "robust_tangents_dir") or m.startswith("tight_")
            ax.errorbar([t], [max(r["max_ulp"], 0.3)], xerr=[[t - r["min_ns"]], [r["max_ns"] - t]],
                        marker=MARKERS[m], color=SCENE_COLORS[sc], markersize=9 if filled else 7,
                        markeredgecolor="black" if filled else SCENE_COLORS[sc], markeredgewidth=0.6,
                        linestyle="none", elinewidth=0.8, capsize=2, alpha=1.0 if filled else 0.75)
            ax.plot([t], [max(r["median_ulp"], 0.3)], marker=MARKERS[m], color=SCENE_COLORS[sc],
                    markerfacecolor="none", markersize=6, linestyle="none")
            ax.plot([t, t], [max(r["median_ulp"], 0.3), max(r["max_ulp"], 0.3)], color=SCENE_COLORS[sc],
                    linewidth=0.5, alpha=0.6)
        if oset == "full":
            # the tolerance entry: time against its worst error, tol = 2^-3 .. 2^-52, per scene
            for sc in SCENES:
                pts = [(eindex[(m, sc)]["median_ns"], max(eindex[(m, sc)]["max_ulp"], 0.3))
                       for m in TOL_FULL if (m, sc) in eindex]
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], color=SCENE_COLORS[sc],
                            linewidth=1.2, marker=".", markersize=5, alpha=0.9)
                    ts += [p[0] for p in pts]
        ax.set_xscale("log")
        ax.set_yscale("log")
        lo, hi = min(ts), max(ts)
        ax.set_xlim(lo / 1.4, hi * 1.4)
        ax.axhline(NO_DIGIT, color="grey", linestyle=":", linewidth=1)
        ax.annotate("2^52 ulp: no correct digit, or no result", xy=(0.01, NO_DIGIT),
                    xycoords=("axes fraction", "data"), xytext=(0, -12), textcoords="offset points",
                    fontsize=8, color="grey")
        ax.xaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0) if hi / lo > 30 else
                                              (1.0, 2.0, 3.0, 5.0) if hi / lo > 8 else
                                              (1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 7.0)))
        ax.xaxis.set_major_formatter(FuncFormatter(_ns))
        ax.xaxis.set_minor_formatter(FuncFormatter(lambda v, _: ""))
        ax.set_ylim(0.2, NO_DIGIT * 20)
        ax.grid(True, which="major", alpha=0.3)
        ax.set_xlabel("run time per ellipse (median of the rounds; bars: min to max)")
        ax.set_title({"full": "full result (errors: tangents and solid angle)",
                      "tangents_dir": "tangents + dir (errors: tangents)"}[oset], fontsize=10)
        handles = [Line2D([], [], marker=MARKERS[m], color="black", linestyle="none", label=LABELS[m])
                   for m in methods]
        if oset == "full":
            handles.append(Line2D([], [], marker=".", color="black", linestyle="-",
                                  label="ffe_front_facing_tol, tol = 2^-3 .. 2^-52 (curve)"))
        ax.legend(handles=handles, fontsize=7.5, loc="center right" if oset == "tangents_dir" else "upper right",
                  bbox_to_anchor=None if oset == "tangents_dir" else (1.0, 0.93), framealpha=0.9,
                  title="marker: method", title_fontsize=8)
    axes[0].set_ylabel("relative error [ulp] (filled: worst case; hollow: median)")
    scene_handles = [Line2D([], [], marker="o", color=SCENE_COLORS[sc], linestyle="none",
                            label=sc.replace("_", " ")) for sc in SCENES]
    fig.legend(handles=scene_handles, loc="lower center", ncol=len(SCENES), fontsize=8,
               title="colour: scene", title_fontsize=8, bbox_to_anchor=(0.5, 0.0))
    fig.suptitle("Front-facing ellipse: run time against error, %d-case samples per scene (%s)"
                 % (results["sample_size"], results["command"]), fontsize=11)
    fig.tight_layout(rect=(0, 0.08, 1, 0.97))
    fig.savefig(path, dpi=110)


def target(name, ratio, goal, op, what, applicable=True, condition=None):
    """One entry of results.json `targets`: value, min, max (min = max for a
    single figure), goal and op (the value must satisfy value OP goal), met
    (None when the target does not apply: its condition is not met)."""
    if isinstance(ratio, dict):
        value, lo, hi = ratio["median"], ratio["min"], ratio["max"]
    else:
        value = lo = hi = ratio
    met = (bool(value <= goal) if op == "<=" else bool(value >= goal)) if applicable else None
    entry = {"name": name, "value": value, "min": lo, "max": hi, "goal": goal, "op": op,
             "met": met, "what": what}
    if isinstance(ratio, dict) and "min_segment" in ratio:
        # the same ratio from each round's fastest segment (informative; met uses value)
        entry["value_min_segment"] = ratio["min_segment"]["median"]
    if condition is not None:
        entry["condition"] = condition
    return entry


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--command", default="make bench")
    ap.add_argument("--no-plot", action="store_true", help="skip pareto.png (tests)")
    args = ap.parse_args()
    timing = read_timing(os.path.join(args.outdir, "timing.tsv"))
    tindex = {(r["method"], r["scene"]): r for r in timing}
    cache_path = os.path.join(args.outdir, "reference-cache.json")
    cache = json.load(open(cache_path)) if os.path.exists(cache_path) else {}
    samples = {s: read_sample(os.path.join(args.outdir, "sample-%s.tsv" % s)) for s in SCENES}
    todo = [(k, c) for s in SCENES for k, c, _ in samples[s] if k not in cache]
    if todo:
        print("report: %d references to compute (mpmath, %d jobs)" % (len(todo), args.jobs), flush=True)
        with multiprocessing.Pool(args.jobs) as pool:
            for k, v in pool.imap_unordered(reference, todo, chunksize=8):
                cache[k] = v
        json.dump(cache, open(cache_path, "w"))
    refs = cache
    rounds = read_rounds(os.path.join(args.outdir, "rounds.tsv"))
    rounds_seg = read_rounds(os.path.join(args.outdir, "rounds.tsv"), column=4)

    def ratio(num, den):
        """round_ratio of the rounds' times, with the same from the rounds'
        fastest segments under "min_segment" (the least disturbed estimate),
        only where both rows have segments of the same size (the batch and
        control rows run on BATCH_SEGMENTS segments at a time: the minimum
        over fewer, longer segments is not comparable with the single call's)."""
        r = round_ratio(rounds[num], rounds[den])
        if (num[0] in SEGMENT_ROWS) == (den[0] in SEGMENT_ROWS):
            r["min_segment"] = round_ratio(rounds_seg[num], rounds_seg[den])
        return r

    results = {"command": args.command, "machine": machine(), "timing": timing, "errors": [],
               "sample_size": len(samples[SCENES[0]]), "peers": {}}
    # the honest peers: per scene and output set, the fastest tight baseline
    # (by its median) and the robust path's per-round ratio to it and to each
    for s in SCENES:
        results["peers"][s] = {}
        for oset, peers in TIGHT.items():
            fastest = min(peers, key=lambda m: tindex[(m, s)]["median_ns"])
            results["peers"][s][oset] = {
                "robust": ROBUST[oset], "fastest": fastest,
                "robust_over_fastest": ratio((ROBUST[oset], s), (fastest, s)),
                "robust_over": {m: ratio((ROBUST[oset], s), (m, s)) for m in peers},
            }
    for s in SCENES:
        for m in SAMPLED:
            e = errors(samples[s], refs, m)
            t = tindex[(m, s)]
            fastest = results["peers"][s][OUTPUTS[m]]["fastest"]
            results["errors"].append({
                "method": m, "scene": s, "outputs": OUTPUTS[m], "cases": len(e),
                "median_ns": t["median_ns"], "min_ns": t["min_ns"], "max_ns": t["max_ns"],
                "over_fastest_tight": ratio((m, s), (fastest, s)),
                "median_ulp": statistics.median(x[0] for x in e),
                "max_ulp": max(x[0] for x in e),
                "max_ulp_over_kappa": max(x[1] for x in e),
                "failed_fraction": sum(1 for x in e if x[2]) / len(e),
            })
    fallback = {}
    for line in open(os.path.join(args.outdir, "fallback.tsv")):
        if line.startswith("#"):
            continue
        scene, n, fb, not_generic, not_proved, above = line.split("\t")
        fallback[scene] = {"n": int(n), "fallbacks": int(fb), "not_generic": int(not_generic),
                           "not_proved": int(not_proved), "above_tolerance": int(above)}
    results["fallback"] = fallback
    eindex = {(r["method"], r["scene"]): r for r in results["errors"]}
    pairs = [line.rstrip("\n").split("\t") for line in open(os.path.join(args.outdir, "pairs.tsv"))
             if not line.startswith("#")]
    rr = {
        "robust_over_seed_generic": ratio(("robust", "generic"), ("seed_analytic", "generic")),
        "certified_over_robust_generic": ratio(("certified", "generic"), ("robust", "generic")),
        "disks_over_generic": round_ratio([float(p[2]) for p in pairs], [float(p[1]) for p in pairs]),
        "near_edge_on_over_generic": round_ratio([float(p[3]) for p in pairs], [float(p[1]) for p in pairs]),
    }
    for s in SCENES:
        for m in TOL_FULL:
            rr["%s_over_robust_%s" % (m, s)] = ratio((m, s), ("robust", s))
        rr["batch1_over_single_" + s] = ratio(("batch_1_thread", s), ("robust", s))
        rr["batch2_over_batch1_" + s] = ratio(("batch_2_threads", s), ("batch_1_thread", s))
        rr["threads_control_speedup_" + s] = ratio(("control_1_thread", s), ("control_2_threads", s))
        rr["batch_speedup_" + s] = ratio(("batch_1_thread", s), ("batch_2_threads", s))
    results["round_ratios"] = rr
    results["pairs"] = [{"generic_ns": float(p[1]), "disks_ns": float(p[2]), "near_edge_on_ns": float(p[3])}
                        for p in pairs]
    pg = results["peers"]["generic"]
    control = rr["threads_control_speedup_generic"]
    control_ok = control["median"] >= 1.9
    b21 = rr["batch2_over_batch1_generic"]
    gain_far = eindex[("seed_analytic", "far")]["max_ulp"] / max(1.0, eindex[("robust", "far")]["max_ulp"])
    gain_edge = (eindex[("seed_analytic", "near_edge_on")]["max_ulp"]
                 / max(1.0, eindex[("robust", "near_edge_on")]["max_ulp"]))
    results["targets"] = [
        # issue 15 (speed); time ratios are medians over rounds of the ratio within a round
        target("robust_over_tight_published_tangents_dir_generic",
               pg["tangents_dir"]["robust_over"]["tight_published_tangents_dir"], 1.5, "<=",
               "robust want=TANGENTS|DIR / tight published method (tangents + dir), generic"),
        target("robust_over_tight_published_full_generic", pg["full"]["robust_over"]["tight_published_full"],
               1.5, "<=", "robust full result / tight published method, full, same solid-angle kernel, generic"),
        target("robust_over_ltc_blinn_generic", pg["full"]["robust_over"]["tight_ltc_full"], 0.8, "<=",
               "robust full result / tight LTC Blinn cubic, full, same solid-angle kernel, generic"),
        target("robust_over_ltc_blinn_tangents_dir_generic",
               pg["tangents_dir"]["robust_over"]["tight_ltc_tangents_dir"], 0.8, "<=",
               "robust want=TANGENTS|DIR / tight LTC Blinn cubic (tangents + dir, as the shader), generic"),
        target("robust_over_fastest_tight_tangents_dir_generic", pg["tangents_dir"]["robust_over_fastest"],
               1.5, "<=", "robust want=TANGENTS|DIR / the fastest tight baseline with those outputs (%s), generic"
               % pg["tangents_dir"]["fastest"]),
        target("robust_over_fastest_tight_full_generic", pg["full"]["robust_over_fastest"], 1.5, "<=",
               "robust full result / the fastest tight full baseline (%s), generic" % pg["full"]["fastest"]),
        target("near_edge_on_over_generic", rr["near_edge_on_over_generic"], 1.2, "<=",
               "robust full result, near edge-on / generic (paired run, pairs.tsv)"),
        target("batch1_over_single_generic", rr["batch1_over_single_generic"], 0.35, "<=",
               "ffe_front_facing_batch (all outputs, 1 thread) per element / ffe_front_facing, generic"),
        target("batch1_over_single_thin", rr["batch1_over_single_thin"], 0.35, "<=",
               "the same, thin ellipses"),
        target("batch1_over_single_near_edge_on", rr["batch1_over_single_near_edge_on"], 0.5, "<=",
               "the same, near edge-on"),
        target("batch1_over_single_disks", rr["batch1_over_single_disks"], 0.5, "<=", "the same, disks"),
        target("batch2_over_batch1_generic", b21, 0.55, "<=",
               "batch wall time, 2 threads / 1 thread, generic (applies when the control loop shows >= 1.9)",
               applicable=control_ok, condition={"threads_control_speedup": control["median"], "at_least": 1.9,
                          "applicable": control_ok}),
        target("threads_control_speedup", control, 1.9, ">=",
               "control loop (fixed scalar work per element), 1 thread / 2 threads, in the generic rounds: "
               "the parallelism the machine gave (the condition of batch2_over_batch1_generic)"),
        # issue 19 (accuracy on demand): the tolerance entry's full result / the default one
        target("tol_10_over_robust_generic", rr["tol_10_over_robust_generic"], 0.4, "<=",
               "ffe_front_facing_tol at tol = 2^-10, full result / ffe_front_facing, generic"),
        target("tol_20_over_robust_generic", rr["tol_20_over_robust_generic"], 0.6, "<=",
               "ffe_front_facing_tol at tol = 2^-20, full result / ffe_front_facing, generic"),
        # the earlier benchmark issue's targets
        target("robust_over_seed_generic", rr["robust_over_seed_generic"], 1.0, "<=",
               "robust full result / the library's guarded published-method seed, generic"),
        target("certified_over_robust_generic", rr["certified_over_robust_generic"], 1.5, "<=",
               "certified path / robust full result, generic"),
        target("disks_over_generic", rr["disks_over_generic"], 0.5, "<=",
               "robust full result, disks / generic (paired run, pairs.tsv)"),
        target("accuracy_gain_far", gain_far, 1e6, ">=",
               "worst ulp of the published method (guarded seed) over the robust path's, far"),
        target("accuracy_gain_near_edge_on", gain_edge, 1e6, ">=",
               "worst ulp of the published method (guarded seed) over the robust path's, near edge-on"),
    ]
    json.dump(results, open(os.path.join(args.outdir, "results.json"), "w"), indent=1)
    write_markdown(results, tindex, rounds, os.path.join(args.outdir, "results.md"))
    if not args.no_plot:
        plot(results, os.path.join(args.outdir, "pareto.png"))
    print(open(os.path.join(args.outdir, "results.md")).read())


def span(r):
    return "%.2f (%.2f-%.2f)" % (r["median"], r["min"], r["max"])


def write_markdown(results, tindex, rounds, path):
    L = []
    n = results["timing"][0]["n"]
    reps = results["timing"][0]["reps"]
    L.append("Benchmark (`%s`): %d ellipses per scene for timing, %d rounds (median, min-max ns "
             "per ellipse), errors on the first %d of each scene against the mpmath oracle. "
             "Machine: %s, %s cores; %s. Time ratios are the median over the rounds of the ratio "
             "within a round (min-max over the rounds)."
             % (results["command"], n, reps, results["sample_size"], results["machine"].get("cpu", "?"),
                results["machine"].get("cores", "?"), results["machine"].get("cc", "?")))
    L.append("")
    L.append("Targets (`results.json`, key `targets`):")
    L.append("")
    L.append("| target | value (min-max) | from the rounds' fastest segments | goal | met |")
    L.append("|---|---|---|---|---|")
    for t in results["targets"]:
        val = ("%.2f (%.2f-%.2f)" % (t["value"], t["min"], t["max"]) if t["min"] != t["max"]
               else ("%.2f" % t["value"] if t["value"] < 1e4 else "%.1e" % t["value"]))
        met = {True: "yes", False: "**no**", None: "n/a (control < 1.9)"}[t["met"]]
        goal = "%g" % t["goal"]
        seg = "%.2f" % t["value_min_segment"] if "value_min_segment" in t else "-"
        L.append("| %s | %s | %s | %s %s | %s |" % (t["name"], val, seg, t["op"], goal, met))
    L.append("")
    L.append("The robust path against the tight baselines with the same outputs (ns per ellipse, "
             "median of the rounds; ratio: robust / baseline, within each round). Full results use the "
             "library's solid-angle kernel in every method, so only the cone computation differs. Last "
             "column: the same ratio from each round's fastest segment of %d inputs (the least disturbed "
             "figure on a shared machine)." % 5000)
    L.append("")
    L.append("| scene | outputs | robust ns | tight published ns | robust / published | tight LTC ns "
             "| robust / LTC | robust / fastest | the same, fastest segments |")
    L.append("|---|---|---|---|---|---|---|---|---|")
    for s in SCENES:
        for oset in ("tangents_dir", "full"):
            p = results["peers"][s][oset]
            pub, ltc = TIGHT[oset]
            L.append("| %s | %s | %.0f | %.0f | %s | %.0f | %s | **%s** | %s |" % (
                s.replace("_", " "), OUTPUT_NAMES[oset], tindex[(p["robust"], s)]["median_ns"],
                tindex[(pub, s)]["median_ns"], span(p["robust_over"][pub]), tindex[(ltc, s)]["median_ns"],
                span(p["robust_over"][ltc]), span(p["robust_over_fastest"]),
                span(p["robust_over_fastest"]["min_segment"])))
    L.append("")
    L.append("Every sampled method (errors over the tangents and the solid angle for the full result, over "
             "the tangents for tangents + dir; a method returning no result or a non-finite value is "
             "charged 2^52 ulp there, \"no digit\"):")
    L.append("")
    L.append("| scene | method | ns (min-max) | / fastest tight, same outputs | median ulp | max ulp "
             "| max ulp/kappa | no result or non-finite |")
    L.append("|---|---|---|---|---|---|---|---|")
    for r in results["errors"]:
        L.append("| %s | %s | %.0f (%.0f-%.0f) | %s | %s | %s | %s | %.1f%% |" % (
            r["scene"].replace("_", " "), LABELS[r["method"]], r["median_ns"], r["min_ns"], r["max_ns"],
            span(r["over_fastest_tight"]), fmt_ulp(r["median_ulp"]), fmt_ulp(r["max_ulp"]),
            fmt_ulp(r["max_ulp_over_kappa"]), 100 * r["failed_fraction"]))
    L.append("")
    L.append("Output subsets (`want`), batch and threads (robust path; values bit-identical to the full "
             "result). In parentheses: relative to the full robust result in the same scene, per round:")
    L.append("")
    extra = ["robust", "robust_tangents", "robust_tangents_solid_angle", "robust_tangents_dir",
             "robust_tangents_solid_angle_dir", "bounds_only", "bounded", "certified",
             "batch_1_thread", "batch_2_threads"] + TOL_FULL
    L.append("| method | " + " | ".join(s.replace("_", " ") for s in SCENES) + " |")
    L.append("|---|" + "---|" * len(SCENES))
    for m in extra:
        cells = []
        for s in SCENES:
            q = round_ratio(rounds[(m, s)], rounds[("robust", s)])
            cells.append("%.0f ns (%.2f)" % (tindex[(m, s)]["median_ns"], q["median"]))
        L.append("| %s | %s |" % (LABELS[m], " | ".join(cells)))
    rr = results["round_ratios"]
    for m in ("control_1_thread", "control_2_threads"):
        L.append("| %s | %s |" % (LABELS[m], " | ".join("%.0f ns" % tindex[(m, s)]["median_ns"] for s in SCENES)))
    L.append("| batch speed-up, 1 / 2 threads | %s |" % " | ".join(span(rr["batch_speedup_" + s]) for s in SCENES))
    L.append("| control speed-up, 1 / 2 threads | %s |"
             % " | ".join(span(rr["threads_control_speedup_" + s]) for s in SCENES))
    L.append("")
    L.append("(batch and control rows are wall time per element, thread creation included; the control "
             "loop is a fixed scalar floating-point work per element with chunks claimed dynamically, "
             "timed in the same rounds as the batch, so its speed-up is the parallelism the machine gave; "
             "the certified row is timed on the first 10000 inputs of each scene, the exact path on the first 300.)")
    L.append("")
    L.append("Exact fallbacks of the certified path (default tolerance 2^-40), over all inputs "
             "of each scene: the float kind is not generic (in-plane, circular, segment), the "
             "certificate cannot be proved, or its bound exceeds the tolerance.")
    L.append("")
    L.append("| scene | inputs | fallback rate | not generic | not proved | above tolerance |")
    L.append("|---|---|---|---|---|---|")
    for s in SCENES:
        f = results["fallback"][s]
        L.append("| %s | %d | %.3f%% | %d | %d | %d |" % (
            s.replace("_", " "), f["n"], 100.0 * f["fallbacks"] / f["n"], f["not_generic"],
            f["not_proved"], f["above_tolerance"]))
    open(path, "w").write("\n".join(L) + "\n")


if __name__ == "__main__":
    main()
