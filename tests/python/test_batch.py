# SPDX-License-Identifier: MIT
"""Output flags, fast paths, culling bounds and the batch entry (issue 5).

Flags and batch are compared with the full single call bit for bit; the
culling bounds and the fast paths against the independent oracle."""
import itertools
import math

import mpmath as mp
import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

import ffe
import oracle
from cases import FAMILIES, sample
from test_accuracy import check

ANY_CASE = st.one_of(*FAMILIES.values())
SUBSETS = [list(c) for r in range(5) for c in itertools.combinations(sorted(ffe.WANT), r)]


def _bits(v):
    return np.asarray(v, dtype=np.float64).view(np.uint64)


def _same(a, b):
    if a is None or b is None:
        return a is b
    return np.array_equal(_bits(a), _bits(b))


@given(ANY_CASE, st.sampled_from(SUBSETS))
def test_every_selection_equals_the_full_result(case, want):
    full = ffe.front_facing(*case)
    part = ffe.front_facing(*case, want=want)
    assert part.kind == full.kind
    for name, fields in (("tangents", ("tan_major", "tan_minor")), ("solid_angle", ("solid_angle",)),
                         ("dir", ("dir",)), ("axes", ("major", "minor"))):
        for f in fields:
            if name in want:
                assert _same(getattr(part, f), getattr(full, f)), (case, want, f)
            else:
                assert getattr(part, f) is None


def test_want_errors_name_the_keyword():
    case = ((0, 0, 2), (1, 0, 0), (0, 1, 0), 1.0, 0.5)
    with pytest.raises(ValueError, match="^want: unknown output 'normal'"):
        ffe.front_facing(*case, want=["normal"])
    with pytest.raises(ValueError, match="^want:"):
        ffe.front_facing(*case, want=3)
    with pytest.raises(ValueError, match="^want: method 'seed'"):
        ffe.front_facing(*case, method="seed", want="tangents")


def _special_cases():
    ex, ey = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)
    return [
        ((0.5, 0.25, 0.0), ex, ey, 2.0, 1.0),   # observer inside, in the plane
        ((2.0, 0.0, 0.0), ex, ey, 2.0, 1.0),    # on the rim
        ((3.0, 1.0, 0.0), ex, ey, 2.0, 1.0),    # edge-on
        ((0.3, 0.2, 2.0), ex, ey, 1.0, 0.0),    # segment
        ((0.3, 0.2, 2.0), ex, ey, 0.0, 0.0),    # point
        ((0.0, 0.0, 2.0), ex, ey, 1.0, 0.5),    # frontal
        ((3.75, 0.0, 3.0), ex, ey, 5.0, 4.0),   # exactly circular cone (focal hyperbola)
    ]


def _arrays(cases):
    c, vx, vy, lx, ly = zip(*cases)
    return np.array(c, float), np.array(vx, float), np.array(vy, float), np.array(lx), np.array(ly)


@pytest.mark.parametrize("threads", [1, 2])
@pytest.mark.parametrize("want", ["all", "solid_angle", ["tangents", "dir"]])
def test_many_equals_single_calls_bit_for_bit(threads, want):
    cases = [c for name in FAMILIES for c in sample(name, 40, seed=5)] + _special_cases()
    res = ffe.front_facing_many(*_arrays(cases), want=want, threads=threads)
    assert res.ok.all()
    for i, case in enumerate(cases):
        one = ffe.front_facing(*case, want=want)
        assert ffe.KINDS[res.kind[i]] == one.kind
        for f in ("dir", "major", "minor", "tan_major", "tan_minor", "solid_angle"):
            got = getattr(res, f)
            assert (got is None) == (getattr(one, f) is None), f
            if got is not None:
                assert _same(got[i], getattr(one, f)), (i, f)


def test_many_bad_elements():
    cases = sample("generic", 10, seed=3)
    c, vx, vy, lx, ly = _arrays(cases)
    ly[3] = -1.0
    vx[6] *= 1.1
    with pytest.raises(ValueError, match=r"^len_y\[3\]: a half-length is negative \(2 bad"):
        ffe.front_facing_many(c, vx, vy, lx, ly)
    res = ffe.front_facing_many(c, vx, vy, lx, ly, errors="mark", threads=2)
    assert list(np.flatnonzero(~res.ok)) == [3, 6]
    assert ffe.status_message(res.status[6]).startswith("an axis direction is not of unit length")
    assert np.isnan(res.solid_angle[3]) and res.kind[3] == -1
    good = ffe.front_facing_many(np.delete(c, [3, 6], 0), np.delete(vx, [3, 6], 0),
                                 np.delete(vy, [3, 6], 0), np.delete(lx, [3, 6]), np.delete(ly, [3, 6]))
    # every float field of a bad element is NaN, and no field of a good one is touched
    for f in ("dir", "major", "minor", "tan_major", "tan_minor", "solid_angle"):
        got = getattr(res, f)
        assert np.isnan(got[[3, 6]]).all(), f
        assert _same(np.delete(got, [3, 6], 0), getattr(good, f)), f
    assert list(np.delete(res.kind, [3, 6])) == list(good.kind)


