# SPDX-License-Identifier: MIT
"""The sampling benchmark's report (issue 21): reads OUT/sampling.tsv written
by build/bench/bench_sampling and writes OUT/sampling.md (timings, the MSE
table at equal sample count and at equal time, each issue target with its
measured value) and OUT/sampling.png (MSE against tilt, per distance and
sample count) when matplotlib is installed.

usage: python bench/sampling.py OUTDIR [--command "make bench-sampling"]
"""
import argparse
import collections
import os


def read(path):
    times, mse = {}, collections.defaultdict(dict)
    for line in open(path):
        if line.startswith("#"):
            continue
        f = line.rstrip("\n").split("\t")
        if f[0] == "time":
            times[f[1]] = tuple(float(v) for v in f[4:7])  # median, min, max ns
        else:
            method, dist, tilt, n, err = f[1], float(f[2]), float(f[3]), int(f[4]), float(f[5])
            mse[(dist, tilt, n)][method] = (err, float(f[6]), float(f[7]))
    return times, mse


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("outdir")
    ap.add_argument("--command", default="make bench-sampling")
    args = ap.parse_args()
    times, mse = read(os.path.join(args.outdir, "sampling.tsv"))
    lines = ["# Sampling benchmark", "", "Reproduce: `%s` (bench/bench_sampling.c, bench/sampling.py)." % args.command, ""]
    lines += ["## Time", "", "| what | ns (median of 7) | min | max |", "|---|---|---|---|"]
    labels = {"setup": "set-up: ffe_front_facing + ffe_sampler_init, per cone",
              "sampler_init": "ffe_sampler_init alone, per cone",
              "solid_angle": "ffe_sample_batch, per sample (lanes: AVX-512, AVX2 or portable, the best here)",
              "sample_single": "ffe_sample, one call per sample",
              "area": "area sampling + pdf conversion, per sample (estimate included)",
              "cap": "bounding-cap sampling + ray/ellipse test, per sample (estimate included)"}
    for k, lab in labels.items():
        if k in times:
            lines.append("| %s | %.1f | %.1f | %.1f |" % ((lab,) + times[k]))
    ratio = times["solid_angle"][0] / times["area"][0]
    single = times["sample_single"][0] / times["area"][0] if "sample_single" in times else float("nan")
    lines += ["", "Per sample, ffe_sample_batch / area sampling: **%.1fx** (target <= 4x: %s); one ffe_sample "
              "call per sample / area sampling: %.1fx (%s). The area sampler is the scalar loop a renderer "
              "writes (not in lanes)."
              % (ratio, "met" if ratio <= 4 else "NOT met", single, "met" if single <= 4 else "NOT met"), ""]
    lines += ["## Mean squared error of the irradiance estimate (relative RMSE in parentheses)", "",
              "Ellipse light 1 x 0.5 (half-lengths), radiance 1, at the distance on the receiver's normal, "
              "tilted about its major axis (tilt 89 = grazing); k x k jittered strata; reference by the "
              "boundary integral (8192-point trapezoid). `area = t` is area sampling with as many samples "
              "as fit in the solid-angle estimate's time (capped at 4096).", "",
              "| distance | tilt | n | solid angle (ffe) | area | cap | area / ffe | area = t (n) | area = t / ffe |",
              "|---|---|---|---|---|---|---|---|---|"]
    worst_equal_count = 0.0
    grazing_gain = []
    equal_time_60 = []
    for (dist, tilt, n), row in sorted(mse.items()):
        sa, ar, cp, at = row["solid_angle"], row["area"], row["cap"], row["area_equal_time"]
        ref = sa[1]

        def cell(v):
            return "%.2e (%.1e)" % (v, v ** 0.5 / ref)
        g = ar[0] / sa[0] if sa[0] > 0 else float("inf")
        gt = at[0] / sa[0] if sa[0] > 0 else float("inf")
        worst_equal_count = max(worst_equal_count, sa[0] / ar[0] if ar[0] > 0 else 0.0)
        if tilt >= 80:
            grazing_gain.append(g)
        if tilt >= 60:
            equal_time_60.append(gt)
        lines.append("| %g | %g | %d | %s | %s | %s | %.3g | %s (%d) | %.3g |"
                     % (dist, tilt, n, cell(sa[0]), cell(ar[0]), cell(cp[0]), g, cell(at[0]), int(at[2]), gt))
    lines += ["", "## Against the issue's targets", "",
              "- per sample <= 4x area sampling: batch %.1fx, %s; single call %.1fx, %s"
              % (ratio, "met" if ratio <= 4 else "NOT met", single, "met" if single <= 4 else "NOT met"),
              "- MSE >= 10x lower than area sampling at tilt >= 80 degrees (equal count): smallest gain %.3gx, %s"
              % (min(grazing_gain), "met" if min(grazing_gain) >= 10 else "NOT met"),
              "- never more than 1.2x higher anywhere (equal count): worst ffe / area %.3g, %s"
              % (worst_equal_count, "met" if worst_equal_count <= 1.2 else "NOT met"),
              "- lower than area sampling at equal time wherever tilt >= 60: %d of %d cells (smallest area/ffe %.3g), %s"
              % (sum(g > 1 for g in equal_time_60), len(equal_time_60), min(equal_time_60),
                 "met" if min(equal_time_60) > 1 else "NOT met"), ""]
    open(os.path.join(args.outdir, "sampling.md"), "w").write("\n".join(lines))
    print("\n".join(lines))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("sampling: matplotlib missing, no plot")
        return
    dists = sorted({k[0] for k in mse})
    ns = sorted({k[2] for k in mse})
    fig, axes = plt.subplots(len(ns), len(dists), figsize=(3.2 * len(dists), 2.6 * len(ns)), squeeze=False)
    for i, n in enumerate(ns):
        for j, dist in enumerate(dists):
            ax = axes[i][j]
            keys = sorted(k for k in mse if k[0] == dist and k[2] == n)
            tilts = [k[1] for k in keys]
            for method, style in (("solid_angle", "o-"), ("area", "s--"), ("cap", "^:"), ("area_equal_time", "x-.")):
                ax.semilogy(tilts, [mse[k][method][0] / mse[k][method][1] ** 2 for k in keys], style, label=method, ms=3)
            ax.set_title("distance %g, n %d" % (dist, n), fontsize=8)
            ax.tick_params(labelsize=7)
            if i == len(ns) - 1:
                ax.set_xlabel("tilt (degrees)", fontsize=8)
            if j == 0:
                ax.set_ylabel("relative MSE", fontsize=8)
    axes[0][0].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(args.outdir, "sampling.png"), dpi=110)


if __name__ == "__main__":
    main()
