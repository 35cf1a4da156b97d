# SPDX-License-Identifier: MIT
"""`python -m ffe report [CASES.json] --out DIR`: the degenerate-case report.

CASES.json is a JSON list of objects with "center", "axis_x", "axis_y" (3
numbers each), "len_x", "len_y" and optionally "name"; numbers may be JSON
numbers or hex-float strings ("0x1.8p+1"). Each case is reported with its
exact kind (ffe.exact.classify: the exact path, no rounding), the robust and
the seed (published) results, the reference (ffe.reference: mpmath with as
many digits as the case's range needs), the errors in ulp and the condition
numbers. Invalid cases are reported with the reason and do not stop the
report. Without a file the built-in sweeps toward each degeneracy run, with
one plot each.

Writes DIR/report.md, DIR/report.json and DIR/*.png (the sweeps: one plot
per sweep; a cases file: cases-error-kappa.png, the error against kappa per
method, and cases-kinds.png, the kinds found). The cases are read and analysed
first; DIR is created only then, and every output is written to a temporary
file in DIR and renamed over its name (os.replace) once all are written, so a
failure leaves the previous outputs as they were. Errors (ReportError) name
the file they concern.
"""
import json
import math
import os
import tempfile

import mpmath as mp

from . import SeedBreakdown, front_facing
from . import reference as oracle
from ._numbers import describe as _describe, loads as _loads, vector as _vector
from ._numbers import number as _number
from ._progress import Progress


class ReportError(Exception):
    """The cases file cannot be read or is not a list, or an output cannot
    be written; the message names the path."""


def ulp_error(got, ref):
    return oracle.ulp_error(got, ref, cap=NO_DIGIT)

NO_DIGIT = 2.0 ** 52
FINITE_KINDS = ("generic", "circular_cone")


def _limit_values(kind):
    """Documented values of the kinds without a finite cone (README, Kinds)."""
    return {"observer_inside": (math.inf, math.inf, 2 * math.pi),
            "observer_on_rim": (math.inf, 1.0, math.pi),
            "point": (0.0, 0.0, 0.0)}.get(kind)


def _result(cone):
    return {"kind": cone.kind, "tan_major": cone.tan_major, "tan_minor": cone.tan_minor,
            "solid_angle": cone.solid_angle}


