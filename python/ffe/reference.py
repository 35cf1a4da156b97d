# SPDX-License-Identifier: MIT
"""Independent high-precision oracle (mpmath), used by the tests and the
accuracy report. Nothing here calls the library.

* The cone: the dual matrix P = a a^T + b b^T - c c^T is formed exactly from
  the float inputs (local coordinates x = C.Vx, y = C.Vy, z = C.(Vx x Vy),
  exact at this precision) and diagonalized by mpmath.eigsy at DPS digits;
  tan_i^2 = p_i / (-p_3).
* The solid angle: quadrature in the ellipse's own plane,
  Omega = |z| |a x b| int_0^{2pi} int_0^1 rho drho dphi / |C + rho u(phi)|^3,
  with the radial integral in closed form and mpmath.quad over phi; and, for
  ulp-level comparisons, (4/3) A B R_J(0, 1+A^2, 1+B^2, 1) with mpmath's own
  elliprj at DPS digits (that formula is itself checked against the
  quadrature, tests/python/test_oracle.py and proofs/solid_angle.md).
* Condition numbers: componentwise relative, with respect to the exact local
  coordinates (x, y, z, lx^2, ly^2), from first-order eigenvalue perturbation
  dmu/dtheta = v^T (dP/dtheta) v.
"""
from dataclasses import dataclass
from fractions import Fraction

import mpmath as mp
from mpmath.libmp import from_man_exp as mp_from_man_exp

DPS = 220  # exact products of up to four doubles, and > 100 digits to spare


@dataclass
class Reference:
    x: mp.mpf
    y: mp.mpf
    z: mp.mpf
    alpha1: mp.mpf
    alpha2: mp.mpf
    mu: tuple  # (mu1 >= mu2 > 0 > mu3)
    vec: tuple  # unit eigenvectors (local frame), columns for mu1, mu2, mu3
    tan_major: mp.mpf
    tan_minor: mp.mpf
    dir_world: tuple
    major_world: tuple
    kappa_major: float
    kappa_minor: float
    kappa_dir: float  # angle of dir (radians) per unit relative perturbation of (x, y, z, alpha1, alpha2)
    grad_major: tuple  # d log tan_major / d log theta, theta = (x, y, z, alpha1, alpha2)
    grad_minor: tuple


def _mpv(v):
    """Exact conversion: floats stay exact, mpf values are kept as they are."""
    return [t if isinstance(t, mp.mpf) else mp.mpf(float(t)) for t in v]


def _fraction(t):
    """The exact value of a float or a (finite) mpf as a Fraction."""
    if isinstance(t, mp.mpf):
        sign, man, exp, _ = t._mpf_
        man = -man if sign else man
        return Fraction(man * 2 ** exp) if exp >= 0 else Fraction(man, 2 ** -exp)
    return Fraction(float(t))


def _dyadic_mpf(q):
    """A Fraction with a power-of-two denominator as the mpf of the same
    value, exactly (no rounding to the working precision)."""
    den = q.denominator
    assert den & (den - 1) == 0, "not a dyadic rational"
    return mp.make_mpf(mp_from_man_exp(q.numerator, -(den.bit_length() - 1)))


def local_coordinates(center, axis_x, axis_y):
    """x = C.Vx, y = C.Vy, z = det[C, Vx, Vy] and the normal Vx x Vy, exactly
    (in rationals: a fixed precision loses z when the products' exponents
    span more than its digits, e.g. center (-1000, -2e-13, -2e-308) with axes
    whose z components are 2e-311: the thorough profile)."""
    c, u, v = ([_fraction(t) for t in w] for w in (center, axis_x, axis_y))
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    x = sum(ci * ui for ci, ui in zip(c, u))
    y = sum(ci * vi for ci, vi in zip(c, v))
    z = sum(ci * ni for ci, ni in zip(c, n))
    return _dyadic_mpf(x), _dyadic_mpf(y), _dyadic_mpf(z), [_dyadic_mpf(t) for t in n]


def digits_needed(center, len_x, len_y, height=None):
    """Working digits for the eigenproblem: DPS, or more when the scene's
    dynamic range is larger (the eigenvalues of P can be as small as
    ly^2 z^2 / |c|^2 next to entries of size |c|^2: about twice the decimal
    range of |c| / min(ly, |z|) digits cancel), plus 60 to spare."""
    # in mpf: big / small overflows binary64 for a subnormal height, and the
    # exact height may lie below the subnormal range (1.2e-325: float() is 0)
    big = max(max(abs(mp.mpf(t)) for t in center), mp.mpf(len_x), mp.mpf(len_y))
    small = min(v for v in (mp.mpf(len_x), mp.mpf(len_y), abs(mp.mpf(height)) if height else big) if v > 0)
    if big == 0 or small == 0:
        return DPS
    return max(DPS, 60 + int(4 * max(0, mp.log10(big / small))))


