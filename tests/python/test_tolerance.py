# SPDX-License-Identifier: MIT
"""Accuracy on demand (issue 19): ffe.front_facing(..., tol=) and
front_facing_many(..., tol=) (ffe_front_facing_tol, proofs/certify.md C-7..C-9)
against the independent mpmath oracle: for every result the error of each
selected output is at most the returned bound, a certified result's bounds are
at most tol, and the values below tol = 2^-42 (and wherever nothing is proved)
are the default ones bit for bit. The work count's monotonicity in tol is a C
test (tests/test_ffe.c, test_tolerance: the counter is internal)."""
import math

import mpmath as mp
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import ffe
import ffe.testing
import oracle
from cases import GENERATORS, sample

TOLS = (2.0 ** -10, 2.0 ** -20, 2.0 ** -30, 2.0 ** -40, 2.0 ** -52)


def _reference(case):
    """(tan_major, tan_minor, solid_angle) of the oracle, or None where it has
    no elliptic cone (segments, points, the observer in the plane)."""
    try:
        ref = oracle.reference(*case)
    except (ValueError, ZeroDivisionError):
        return None
    return ref.tan_major, ref.tan_minor, oracle.cone_solid_angle(ref.tan_major, ref.tan_minor)


def _check(res, refs, tol, default):
    """The contract on one result; returns whether it is certified."""
    got = (res.tan_major, res.tan_minor, res.solid_angle)
    bounds = (res.tan_major_bound, res.tan_minor_bound, res.solid_angle_bound)
    if res.certified:
        assert max(bounds) <= tol, (bounds, tol)
    if all(math.isinf(b) for b in bounds):
        # nothing proved: the default evaluation, bit for bit
        assert not res.certified
        assert got == (default.tan_major, default.tan_minor, default.solid_angle)
        return False
    assert refs is not None, "a bound without an elliptic cone"
    for g, b, r in zip(got, bounds, refs):
        assert abs(mp.mpf(g) - r) <= mp.mpf(b) * r, (g, b, mp.nstr(r, 20), tol)
    return res.certified


@pytest.mark.parametrize("family", sorted(GENERATORS))
def test_contract_against_the_oracle(family):
    """Every family of tests/python/cases.py at tol = 2^-10 .. 2^-40 and 2^-52:
    error <= bound (mpmath), bound <= tol when certified; certified on the
    finite cones from 2^-10 to 2^-30 but for at most one case in ten, never
    at 2^-52 (the solid angle kernel's own bound exceeds it: C-7)."""
    cases = sample(family, 30, seed=19)
    certified = {tol: 0 for tol in TOLS}
    finite = 0
    for case in cases:
        refs = _reference(case)
        default = ffe.front_facing(*case)
        finite += default.kind in ("generic", "circular_cone") and refs is not None
        for tol in TOLS:
            res = ffe.front_facing(*case, tol=tol)
            assert res.kind == default.kind or {res.kind, default.kind} == {"generic", "circular_cone"}
            if tol < 2.0 ** -42:
                assert res == ffe.BoundedCone(**{**res.__dict__, **{
                    f: getattr(default, f) for f in default.__dict__}})
            certified[tol] += _check(res, refs, tol, default)
    assert certified[2.0 ** -52] == 0
    for tol in TOLS[:3]:
        assert certified[tol] >= 0.9 * finite, (family, tol, certified, finite)


LOOSE_TOLS = (2.0 ** -3, 2.0 ** -5, 2.0 ** -7)


@pytest.mark.parametrize("family", sorted(GENERATORS))
def test_loose_tols_against_the_oracle(family):
    """The loosest tolerances, where the iteration is tested after one or two
    steps and the cheaper proof (plain coordinates C-10, the bound at the roots
    C-11, the inside count test C-12) is used: error <= bound (mpmath) on every
    family, bound <= tol when certified, and most finite cones certified. An
    iteration that stopped at its test without proving the enclosure returns
    iterates several times farther than their bound here."""
    cases = sample(family, 40, seed=23)
    certified = {tol: 0 for tol in LOOSE_TOLS}
    finite = 0
    for case in cases:
        refs = _reference(case)
        default = ffe.front_facing(*case)
        finite += default.kind in ("generic", "circular_cone") and refs is not None
        for tol in LOOSE_TOLS:
            res = ffe.front_facing(*case, tol=tol)
            assert res.kind == default.kind or {res.kind, default.kind} == {"generic", "circular_cone"}
            certified[tol] += _check(res, refs, tol, default)
    for tol in LOOSE_TOLS:
        assert certified[tol] >= 0.9 * finite, (family, tol, certified, finite)


