# SPDX-License-Identifier: MIT
"""Wrong answers at the edges of binary64 that consistency fuzzing cannot see
(issue 16): each case is compared with the exact path (ffe.exact: the inputs
read as exact rationals, kinds certified, values correctly rounded), which
is independent of the robust path's numerics. Every case here failed before
the fix named in its comment."""
import math

import pytest

import ffe
import ffe.exact as exact
from measure import ulp_error

EX, EY = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)
H = float.fromhex

# (center, len_x, len_y, what it was before); axes (1,0,0), (0,1,0)
FIXED = [
    # a thin ellipse seen from its principal plane x = 0: the deflated two-pole
    # problem lived at the scale 2^-562 and its products underflowed (S-7b);
    # before: circular_cone, both tangents 0
    ((0.0, 1.5, 0.25), H("0x1p+280"), 1.0, "zero cone"),
    # the same at ly/lx = 2^-512 with a height 2^-51 of y: the squares of y
    # and z were zeroed as negligible at the scene's scale; before: generic
    # with equal tangents 2^511 and solid angle 2 pi
    ((0.0, 2.0, H("0x1p-51")), H("0x1p+512"), 1.0, "equal tangents"),
    # 2^-310 above the end of the long axis (y = 0 exactly): before,
    # observer_on_rim with solid angle pi instead of 5.1e-50
    ((1.0, 0.0, H("0x1p-310")), 1.0, H("0x1p-320"), "near-plane expansion at the rim"),
]


@pytest.mark.parametrize("center, lx, ly, before", FIXED, ids=[c[3] for c in FIXED])
def test_against_the_exact_path(center, lx, ly, before):
    """Kind exact, tangents and solid angle within 2 ulp of the correctly
    rounded values (these cases are well-conditioned: kappa < 2)."""
    got = ffe.front_facing(center, EX, EY, lx, ly)
    want = exact.front_facing(center, EX, EY, lx, ly)
    assert got.kind == want.kind, (before, got, want)
    for name in ("tan_major", "tan_minor", "solid_angle"):
        g, w = getattr(got, name), getattr(want, name)
        assert ulp_error(g, w) <= 2, (before, name, g.hex(), w.hex())
    dot = sum(a * b for a, b in zip(got.dir, want.dir))
    assert dot > 1 - 2.0 ** -50, (before, got.dir, want.dir)


@pytest.mark.parametrize("center", [(0.7, 1.5, 0.25), (0.3, -0.2, 0.05), (1.3, 0.001, -0.4)])
def test_thin_ellipses_down_to_the_subnormal_ratio(center):
    """ly/lx = 2^-200 ... 2^-1074 seen from generic positions (kappa < 3):
    kind exact and every value within 4 ulp of the exact path. Before S-12a
    the iteration for mu2, in a bracket of width alpha2, formed products that
    underflowed: 13 of these 375 cases were wrong by up to 5.6e10 ulp (and
    before S-7b's rescaled two-pole problems, far more: a zero cone)."""
    for k in range(200, 1075, 7):
        ly = math.ldexp(1.0, -k)
        got = ffe.front_facing(center, EX, EY, 1.0, ly)
        want = exact.front_facing(center, EX, EY, 1.0, ly)
        assert got.kind == want.kind, (k, got, want)
        for name in ("tan_major", "tan_minor", "solid_angle"):
            g, w = getattr(got, name), getattr(want, name)
            assert ulp_error(g, w) <= 4, (k, name, g.hex(), w.hex())


def test_thin_generic_far_below_the_scene():
    """A case of the whole-range sweep (exponents drawn independently): lx
    2^99, ly 2^-205 seen from (2^-117, 2^-87, -2^-171) scale: the robust
    path returned circular_cone with both tangents 0."""
    c = (H("0x1.52fea5ad8a7acp-117"), H("0x1.a267893b32c7ap-87"), H("-0x1.b522fb4b01c37p-171"))
    lx, ly = H("0x1.8de2efa6c9f02p+99"), H("0x1.48293de72957ep-205")
    got = ffe.front_facing(c, EX, EY, lx, ly)
    want = exact.front_facing(c, EX, EY, lx, ly)
    assert got.kind == want.kind == "generic"
    for name in ("tan_major", "tan_minor", "solid_angle"):
        assert ulp_error(getattr(got, name), getattr(want, name)) <= 4, name