def analyze(case):
    """One case: a dict with the exact kind, each method's result and errors."""
    c, vx, vy, lx, ly = case
    row = {"input": [list(c), list(vx), list(vy), lx, ly]}
    try:
        robust = front_facing(*case)
    except ValueError as exc:
        row["invalid"] = str(exc)
        return row
    try:
        from . import exact as exact_path
    except ImportError:  # the exact library is not built: no exact kind
        exact_path = None
    if exact_path is not None:
        cls = exact_path.classify(*case)
        kind = cls["kind"]
        row["exact_stage"] = cls["stage"]
        try:
            e = exact_path.front_facing(*case)
            row["exact"] = {"kind": e.kind, "tan_major": e.tan_major, "tan_minor": e.tan_minor,
                            "solid_angle": e.solid_angle, "bits": e.bits}
        except exact_path.ExactLimit as exc:
            row["exact"] = {"kind": "limit: %s" % exc}
        try:
            cert = exact_path.certified(*case)
            row["certified"] = dict(_result(cert), fallback=cert.fallback,
                                    bound=max(cert.tan_major_bound, cert.tan_minor_bound,
                                              cert.solid_angle_bound))
        except exact_path.ExactLimit as exc:
            row["certified"] = {"kind": "limit: %s" % exc}
    else:
        kind = "unknown (the exact path is not built)"
    row["exact_kind"] = kind
    row["robust"] = _result(robust)
    try:
        row["seed"] = _result(front_facing(*case, method="seed"))
    except SeedBreakdown:
        row["seed"] = {"kind": "breakdown"}
    ref = None
    if kind in FINITE_KINDS:
        r = oracle.reference(*case)
        om = oracle.cone_solid_angle(r.tan_major, r.tan_minor)
        ref = (r.tan_major, r.tan_minor, om)
        row["kappa"] = max(r.kappa_major, r.kappa_minor, oracle.solid_angle_kappa(r))
    elif kind in ("edge_on", "segment"):
        # the wedge: tan_minor = 0 and no area; tan_major compared only for the flat kinds'
        # tangents' finiteness (its reference needs the in-plane 2x2 problem)
        ref = (None, 0.0, 0.0)
        row["kappa"] = None
    else:
        ref = _limit_values(kind)
        row["kappa"] = None
    row["reference"] = [None if v is None else float(v) for v in ref]
    for m in ("robust", "seed", "exact", "certified"):
        if m not in row:
            continue
        res = row[m]
        if res["kind"].startswith("limit"):
            res["errors_ulp"], res["max_error_ulp"], res["kind_ok"] = [NO_DIGIT] * 3, NO_DIGIT, False
            continue
        if res["kind"] == "breakdown":
            res["errors_ulp"] = [NO_DIGIT] * 3
            res["max_error_ulp"] = NO_DIGIT
            res["kind_ok"] = False
            continue
        errs = []
        for key, rv in zip(("tan_major", "tan_minor", "solid_angle"), ref):
            if rv is None:
                continue
            got = res[key]
            if isinstance(rv, float) and math.isinf(rv):
                errs.append(0.0 if got == rv else NO_DIGIT)
            else:
                errs.append(ulp_error(got, rv))
        res["errors_ulp"] = errs
        res["max_error_ulp"] = max(errs) if errs else 0.0
        res["kind_ok"] = res["kind"] == kind or (kind == "circular_cone" and res["kind"] == "generic"
                                                 and m != "certified")
    cert = row.get("certified")
    if cert is None:
        row["certified_fallback"] = "n/a (libffe_exact not built)"
    elif cert["kind"].startswith("limit"):
        row["certified_fallback"] = cert["kind"]
    else:
        row["certified_fallback"] = "%s, bound %.2g" % ("exact" if cert["fallback"] else "float",
                                                        cert["bound"])
    return row


def case_name(obj, i):
    v = obj.get("name") if isinstance(obj, dict) else None
    if isinstance(v, str):
        return v if len(v) <= 200 else v[:200] + "..."
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return repr(v)
    return "case %d" % i


def parse_case(obj, i):
    name = case_name(obj, i)
    if not isinstance(obj, dict):
        raise ValueError("expected an object with center, axis_x, axis_y, len_x, len_y, got %s"
                         % _describe(obj))
    out = []
    for f in ("center", "axis_x", "axis_y"):
        out.append(tuple(_vector(obj.get(f), f)))
    for f in ("len_x", "len_y"):
        if f not in obj:
            raise ValueError("%s: missing" % f)
        out.append(_number(obj[f], f))
    return name, tuple(out)


# ---------------------------------------------------------------- sweeps

EX, EY = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)
LX, LY = 1.0, 0.5


def _rot(theta):
    """Frame tilted by theta about the x axis (exact at theta = pi/2 is not
    representable; the sweep parameter is the angle to edge-on)."""
    return (1.0, 0.0, 0.0), (0.0, math.cos(theta), math.sin(theta))