def test_culled_elements_carry_no_value():
    # culled elements: status CULLED, kind -1, every returned float field NaN; the
    # others identical to the call without culling
    cases = sample("far", 20, seed=4) + sample("generic", 20, seed=5)
    arrays = _arrays(cases)
    full = ffe.front_facing_many(*arrays)
    threshold = float(np.median(full.solid_angle))
    for want in ("all", ["tangents", "solid_angle"]):
        res = ffe.front_facing_many(*arrays, want=want, min_solid_angle=threshold)
        assert 0 < res.culled.sum() < len(cases)
        assert (res.kind[res.culled] == -1).all()
        for f in ("dir", "major", "minor", "tan_major", "tan_minor", "solid_angle"):
            got = getattr(res, f)
            if got is None:
                continue
            assert np.isnan(got[res.culled]).all(), f
            assert _same(got[~res.culled], getattr(full, f)[~res.culled]), f


def test_many_argument_errors_name_the_field():
    c, vx, vy, lx, ly = _arrays(sample("generic", 4))
    with pytest.raises(ValueError, match=r"^axes_y: has 3 elements, the arrays before it 4"):
        ffe.front_facing_many(c, vx, vy[:3], lx, ly)
    with pytest.raises(ValueError, match=r"^len_x: must have shape \(n,\) or \(\)"):
        ffe.front_facing_many(c, vx, vy, lx[:, None], ly)
    with pytest.raises(ValueError, match="^centers:"):
        ffe.front_facing_many(c[:, :2], vx, vy, lx, ly)
    # one center for every ellipse is numpy broadcasting, not an error (test_broadcast.py)
    assert ffe.front_facing_many(c[0], vx, vy, lx, ly).status.shape == (4,)
    with pytest.raises(ValueError, match="^min_solid_angle:"):
        ffe.front_facing_many(c, vx, vy, lx, ly, min_solid_angle=float("nan"))
    with pytest.raises(ValueError, match="^threads:"):
        ffe.front_facing_many(c, vx, vy, lx, ly, threads=0)
    with pytest.raises(ValueError, match="^errors:"):
        ffe.front_facing_many(c, vx, vy, lx, ly, errors="ignore")
    empty = ffe.front_facing_many(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 3)),
                                  np.zeros(0), np.zeros(0))
    assert empty.solid_angle.shape == (0,)


def _true_solid_angle(case):
    """The oracle's solid angle: the cone formula on the mpmath tangents, or
    the in-plane quadrature where the observer is (nearly) in the plane."""
    try:
        ref = oracle.reference(*case)
        return oracle.cone_solid_angle(ref.tan_major, ref.tan_minor)
    except ValueError:
        a, b = oracle.semi_diameters(case[1], case[2], case[3], case[4])
        return oracle.solid_angle_quadrature(case[0], a, b)


@given(ANY_CASE, st.floats(0.0, 7.0))
def test_culling_never_skips_a_visible_ellipse(case, threshold):
    lo, hi = ffe.solid_angle_bounds(*case)
    true = _true_solid_angle(case)
    assert mp.mpf(lo) <= true <= mp.mpf(hi), (case, lo, float(true), hi)
    res = ffe.front_facing_many(*_arrays([case]), min_solid_angle=threshold)
    if res.culled[0]:
        assert true < threshold
    else:
        assert res.ok[0]


def test_bounds_are_informative():
    # the cull test must be able to fail: bounds that are always [0, 2 pi]
    # would pass the containment property; these are tight where they should be
    # (far away, r in [d - R, d + R]: relative width about 6 R / d, plus the margins)
    for case in sample("far", 50, seed=9):
        lo, hi = ffe.solid_angle_bounds(*case)
        om = ffe.solid_angle(*case)
        rel = 6 * max(case[3], case[4]) / math.sqrt(sum(t * t for t in case[0])) + 2.0 ** -30
        assert hi <= om * (1 + rel) and lo >= om * (1 - rel), (case, lo, om, hi)
    lo, hi = ffe.solid_angle_bounds((50.0, 0.0, 0.0), (1, 0, 0), (0, 1, 0), 1.0, 1.0)
    assert lo == 0.0 and hi < 2e-3  # in the plane: the cap bound


def _near(case, rel):
    c, vx, vy, lx, ly = case
    return c, vx, vy, lx, ly * (1 - rel)


@pytest.mark.parametrize("case", [c for c in sample("circles, near-circles", 60, seed=11)
                                  if c[3] == c[4]][:12] + _special_cases()[5:])
def test_fast_paths_agree_with_the_general_path_and_the_oracle(case):
    """Exact circles, the frontal observer and the exactly circular cone take
    closed forms; a relative change of 2^-40 in len_y moves the input off their
    condition onto the general path. Both meet the accuracy bound against the
    oracle, and they agree with each other to the size of the change."""
    check(case)
    moved = _near(case, 2.0 ** -40)
    check(moved)
    a, b = ffe.front_facing(*case), ffe.front_facing(*moved)
    for f in ("tan_major", "tan_minor", "solid_angle"):
        assert abs(getattr(a, f) - getattr(b, f)) <= 2.0 ** -36 * getattr(a, f), f


@pytest.mark.parametrize("side", [-1, 0, 1])
def test_far_field_threshold(side):
    """Half-lengths at, just below and just above 2^-30 of the scene's scale
    (the far-field closed form starts at or below it): both sides meet the
    bound against the oracle and agree with each other."""
    import math
    for c in sample("generic", 6, seed=21):
        center, vx, vy, lx, ly = c
        # scale the center so that max |center_i| is in [1/2, 1) times 2^k
        m = max(abs(t) for t in center)
        e = math.frexp(m)[1]
        l1 = max(lx, ly)
        target = math.ldexp(1.0, e - 30)  # l1 after scaling == 2^-30
        if side:
            target = math.nextafter(target, math.inf if side > 0 else 0.0)
        k = target / l1
        case = (center, vx, vy, lx * k, ly * k)
        check(case)
