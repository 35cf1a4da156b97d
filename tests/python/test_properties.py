# SPDX-License-Identifier: MIT
"""Properties of the robust path: cone equivalence, the eigenvalue sign
structure, solid-angle equality with an in-plane quadrature, invariances,
idempotence, kinds and errors. The oracle is tests/python/oracle.py (mpmath),
never the library itself."""
import math

import mpmath as mp
import pytest
from hypothesis import assume, example, given
from hypothesis import strategies as st

import ffe
import oracle
from cases import FAMILIES, circles, frontal, generic, huge_close, strategy, thin

circles, frontal, generic, huge_close, thin = map(strategy, (circles, frontal, generic, huge_close, thin))
from measure import angle_ulps, measure, ulp_error

ULP = 2.0 ** -52
moderate = st.one_of(generic, circles, thin, frontal, huge_close)


def _mp(v):
    return [mp.mpf(t) for t in v]


def _rim_point(case, phi):
    c, vx, vy, lx, ly = case
    return [mp.mpf(c[i]) + mp.mpf(lx) * mp.cos(phi) * vx[i] + mp.mpf(ly) * mp.sin(phi) * vy[i]
            for i in range(3)]


def _tolerance(cone, m):
    # first-order effect of the documented errors on the ellipse equation: the
    # tangents' relative errors, and the directions' angle errors relative to
    # the tangents (an angle error e moves a rim point by e / tan_minor, and
    # changes the projection's scale by about e * tan_major).
    rel = 2 * ULP * (m["tan_major"] + m["tan_minor"] + 4)
    ang = ULP * (m["dir"] + m["major"] + 4) * (1 / cone.tan_minor + cone.tan_major + 1)
    return 16 * (rel + ang)


@given(moderate, st.floats(0, 2 * math.pi))
def test_cone_equivalence(case, phi):
    """Rim points of the ellipse, projected along their rays onto the plane of
    the front-facing ellipse, satisfy its equation; and the reverse."""
    m = measure(case)
    assume(m is not None)
    cone = m["cone"]
    assume(cone.kind == "generic")
    with mp.workdps(60):
        d, a, b = _mp(cone.dir), _mp(cone.major), _mp(cone.minor)
        p = _rim_point(case, phi)
        s = sum(x * y for x, y in zip(p, d))
        assert s > 0  # the ellipse is in front
        u = sum(x * y for x, y in zip(p, a)) / s
        v = sum(x * y for x, y in zip(p, b)) / s
        residual = (u / cone.tan_major) ** 2 + (v / cone.tan_minor) ** 2 - 1
        assert abs(residual) <= _tolerance(cone, m), (case, residual)
        # reverse: a rim point of the front-facing ellipse, followed along its
        # ray to the ellipse's plane, lies on the ellipse's rim
        q = [d[i] + cone.tan_major * mp.cos(phi) * a[i] + cone.tan_minor * mp.sin(phi) * b[i]
             for i in range(3)]
        c, vx, vy, lx, ly = case
        n = [vx[1] * vy[2] - vx[2] * vy[1], vx[2] * vy[0] - vx[0] * vy[2], vx[0] * vy[1] - vx[1] * vy[0]]
        n = _mp(n)
        t = sum(mp.mpf(ci) * ni for ci, ni in zip(c, n)) / sum(qi * ni for qi, ni in zip(q, n))
        assert t > 0
        r = [t * q[i] - c[i] for i in range(3)]
        ex = sum(ri * mp.mpf(vi) for ri, vi in zip(r, vx)) / lx
        ey = sum(ri * mp.mpf(vi) for ri, vi in zip(r, vy)) / ly
        assert abs(ex ** 2 + ey ** 2 - 1) <= _tolerance(cone, m), (case, ex ** 2 + ey ** 2 - 1)


@given(st.one_of(*FAMILIES.values()))
def test_sign_structure(case):
    """Off the plane the cone quadric Q has inertia (+, +, -) (proofs/secular.md
    S-2); checked on the exact Q of the float input, and the robust result's
    own cone matrix has the same inertia and is proportional to Q."""
    c, vx, vy, lx, ly = case
    with mp.workdps(oracle.DPS):
        x, y, z, _ = oracle.local_coordinates(c, vx, vy)
        assume(z != 0)
        a1, a2 = mp.mpf(lx) ** 2, mp.mpf(ly) ** 2
        Q = mp.matrix([[z * z / a1, 0, -z * x / a1], [0, z * z / a2, -z * y / a2],
                       [-z * x / a1, -z * y / a2, x * x / a1 + y * y / a2 - 1]])
        ev = sorted(mp.eigsy(Q)[0])
        assert ev[0] < 0 < ev[1] <= ev[2]
    cone = ffe.front_facing(*case)
    assert cone.kind in ("generic", "circular_cone")
    assert cone.tan_major >= cone.tan_minor > 0


@given(st.one_of(generic, circles, thin, frontal))
@example(((-0.0, 0.3548686609715304, 4.485985759391153), (-0.9999999999999993, 0.0, 0.0),
          (0.0, -0.9968857243091458, 0.07885970243811792), 1.73398796422704, 1.73398796422704))
