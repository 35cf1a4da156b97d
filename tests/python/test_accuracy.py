# SPDX-License-Identifier: MIT
"""Accuracy of the robust path against the independent mpmath oracle, per
input family: relative errors of the tangents and the solid angle at most
8 ulp x max(1, kappa), dir within 64 ulp x max(1, kappa_dir) (radians /
2^-52), major checked where the tangents are well separated."""
import pytest
from hypothesis import given

from cases import FAMILIES
from measure import measure, scaled
from test_differential import WIDE_SPREAD, local_spread_log2

BOUND_ULP = 8.0
# The conjugate entry's contract (README, "Accuracy"): its principal frame is
# rounded, so its local coordinates are accurate normwise; the in-plane
# rounding of the frame is amplified by |x| / |y| for an observer near the
# major axis's line. Measured worst, against this oracle: 14.0 ulp x kappa
# (found by the thorough profile: THOROUGH_CONJUGATE_CASES below).
CONJUGATE_BOUND_ULP = 16.0
DIR_BOUND = 64.0


def check(case):
    m = measure(case)
    if m is None:  # in the plane exactly: covered by the kind tests
        return
    s = scaled(m)
    assert m["finite"], case
    assert s["tan_major"] <= BOUND_ULP, (case, m["tan_major"], m["kappa_major"])
    assert s["tan_minor"] <= BOUND_ULP, (case, m["tan_minor"], m["kappa_minor"])
    assert s["solid_angle"] <= BOUND_ULP, (case, m["solid_angle"], m["kappa_solid_angle"])
    # dir's contract is 64 ulp x max(1, kappa_dir) (README; about 1 in every
    # family, but 150 and 169 for two thin ellipses the thorough profile found,
    # one seen from 2e-18 above its plane just outside the rim: 218 and 64 ulp,
    # 1.5 and 0.4 ulp per kappa_dir); major, orthogonal to dir, turns with it
    k_dir = max(1.0, m["kappa_dir"])
    assert m["dir"] <= DIR_BOUND * k_dir, (case, m["dir"], m["kappa_dir"])
    if m["major_gap"] >= 1e-3:
        assert m["major"] <= DIR_BOUND * k_dir / m["major_gap"], (case, m["major"], m["major_gap"])


@pytest.mark.parametrize("case", [
    # found by the thorough profile (far family): height/distance 5e-188, z^2 underflows
    ((-0.0, 1000.0, -4.871237264833648e-185), (-1.0, 0.0, 0.0), (0.0, -1.0, 0.0), 1.0, 0.5),
    # and height/distance 5e-145 with x = 0: the deflated root was formed subnormal
    ((-0.0, 1e10, -5.01469089431837e-135), (-1.0, 0.0, 0.0), (0.0, -1.0, 0.0), 1.0, 0.5),
    ((0.2, 0.1, 1e-200), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 1.0, 0.5),   # inside, tiny height
    ((3.0, 1.0, -1e-170), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), 1.0, 0.5),  # outside, tiny height
])
def test_heights_below_the_underflow_threshold(case):
    check(case)


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_family(family):
    given(FAMILIES[family])(check)()


def world_reference(c, a, b):
    """Tangents of the exact dual a a^T + b b^T - c c^T of the float input
    (oracle.conjugate_reference: mpmath, the precision doubled until the
    eigenvalues are resolved); None off the domain (in the plane)."""
    import oracle
    return oracle.conjugate_reference(c, a, b)


def check_conjugate(case, t):
    """The conjugate entry on a rotated pair of conjugate semi-diameters of the
    same ellipse (a disk under shear gives such pairs), against the exact dual
    of its own float input; kappa from the orthonormal description, and the
    conjugate entry's own contract, CONJUGATE_BOUND_ULP."""
    import math

    import ffe
    import oracle
    from measure import ulp_error
    c, vx, vy, lx, ly = case
    A = [lx * v for v in vx]
    B = [ly * v for v in vy]
    a = [math.cos(t) * p + math.sin(t) * q for p, q in zip(A, B)]
    b = [-math.sin(t) * p + math.cos(t) * q for p, q in zip(A, B)]
    if local_spread_log2(case) > WIDE_SPREAD:
        # inside the README's documented exception (a nonzero local value below
        # 2^-700 of the largest: the thorough profile drew a far ellipse whose
        # height is 1.6e-327 of its distance, read as edge_on)
        return
    ref = world_reference(c, a, b)
    if ref is None:
        return
    try:
        o = oracle.reference(*case)
    except ValueError:
        return
    s = ffe.front_facing_conjugate(c, a, b)
    bound = CONJUGATE_BOUND_ULP
    assert ulp_error(s.tan_major, ref[0]) <= bound * max(1.0, o.kappa_major), (case, t)
    assert ulp_error(s.tan_minor, ref[1]) <= bound * max(1.0, o.kappa_minor), (case, t)


# Found by `make test-thorough`: two thin ellipses whose axes are one ulp off
# orthonormal (14.0 and 8.2 ulp x kappa: above 8, within the entry's 16), and
# a far one whose dual has eigenvalues 1e-458 next to 1e6 (the oracle's fixed
# 220 digits gave tan_minor 6.4e-130 against the true 1.58e-232).
THOROUGH_CONJUGATE_CASES = [
    ((-0.6125, -0.7906249999999999, -0.015624999999999998), (0.6000000000000001, 0.7999999999999999, 0.0),
     (0.7999999999999999, -0.5999999999999999, 0.0), 2.0, 0.0002),
    ((-1.2125000000000001, -1.590625, -0.015624999999999998), (0.6000000000000001, 0.7999999999999999, 0.0),
     (0.7999999999999999, -0.5999999999999999, 0.0), 1.0, 0.0001),
    ((999.9999999999995, -2.3285067491632243e-210, -1.0486662127861179e-194), (-0.9999999999999996, 0.0, 0.0),
     (0.0, 2.220446049250313e-16, 0.9999999999999998), 1.0, 0.5),
]


@pytest.mark.parametrize("case", THOROUGH_CONJUGATE_CASES)
def test_conjugate_cases_of_the_thorough_profile(case):
    check_conjugate(case, 0.0)


@pytest.mark.parametrize("family", ["generic", "far", "near edge-on", "circles, near-circles",
                                    "thin", "frontal"])
def test_conjugate_family(family):
    from hypothesis import strategies as st
    given(FAMILIES[family], st.floats(-1.5, 1.5))(check_conjugate)()


@pytest.mark.parametrize("factor", [1e20, 1e100, 1e200, 1e290])
def test_far_field_accurate_at_any_distance(factor):
    """The far-field closed form (proofs/secular.md, S-11) never forms l1^2, so
    the contract holds for size/distance far below the squares' underflow
    (1e-154), and for the solid angle down to its subnormal range."""
    import math
    from cases import sample
    for c in sample("far", 12, seed=int(math.log10(factor))):
        case = (tuple(t * factor for t in c[0]),) + c[1:]
        if not all(math.isfinite(t) for t in case[0]):
            continue
        m = measure(case)
        s = scaled(m)
        assert s["tan_major"] <= BOUND_ULP and s["tan_minor"] <= BOUND_ULP, (case, s)
        assert m["dir"] <= DIR_BOUND, (case, m["dir"])
        assert s["solid_angle"] <= BOUND_ULP, (case, s)  # ulp of subnormals: 2^-1074
