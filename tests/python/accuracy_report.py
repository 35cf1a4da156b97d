# SPDX-License-Identifier: MIT
"""Measure the worst error per input family against the mpmath oracle, for
the robust path and the published (seed) method, and write a Markdown table.

    .venv/bin/python tests/python/accuracy_report.py [--n 300] [--out build/accuracy.md]

Errors are relative, in ulps of the reference (README, "Accuracy"); "/kappa"
columns divide each error by max(1, kappa), the componentwise condition number
of that output with respect to the exact local coordinates (x, y, z, lx^2, ly^2).
The cases are seeded samples of tests/python/cases.py (reproducible).
"""
import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "python"))

from cases import GENERATORS, sample  # noqa: E402
from measure import measure, scaled  # noqa: E402


def fmt(v):
    if v is None:
        return "-"
    if math.isinf(v):
        return "inf"
    if v >= 1e4:
        return "%.1e" % v
    return "%.2f" % v


def family_row(name, n):
    worst = {"tan_major": 0.0, "tan_minor": 0.0, "solid_angle": 0.0, "dir": 0.0}
    worst_raw = 0.0
    seed_worst = 0.0
    seed_breakdowns = 0
    count = 0
    for case in sample(name, n):
        m = measure(case)
        if m is None:
            continue
        count += 1
        s = scaled(m)
        for k in ("tan_major", "tan_minor", "solid_angle"):
            worst[k] = max(worst[k], s[k])
        worst_raw = max(worst_raw, m["tan_major"], m["tan_minor"], m["solid_angle"])
        worst["dir"] = max(worst["dir"], m["dir"])
        sm = measure(case, method="seed")
        if sm["breakdown"]:
            seed_breakdowns += 1
        else:
            e = max(sm["tan_major"], sm["tan_minor"])
            seed_worst = max(seed_worst, e if math.isfinite(e) else math.inf)
    return count, worst, worst_raw, seed_worst, seed_breakdowns


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=300, help="cases per family")
    ap.add_argument("--out", default=None)
    args = ap.parse_args()
    lines = [
        "| family | cases | tan_major /kappa | tan_minor /kappa | solid angle /kappa | "
        "dir (ulp of angle) | worst raw ulp | seed: worst tangent ulp | seed breakdowns |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for name in GENERATORS:
        count, w, raw, sw, sb = family_row(name, args.n)
        lines.append("| %s | %d | %s | %s | %s | %s | %s | %s | %d |" % (
            name, count, fmt(w["tan_major"]), fmt(w["tan_minor"]), fmt(w["solid_angle"]),
            fmt(w["dir"]), fmt(raw), fmt(sw), sb))
        print(lines[-1], flush=True)
    text = "\n".join(lines) + "\n"
    if args.out:
        os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
        with open(args.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
