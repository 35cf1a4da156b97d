# SPDX-License-Identifier: MIT
"""The certified path (issue 3, part 3): ffe_front_facing_bounded's
a-posteriori bounds and ffe_front_facing_certified's exact fallback, against
the independent mpmath oracle and the exact classification."""
import math
import sys

import mpmath as mp
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

import ffe
import ffe.exact as exact
import oracle
from cases import FAMILIES, GENERATORS, sample
from rational_kind import classify as rational_classify
from test_exact import EX, EY, near


def _within(got, bound, ref):
    """|got - ref| <= bound * ref, decided in mpmath at the oracle's precision."""
    if mp.isinf(ref) or ref == 0:
        return got == ref
    return abs(mp.mpf(got) - ref) <= mp.mpf(bound) * ref


@pytest.mark.parametrize("family", sorted(GENERATORS))
def test_bounds_hold_against_the_oracle(family):
    """Every certified bound holds against the oracle, on every family."""
    certified = 0
    for case in sample(family, 40, seed=77):
        b = ffe.front_facing_bounded(*case)
        if not b.certified:
            continue
        certified += 1
        ref = oracle.reference(*case)
        om = oracle.cone_solid_angle(ref.tan_major, ref.tan_minor)
        assert b.kind == "generic"
        for got, bound, r in ((b.tan_major, b.tan_major_bound, ref.tan_major),
                              (b.tan_minor, b.tan_minor_bound, ref.tan_minor),
                              (b.solid_angle, b.solid_angle_bound, om)):
            assert _within(got, bound, r), (case, got, bound, mp.nstr(r, 20))
    assert certified > 0


@given(st.one_of(near, *FAMILIES.values()))
# the thorough profile: a subnormal height made the oracle's digit count
# overflow (and its tangents overflow binary64), the same over a segment, and
# an exact height of 1.2e-325 that the oracle's fixed 220 digits read as 0
@example(((0.0, 0.0, 5e-324), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 1.0, 1.0))
@example(((0.0, 0.0, 5e-324), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 1.0, 0.0))
# subnormal tangents (2e-320, 1e-308): bounds 2^-1075 / lo, above and below tol
@example(((-1000.0, 0.0, 2e-314), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 1.0, 0.5))
@example(((-1000.0, 0.0, 1e-302), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 1.0, 0.5))
@example(((-999.9999999999998, -2.220446049250313e-13, -2.2250738585069563e-308),
          (2.220446049250313e-16, 0.9999999999999998, 2.225073858507e-311),
          (0.9999999999999998, 2.220446049250313e-16, 2.225073858507e-311), 1.0, 0.5))
def test_certified_kind_is_the_exact_kind_and_values_meet_the_tolerance(case):
    """Degenerate and near-degenerate inputs (exact in-plane, rim, frontal
    circles, zero and subnormal coordinates) and every family: the kind is
    the exact kind (two independent exact classifiers), and the values are
    within the tolerance of the oracle."""
    c = ffe.front_facing(*case, method="certified")
    kind = exact.classify(*case)["kind"]
    assert c.kind == kind == rational_classify(*case), (case, c)
    assert c.certified
    tol = exact.DEFAULT_TOLERANCE
    bounds = (c.tan_major_bound, c.tan_minor_bound, c.solid_angle_bound)
    values = (c.tan_major, c.tan_minor, c.solid_angle)
    if max(bounds) > tol:
        # only outside the normal range (README): a value above it rounds to
        # +inf, one below it is rounded with an absolute error, so the exact
        # path's enclosure must be [DBL_MAX, inf] or start below DBL_MIN
        x = exact.front_facing(*case)
        assert c.fallback and values == (x.tan_major, x.tan_minor, x.solid_angle), (case, c, x)
        encs = (x.tan_major_enclosure, x.tan_minor_enclosure, x.solid_angle_enclosure)
        for got, bound, enc in zip(values, bounds, encs):
            if bound > tol:
                assert (got == math.inf and enc == (sys.float_info.max, math.inf)) or \
                    enc[0] < sys.float_info.min, (case, c, x)
    if kind in ("generic", "circular_cone"):
        ref = oracle.reference(*case)
        om = oracle.cone_solid_angle(ref.tan_major, ref.tan_minor)
        for got, bound, r in zip(values, bounds, (ref.tan_major, ref.tan_minor, om)):
            if bound <= tol:  # every finite bound claimed must hold
                assert _within(got, bound, r), (case, got, bound, mp.nstr(r, 20))


