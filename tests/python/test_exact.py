# SPDX-License-Identifier: MIT
"""The exact path (libffe_exact, ffe.exact) against the independent mpmath
oracle and on exactly degenerate inputs (issue 3, first part: certified
classification and correctly rounded references)."""
import math
import time

import mpmath as mp
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

import ffe
import ffe.exact as exact
import oracle
from cases import FAMILIES, GENERATORS, sample
from rational_kind import classify as rational_classify
from measure import ulp_error
from test_differential import WIDE_SPREAD, local_spread_log2

EX, EY = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)


@pytest.mark.parametrize("family", sorted(GENERATORS))
def test_correctly_rounded_against_the_oracle(family):
    """Rounded to nearest: within 0.5 ulp of the oracle; the enclosures
    contain the oracle's values."""
    for case in sample(family, 15, seed=31):
        try:
            ref = oracle.reference(*case)
        except ValueError:
            continue
        e = exact.front_facing(*case)
        om = oracle.cone_solid_angle(ref.tan_major, ref.tan_minor)
        for got, enc, r in ((e.tan_major, e.tan_major_enclosure, ref.tan_major),
                            (e.tan_minor, e.tan_minor_enclosure, ref.tan_minor),
                            (e.solid_angle, e.solid_angle_enclosure, om)):
            assert ulp_error(got, r) <= 0.5, (case, got, mp.nstr(r, 20))
            assert mp.mpf(enc[0]) <= r <= mp.mpf(enc[1]), (case, enc, mp.nstr(r, 20))


def _reference_directions(ref, major_hint):
    """dir, major, minor of the oracle with the library's construction: major
    orthogonalized against dir in world coordinates, minor = dir x major; the
    sign of major (defined up to sign) taken from the hint."""
    d = [mp.mpf(t) for t in ref.dir_world]
    m = [mp.mpf(t) for t in ref.major_world]
    k = sum(a * b for a, b in zip(m, d))
    m = [a - k * b for a, b in zip(m, d)]
    s = mp.sqrt(sum(a * a for a in m))
    m = [a / s for a in m]
    if sum(a * b for a, b in zip(m, major_hint)) < 0:
        m = [-a for a in m]
    minor = [d[1] * m[2] - d[2] * m[1], d[2] * m[0] - d[0] * m[2], d[0] * m[1] - d[1] * m[0]]
    return d, m, minor


@pytest.mark.parametrize("family", sorted(GENERATORS))
def test_directions_correctly_rounded(family):
    """Every component of dir, major and minor within 0.5 ulp of the oracle
    (exact zeros exactly), on every family; circles included (the double pole
    of S-7)."""
    for case in sample(family, 10, seed=8):
        e = exact.front_facing(*case)
        assert e.kind == "generic" and e.dir is not None and e.major is not None, (case, e)
        ref = oracle.reference(*case)
        with mp.workdps(60):
            for got, enc, want in zip((e.dir, e.major, e.minor),
                                      (e.dir_enclosure, e.major_enclosure, e.minor_enclosure),
                                      _reference_directions(ref, e.major)):
                for g, (lo, hi), w in zip(got, enc, want):
                    if w == 0:
                        assert g == 0.0, (case, got, want)
                    else:
                        assert ulp_error(g, w) <= 0.5, (case, got, [mp.nstr(t, 20) for t in want])
                        assert mp.mpf(lo) <= w <= mp.mpf(hi), (case, enc, mp.nstr(w, 20))


def test_directions_of_the_other_kinds():
    """No unique axis without a finite cone: None; a circular cone has dir only."""
    for case in (((0.5, 0.25, 0.0), EX, EY, 2.0, 1.0), ((2.0, 0.0, 0.0), EX, EY, 2.0, 1.0),
                 ((3.0, 0.0, 0.0), EX, EY, 2.0, 1.0), ((0.3, 0.2, 2.0), EX, EY, 1.0, 0.0)):
        e = exact.front_facing(*case)
        assert e.dir is None and e.major is None and e.minor is None, (case, e)
    e = exact.front_facing((0.0, 0.0, 2.0), EX, EY, 1.0, 1.0)
    assert e.kind == "circular_cone" and e.dir == (0.0, 0.0, 1.0) and e.major is None
    case = ((3.75, 0.0, 3.0), EX, EY, 5.0, 4.0)  # an exactly circular cone off the axis
    e = exact.front_facing(*case)
    assert e.kind == "circular_cone" and e.major is None
    ref = oracle.reference(*case)
    assert e.dir[1] == 0.0
    for g, w in zip(e.dir, ref.dir_world):
        if w != 0:
            assert ulp_error(g, w) <= 0.5, (e.dir, ref.dir_world)


def test_exactly_degenerate_inputs_and_one_ulp_moves():
    up = math.nextafter
    kinds = [
        (((0.5, 0.25, 0.0), EX, EY, 2.0, 1.0), "observer_inside"),
        (((2.0, 0.0, 0.0), EX, EY, 2.0, 1.0), "observer_on_rim"),
        (((up(2.0, 0), 0.0, 0.0), EX, EY, 2.0, 1.0), "observer_inside"),
        (((up(2.0, 3), 0.0, 0.0), EX, EY, 2.0, 1.0), "edge_on"),
        (((0.5, 0.25, 5e-324), EX, EY, 2.0, 1.0), "generic"),
        (((0.0, 0.0, 2.0), EX, EY, 1.0, 1.0), "circular_cone"),
        (((0.0, 0.0, 2.0), EX, EY, 1.0, up(1.0, 0)), "generic"),
        (((3.75, 0.0, 3.0), EX, EY, 5.0, 4.0), "circular_cone"),
        (((up(3.75, 4), 0.0, 3.0), EX, EY, 5.0, 4.0), "generic"),
        (((0.3, 0.2, 2.0), EX, EY, 1.0, 0.0), "segment"),
        (((0.3, 0.2, 2.0), EX, EY, 0.0, 0.0), "point"),
        # an axis-aligned frame other than the identity: the plane x = 0
        (((0.0, 0.5, 0.25), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), 2.0, 1.0), "observer_inside"),
        (((5e-324, 0.5, 0.25), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), 2.0, 1.0), "generic"),
    ]
    for case, kind in kinds:
        c = exact.classify(*case)
        assert c["kind"] == kind, (case, c)
        assert rational_classify(*case) == kind  # the independent Python classifier agrees
        assert exact.front_facing(*case).kind == kind


