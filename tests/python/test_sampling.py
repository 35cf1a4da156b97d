# SPDX-License-Identifier: MIT
"""Uniform sampling in the cone's solid angle (ffe.sample, ffe.sample_inverse;
src/sample.c, proofs/sampling.md), against an independent oracle.

The oracle is the spherical measure in coordinates where it is elementary,
integrated by mpmath at 30 digits from the cone's tangents alone (none of the
library's R_J or Newton code): for the strip map a direction is
cos(g) (sin(xi), 0, cos(xi)) + sin(g) (0, 1, 0) in the cone frame, where the
measure is d(sin g) d(xi), and the cone's slab at angle xi spans
|sin g| <= S(xi) = Y/sqrt(1 + X^2 + Y^2), X = tan xi, Y = b sqrt(1 - X^2/a^2)
(the cone's own boundary). The image of [u1a, u1b] x [u2a, u2b] is read off
the sampled directions (their slab angles, and sin g against (2 u2 - 1) S(xi)
at every edge point), and its measure is the mpmath quadrature of
(sin g_hi - sin g_lo) over the slab angles; it must equal the rectangle's area
times Omega, Omega itself the oracle's quadrature over the whole cone.

Families: ffe.testing's generic, far, near edge-on, thin, huge and close and
circles. The accuracy tests run the map on the cone's tangents in an aligned
frame (dir = z, major = x), where a direction's components carry the cone's
size to full relative precision; in a world frame a unit vector's rounding,
2^-53, is 1e-4 of a cone 1e-12 wide, and the tests there are conditioned on
that (README, "Sampling").
"""
import math

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import ffe
import ffe.testing

mp = mpmath.mp
FAMILIES = ["generic", "far", "near edge-on", "thin", "huge and close", "circles, near-circles"]
U = 2.0 ** -53


def cones(family, n, seed):
    out = []
    for e in ffe.testing.sample(family, n, seed):
        c = ffe.front_facing(*e)
        if c.kind in ("generic", "circular_cone"):
            out.append((e, c))
    return out


def aligned(c):
    """The same cone (tangents, kind) in the frame dir = z, major = x, minor = y."""
    return ffe.Cone(kind=c.kind, dir=(0.0, 0.0, 1.0), major=(1.0, 0.0, 0.0), minor=(0.0, 1.0, 0.0),
                    tan_major=c.tan_major, tan_minor=c.tan_minor, solid_angle=c.solid_angle)


# ---- the oracle (mpmath, from the tangents only) ----