def test_tangents_only_and_the_bound_of_what_is_not_selected():
    case = sample("generic", 1, seed=3)[0]
    res = ffe.front_facing(*case, tol=2.0 ** -20, want="tangents")
    assert res.solid_angle is None and res.dir is None and math.isinf(res.solid_angle_bound)
    assert res.certified and max(res.tan_major_bound, res.tan_minor_bound) <= 2.0 ** -20


@pytest.mark.parametrize("bad", [float("nan"), 2.0 ** -53, 0.25, -1e-3, math.inf, 0.0, "1e-3", None.__class__])
def test_bad_tol_names_tol(bad):
    case = sample("generic", 1, seed=3)[0]
    with pytest.raises(ValueError, match="^tol"):
        ffe.front_facing(*case, tol=bad)
    with pytest.raises(ValueError, match="^tol"):
        ffe.front_facing_many(*[np.asarray([v], dtype=float) for v in case], tol=bad)


def test_tol_is_for_the_robust_method():
    case = sample("generic", 1, seed=3)[0]
    with pytest.raises(ValueError, match="^tol"):
        ffe.front_facing(*case, method="seed", tol=1e-3)


def test_many_is_the_single_call():
    """front_facing_many(..., tol=) element by element equals front_facing(..., tol=),
    values and bounds, on 1 and 2 threads; status not ok gives NaN bounds."""
    cases = [c for fam in sorted(GENERATORS) for c in sample(fam, 6, seed=4)]
    arrays = [np.array([c[k] for c in cases], dtype=float) for k in range(5)]
    for threads in (1, 2):
        m = ffe.front_facing_many(*arrays, tol=2.0 ** -20, threads=threads)
        for i, case in enumerate(cases):
            res = ffe.front_facing(*case, tol=2.0 ** -20)
            assert m.tan_major[i] == res.tan_major and m.solid_angle[i] == res.solid_angle
            assert tuple(m.dir[i]) == res.dir
            assert bool(m.certified[i]) == res.certified
            assert (m.tan_major_bound[i], m.tan_minor_bound[i], m.solid_angle_bound[i]) == \
                (res.tan_major_bound, res.tan_minor_bound, res.solid_angle_bound)
    plain = ffe.front_facing_many(*arrays)
    assert plain.certified is None and plain.tan_major_bound is None
    arrays[3][0] = -1.0
    m = ffe.front_facing_many(*arrays, tol=2.0 ** -20, errors="mark")
    assert m.status[0] != 0 and math.isnan(m.tan_major_bound[0]) and not m.certified[0]


@given(ffe.testing.ellipses(), st.integers(3, 52), st.integers(1, 30),
       st.sampled_from(["all", "tangents", ("tangents", "solid_angle"), ("solid_angle",)]))
def test_any_tol_keeps_its_bound(ellipse, k, looser_by, want):
    """Any ellipse of any family, any tol = 2^-k and a looser one: each
    result's bounds hold against the oracle and a certified one is within its
    tol; a looser tol never proves less (certified at tol implies certified
    at the looser tol, for the outputs selected)."""
    tol = 2.0 ** -k
    looser = 2.0 ** -max(3, k - looser_by)
    refs = _reference(ellipse)
    default = ffe.front_facing(*ellipse)
    results = []
    for t in (tol, looser):
        res = ffe.front_facing(*ellipse, tol=t, want=want)
        full = ffe.front_facing(*ellipse, tol=t)
        if want == "all":
            _check(res, refs, t, default)
        bounds = [(res.tan_major_bound, full.tan_major), (res.tan_minor_bound, full.tan_minor),
                  (res.solid_angle_bound, full.solid_angle)]
        if refs is not None:
            for (b, g), r in zip(bounds, refs):
                if math.isfinite(b):
                    assert abs(mp.mpf(g) - r) <= mp.mpf(b) * r
        results.append(res)
    if results[0].certified:
        assert results[1].certified, (ellipse, tol, looser)