IN_PLANE_KINDS = [
    # x = 1e-320 beyond the end of the minor axis (y = ly): the square term
    # (x ly)^2 underflowed and the sum came out 0 (S-8a); before: observer_on_rim
    ((1e-320, 1.0, 0.0), 2.0, 1.0, "edge_on"),
    # the minor half-length 5e-324 underflows in the scaling: on the long
    # axis inside (before: segment), and off it (before: segment)
    ((0.5, 0.0, 0.0), 1.0, 5e-324, "observer_inside"),
    ((0.5, 1e-300, 0.0), 1.0, 5e-324, "edge_on"),
    # off the plane: generic (before: segment)
    ((0.5, 0.25, 1e-3), 1.0, 5e-324, "generic"),
]


@pytest.mark.parametrize("center, lx, ly, kind", IN_PLANE_KINDS, ids=[c[3] for c in IN_PLANE_KINDS])
def test_kinds_follow_the_input_as_given(center, lx, ly, kind):
    """A positive half-length is never a segment, and the side of the rim is
    decided exactly although a square term underflows (S-8a, S-12b): the
    kind is the exact path's."""
    got = ffe.front_facing(center, EX, EY, lx, ly)
    assert exact.classify(center, EX, EY, lx, ly)["kind"] == kind
    assert got.kind == kind, got


def test_cones_below_the_underflow_are_generic():
    """An ellipse whose size underflows in the scaling (5e-324 seen from a
    distance 4) is not a point: the exact kind is generic off the plane and
    edge_on in it, with tangents that round to 0 (S-12b); before: point."""
    for center, lx, ly, kind in (((4.0, 1.0, 1.0), 5e-324, 5e-324, "generic"),
                                 ((4.0, 1.0, 0.0), 5e-324, 5e-324, "edge_on")):
        got = ffe.front_facing(center, EX, EY, lx, ly)
        assert exact.classify(center, EX, EY, lx, ly)["kind"] == kind
        assert got.kind == kind, got
        assert got.tan_major == got.tan_minor == got.solid_angle == 0.0


def test_observer_inside_looks_along_the_given_normal():
    """README: observer_inside has dir = +normal (axis_x x axis_y), also when
    ly > lx puts the principal frame in the order (Vy, Vx, -Vz); before, dir
    was -normal then."""
    for lx, ly in ((1.0, 2.0), (2.0, 1.0)):
        got = ffe.front_facing((0.1, 0.0, 0.0), EX, EY, lx, ly)
        assert got.kind == "observer_inside"
        assert got.dir == (0.0, 0.0, 1.0), (lx, ly, got.dir)


def test_far_segments():
    """Segments far away (d / l from 2^31 to 2^1000, alpha1 underflowing
    beyond about 2^540) take the far-field closed form (S-11 with rho = 0):
    tan_major within 4 ulp of the exact path. Before, alpha1 underflowed in
    the segment's two-pole problem: tan_major wrong by up to 1e16 ulp."""
    import random
    rng = random.Random(5)
    c, s = 0.6, 0.8
    for k in range(31, 1000, 13):
        center = (rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.1, 1))
        ly = math.ldexp(rng.uniform(0.5, 1), -k)
        vx, vy = (c, s, 0.0), (-s, c, 0.0)
        got = ffe.front_facing(center, vx, vy, 0.0, ly)
        want = exact.front_facing(center, vx, vy, 0.0, ly)
        assert got.kind == want.kind == "segment"
        assert got.tan_minor == want.tan_minor == 0.0
        assert ulp_error(got.tan_major, want.tan_major) <= 4, (k, got.tan_major, want.tan_major)


def test_dir_near_the_rim_within_its_condition_number():
    """An observer within 1e-9 of the plane and of the rim: dir is wrong by
    up to 1e8 ulp, which the README's unconditional 64 ulp did not allow, but
    the robust path is backward stable there: the angle error is at most
    64 ulp x max(1, kappa_dir), kappa_dir the oracle's condition number of
    the axis (first-order eigenvector perturbation, ffe.reference), and the
    tangents meet their contract."""
    import random
    from measure import measure, scaled
    rng = random.Random(9)
    worst_kappa = 0.0
    for _ in range(12):
        t = rng.uniform(0, 2 * math.pi)
        out = 1 + rng.choice((-1, 1)) * 10 ** rng.uniform(-12, -9) / 2
        center = (2.0 * math.cos(t) * out, 1.0 * math.sin(t) * out, rng.choice((-1, 1)) * 10 ** rng.uniform(-12, -9))
        m = measure((center, EX, EY, 2.0, 1.0))
        s = scaled(m)
        worst_kappa = max(worst_kappa, m["kappa_dir"])
        assert m["dir"] <= 64 * max(1.0, m["kappa_dir"]), (center, m["dir"], m["kappa_dir"])
        assert max(s.values()) <= 8, (center, s)
    assert worst_kappa > 1e6  # the family does reach ill-conditioned axes