class Oracle:
    def __init__(self, cone):
        mp.dps = 30
        self.kind = cone.kind
        self.a = mpmath.mpf(cone.tan_major)
        self.b = mpmath.mpf(cone.tan_minor)
        self.edge = mpmath.atan(self.a)
        if self.kind == "circular_cone":
            self.cap = 1 - 1 / mpmath.sqrt(1 + self.a ** 2)
            self.omega = 2 * mpmath.pi * self.cap
        else:
            self.omega = self.slab_measure(-self.edge, self.edge)

    def S(self, xi):
        """sin of the cone's edge in the slab at angle xi (0 beyond the edge)."""
        X = mpmath.tan(xi)
        r = 1 - (X / self.a) ** 2
        if r <= 0:
            return mpmath.mpf(0)
        Y = self.b * mpmath.sqrt(r)
        return Y / mpmath.sqrt(1 + X * X + Y * Y)

    def slab_measure(self, xa, xb):
        """The measure of the cone between slab angles xa <= xb: int 2 S dxi,
        in xi where |X| <= a/2 (breakpoints at |X| = 10^k: huge cones
        concentrate near X ~ 1) and in chi, X = a sin(chi), beyond (smooth up
        to the edge). The integrands are scaled to O(1): mpmath's quad is
        accurate in absolute terms."""
        if xa >= xb:
            return mpmath.mpf(0)
        a, b = self.a, self.b
        split = mpmath.atan(a / 2)

        def chi_of(xi):
            return mpmath.asin(max(-1, min(1, mpmath.tan(xi) / a)))

        def outer(chi):  # 2 S dxi/dchi / (a b)
            X, Y = a * mpmath.sin(chi), b * mpmath.cos(chi)
            return 2 * mpmath.cos(chi) ** 2 / (mpmath.sqrt(1 + X * X + Y * Y) * (1 + X * X))

        def inner(xi):  # 2 S / b
            X = mpmath.tan(xi)
            r = 1 - (X / a) ** 2
            return 2 * mpmath.sqrt(r) / mpmath.sqrt(1 + X * X + b * b * r)

        total = mpmath.mpf(0)
        for lo, hi, middle in ((xa, min(xb, -split), False), (max(xa, -split), min(xb, split), True),
                               (max(xa, split), xb, False)):
            if lo >= hi:
                continue
            if middle:
                pts = [t for k in range(-3, 20) for t in (-mpmath.atan(mpmath.mpf(10) ** k),
                                                          mpmath.atan(mpmath.mpf(10) ** k)) if lo < t < hi]
                total += b * mpmath.quad(inner, [lo] + sorted(pts + ([0] if lo < 0 < hi else [])) + [hi])
            else:
                total += a * b * mpmath.quad(outer, [chi_of(lo), chi_of(hi)])
        return total

    def coords(self, d):
        """(xi, sin g) of a cone-frame direction (strip), or (phi, 1 - cos theta) (polar)."""
        x, y, z = (mpmath.mpf(float(t)) for t in d)
        n = mpmath.sqrt(x * x + y * y + z * z)
        if self.kind == "circular_cone":
            phi = mpmath.atan2(y, x)
            return (phi if phi >= 0 else phi + 2 * mpmath.pi), (x * x + y * y) / (n * (n + z))
        return mpmath.atan2(x, z), y / n

    def rectangle(self, c, u1a, u1b, u2a, u2b, m=5):
        """The oracle's measure of the image of the rectangle (as read off the
        samples) and the worst in-slab placement error (units of the widest
        slab's S(0): near the edge S(xi) is ill-conditioned in xi)."""
        pts = {}
        for u1 in np.linspace(u1a, u1b, m):
            for u2 in (u2a, u2b):
                pts[(u1, u2)] = ffe.sample(c, [[min(u1, 1 - U), u2]])[0]
        worst = mpmath.mpf(0)
        if self.kind == "circular_cone":
            # the image is {phi in [phi_a, phi_b], 1 - cos theta in [h_a, h_b]}: check and measure;
            # the azimuths from the corners at u2b (u2 = 0 is the axis, where every u1 maps
            # to one direction and its azimuth is not defined)
            pa, ha = self.coords(pts[(u1a, u2b)])[0], self.coords(pts[(u1a, u2a)])[1]
            pb, hb = self.coords(pts[(u1b, u2b)])
            if u1b == 1.0:
                pb = 2 * mpmath.pi
            for (u1, u2), d in pts.items():
                p, h = self.coords(d)
                worst = max(worst, abs(h - u2 * self.cap) / self.cap)
            return (pb - pa) * (hb - ha), worst
        xs = {}
        for (u1, u2), d in pts.items():
            xi, sg = self.coords(d)
            xs[u1] = xi
            # the placement, less the conditioning of S at the slab angle read
            # from a rounded direction (S has a square-root edge)
            cond = abs(self.S(xi * (1 + 4 * mpmath.mpf(U))) - self.S(xi)) + abs(self.S(xi * (1 - 4 * mpmath.mpf(U))) - self.S(xi))
            worst = max(worst, max(0, abs(sg - (2 * mpmath.mpf(u2) - 1) * self.S(xi)) - cond) / self.S(0))
        xa, xb = xs[u1a], xs[u1b]
        if u1b == 1.0:
            xb = self.edge
        return (mpmath.mpf(u2b) - mpmath.mpf(u2a)) * self.slab_measure(xa, xb), worst


# ---- the accuracy contract ----