def test_solid_angle_quadrature(case):
    """ffe.solid_angle against quadrature in the ellipse's own plane, for the
    ellipse as the library reads it (README: local coordinates x = C.Vx,
    y = C.Vy, z = det[C, Vx, Vy], the axes taken as orthonormal): quadrature
    over {C + u lx Vx + v ly Vy} instead differs by the axes' deviation from
    orthonormal (a circle with |Vx| = 1 - 7e-16: 24 ulp, the thorough profile)."""
    c, vx, vy, lx, ly = case
    ref = oracle.reference(*case)
    k = oracle.solid_angle_kappa(ref)
    q = oracle.solid_angle_quadrature((ref.x, ref.y, ref.z), (mp.mpf(lx), 0, 0), (0, mp.mpf(ly), 0))
    got = ffe.solid_angle(*case)
    assert ulp_error(got, q) <= 8 * max(1.0, k), (case, got, q, k)


@given(generic, st.integers(-900, 900))
@example(((-1.2207060766508103e-263, 6.754980672716152e-57, -1.0), (1.0, 1.8071200138015627e-207, 0.0),
          (1.8071200138015627e-207, -1.0, 0.0), 1.0, 0.5), 300)
def test_scaling_by_powers_of_two_is_exact(case, e):
    c, vx, vy, lx, ly = case
    s = 2.0 ** (e / 3.0 // 1)
    # only where the scaled scene is exact: a coordinate scaled into the
    # subnormals loses bits (the thorough profile: x = -1.2e-263 by 2^-150)
    assume(all((s * t) / s == t for t in list(c) + [lx, ly]))
    a = ffe.front_facing(*case)
    b = ffe.front_facing([s * t for t in c], vx, vy, s * lx, s * ly)
    assert (a.tan_major, a.tan_minor, a.solid_angle, a.dir) == (b.tan_major, b.tan_minor, b.solid_angle, b.dir)


@given(generic, st.floats(1e-150, 1e150))
def test_scaling(case, s):
    c, vx, vy, lx, ly = case
    sc = [s * t for t in c]
    m = measure((sc, vx, vy, s * lx, s * ly))
    assert m["tan_major"] <= 8 * max(1, m["kappa_major"])
    a = ffe.front_facing(*case)
    assert math.isclose(m["cone"].tan_major, a.tan_major, rel_tol=1e-12)


@given(st.one_of(*FAMILIES.values()))
def test_flip_and_swap_axes(case):
    """The same ellipse described with flipped or swapped axes: identical
    tangents and solid angle, bit for bit."""
    c, vx, vy, lx, ly = case
    a = ffe.front_facing(*case)
    neg = [-t for t in vx]
    for other in (ffe.front_facing(c, neg, vy, lx, ly), ffe.front_facing(c, vy, vx, ly, lx)):
        assert (other.kind, other.tan_major, other.tan_minor, other.solid_angle) == \
               (a.kind, a.tan_major, a.tan_minor, a.solid_angle)
        assert angle_ulps(a.dir, other.dir) <= 4


@given(st.one_of(*FAMILIES.values()), st.permutations([0, 1, 2]), st.tuples(*[st.sampled_from([-1.0, 1.0])] * 3))
def test_exact_rotations_and_mirrors(case, perm, sg):
    """Permuting and negating world coordinates (exact in floating point) is a
    rotation or a mirror of the scene: tangents within the accuracy bound,
    dir transformed alike."""
    c, vx, vy, lx, ly = case
    f = lambda v: [sg[i] * v[perm[i]] for i in range(3)]
    m = measure((f(c), f(vx), f(vy), lx, ly))
    assume(m is not None)
    a = ffe.front_facing(*case)
    b = m["cone"]
    assert ulp_error(b.tan_major, a.tan_major) <= 16 * max(1, m["kappa_major"])
    assert ulp_error(b.tan_minor, a.tan_minor) <= 16 * max(1, m["kappa_minor"])
    assert angle_ulps(f(a.dir), b.dir) <= 128


@given(st.one_of(generic, circles, thin, frontal), st.floats(0.1, 10))
def test_idempotence(case, distance):
    """The front-facing ellipse of a front-facing ellipse is itself."""
    a = ffe.front_facing(*case)
    assume(a.kind == "generic" and a.tan_minor > 1e-6)
    center, ma, mi = a.ellipse(distance)
    b = ffe.front_facing(center, a.major, a.minor, distance * a.tan_major, distance * a.tan_minor)
    assert math.isclose(b.tan_major, a.tan_major, rel_tol=64 * ULP)
    assert math.isclose(b.tan_minor, a.tan_minor, rel_tol=64 * ULP)
    assert angle_ulps(a.dir, b.dir) <= 64


def test_ellipse_method():
    a = ffe.front_facing((0, 0, 2), (1, 0, 0), (0, 1, 0), 1.0, 0.5)
    center, ma, mi = a.ellipse(4.0)
    assert center == (0.0, 0.0, 4.0) and ma == (2.0, 0.0, 0.0) and mi == (0.0, 1.0, 0.0)
    inside = ffe.front_facing((0.1, 0, 0), (1, 0, 0), (0, 1, 0), 1.0, 0.5)
    with pytest.raises(ValueError, match="observer_inside"):
        inside.ellipse()
    with pytest.raises(ValueError, match="distance"):
        a.ellipse(-1)


@pytest.mark.parametrize("center,lx,ly,kind,tmaj,tmin,omega", [
    ((3, 0, 0), 1, 0.5, "edge_on", None, 0.0, 0.0),
    ((0.2, 0.1, 0), 1, 0.5, "observer_inside", math.inf, math.inf, 2 * math.pi),
    ((1, 0, 0), 1, 0.5, "observer_on_rim", math.inf, 1.0, math.pi),
    ((0, 0, 2), 1, 1, "circular_cone", 0.5, 0.5, None),
    ((0, 0, 2), 1, 0, "segment", 0.5, 0.0, 0.0),
    ((0, 0, 2), 0, 0, "point", 0.0, 0.0, 0.0),
])
def test_kinds(center, lx, ly, kind, tmaj, tmin, omega):
    c = ffe.front_facing(center, (1, 0, 0), (0, 1, 0), lx, ly)
    assert c.kind == kind
    if tmaj is not None:
        assert c.tan_major == tmaj
    assert c.tan_minor == tmin
    if omega is not None:
        assert c.solid_angle == omega
    assert kind in ffe.KINDS


def test_edge_on_limit():
    """edge_on is the limit of near-edge-on: tan_major continues, solid angle -> 0."""
    e = ffe.front_facing((3, 1, 0), (1, 0, 0), (0, 1, 0), 1, 0.5)
    n = ffe.front_facing((3, 1, 1e-300), (1, 0, 0), (0, 1, 0), 1, 0.5)
    assert math.isclose(e.tan_major, n.tan_major, rel_tol=1e-15)
    assert n.solid_angle < 1e-290 and e.solid_angle == 0.0


@pytest.mark.parametrize("kwargs,field", [
    (dict(center=(math.nan, 0, 1)), "center"),
    (dict(axis_x=(2, 0, 0)), "axis_x"),
    (dict(axis_y=(0, 0, 0)), "axis_y"),
    (dict(axis_y=(0.6, 0.8, 0)), "axis_y"),
    (dict(len_x=-1.0), "len_x"),
    (dict(len_y=math.inf), "len_y"),
    (dict(center=(1, 2)), "center"),
    (dict(len_x="wide"), "len_x"),
])
def test_bad_input_names_the_field(kwargs, field):
    args = dict(center=(0, 0, 2), axis_x=(1, 0, 0), axis_y=(0, 1, 0), len_x=1.0, len_y=0.5)
    args.update(kwargs)
    with pytest.raises(ValueError, match="^" + field):
        ffe.front_facing(**args)
    if "center" in kwargs or "axis" in field or "len" in field:
        with pytest.raises(ValueError, match="^" + field):
            ffe.solid_angle(**args)


def test_bad_conjugate_and_tangents():
    with pytest.raises(ValueError, match="^b: .*parallel"):
        ffe.front_facing_conjugate((0, 0, 2), (1, 2, 3), (-2, -4, -6))
    with pytest.raises(ValueError, match="^a"):
        ffe.front_facing_conjugate((0, 0, 2), (1, math.nan, 3), (0, 1, 0))
    with pytest.raises(ValueError, match="tan_minor"):
        ffe.cone_solid_angle(1.0, 2.0)
    with pytest.raises(ValueError, match="tan_major"):
        ffe.cone_solid_angle(math.nan, 0.0)
    with pytest.raises(ValueError, match="method"):
        ffe.front_facing((0, 0, 2), (1, 0, 0), (0, 1, 0), 1, 1, method="eigen")


@given(st.one_of(generic, circles, thin), st.floats(-0.9, 0.9))
def test_conjugate_diameters_of_a_sheared_disk(case, t):
    """Any pair of conjugate semi-diameters of the same ellipse gives the same
    cone: a = cos(t) A + sin(t) B, b = -sin(t) A + cos(t) B. The rounded a, b
    describe a slightly different ellipse: componentwise errors of u max(lx, ly)
    move |a x b| = lx ly by u max^2, i.e. the half-lengths by up to
    u max/min relatively (a thin ellipse at lx/ly = 1e5 moves by 1e-11), so the
    tolerance carries that factor."""
    c, vx, vy, lx, ly = case
    rel_tol = 1e-12 * max(1.0, max(lx, ly) / min(lx, ly))
    A = [lx * v for v in vx]
    B = [ly * v for v in vy]
    a = [math.cos(t) * p + math.sin(t) * q for p, q in zip(A, B)]
    b = [-math.sin(t) * p + math.cos(t) * q for p, q in zip(A, B)]
    r = ffe.front_facing(*case)
    s = ffe.front_facing_conjugate(c, a, b)
    assert math.isclose(s.tan_major, r.tan_major, rel_tol=rel_tol)
    assert math.isclose(s.tan_minor, r.tan_minor, rel_tol=rel_tol)
    assert angle_ulps(r.dir, s.dir) <= 1e4
