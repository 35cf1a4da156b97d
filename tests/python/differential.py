# SPDX-License-Identifier: MIT
"""Differential testing of the robust path against the exact path over the
whole binary64 range (issue 16): the exponents of each local coordinate and
half-length are drawn independently below a common base exponent, the frame
is a signed permutation (local coordinates exact) or a random rotation.

`python tests/python/differential.py SEED N SPREAD` measures the failure rate
of the contract (kind exact, tangents and solid angle within 8 ulp x max(1,
kappa)) at a given spread (the largest ratio 2^SPREAD between the largest and
a nonzero smallest magnitude); tests/python/test_differential.py asserts it
where the README claims it.
"""
import math
import random
import sys

import ffe
import ffe.exact as exact
import oracle
from measure import ulp_error

CONTRACT_ULPS = 8.0


def draw_case(uniform, randint, choice, spread):
    """(center, axis_x, axis_y, len_x, len_y) from the three sources."""
    base = randint(-1000 + spread, 1000)

    def magnitude():
        if uniform() < 0.12:
            return 0.0
        return math.ldexp(1.0 + uniform(), base - randint(0, spread))

    local = [choice((-1.0, 1.0)) * magnitude() for _ in range(3)]
    lx, ly = magnitude(), magnitude()
    if choice((0, 1, 2)) == 0:
        i = randint(0, 2)
        j = (i + 1 + randint(0, 1)) % 3
        vx, vy = [0.0] * 3, [0.0] * 3
        vx[i], vy[j] = choice((-1.0, 1.0)), choice((-1.0, 1.0))
    else:
        q = [uniform() - 0.5 for _ in range(4)]
        n = math.sqrt(sum(t * t for t in q))
        w, x, y, z = (t / n for t in q)
        vx = [1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)]
        vy = [2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)]
    vz = [vx[1] * vy[2] - vx[2] * vy[1], vx[2] * vy[0] - vx[0] * vy[2], vx[0] * vy[1] - vx[1] * vy[0]]
    center = tuple(local[0] * vx[k] + local[1] * vy[k] + local[2] * vz[k] for k in range(3))
    return center, tuple(vx), tuple(vy), lx, ly


def kappas(case):
    """Condition numbers of tan_major, tan_minor and the solid angle from the
    mpmath oracle (None where it defines none: in-plane, segments, points)."""
    try:
        ref = oracle.reference(*case)
    except ValueError:
        return None
    return ref.kappa_major, ref.kappa_minor, oracle.solid_angle_kappa(ref)


def kappas_by_perturbation(case, want):
    """For the flat kinds (segment, edge_on: no oracle condition number), the
    condition numbers of tan_major, tan_minor and the solid angle estimated
    from the exact path itself: the largest relative change of each exact
    value when one input (a center coordinate or a half-length) moves by one
    ulp, divided by that relative move. None if the exact path fails."""
    names = ("tan_major", "tan_minor", "solid_angle")
    base = [getattr(want, n) for n in names]
    worst = [0.0, 0.0, 0.0]
    c, vx, vy, lx, ly = case
    variants = []
    for i in range(3):
        for d in (math.inf, -math.inf):
            cc = list(c)
            cc[i] = math.nextafter(cc[i], d)
            variants.append(((tuple(cc), vx, vy, lx, ly), abs(cc[i] - c[i]) / max(abs(c[i]), 5e-324)))
    for j, v in ((3, lx), (4, ly)):
        if v > 0:
            args = list(case)
            args[j] = math.nextafter(v, math.inf)
            variants.append((tuple(args), (args[j] - v) / v))
    for args, rel in variants:
        try:
            e = exact.front_facing(*args)
        except (exact.ExactLimit, ValueError):
            return None
        for k, n in enumerate(names):
            b, g = base[k], getattr(e, n)
            if b == g:
                continue
            if not (math.isfinite(b) and math.isfinite(g)) or b == 0:
                worst[k] = math.inf
            else:
                worst[k] = max(worst[k], abs(g - b) / abs(b) / rel)
    return tuple(worst)


def violation(case):
    """None if the robust result meets the contract against the exact path,
    else a description."""
    try:
        got = ffe.front_facing(*case)
    except ValueError:
        return None  # rejected input (e.g. axes not unit after rounding): not a result
    try:
        want = exact.front_facing(*case)
    except exact.ExactLimit:
        return None
    finite = {"generic", "circular_cone"}
    if got.kind != want.kind and not (got.kind in finite and want.kind in finite):
        return "kind %s, exact %s" % (got.kind, want.kind)
    # generic against circular_cone is the documented deviation (README,
    # Kinds): the float path compares its rounded tangents; the values must
    # still meet the contract
    names = ("tan_major", "tan_minor", "solid_angle")
    errs = [0.0 if getattr(got, n) == getattr(want, n) else ulp_error(getattr(got, n), getattr(want, n))
            for n in names]
    if max(errs) <= CONTRACT_ULPS:
        return None
    ks = kappas(case)
    if ks is None:
        ks = kappas_by_perturbation(case, want)
    if ks is None:
        return "values %s (no condition number)" % (["%.3g" % e for e in errs],)
    bad = [(n, e, k) for n, e, k in zip(names, errs, ks) if e > CONTRACT_ULPS * max(1.0, k)]
    if not bad:
        return None
    return "; ".join("%s %.3g ulp, kappa %.3g" % b for b in bad)


def main():
    seed, n, spread = (int(a) for a in sys.argv[1:4])
    rng = random.Random(seed)
    bad = 0
    for _ in range(n):
        case = draw_case(rng.random, rng.randint, rng.choice, spread)
        why = violation(case)
        if why:
            bad += 1
            print(why, "|", " ".join(float(t).hex() for t in case[0] + case[1] + case[2] + case[3:]))
    print("spread 2^%d: %d of %d inputs outside the contract" % (spread, bad, n))


if __name__ == "__main__":
    main()