def sweeps():
    """(name, title, parameter label, [(curve label, [(param, case)])])"""
    hs = [10.0 ** -k for k in range(1, 61, 3)]
    out = []
    out.append(("height", "observer height above the plane -> 0 (distance about 1)",
                "height / distance", [
                    ("projection inside", [(h, ((0.3, 0.1, h), EX, EY, LX, LY)) for h in hs]),
                    ("projection outside", [(h / 2.0, ((2.0, 0.0, h), EX, EY, LX, LY)) for h in hs]),
                    ("projection on the rim", [(h, ((1.0, 0.0, h), EX, EY, LX, LY)) for h in hs]),
                ]))
    ds = [10.0 ** k for k in range(0, 301, 15)]
    out.append(("distance", "distance -> infinity (oblique view)", "distance / size",
                [("oblique", [(d, ((0.6 * d, 0.3 * d, 0.74 * d), EX, EY, LX, LY)) for d in ds])]))
    es = [10.0 ** -k for k in range(1, 17)]
    out.append(("circle", "lx / ly -> 1 (near-circles), oblique view", "1 - ly / lx",
                [("oblique", [(e, ((0.7, 0.4, 1.5), EX, EY, 1.0, 1.0 - e)) for e in es])]))
    rs = [10.0 ** -k for k in range(1, 301, 15)]
    out.append(("thin", "ly -> 0 (thin ellipses), oblique view", "ly / lx",
                [("oblique", [(r, ((0.7, 0.4, 1.5), EX, EY, 1.0, r)) for r in rs])]))
    zs = [10.0 ** -k for k in range(0, 301, 15)]
    out.append(("center", "observer approaching the center along the normal", "height / lx",
                [("on the normal", [(z, ((0.0, 0.0, z), EX, EY, LX, LY)) for z in zs])]))
    ts = [10.0 ** -k for k in range(1, 17)]
    cases = []
    for t in ts:
        vx, vy = _rot(math.pi / 2 - t)
        cases.append((t, ((0.2, 0.1, 3.0), vx, vy, LX, LY)))
    out.append(("rotation", "ellipse rotating through edge-on (observer above, tilt toward 90 degrees)",
                "angle to edge-on [rad]", [("tilting", cases)]))
    return out


def _first_failure(points, method):
    for p, row in points:
        res = row.get(method, {})
        if res.get("kind") == "breakdown" or not res.get("kind_ok", True) \
                or res.get("max_error_ulp", 0.0) >= NO_DIGIT:
            return p
    return None


def _log_limits(values):
    """Log-axis limits covering the positive finite values with a margin of
    3% of the span in decades (at least 0.1 decade), kept inside the float64
    range: matplotlib's own margins overflow for data up to 1e300 and it then
    fell back to 1..10."""
    vals = [v for v in values if v is not None and 0.0 < v < math.inf]
    if not vals:
        return None
    lo, hi = math.log10(min(vals)), math.log10(max(vals))
    pad = max(0.1, 0.03 * (hi - lo))
    return 10.0 ** max(lo - pad, min(lo, -307.0)), 10.0 ** min(hi + pad, max(hi, 307.0))


def _set_log_axis(ax, which, limits):
    """Log scale on ax.xaxis or ax.yaxis with these limits and decade ticks
    placed here: matplotlib's LogLocator steps past 1e308 for data spanning
    hundreds of decades and its formatter then overflows."""
    import matplotlib.ticker as mticker
    lo, hi = limits
    getattr(ax, "set_%slim" % which)(lo, hi)  # first: no autoscaling on the change of scale
    getattr(ax, "set_%sscale" % which)("log")
    a, b = math.ceil(math.log10(lo)), math.floor(math.log10(hi))
    step = max(1, math.ceil((b - a + 1) / 12))
    axis = getattr(ax, "%saxis" % which)
    axis.set_major_locator(mticker.FixedLocator([10.0 ** k for k in range(a, b + 1, step)]))
    axis.set_major_formatter(mticker.FuncFormatter(lambda v, _: "$10^{%d}$" % round(math.log10(v))))
    if step > 1:
        axis.set_minor_locator(mticker.NullLocator())


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def draw_sweep(sweep, rows):
    """The plot of one sweep, as a matplotlib Figure (closed to pyplot; save
    it with fig.savefig). rows: {curve label: [(parameter, analyze row)]}."""
    plt = _pyplot()
    name, title, xlabel, curves = sweep
    fig, ax = plt.subplots(figsize=(8, 5))
    styles = {"robust": ("o", "-"), "seed": ("s", "--")}
    colors = ["#1f77b4", "#ff7f0e", "#2ca02c"]
    all_x = []
    for ci, (label, _) in enumerate(curves):
        pts = rows[label]
        for m in ("robust", "seed"):
            xs = [p for p, r in pts if "invalid" not in r]
            ys = [max(0.5, r[m]["max_error_ulp"]) for p, r in pts if "invalid" not in r]
            all_x += xs
            mk, ls = styles[m]
            ax.plot(xs, ys, marker=mk, linestyle=ls, color=colors[ci], markersize=4,
                    label="%s, %s" % ("robust" if m == "robust" else "seed (published)", label))
            first = _first_failure(pts, m)
            if first is not None:
                ax.axvline(first, color=colors[ci], linestyle=ls, alpha=0.3)
    _set_log_axis(ax, "x", _log_limits(all_x) or (0.1, 10.0))
    _set_log_axis(ax, "y", (0.3, NO_DIGIT * 30))
    ax.axhline(NO_DIGIT, color="grey", linestyle=":")
    ax.annotate("2^52 ulp: no correct digit, no result or wrong kind", xy=(0.01, NO_DIGIT),
                xycoords=("axes fraction", "data"), xytext=(0, -12), textcoords="offset points",
                fontsize=8, color="grey")
    ax.set_xlabel(xlabel + " (log scale)")
    ax.set_ylabel("worst error of tan_major, tan_minor, solid angle [ulp]")
    ax.set_title(title + "\n(vertical lines: first value where a method fails)", fontsize=10)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    plt.close(fig)
    return fig