@pytest.mark.parametrize("family", FAMILIES)
def test_measure_of_subrectangles(family):
    """Every sub-rectangle of a 3 x 3 grid with jittered lines, and a thin
    strip at each edge, maps to a region of measure area x Omega (<= 1e-12
    relative, by quadrature), and each sample lies where the slab's share
    u2 puts it (<= 1e-13 of the slab)."""
    rng = np.random.default_rng(21)
    for e, c in cones(family, 4, 3):
        ca = aligned(c)
        orc = Oracle(ca)
        assert abs(orc.omega - mpmath.mpf(c.solid_angle)) <= 1e-14 * orc.omega
        g1 = np.sort(np.concatenate([[0.0, 1.0], rng.uniform(0.05, 0.95, 2)]))
        g2 = np.sort(np.concatenate([[0.0, 1.0 - U], rng.uniform(0.05, 0.95, 2)]))
        rects = [(g1[i], g1[i + 1], g2[j], g2[j + 1]) for i in range(3) for j in range(3)]
        rects += [(0.0, 1e-3, 0.2, 0.7), (1 - 1e-3, 1.0 - U, 0.0, 0.5), (0.4, 0.6, 0.0, 1e-3)]
        for u1a, u1b, u2a, u2b in rects:
            measure, worst = orc.rectangle(ca, u1a, u1b, u2a, u2b)
            want = (mpmath.mpf(u1b) - mpmath.mpf(u1a)) * (mpmath.mpf(u2b) - mpmath.mpf(u2a)) * orc.omega
            rel = abs(measure / want - 1)
            assert rel <= 1e-12, (family, e, (u1a, u1b, u2a, u2b), float(rel))
            assert worst <= 1e-13, (family, e, (u1a, u1b, u2a, u2b), float(worst))


@pytest.mark.parametrize("family", FAMILIES)
def test_round_trip(family):
    """inverse(sample(u)) = u within 8 ulp of 1/2 (4.4e-16) in the cone frame,
    away from the cone's edge slabs (u1 within 1e-3 of 0 or 1), where the slab's
    width depends on the slab angle with condition 1/(1 - (X/a)^2) and the
    bound is scaled by it."""
    rng = np.random.default_rng(5)
    for e, c in cones(family, 6, 4):
        ca = aligned(c)
        u = rng.random((300, 2))
        # (u1 = 0 is the cone's tip, one direction for every u2: not invertible)
        u[:5, 0] = [2 ** -60, 0.5, 0.25, 0.75, 1e-9]
        d = ffe.sample(ca, u)
        assert np.isfinite(d).all()
        assert np.abs(np.einsum("ij,ij->i", d, d) - 1).max() <= 8 * U
        back = ffe.sample_inverse(ca, d)
        assert ((back >= 0) & (back < 1)).all()
        err = np.abs(back - u)
        if c.kind == "circular_cone":
            cond = np.ones(len(u))
        else:
            X = np.abs(d[:, 0] / d[:, 2])
            cond = 1.0 / np.maximum((1 - X / c.tan_major) * (1 + X / c.tan_major), 1e-300)
        assert (err[:, 0] <= 8 * U * 0.5 * 2).all(), (family, e, err[:, 0].max())
        assert (err[:, 1] <= 8 * U * cond).all(), (family, e, (err[:, 1] / cond).max() / U)


@pytest.mark.parametrize("family", FAMILIES + ["near edge-on (exact frame)"])
def test_rays_meet_the_ellipse(family):
    """Every sampled ray, in the world frame, meets the ellipse: its
    intersection with the ellipse's plane (mpmath, 40 digits) has
    (x/lx)^2 + (y/ly)^2 <= 1 + tol, tol covering the cone's own rounding
    (64 u) and the unit vector's (4 u per component over the cone's minor
    angular size)."""
    rng = np.random.default_rng(9)
    mp.dps = 40
    for e, c in cones(family, 5, 6):
        center, vx, vy, lx, ly = e
        d = ffe.sample(c, rng.random((200, 2)))
        C = [mpmath.mpf(t) for t in center]
        Vx = [mpmath.mpf(t) for t in vx]
        Vy = [mpmath.mpf(t) for t in vy]
        n = [Vx[1] * Vy[2] - Vx[2] * Vy[1], Vx[2] * Vy[0] - Vx[0] * Vy[2], Vx[0] * Vy[1] - Vx[1] * Vy[0]]
        cn = sum(C[i] * n[i] for i in range(3))
        size = c.tan_minor / (1 + c.tan_major ** 2)
        tol = 64 * U + 16 * U / size
        for row in d:
            D = [mpmath.mpf(t) for t in row]
            t = cn / sum(D[i] * n[i] for i in range(3))
            assert t > 0, (family, e, row)
            P = [t * D[i] - C[i] for i in range(3)]
            x = sum(P[i] * Vx[i] for i in range(3)) / lx
            y = sum(P[i] * Vy[i] for i in range(3)) / ly
            assert x * x + y * y <= 1 + tol, (family, e, row, float(x * x + y * y - 1), tol)


# ---- Hypothesis properties ----