# Three scales at once (issue 16, README "Whole-range differential testing"):
# the robust path against the exact path under the contract (kind exact,
# values within 8 ulp x max(1, kappa)), tests/python/differential.py. Each
# case failed before the fix named in its comment.
MULTI_SCALE = [
    # S-13, the far pole: a thin ellipse (ly/lx = 2^-410) seen from 2^-420
    # above a point near its center; y^2, z^2 and alpha2 were zeroed at the
    # scene's scale. Before: tan_minor 4.1e3 ulp off
    ((H("0x1p-200"), H("0x1p-400"), H("0x1p-420")), EX, EY, 1.0, H("0x1p-410")),
    # the same nearer the rim of the thin ellipse; before 9e3 ulp
    ((H("0x1p-3"), H("0x1.8p-500"), H("0x1p-520")), EX, EY, 1.0, H("0x1p-500")),
    # before: 9e12 ulp
    ((H("0x1p-2"), H("-0x1p-350"), H("0x1p-340")), EX, EY, 1.0, H("0x1p-345")),
    # from differential.py 2017 2000 400; before: 51 ulp (kappa 3.5)
    ((H("0x1.8dcaab5eb6616p+403"), H("0x1.6c5ddcb381fbcp+604"), H("0x1.72a522a562350p+598")),
     (-1.0, 0.0, 0.0), EY, H("0x1.b851dc8308a68p+776"), H("0x1.618d6d35482c8p+441")),
    # from differential.py 2017 2000 1000; before: observer_inside, exact generic
    ((H("-0x1.0e66b28f70cd6p-379"), H("0x1.8636c93c57f86p-167"), H("0x1.7c20cc89a8e78p-495")),
     (0.0, 0.0, -1.0), EY, H("0x1.2f8771bb6fed8p-426"), H("0x1.1099df3ef8ceap+248")),
    # S-13a, a segment on its own scale: rho^2 = y^2 + z^2 underflowed and was
    # read as an observer on the segment's line; before: tan_major 0
    ((1.0, H("0x1p-700"), H("0x1p-710")), EX, EY, H("0x1p-300"), 0.0),
    # from differential.py 2017 2000 400; before: 1.35e11 ulp
    ((H("-0x1.d51be97bf0a86p+607"), H("-0x1.98df503fb970ap+954"), H("-0x1.1a802c4a3185cp+622")),
     (0.0, 0.0, -1.0), EY, 0.0, H("0x1.7106a1423163ap+756")),
    # S-13b, the far field with a height far below the distance (from
    # differential.py 2017 2000 600): z^2 was zeroed and the far field
    # skipped; before: 4.7e15 ulp
    ((H("0x1.4a8650c110b8cp+360"), H("-0x1.62ef69e8af0dep+40"), H("0x1.53597d6419388p+0")),
     (0.0, 0.0, 1.0), (-1.0, 0.0, 0.0), H("0x1.5bf255b56f588p-193"), H("0x1.3ac316beff516p-38")),
    # S-13f, near the rim off the plane (issue 16): 1e-320 and 2^-1000 above the
    # rim point (0, 1) of the ellipse (2, 1); before: observer_on_rim, exact
    # generic with tan_major 2.0e160 and 6.5e150
    ((0.0, 1.0, 1e-320), EX, EY, 2.0, 1.0),
    ((0.0, 1.0, H("0x1p-1000")), EX, EY, 2.0, 1.0),
    # S-13g, a thin ellipse edge-on on its long axis's line beyond its end
    # (differential.py 7 2000 1000); before: the segment's tan_major 0
    ((H("-0x1.f0e171e8c4056p+149"), 0.0, 0.0), (-1.0, 0.0, 0.0), (0.0, -1.0, 0.0),
     H("0x1.fa1338eb99972p+130"), H("0x1.3a6931ecd3b71p-490")),
    # S-13h, y negligible against l2: a thin ellipse (ly = 2^-412 of the scale)
    # seen from a height 2^-404 near its long axis's line (differential.py 7
    # 2000 1000); before: circular_cone for a generic cone, 5e15 ulp
    ((H("0x1.adf346a259e44p-252"), H("-0x1.929cedd64b8fep+452"), H("-0x1.80cd2a919e35ep+48")),
     (0.0, -1.0, 0.0), (-1.0, 0.0, 0.0), H("0x1.c1c43b7e56bfep+450"), H("0x1.f5db6a3717579p+40")),
]


@pytest.mark.parametrize("case", MULTI_SCALE, ids=[str(i) for i in range(len(MULTI_SCALE))])
def test_three_scales_against_the_exact_path(case):
    from differential import violation
    why = violation(case)
    assert why is None, (why, case)