METHOD_STYLE = {"robust": ("o", "#1f77b4"), "seed": ("s", "#ff7f0e"), "exact": ("^", "#2ca02c"),
                "certified": ("D", "#9467bd")}


def draw_cases_error(data):
    """Cases file: the worst error (ulp) of each method against kappa, for the
    cases with a finite cone (a Figure)."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(8, 5))
    kappas = [r["kappa"] for r in data if r.get("kappa") is not None]
    for m, (mk, color) in METHOD_STYLE.items():
        pts = [(r["kappa"], max(0.5, r[m]["max_error_ulp"])) for r in data
               if r.get("kappa") is not None and "max_error_ulp" in r.get(m, {})]
        if pts:
            ax.scatter([max(k, 1.0) for k, _ in pts], [e for _, e in pts], marker=mk, color=color,
                       s=18, label="%s (%d cases)" % (m, len(pts)), alpha=0.8)
    xlim = _log_limits([max(k, 1.0) for k in kappas] or [1.0])
    _set_log_axis(ax, "x", xlim)
    _set_log_axis(ax, "y", (0.3, NO_DIGIT * 30))
    ks = [10.0 ** (math.log10(xlim[0]) + t * (math.log10(xlim[1]) - math.log10(xlim[0])) / 50)
          for t in range(51)]
    ax.plot(ks, [8 * k for k in ks], color="grey", linestyle="--", label="contract: 8 ulp x kappa")
    ax.axhline(NO_DIGIT, color="grey", linestyle=":")
    ax.set_xlabel("kappa (condition number, log scale; 1 where below)")
    ax.set_ylabel("worst error of tan_major, tan_minor, solid angle [ulp]")
    ax.set_title("error against kappa per method (%d cases with a finite cone; 2^52: no digit)"
                 % len(kappas), fontsize=10)
    if kappas:
        ax.legend(fontsize=8, loc="upper left")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    plt.close(fig)
    return fig


def draw_cases_kinds(data):
    """Cases file: how many cases of each kind, exact and per method (a Figure)."""
    plt = _pyplot()
    from . import KINDS
    fig, ax = plt.subplots(figsize=(8, 5))
    series = [("exact kind", [r.get("exact_kind") for r in data])] + \
        [(m, [r[m]["kind"] for r in data if m in r]) for m in ("robust", "seed", "certified")]
    labels = list(KINDS) + ["other"]
    width = 0.8 / len(series)
    for si, (label, kinds) in enumerate(series):
        counts = [sum(1 for k in kinds if k == name) for name in KINDS]
        counts.append(sum(1 for k in kinds if k is not None and k not in KINDS))
        ax.bar([j + si * width for j in range(len(labels))], counts, width=width, label=label)
    ax.set_xticks([j + 0.4 - width / 2 for j in range(len(labels))])
    ax.set_xticklabels(labels, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("cases")
    n_invalid = sum(1 for r in data if "invalid" in r or "failed" in r)
    ax.set_title("kinds found (%d cases, %d invalid or failed; 'other': breakdown or limit)"
                 % (len(data), n_invalid), fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    plt.close(fig)
    return fig


# ---------------------------------------------------------------- sampling

# an 8 x 8 grid of stratum centers and the corners' neighbours: what a renderer draws
_SAMPLING_U = [((i + 0.5) / 8, (j + 0.5) / 8) for i in range(8) for j in range(8)] + [
    (2.0 ** -40, 0.5), (1 - 2.0 ** -40, 0.5), (0.5, 2.0 ** -40), (0.5, 1 - 2.0 ** -40)]


def sample_check(case):
    """The sampler on one case: None when the cone has no solid angle (the
    documented error), else a dict with the worst round trip |inverse(sample(u))
    - u| in units of 2^-53 (away from the edge slabs u1 within 1e-3 of 0 or 1,
    where the slab width is ill-conditioned), the worst |norm - 1| of a sample,
    and for cones that lie in front of the observer the worst excess
    sqrt((x/lx)^2 + (y/ly)^2) - 1 of each sampled ray's hit on the ellipse's
    plane (mpmath, 40 digits: independent of the sampler's formulas), in units
    of what a world-frame unit vector resolves."""
    import numpy as np
    from . import Cone, sample, sample_inverse
    center, vx, vy, lx, ly = case
    cone = front_facing(center, vx, vy, lx, ly)
    if cone.kind in ("edge_on", "segment", "point"):
        return None
    u = np.array(_SAMPLING_U)
    d = sample(cone, u)
    out = {"kind": cone.kind, "finite": bool(np.isfinite(d).all()),
           "norm_error": float(np.abs(np.einsum("ij,ij->i", d, d) - 1).max())}
    # the round trip of the map itself, in the cone's own frame (a world-frame unit
    # vector cannot resolve a position inside a cone narrower than about 2^-53 rad)
    own = Cone(kind=cone.kind, dir=(0.0, 0.0, 1.0), major=(1.0, 0.0, 0.0), minor=(0.0, 1.0, 0.0),
               tan_major=cone.tan_major, tan_minor=cone.tan_minor, solid_angle=cone.solid_angle)
    back = sample_inverse(own, sample(own, u))
    inner = (u[:, 0] > 1e-3) & (u[:, 0] < 1 - 1e-3)
    out["round_trip_ulp"] = float(np.abs(back - u)[inner, 0].max() * 2.0 ** 53)
    if cone.kind in ("generic", "circular_cone"):
        # in units of what the world-frame unit vector can resolve: 64 u of the
        # cone's rounding and 16 u (4 u per component) over its minor angular size
        size = cone.tan_minor / (1 + cone.tan_major ** 2)
        tol = 64 * 2.0 ** -53 + 16 * 2.0 ** -53 / size
        with mp.workdps(40):
            C, Vx, Vy = ([mp.mpf(t) for t in v] for v in (center, vx, vy))
            n = [Vx[1] * Vy[2] - Vx[2] * Vy[1], Vx[2] * Vy[0] - Vx[0] * Vy[2], Vx[0] * Vy[1] - Vx[1] * Vy[0]]
            cn = sum(C[i] * n[i] for i in range(3))
            worst = -mp.inf
            for row in d:
                D = [mp.mpf(float(t)) for t in row]
                dn = sum(D[i] * n[i] for i in range(3))
                if not dn or cn / dn <= 0:
                    worst = mp.inf
                    break
                t = cn / dn
                P = [t * D[i] - C[i] for i in range(3)]
                x = sum(P[i] * Vx[i] for i in range(3)) / lx
                y = sum(P[i] * Vy[i] for i in range(3)) / ly
                worst = max(worst, mp.sqrt(x * x + y * y) - 1)
            out["hit_excess"] = float(worst / tol)
    return out


def run_sampling(all_sweeps):
    """The sampling lines of the report and their rows: per sweep curve, how
    many points were sampled, the worst figures of sample_check."""
    lines = ["## Sampling along the sweeps", "",
             "`ffe.sample` on every sweep point (an 8 x 8 grid of stratum centers and four "
             "points 2^-40 from the square's edges): points sampled (the others have no solid "
             "angle: `edge_on`, `segment`, `point`; \"refused\" counts the cones the sampler refuses "
             "with `FFE_ERR_BAD_CONE`, their tangents outside its documented range 2^-960 .. 2^250), "
             "samples not finite, "
             "the worst round trip |inverse(sample(u)) - u1| in units of 2^-53, in the cone's own frame "
             "(u1 within 1e-3 of 0 or 1 left out: the edge slabs' width is ill-conditioned there), "
             "the worst |norm - 1| of a world-frame sample, and the worst sqrt((x/lx)^2 + (y/ly)^2) - 1 "
             "of a sampled ray's hit on the ellipse's plane (mpmath, 40 digits) in units of what a "
             "world-frame unit vector resolves (64 u + 16 u over the cone's minor angular size): "
             "at most 1 means every ray meets the ellipse within rounding; not defined for the "
             "observer in the plane, whose map is the limiting hemisphere or lune.", "",
             "| sweep | curve | sampled | not finite | round trip (2^-53) | norm - 1 | hit excess / rounding |",
             "|---|---|---|---|---|---|---|"]
    rows = []
    for name, _title, _xlabel, curves in all_sweeps:
        for label, pts in curves:
            got = []
            for p, case in pts:
                try:
                    r = sample_check(case)
                except ValueError as exc:
                    r = {"error": str(exc)}
                if r is not None:
                    got.append(r)
                    rows.append({"sweep": name, "curve": label, "parameter": p, **r})
            ok = [r for r in got if "error" not in r]
            hits = [r["hit_excess"] for r in ok if "hit_excess" in r]
            lines.append("| %s | %s | %d of %d%s | %d | %s | %s | %s |" % (
                name, label, len(ok), len(pts),
                "" if len(ok) == len(got) else " (%d refused)" % (len(got) - len(ok)),
                sum(1 for r in ok if not r["finite"]),
                "%.3g" % max(r["round_trip_ulp"] for r in ok) if ok else "-",
                "%.2g" % max(r["norm_error"] for r in ok) if ok else "-",
                "%.2g" % max(hits) if hits else "-"))
    lines.append("")
    return lines, rows


def _fmt(v):
    if v is None:
        return "-"
    if v >= NO_DIGIT:
        return "no digit"
    return "%.3g" % v


def run_sweeps(outdir=None):
    """(report lines, report.json rows, {png name: Figure}); outdir unused
    (kept for callers of the earlier signature)."""
    figures = {}
    data = []
    lines = []
    summary = []
    worst_robust = 0.0
    all_sweeps = list(sweeps())
    total = sum(len(pts) for _, _, _, curves in all_sweeps for _, pts in curves)
    progress = Progress("report", total)
    for sweep in all_sweeps:
        name, title, xlabel, curves = sweep
        rows = {}
        for label, pts in curves:
            rows[label] = []
            for p, case in pts:
                rows[label].append((p, analyze(case)))
                progress.step("sweep %s" % name)
        png = "sweep-%s.png" % name
        figures[png] = draw_sweep(sweep, rows)
        lines.append("## %s\n\n![%s](%s)\n" % (title, name, png))
        lines.append("| curve | %s | exact kind | robust kind | robust worst ulp | seed kind | seed worst ulp |" % xlabel)
        lines.append("|---|---|---|---|---|---|---|")
        for label, pts in rows.items():
            fr, fs = _first_failure(pts, "robust"), _first_failure(pts, "seed")
            summary.append((title, label, fr, fs))
            for p, r in pts:
                if "invalid" in r:
                    lines.append("| %s | %.3g | invalid: %s | | | | |" % (label, p, r["invalid"]))
                    continue
                worst_robust = max(worst_robust, r["robust"]["max_error_ulp"])
                lines.append("| %s | %.3g | %s | %s | %s | %s | %s |" % (
                    label, p, r["exact_kind"], r["robust"]["kind"], _fmt(r["robust"]["max_error_ulp"]),
                    r["seed"]["kind"], _fmt(r["seed"].get("max_error_ulp"))))
                data.append({"sweep": name, "curve": label, "parameter": p, **r})
        lines.append("")
    progress.__exit__(None, None, None)
    n_points = len(data)
    sampling_lines, sampling_rows = run_sampling(all_sweeps)
    lines += sampling_lines
    data += [{"sampling": True, **r} for r in sampling_rows]
    head = ["# Degenerate-case report (built-in sweeps)", ""]
    robust_fail = [s for s in summary if s[2] is not None]
    head.append("**Findings.** Over %d sweep points toward six degeneracies, the robust path's worst "
                "error is %s ulp and it %s. The published (seed) method fails (no result, a "
                "non-finite value, no correct digit or the wrong kind) on %d of the %d curves; "
                "where it first fails:" % (
                    n_points, _fmt(worst_robust),
                    "never fails" if not robust_fail else "fails on %d curves" % len(robust_fail),
                    sum(1 for s in summary if s[3] is not None), len(summary)))
    head.append("")
    head.append("| sweep | curve | robust first fails at | seed first fails at |")
    head.append("|---|---|---|---|")
    for title, label, fr, fs in summary:
        head.append("| %s | %s | %s | %s |" % (title, label, "never" if fr is None else "%.3g" % fr,
                                              "never" if fs is None else "%.3g" % fs))
    head.append("")
    head.append("Errors are relative, in ulp of the reference (mpmath, `ffe.reference`, with the digits "
                "the case needs); the kinds are checked against the certified classification of the "
                "exact path (`ffe.exact`, CGAL; cross-checked in the tests by tests/python/rational_kind.py), "
                "whose correctly rounded values are in report.json; 'no digit' is 2^52 ulp. The certified "
                "column says whether the certified path (`method=\"certified\"`, tolerance 2^-40) "
                "answered with the certified float result or fell back to the exact path, and the "
                "relative bound it proved.")
    head.append("")
    return head + lines, data, figures


def read_cases(cases_path):
    """The cases file as a list (ReportError naming the path otherwise)."""
    try:
        with open(cases_path, encoding="utf-8-sig") as f:
            raw = _loads(f.read())
    except UnicodeDecodeError as exc:
        raise ReportError("cannot read cases %s: not UTF-8 text (offset %d)" % (cases_path, exc.start)) from None
    except OSError as exc:
        raise ReportError("cannot read cases %s: %s" % (cases_path, exc.strerror or exc)) from None
    except json.JSONDecodeError as exc:
        raise ReportError("cannot read cases %s: not JSON: %s" % (cases_path, exc)) from None
    except RecursionError:
        raise ReportError("cannot read cases %s: JSON nested too deeply" % cases_path) from None
    if not isinstance(raw, list):
        raise ReportError("%s: the cases file must hold a JSON list of objects, got %s"
                          % (cases_path, _describe(raw)))
    return raw


def run_cases(cases_path, raw=None):
    """(report lines, report.json rows, {png name: Figure}). One case that
    is invalid, or whose analysis fails, is reported as such and does not
    stop the others."""
    if raw is None:
        raw = read_cases(cases_path)
    data, lines = [], []
    n_invalid = 0
    progress = Progress("report", len(raw))
    for i, obj in enumerate(raw):
        progress.step("case %d" % (i + 1))
        name = case_name(obj, i)
        try:
            name, case = parse_case(obj, i)
            row = analyze(case)
        except ValueError as exc:
            row = {"invalid": str(exc)}
        except Exception as exc:  # noqa: BLE001 -- one case never stops the report
            row = {"invalid": "analysis failed: %s: %s" % (type(exc).__name__, exc)}
        row["name"] = name
        data.append(row)
        if "invalid" in row:
            n_invalid += 1
    progress.__exit__(None, None, None)
    worst = max((r["robust"]["max_error_ulp"] for r in data if "robust" in r), default=0.0)
    kind_bad = [r["name"] for r in data if "robust" in r and not r["robust"]["kind_ok"]]
    lines += ["# Degenerate-case report (%s)" % cases_path, ""]
    certs = [r["certified"] for r in data if "certified" in r and "fallback" in r["certified"]]
    cert_bad = [r["name"] for r in data if "certified" in r and not r["certified"].get("kind_ok", True)]
    lines.append("**Findings.** %d cases, %d invalid (reported with the reason). Robust path: worst error "
                 "%s ulp; kind different from the exact one on %d case(s)%s. Certified path: %d of %d "
                 "answered by the certified float result, %d by the exact path; kind different from "
                 "the exact one on %d case(s)." % (
                     len(data), n_invalid, _fmt(worst), len(kind_bad),
                     (": " + ", ".join(kind_bad)) if kind_bad else "",
                     sum(1 for c in certs if not c["fallback"]), len(certs),
                     sum(1 for c in certs if c["fallback"]), len(cert_bad)))
    lines.append("")
    lines.append("| case | exact kind (stage) | robust kind | robust tan_major, tan_minor, solid angle | robust ulp | kappa | seed kind | seed ulp | exact ulp | certified fallback |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    for r in data:
        if "invalid" in r:
            lines.append("| %s | invalid: %s | | | | | | | | |" % (r["name"], r["invalid"]))
            continue
        rb = r["robust"]
        lines.append("| %s | %s (%s) | %s | %.17g, %.17g, %.17g | %s | %s | %s | %s | %s | %s |" % (
            r["name"], r["exact_kind"], r.get("exact_stage", "rational"), rb["kind"], rb["tan_major"],
            rb["tan_minor"], rb["solid_angle"], _fmt(rb["max_error_ulp"]), _fmt(r["kappa"]), r["seed"]["kind"],
            _fmt(r["seed"].get("max_error_ulp")), _fmt(r.get("exact", {}).get("max_error_ulp")),
            r["certified_fallback"]))
    lines.append("")
    lines.append("Plots: cases-error-kappa.png (the worst error of each method against kappa), "
                 "cases-kinds.png (the kinds found).")
    lines.append("")
    figures = {"cases-error-kappa.png": draw_cases_error(data), "cases-kinds.png": draw_cases_kinds(data)}
    return lines, data, figures


def _json_safe(v):
    if isinstance(v, float) and not math.isfinite(v):
        return "inf" if v > 0 else ("-inf" if v < 0 else "nan")
    if isinstance(v, dict):
        return {k: _json_safe(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_json_safe(x) for x in v]
    return v


def _umask():
    mask = os.umask(0o22)
    os.umask(mask)
    return mask


def _write_outputs(outdir, outputs):
    """outputs: {file name: writer(binary file)}. Each goes to a temporary
    file in outdir; when all are written they are renamed over their names.
    ReportError names the path that failed; no temporary file is left."""
    try:
        os.makedirs(outdir, exist_ok=True)
    except OSError as exc:
        raise ReportError("cannot create the output directory %s: %s" % (outdir, exc.strerror or exc)) from None
    temps = []
    try:
        for name, write in outputs.items():
            final = os.path.join(outdir, name)
            if os.path.isdir(final):
                raise ReportError("cannot write %s: it is a directory" % final)
            try:
                fd, tmp = tempfile.mkstemp(prefix="." + name + ".", suffix=".tmp", dir=outdir)
            except OSError as exc:
                raise ReportError("cannot write %s: %s" % (final, exc.strerror or exc)) from None
            temps.append((tmp, final))
            try:
                os.chmod(tmp, 0o666 & ~_umask())  # as open() would create it (mkstemp: 0600)
                with os.fdopen(fd, "wb") as f:
                    write(f)
            except OSError as exc:
                raise ReportError("cannot write %s: %s" % (final, exc.strerror or exc)) from None
        for tmp, final in temps:
            try:
                os.replace(tmp, final)
            except OSError as exc:
                raise ReportError("cannot write %s: %s" % (final, exc.strerror or exc)) from None
    finally:
        for tmp, _ in temps:
            if os.path.exists(tmp):
                os.unlink(tmp)


def main(cases_path, outdir):
    """Run the report (a cases file, or the sweeps when cases_path is None)
    and write DIR/report.md, report.json and the plots; returns the report's
    lines. ReportError names the file concerned."""
    if cases_path:
        lines, data, figures = run_cases(cases_path, read_cases(cases_path))
    else:
        lines, data, figures = run_sweeps()
    md = ("\n".join(lines) + "\n").encode("utf-8")
    js = json.dumps(_json_safe(data), indent=1).encode("utf-8")
    outputs = {"report.md": lambda f: f.write(md), "report.json": lambda f: f.write(js)}
    for png, fig in figures.items():
        outputs[png] = (lambda fig: lambda f: fig.savefig(f, format="png", dpi=100))(fig)
    _write_outputs(outdir, outputs)
    return lines