def _cone_of(family):
    return ffe.testing.ellipses(family).map(lambda e: ffe.front_facing(*e)).filter(
        lambda c: c.kind in ("generic", "circular_cone"))


@pytest.mark.parametrize("family", FAMILIES)
@settings(max_examples=8, deadline=None)
@given(data=st.data())
def test_strata_have_equal_measure(family, data):
    """A k x k grid of strata maps to k^2 regions of measure Omega / k^2 each."""
    c = aligned(data.draw(_cone_of(family)))
    k = data.draw(st.integers(2, 4))
    orc = Oracle(c)
    lines = [i / k for i in range(k)] + [1.0 - U]
    for i in range(k):
        for j in range(k):
            m, worst = orc.rectangle(c, lines[i], lines[i + 1] if i + 1 < k else 1.0, lines[j], lines[j + 1], m=3)
            want = orc.omega * (mpmath.mpf(lines[i + 1] if i + 1 < k else 1) - lines[i]) \
                * (mpmath.mpf(lines[j + 1]) - lines[j])
            assert abs(m / want - 1) <= 1e-12
            assert worst <= 1e-13


def _frame_coords(c, d):
    """(slab angle or azimuth, minor coordinate or polar height) of cone-frame directions."""
    if c.kind == "circular_cone":
        return np.mod(np.arctan2(d[:, 1], d[:, 0]), 2 * math.pi), d[:, 0] ** 2 + d[:, 1] ** 2
    return np.arctan2(d[:, 0], d[:, 2]), d[:, 1]


@pytest.mark.parametrize("family", FAMILIES)
@settings(max_examples=20, deadline=None)
@given(data=st.data())
def test_monotone_in_each_coordinate(family, data):
    """Increasing u1 at fixed u2 moves the slab angle (azimuth) up; increasing
    u2 at fixed u1 moves the minor coordinate (polar angle) up."""
    c = aligned(data.draw(_cone_of(family)))
    fixed = data.draw(st.floats(0.0, 1.0, exclude_max=True))
    grid = np.sort(np.array(data.draw(st.lists(st.floats(0.0, 1.0, exclude_max=True), min_size=2,
                                                max_size=12, unique=True))))
    d1 = ffe.sample(c, np.column_stack([grid, np.full(len(grid), fixed)]))
    d2 = ffe.sample(c, np.column_stack([np.full(len(grid), fixed), grid]))
    first, _ = _frame_coords(c, d1)
    _, second = _frame_coords(c, d2)
    # monotone to within the root's resolution: SA-5 stops on a step of one ulp
    # of X, so two samples whose exact slab angles are within an ulp (at the
    # cone's edge, u1 = 3.5e-191 and 3.9e-28 of a far cone both round to X = -a)
    # may come out an ulp apart either way
    assert (np.diff(first) >= -4 * U * np.abs(first[1:])).all(), first
    assert (np.diff(second) >= -4 * U * np.abs(second[1:])).all(), second


@pytest.mark.parametrize("family", FAMILIES)
@settings(max_examples=20, deadline=None)
@given(data=st.data())
def test_bijective(family, data):
    """Directions drawn anywhere inside the cone (from the cone's boundary
    ellipse in the tangent plane) have a preimage u, whose image is inside the
    cone and maps back to u: the map is onto and one to one (up to rounding;
    test_round_trip has the tolerances)."""
    c = aligned(data.draw(_cone_of(family)))
    r = data.draw(st.floats(0.0, 0.999))
    t = data.draw(st.floats(0.0, 2 * math.pi))
    X, Y = r * c.tan_major * math.cos(t), r * c.tan_minor * math.sin(t)
    d = np.array([X, Y, 1.0]) / math.sqrt(1 + X * X + Y * Y)
    u = ffe.sample_inverse(c, d)
    again = ffe.sample(c, u)
    # the image is in the cone and maps back to u: in u space, since far out
    # in a huge cone a float u1 near 1 spans a wide range of directions
    X, Y = again[0] / again[2], again[1] / again[2]
    assert (X / c.tan_major) ** 2 + (Y / c.tan_minor) ** 2 <= 1 + 1e-12
    back = ffe.sample_inverse(c, again)
    cond = 1.0 / max((1 - abs(X) / c.tan_major) * (1 + abs(X) / c.tan_major), 1e-300)
    # (u2 = 0 of the polar map is its pole, the axis: one direction for every u1)
    pole = c.kind == "circular_cone" and u[1] == 0
    assert (pole or abs(back[0] - u[0]) <= 8 * U) and abs(back[1] - u[1]) <= 8 * U * cond, (u, back)