def reference(center, axis_x, axis_y, len_x, len_y):
    """Reference cone for an off-plane ellipse with lx, ly > 0 (ValueError
    otherwise: segments, points and in-plane observers have exact values)."""
    if not (float(len_x) > 0 and float(len_y) > 0):
        raise ValueError("a segment or a point: no elliptic cone")
    with mp.workdps(DPS):
        z0 = local_coordinates(center, axis_x, axis_y)[2]
    with mp.workdps(digits_needed(center, len_x, len_y, z0)):
        x, y, z, n = local_coordinates(center, axis_x, axis_y)
        a1 = mp.mpf(float(len_x)) ** 2
        a2 = mp.mpf(float(len_y)) ** 2
        c = [x, y, z]
        P = mp.matrix(3, 3)
        d = [a1, a2, mp.mpf(0)]
        for i in range(3):
            for j in range(3):
                P[i, j] = (d[i] if i == j else 0) - c[i] * c[j]
        E, Q = mp.eigsy(P)
        order = sorted(range(3), key=lambda k: -E[k])
        mu = tuple(E[k] for k in order)
        vec = tuple(tuple(Q[i, k] for i in range(3)) for k in order)
        if not (mu[1] > 0 and mu[2] < 0):
            raise ValueError("not an off-plane ellipse")
        tmaj = mp.sqrt(mu[0] / -mu[2])
        tmin = mp.sqrt(mu[1] / -mu[2])
        frame = [_mpv(axis_x), _mpv(axis_y), n]

        def world(v):
            w = [sum(frame[k][i] * v[k] for k in range(3)) for i in range(3)]
            s = mp.sqrt(sum(t * t for t in w))
            return [t / s for t in w]

        dirw = world(vec[2])
        if sum(a * mp.mpf(float(b)) for a, b in zip(dirw, center)) < 0:
            dirw = [-t for t in dirw]
        majw = world(vec[0])

        def dlogmu(k):
            v = vec[k]
            cv = sum(ci * vi for ci, vi in zip(c, v))
            return [
                -2 * x * v[0] * cv / mu[k],
                -2 * y * v[1] * cv / mu[k],
                -2 * z * v[2] * cv / mu[k],
                a1 * v[0] ** 2 / mu[k],
                a2 * v[1] ** 2 / mu[k],
            ]

        g3 = dlogmu(2)
        g_major = tuple((p - q) / 2 for p, q in zip(dlogmu(0), g3))
        g_minor = tuple((p - q) / 2 for p, q in zip(dlogmu(1), g3))
        k_major = float(sum(abs(g) for g in g_major))
        k_minor = float(sum(abs(g) for g in g_minor))
        # dir: first-order eigenvector perturbation, dv3 = sum_{j != 3}
        # v_j (v_j^T dP v3) / (mu3 - mu_j), for dP = theta_k dP/dtheta_k, each
        # parameter's rotation added in absolute value (componentwise)
        v3 = vec[2]

        def quad(u, k, v):
            # u^T (theta_k dP/dtheta_k) v, P = diag(a1, a2, 0) - c c^T
            if k < 3:
                return -c[k] * (u[k] * sum(ci * vi for ci, vi in zip(c, v))
                                + v[k] * sum(ci * ui for ci, ui in zip(c, u)))
            return d[k - 3] * u[k - 3] * v[k - 3]

        k_dir = mp.mpf(0)
        for k in range(5):
            k_dir += mp.sqrt(sum((quad(vec[j], k, v3) / (mu[2] - mu[j])) ** 2 for j in (0, 1)))
        return Reference(x, y, z, a1, a2, mu, vec, tmaj, tmin, tuple(dirw), tuple(majw),
                         k_major, k_minor, float(k_dir), g_major, g_minor)


def cone_solid_angle(A, B):
    """(4/3) A B R_J(0, 1+A^2, 1+B^2, 1) at DPS digits (mpmath's elliprj)."""
    with mp.workdps(DPS):
        A, B = mp.mpf(A), mp.mpf(B)
        if B == 0:
            return mp.mpf(0)
        return 4 * A * B / 3 * mp.elliprj(0, 1 + A * A, 1 + B * B, 1)


def solid_angle_kappa(ref):
    """Componentwise condition number of the solid angle with respect to the
    local coordinates, through its tangents."""
    ca, cb = cone_solid_angle_kappa(ref.tan_major, ref.tan_minor)
    return float(sum(abs(ca * ga + cb * gb) for ga, gb in zip(ref.grad_major, ref.grad_minor)))