def test_stages_decide_and_are_counted():
    stages = {"interval": 0, "exact": 0}
    for name in GENERATORS:
        for case in sample(name, 20, seed=5):
            stages[exact.classify(*case)["stage"]] += 1
    # generic positions are decided by intervals; exact rationals only where needed
    assert stages["interval"] > 0
    c = exact.classify((0.5, 0.25, 0.0), EX, EY, 2.0, 1.0)
    assert c["stage_height"] == "exact" and c["stage_rim"] in ("interval", "exact")
    assert exact.classify((0.3, 0.2, 2.0), EX, EY, 1.0, 0.5)["stage"] == "interval"


# degenerate and near-degenerate inputs built from exactly representable parts
near = st.builds(
    lambda x, y, z, lx, ly, frame: ((x, y, z), frame[0], frame[1], lx, ly),
    st.sampled_from([0.0, 0.5, 1.0, 2.0, 3.75, math.nextafter(2.0, 3), 1e-300]),
    st.sampled_from([0.0, 0.25, 0.5, -1.0, 5e-324]),
    st.sampled_from([0.0, 5e-324, 1e-300, 1e-20, 3.0, -2.0]),
    st.sampled_from([1.0, 2.0, 5.0]),
    st.sampled_from([0.0, 1.0, 0.5, 4.0]),
    st.sampled_from([(EX, EY), (EY, EX), ((0.0, 0.0, 1.0), EX), ((0.0, -1.0, 0.0), (0.0, 0.0, 1.0))]))


@given(st.one_of(near, *FAMILIES.values()))
# a circle seen from 2.2e-16 above its rim: exactly generic, but its exact
# tangents round to the same double, as the float path's do (circular_cone);
# generated on Python 3.9's Hypothesis, it failed the one-way deviation before
@example(((-0.0, 0.9999999999999993, -2.220446049250312e-16), (-0.9999999999999996, 0.0, 0.0),
          (0.0, 2.220446049250313e-16, 0.9999999999999998), 1.0, 1.0))
def test_float_classification_against_the_exact_one(case):
    """The float path's kind equals the exact one, except the documented
    differences (README, Kinds), each checked against the exact values:
    generic against circular_cone when the tangents are within rounding of
    each other, in either direction (the float decision compares the computed
    tangents); a height so small that the exact
    tangents round to +inf (resp. tan_minor to 0) gives the in-plane limit
    kind observer_inside (resp. edge_on)."""
    e = exact.classify(*case)["kind"]
    got = ffe.front_facing(*case)
    f = got.kind
    assert e == rational_classify(*case)
    if f == e or (e == "circular_cone" and f == "generic"):
        return
    if e == "generic" and f == "circular_cone":
        # the other direction of the same deviation (README, Kinds): tangents
        # within rounding of each other, rounded equal; both within the
        # contract of the exact values (8 ulp x max(1, kappa))
        x = exact.front_facing(*case)
        ref = oracle.reference(*case)
        for name, k in (("tan_major", ref.kappa_major), ("tan_minor", ref.kappa_minor)):
            assert ulp_error(getattr(got, name), getattr(x, name)) <= 8 * max(1.0, k), (case, name, x)
        return
    x = exact.front_facing(*case)
    assert e in ("generic", "circular_cone"), (case, e, f)
    if local_spread_log2(case) > WIDE_SPREAD and f in ("observer_on_rim", "observer_inside", "edge_on"):
        # the README's documented exception (a nonzero local value below
        # 2^-700 of the largest): an observer 5e-324 above the rim of a unit
        # disk (the thorough profile) is read in the plane, on the rim
        return
    if f == "observer_inside":
        assert math.isinf(x.tan_major), (case, x)
    elif f == "edge_on":
        assert x.tan_minor == 0.0 and x.solid_angle == 0.0, (case, x)
    else:
        raise AssertionError((case, e, f))


@pytest.mark.parametrize("case", [
    ((1e300, -3e299, 7e299), EX, EY, 1e-300, 5e-301),
    ((1e-300, 2e-300, 5e-324), EX, EY, 1e300, 1e299),
    ((1.7976931348623157e308, 1e308, 1e308), EX, EY, 5e-324, 5e-324),
    ((5e-324, 5e-324, 5e-324), EX, EY, 1.7976931348623157e308, 1e308),
])
def test_hostile_inputs_take_bounded_time(case):
    t0 = time.perf_counter()
    try:
        exact.classify(*case)
        exact.front_facing(*case)
    except exact.ExactLimit:
        pass
    assert time.perf_counter() - t0 < 10.0


def test_errors_name_the_field():
    with pytest.raises(ValueError, match="^len_y:"):
        exact.front_facing((0, 0, 2), EX, EY, 1.0, -1.0)
    with pytest.raises(ValueError, match="^max_bits:"):
        exact.front_facing((0, 0, 2), EX, EY, 1.0, 0.5, max_bits=10)