@pytest.mark.parametrize("family", FAMILIES)
@settings(max_examples=20, deadline=None)
@given(data=st.data())
def test_symmetries(family, data):
    """The ellipse's reflections: u1 -> 1 - u1 mirrors the major coordinate,
    u2 -> 1 - u2 the minor one (for the strip map); a rotation of the scene
    rotates the samples."""
    e = data.draw(ffe.testing.ellipses(family))
    c = ffe.front_facing(*e)
    if c.kind not in ("generic",):
        return
    ca = aligned(c)
    # on the grid of 2^-53, so that 1 - u is exact: the mirrored input is the
    # mirror (a rounded 1 - u moves u by up to 2^-54, which the map amplifies
    # by 1/u at u2 near 0: a huge-and-close cone at u2 = 1e-5 moved 4e-15)
    u1 = math.ldexp(math.floor(math.ldexp(data.draw(st.floats(2 ** -20, 1 - 2 ** -20)), 53)), -53)
    u2 = math.ldexp(math.floor(math.ldexp(data.draw(st.floats(2 ** -20, 1 - 2 ** -20)), 53)), -53)
    assert 1 - (1 - u1) == u1 and 1 - (1 - u2) == u2
    d, dm1, dm2 = ffe.sample(ca, [[u1, u2], [1 - u1, u2], [u1, 1 - u2]])
    scale = np.array([c.tan_major, c.tan_minor, 1.0]) / (1 + c.tan_major ** 2)
    assert np.all(np.abs(dm1 - d * [-1, 1, 1]) <= 1e-12 * scale + 8 * U), (d, dm1)
    assert np.all(np.abs(dm2 - d * [1, -1, 1]) <= 1e-12 * scale + 8 * U), (d, dm2)
    # a rotation of the world: the sampled directions rotate with the cone's frame
    R = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # exact quarter turn about z
    center, vx, vy, lx, ly = e
    cr = ffe.front_facing(R @ center, R @ vx, R @ vy, lx, ly)
    if cr.kind != c.kind or cr.tan_major != c.tan_major or cr.tan_minor != c.tan_minor:
        return
    a, b = ffe.sample(c, [[u1, u2]])[0], ffe.sample(cr, [[u1, u2]])[0]
    same = np.abs(R @ a - b).max() <= 64 * U
    flipped = np.abs(R @ ffe.sample(c, [[1 - u1, 1 - u2]])[0] - b).max() <= 64 * U  # major may flip sign
    assert same or flipped or not np.allclose(np.abs(R @ np.array(c.major)), np.abs(cr.major), atol=1e-12)


# ---- degenerate kinds and bad input ----

def test_cones_below_the_square_root_of_the_smallest_normal():
    """Cones so narrow that a^2 underflows (a < 1.5e-154): the map is the
    tiny-cone law 1 - w = (2/pi)(chi + sin chi cos chi), sin chi = X/a, exactly
    to within a^2 (mpmath). A draft of the iteration in X divided its
    curvature by a^2 = 0, and the infinite Halley denominator stopped it with
    a zero step (76 ulp at a = 8.1e-166, u1 = 0.3125)."""
    mp.dps = 40
    for a in (8.12e-151, 8.12e-166, 3e-200, 1e-288):
        c = ffe.Cone(kind="generic", dir=(0.0, 0.0, 1.0), major=(1.0, 0.0, 0.0), minor=(0.0, 1.0, 0.0),
                     tan_major=a, tan_minor=0.56 * a, solid_angle=math.pi * a * (0.56 * a))
        u1 = np.array([0.05, 0.1, 0.25, 0.3125, 0.4, 0.49, 0.51, 0.6, 0.6875, 0.9, 0.999])
        d = ffe.sample(c, np.stack([u1, np.full(len(u1), 0.0625)], axis=1))
        for ui, row in zip(u1, d):
            s = mpmath.mpf(abs(row[0])) / mpmath.mpf(row[2]) / mpmath.mpf(a)
            T = 1 - 2 / mpmath.pi * (mpmath.asin(s) + s * mpmath.sqrt(1 - s * s))
            got = T / 2 if row[0] < 0 else 1 - T / 2
            assert abs(got - ui) <= 4 * U, (a, ui, float((got - ui) / U))


