# SPDX-License-Identifier: MIT
"""Measure the stress driver's candidates against the oracle and keep the
worst cases as a regression file (CORE-MATH style: one case per line, hex
floats, a comment saying how it was found).

    python tests/stress/select_worst.py CANDIDATES.txt OUT.wc --how "..."

Each kept line is "cx cy cz vxx vxy vxz vyx vyy vyz lx ly # entry family
error/kappa" for entry robust (ffe_front_facing) or conjugate
(ffe_front_facing_conjugate on a = lx Vx, b = ly Vy, exact for the probed
inputs). tests/python/test_stress_regressions.py replays the file.
"""
import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "python"))

import ffe  # noqa: E402
from measure import measure, scaled, ulp_error  # noqa: E402

KEEP = 8


def parse(line):
    data, _, comment = line.partition("#")
    v = [float.fromhex(t) for t in data.split()]
    return (tuple(v[0:3]), tuple(v[3:6]), tuple(v[6:9]), v[9], v[10]), comment.split()


def conjugate_scaled(case, m):
    """The conjugate entry against the exact dual of its own input a, b (the
    ellipse {C + u a + v b}, which differs from the robust entry's reading of
    nearly orthonormal axes by a rounding-level perturbation); kappa from the
    orthonormal description, as in tests/python/test_accuracy.py."""
    from test_accuracy import world_reference
    c, vx, vy, lx, ly = case
    a, b = [lx * t for t in vx], [ly * t for t in vy]
    cone = ffe.front_facing_conjugate(c, a, b)
    ref = world_reference(c, a, b)
    if ref is None:
        return 0.0
    return max(ulp_error(cone.tan_major, ref[0]) / max(1.0, m["kappa_major"]),
               ulp_error(cone.tan_minor, ref[1]) / max(1.0, m["kappa_minor"]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("candidates")
    ap.add_argument("out")
    ap.add_argument("--how", default="make stress")
    args = ap.parse_args()
    robust, conj = [], []
    for line in open(args.candidates):
        case, comment = parse(line)
        m = measure(case)
        if m is None:
            continue
        s = scaled(m)
        family = comment[0] if comment else "?"
        robust.append((max(s.values()), case, family))
        pow2 = all(v > 0 and math.frexp(v)[0] == 0.5 for v in (case[3], case[4]))
        if pow2:
            conj.append((conjugate_scaled(case, m), case, family))
    robust.sort(key=lambda t: -t[0])
    conj.sort(key=lambda t: -t[0])
    with open(args.out, "w") as f:
        f.write("# Worst cases found by the stress driver (%s), measured against the oracle.\n" % args.how)
        f.write("# cx cy cz vxx vxy vxz vyx vyy vyz lx ly # entry family max(error/max(1,kappa)) [ulp]\n")
        for entry, rows in (("robust", robust), ("conjugate", conj)):
            for err, case, family in rows[:KEEP]:
                c, vx, vy, lx, ly = case
                vals = list(c) + list(vx) + list(vy) + [lx, ly]
                f.write(" ".join(float.hex(v) for v in vals) + " # %s %s %.3g\n" % (entry, family, err))
    print("select_worst: %d candidates measured; worst robust %.3g ulp/kappa (%s), worst conjugate %.3g (%s)"
          % (len(robust), robust[0][0], robust[0][2], conj[0][0] if conj else 0.0,
             conj[0][2] if conj else "-"))


if __name__ == "__main__":
    main()