def cone_solid_angle_kappa(A, B):
    """d log Omega / d log A and d log B: central differences in log A, log B
    with step h = 1e-20 at 60 digits (truncation O(h^2) = 1e-40, rounding
    1e-60 / h = 1e-40: far below the 3 digits a condition number needs)."""
    with mp.workdps(60):
        A, B = mp.mpf(A), mp.mpf(B)
        f = lambda a, b: mp.log(4 * a * b / 3 * mp.elliprj(0, 1 + a * a, 1 + b * b, 1))
        h = mp.mpf(10) ** -20
        up, down = mp.exp(h), mp.exp(-h)
        da = (f(A * up, B) - f(A * down, B)) / (2 * h)
        db = (f(A, B * up) - f(A, B * down)) / (2 * h)
        return float(da), float(db)


def semi_diameters(axis_x, axis_y, len_x, len_y):
    """a = lx Vx, b = ly Vy, exactly (mpf)."""
    with mp.workdps(DPS):
        return ([mp.mpf(len_x) * mp.mpf(t) for t in axis_x],
                [mp.mpf(len_y) * mp.mpf(t) for t in axis_y])


def solid_angle_quadrature(center, a, b, dps=40):
    """Solid angle of {C + u a + v b : u^2+v^2 <= 1} by quadrature in its plane
    (independent of any cone formula). a, b: conjugate semi-diameters (floats
    or exact mpf values)."""
    with mp.workdps(DPS):
        C, A, Bv = _mpv(center), _mpv(a), _mpv(b)
        cr = [A[1] * Bv[2] - A[2] * Bv[1], A[2] * Bv[0] - A[0] * Bv[2], A[0] * Bv[1] - A[1] * Bv[0]]
        area = mp.sqrt(sum(t * t for t in cr))
        height = abs(sum(ci * ni for ci, ni in zip(C, cr))) / area
        r2 = sum(t * t for t in C)
    with mp.workdps(dps + 20):
        def radial(phi):
            u = [mp.cos(phi) * A[i] + mp.sin(phi) * Bv[i] for i in range(3)]
            Bq = sum(C[i] * u[i] for i in range(3))
            D = sum(t * t for t in u)
            cu = [C[1] * u[2] - C[2] * u[1], C[2] * u[0] - C[0] * u[2], C[0] * u[1] - C[1] * u[0]]
            delta = sum(t * t for t in cu)  # A D - B^2 = |C x u|^2
            q1 = r2 + 2 * Bq + D
            return (mp.sqrt(r2) - (r2 + Bq) / mp.sqrt(q1)) / delta

        pts = mp.linspace(0, 2 * mp.pi, 33)
        val = mp.quad(radial, pts)
        return +(height * area * val)


def _conjugate_tangents(center, a, b, dps):
    """Tangents of the exact dual a a^T + b b^T - c c^T at dps digits; None
    off the domain (in the plane)."""
    with mp.workdps(dps):
        C, A, B = (mp.matrix([mp.mpf(t) for t in v]) for v in (center, a, b))
        E = sorted(mp.eigsy(A * A.T + B * B.T - C * C.T)[0], reverse=True)
        if not (E[1] > 0 and E[2] < 0):
            return None
        return mp.sqrt(E[0] / -E[2]), mp.sqrt(E[1] / -E[2])


def conjugate_reference(center, a, b):
    """(tan_major, tan_minor) of the ellipse {C + u a + v b : u^2 + v^2 <= 1}
    for conjugate semi-diameters a, b as given (the reading of
    ffe_front_facing_conjugate), or None off the domain. The eigenvalues span
    up to twice the input's decimal range (far away: 1e-458 next to 1e6,
    which 220 fixed digits do not resolve): the digits are doubled from 50
    until two evaluations agree to 40 digits."""
    dps = 50
    got = _conjugate_tangents(center, a, b, dps)
    while dps < 20000:
        dps *= 2
        more = _conjugate_tangents(center, a, b, dps)
        if got is None and more is None:
            return None
        if got is not None and more is not None and all(
                abs(g - m) <= mp.mpf(10) ** -40 * abs(m) for g, m in zip(got, more)):
            return more
        got = more
    raise ArithmeticError("conjugate_reference: no agreement at 20000 digits")


def ulp_error(got, ref, cap=None):
    """|got - ref| in ulp of ref, ulp(v) = 2^max(floor(log2 |v|) - 52, -1074)
    (the spacing of binary64 at v, subnormals included). A non-finite got is
    inf, or cap when given; cap also bounds the result."""
    import math
    if got is None or not math.isfinite(got):
        return math.inf if cap is None else cap
    # at 60 digits, not mpmath's default 15: the reference must not be
    # rounded to binary64 before the difference is taken
    with mp.workdps(60):
        ref = mp.mpf(ref)
        if ref == 0:
            err = 0.0 if got == 0 else math.inf
        else:
            e = max(mp.floor(mp.log(abs(ref), 2)) - 52, -1074)
            err = float(abs(mp.mpf(got) - ref) / mp.mpf(2) ** e)
    return err if cap is None else min(cap, err)