def test_fallback_follows_the_bound_and_the_kind():
    gen = ((0.3, 0.2, 2.0), EX, EY, 1.0, 0.5)
    c = ffe.front_facing(*gen, method="certified")
    assert not c.fallback and c == ffe.front_facing_bounded(*gen)
    # a tolerance below what the certificate can prove: the exact path answers
    tight = ffe.front_facing(*gen, method="certified", tolerance=2.0 ** -52)
    x = exact.front_facing(*gen)
    assert tight.fallback and (tight.tan_major, tight.tan_minor, tight.solid_angle) == \
        (x.tan_major, x.tan_minor, x.solid_angle)
    assert tight.tan_major_bound == 2.0 ** -53
    assert (tight.dir, tight.major, tight.minor) == (x.dir, x.major, x.minor)
    # kinds the float certificate leaves to the exact path
    for case, kind in ((((0.5, 0.25, 0.0), EX, EY, 2.0, 1.0), "observer_inside"),
                       (((2.0, 0.0, 0.0), EX, EY, 2.0, 1.0), "observer_on_rim"),
                       (((0.0, 0.0, 2.0), EX, EY, 1.0, 1.0), "circular_cone"),
                       (((0.0, 0.0, 2.0), EX, EY, 1.0, math.nextafter(1.0, 0)), "generic"),
                       (((0.5, 0.25, 5e-324), EX, EY, 2.0, 1.0), "generic"),
                       (((0.3, 0.2, 2.0), EX, EY, 1.0, 0.0), "segment")):
        c = ffe.front_facing(*case, method="certified")
        assert c.kind == kind and c.fallback, (case, c)
        # the constant pi and 2 pi are not doubles: their bound is not zero
        if kind in ("observer_inside", "observer_on_rim"):
            assert 0 < c.solid_angle_bound <= 2.0 ** -52


def test_generic_inputs_rarely_fall_back():
    """Fast when far from degenerate: the float result is certified at the
    default tolerance for nearly all generic inputs (rates per family are in
    the benchmark)."""
    cases = sample("generic", 200, seed=3)
    fallbacks = sum(ffe.front_facing(*c, method="certified").fallback for c in cases)
    assert fallbacks <= 4, fallbacks


def test_errors_name_the_field():
    gen = ((0.3, 0.2, 2.0), EX, EY, 1.0, 0.5)
    for tol in (1e-17, 0.5, float("nan"), -1.0):
        with pytest.raises(ValueError, match="^tolerance"):
            ffe.front_facing(*gen, method="certified", tolerance=tol)
    with pytest.raises(ValueError, match="^tolerance"):
        ffe.front_facing(*gen, tolerance=1e-12)
    with pytest.raises(ValueError, match="^len_y"):
        ffe.front_facing((0.3, 0.2, 2.0), EX, EY, 1.0, -0.5, method="certified")
    with pytest.raises(ValueError, match="^axis_x"):
        ffe.front_facing_bounded((0.3, 0.2, 2.0), (2, 0, 0), EY, 1.0, 0.5)
    with pytest.raises(ValueError, match="^want"):
        ffe.front_facing(*gen, method="certified", want="tangents")


def test_kernel_errors_below_their_written_bounds():
    """W-8: each branch of the solid-angle kernel (ffe_cone_solid_angle) stays
    below the smallest bound its branch can state (closed forms 2^-50, the AGM
    60u, Carlson 130u: the bounds only grow with the step count), measured
    against mpmath's R_J on a grid across the branches."""
    u = 2.0 ** -53
    worst = {}
    values = [2.0 ** e for e in (-40, -27, -25, -10, -3, -1)] + \
        [0.3, 0.7, 1.0, 1.4, 2.0, 2.8, 5.0, 30.0, 1e4, 1e12, 2.0 ** 63, 2.0 ** 65, 1e30]
    for A in values:
        for B in values:
            if B > A:
                continue
            got = ffe.cone_solid_angle(A, B)
            ref = oracle.cone_solid_angle(mp.mpf(A), mp.mpf(B))
            err = float(abs(mp.mpf(got) - ref) / ref)
            if A > 2.0 ** 64 or A < 2.0 ** -26:
                branch, bound = "closed form", 2.0 ** -50
            elif (1 + A * A) * (1 + B * B) <= 9:
                branch, bound = "agm", 60 * u
            else:
                branch, bound = "carlson", 130 * u
            assert err <= bound, (A, B, branch, err / u)
            worst[branch] = max(worst.get(branch, 0.0), err / u)
    assert set(worst) == {"closed form", "agm", "carlson"}, worst
