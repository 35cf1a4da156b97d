# SPDX-License-Identifier: MIT
"""Search for hard cases of the correctly rounded path (issue 20): random
inputs of the families of ffe.testing and of two wide-cone families of the
correctly rounded path's own (the observer near the rim and the plane, as in
make bench-cr's near_rim scene, and just above the ellipse), and of the whole
binary64 range by scaling, scored by the distance of each exact tangent and
of the exact solid angle to the nearest rounding midpoint, in ulps, as
computed by the independent mpmath oracle (ffe.reference at 220 digits, the
solid angle by mpmath's R_J at 60 digits from those tangents; the library is
not called). The closest cases per family and output are written in the
manner of tests/stress/worst.wc (hex floats, one case per line, a comment
saying where it came from):

    .venv/bin/python tests/python/cr_search.py N SEED [KEEP] > tests/cr_worst.wc

tests/python/test_correctly_rounded.py replays the file against the exact path.
"""
import math
import os
import sys

import mpmath as mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import oracle  # noqa: E402
import random  # noqa: E402

from ffe.reference import cone_solid_angle  # noqa: E402
from ffe.testing import _assemble, _RandomDraw, sample  # noqa: E402

FAMILIES = ("generic", "far", "near edge-on", "circles, near-circles", "thin", "frontal", "huge and close",
            "near the rim", "just above")


def wide_family(name, n, seed):
    """The wide cones of the correctly rounded path (proofs/cr.md CR-7b, CR-8):
    near the rim (a rim point pushed 1e-15..1e-9 of l1 along its outward
    normal and off the plane, tests/random_frame.h's near_rim_point) or just
    above the ellipse (inside the rim, 1e-16..1e-6 of l1 off the plane); random
    frames, ellipses and disks."""
    rng = random.Random("%s/%d" % (name, seed))
    d = _RandomDraw(rng)
    cases = []
    for i in range(n):
        lx = rng.uniform(0.2, 1.2)
        ly = lx if i % 5 == 0 else lx * rng.uniform(0.1, 0.9)
        side = lambda: rng.choice([-1.0, 1.0])  # noqa: E731
        if name == "near the rim":
            phi = rng.uniform(0, 2 * math.pi)
            gx, gy = ly * math.cos(phi), lx * math.sin(phi)
            gn = math.hypot(gx, gy)
            out = side() * lx * 10.0 ** rng.uniform(-15, -9)
            local = (lx * math.cos(phi) + out * gx / gn, ly * math.sin(phi) + out * gy / gn,
                     side() * lx * 10.0 ** rng.uniform(-15, -9))
        else:
            r, phi = 0.95 * math.sqrt(rng.random()), rng.uniform(0, 2 * math.pi)
            local = (lx * r * math.cos(phi), ly * r * math.sin(phi), side() * lx * 10.0 ** rng.uniform(-16, -6))
        cases.append(_assemble(d, lx, ly, local))
    return cases


def midpoint_distance(v):
    """|position of v between two doubles - 1/2| in ulps (0: on a midpoint)."""
    d = float(v)
    lo = d if mp.mpf(d) <= v else math.nextafter(d, -math.inf)
    ulp = math.nextafter(lo, math.inf) - lo
    t = (v - mp.mpf(lo)) / mp.mpf(ulp)
    return abs(t - mp.mpf(0.5))


def scaled(case, k):
    """The same cone with every length scaled by 2^k (exact): the whole exponent range."""
    c, ax, ay, lx, ly = case
    return (tuple(math.ldexp(v, k) for v in c), ax, ay, math.ldexp(lx, k), math.ldexp(ly, k))


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 20
    keep = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    rows = []
    with mp.workdps(oracle.DPS):
        for family in FAMILIES:
            best = {"tan_major": [], "tan_minor": [], "solid_angle": []}
            cases = wide_family(family, n, seed) if family in ("near the rim", "just above") else \
                sample(family, n, seed=seed)
            for i, case in enumerate(cases):
                if i % 4 == 3:  # a quarter of them moved across the exponent range
                    case = scaled(case, (i * 37) % 1200 - 600)
                ref = oracle.reference(*case)
                for out in best:
                    if out == "solid_angle":
                        if not (mp.isfinite(ref.tan_minor) and ref.tan_minor > 0):
                            continue
                        with mp.workdps(60):
                            v = cone_solid_angle(ref.tan_major, ref.tan_minor)
                    else:
                        v = getattr(ref, out)
                    if not (mp.isfinite(v) and v > 0):
                        continue
                    best[out].append((midpoint_distance(v), case))
            for out, found in best.items():
                found.sort(key=lambda t: t[0])
                for dist, case in found[:keep]:
                    rows.append((family, out, dist, case))
    print("# Hard cases of the correctly rounded path: the exact tangents and solid angles closest to a rounding midpoint")
    print("# python tests/python/cr_search.py %d %d %d (mpmath oracle, %d digits; the solid angle at 60); replayed by"
          % (n, seed, keep, oracle.DPS))
    print("# tests/python/test_correctly_rounded.py against the exact path, bit for bit.")
    print("# cx cy cz vxx vxy vxz vyx vyy vyz lx ly # family output distance-to-midpoint [ulp]")
    for family, out, dist, case in rows:
        c, ax, ay, lx, ly = case
        vals = list(c) + list(ax) + list(ay) + [lx, ly]
        print(" ".join(float(v).hex() for v in vals) + " # %s %s %s" % (family.replace(" ", "_"), out,
                                                                        mp.nstr(dist, 3)))


if __name__ == "__main__":
    main()