def test_in_plane_kinds():
    """observer_inside: the hemisphere around dir (solid angle 2 pi); on the
    rim: the lune |minor coordinate| <= dir coordinate (pi); both uniform
    (strata measured by the slab oracle with S = 1 and S = cos xi/sqrt(1 + cos^2 xi))."""
    inside = ffe.front_facing((0.1, 0.2, 0.0), (1, 0, 0), (0, 1, 0), 1.0, 0.5)
    rim = ffe.front_facing((1.0, 0.0, 0.0), (1, 0, 0), (0, 1, 0), 1.0, 0.5)
    assert (inside.kind, rim.kind) == ("observer_inside", "observer_on_rim")
    mp.dps = 30
    rng = np.random.default_rng(2)
    for c, S, omega in ((inside, lambda xi: mpmath.mpf(1), 2 * mpmath.pi),
                        (rim, lambda xi: mpmath.cos(xi) / mpmath.sqrt(1 + mpmath.cos(xi) ** 2), mpmath.pi)):
        ca = aligned(c)
        u = rng.random((400, 2))
        d = ffe.sample(ca, u)
        assert d[:, 2].min() >= 0
        if c.kind == "observer_on_rim":
            assert (np.abs(d[:, 1]) <= d[:, 2] * (1 + 4 * U) + 4 * U).all()
        back = ffe.sample_inverse(ca, d)
        assert np.abs(back - u).max() <= 1e-13
        for u1a, u1b in ((0.0, 0.3), (0.3, 0.71), (0.71, 1.0)):
            xa = mpmath.atan2(ffe.sample(ca, [[u1a, 0.5]])[0][0], ffe.sample(ca, [[u1a, 0.5]])[0][2])
            xb = mpmath.pi / 2 if u1b == 1.0 else \
                mpmath.atan2(ffe.sample(ca, [[u1b, 0.5]])[0][0], ffe.sample(ca, [[u1b, 0.5]])[0][2])
            m = 2 * mpmath.quad(S, [xa, xb])
            assert abs(m / ((u1b - u1a) * omega) - 1) <= 1e-12


def test_zero_solid_angle_and_bad_input():
    c = ffe.front_facing((0.3, -0.2, 2.0), (1, 0, 0), (0, 1, 0), 1.0, 0.4)
    for e in [((3.0, 0, 0), (1, 0, 0), (0, 1, 0), 1.0, 0.5), ((0, 0, 2.0), (1, 0, 0), (0, 1, 0), 1.0, 0.0),
              ((0, 0, 2.0), (1, 0, 0), (0, 1, 0), 0.0, 0.0)]:
        flat = ffe.front_facing(*e)
        with pytest.raises(ValueError, match="^cone.kind: (edge_on|segment|point)"):
            ffe.sample(flat, [[0.5, 0.5]])
    for bad, field in (([[0.5, 1.0]], r"u\[0, 1\]"), ([[-0.0, 0.5], [math.nan, 0.1]], r"u\[1, 0\]"),
                       ([[0.5]], "u:"), ("xy", "u:")):
        with pytest.raises(ValueError, match="^" + field):
            ffe.sample(c, bad)
    d = ffe.sample(c, [[0.3, 0.3], [0.6, 0.2]])
    d[1] = -d[1]
    with pytest.raises(ValueError, match=r"^dirs\[1\]: the direction"):
        ffe.sample_inverse(c, d)
    with pytest.raises(ValueError, match=r"^dirs\[0\]"):
        ffe.sample_inverse(c, [[0.0, 0.0, 0.0]])
    import dataclasses
    with pytest.raises(ValueError, match="^cone: the cone is invalid"):
        ffe.sample(dataclasses.replace(c, tan_minor=2 * c.tan_major), [[0.5, 0.5]])
    with pytest.raises(ValueError, match="^cone.dir: not computed"):
        ffe.sample(ffe.front_facing((0, 0, 2.0), (1, 0, 0), (0, 1, 0), 1.0, 0.5, want="tangents"), [[0.5, 0.5]])
    with pytest.raises(ValueError, match="^cone: must be an ffe.Cone"):
        ffe.sample((0, 0, 1), [[0.5, 0.5]])
    # a single u and a single direction
    one = ffe.sample(c, [0.25, 0.75])
    assert one.shape == (3,) and ffe.sample_inverse(c, one).shape == (2,)
