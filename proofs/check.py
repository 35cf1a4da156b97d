# SPDX-License-Identifier: MIT
"""Machine checks of the lemmas in proofs/*.md (sympy: exact symbolic
arithmetic; mpmath: high-precision numerical checks where a lemma is about an
integral; gappa: floating-point rounding bounds; coq: the error-free
transformations with Flocq). Run by `make proofs` and `make test`; exits
non-zero on failure.

Each check names its lemma. `python proofs/check.py --self-test` also shows
that a deliberately wrong statement fails (the checker can fail), and that a
changed *shipped* constant fails them: the constants are read from
src/ffe_constants.h (proofs/constants.py), the one home of every proved number
of src/, and the self-test writes a copy of that header with one value changed
and reruns the checks that read it against the copy.
"""
import math
import functools
import os
import sys
from fractions import Fraction

import mpmath as mp
import sympy as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import constants  # noqa: E402


def p2(q):
    """A rational for printing: 2^k if it is a power of two, else its value."""
    q = sp.Rational(q)
    if q > 0 and q.p & (q.p - 1) == 0 and q.q & (q.q - 1) == 0:
        return "2^%d" % (q.p.bit_length() - q.q.bit_length())
    return "%.6g" % float(q)


class ShippedConstants:
    """The values of src/ffe_constants.h (exact: Fraction or int), recording
    which check function read which name (so that the self-test reruns only
    the checks a mutated constant reaches, and the tests can see that every
    proved constant is read by a check)."""

    def __init__(self, table):
        self.table = table
        self.reader = None
        self.readers = {}

    def __getitem__(self, name):
        if self.reader:
            self.readers.setdefault(name, set()).add(self.reader)
        return self.table[name].value

    def q(self, name):
        """as a sympy Rational"""
        v = self[name]
        return sp.Rational(v.numerator, v.denominator) if isinstance(v, Fraction) else sp.Integer(v)

    def mp(self, name):
        """as an mpmath number (exact: a binary64 value)"""
        v = self[name]
        return mp.mpf(v.numerator) / v.denominator if isinstance(v, Fraction) else mp.mpf(v)


K = ShippedConstants(constants.load())

x, y, z, mu = sp.symbols("x y z mu", real=True)
lx, ly = sp.symbols("l_x l_y", positive=True)
a1, a2 = lx ** 2, ly ** 2
c = sp.Matrix([x, y, z])
D = sp.diag(a1, a2, 0)
P = D - c * c.T
Q = sp.Matrix([[z ** 2 / a1, 0, -z * x / a1],
               [0, z ** 2 / a2, -z * y / a2],
               [-z * x / a1, -z * y / a2, x ** 2 / a1 + y ** 2 / a2 - 1]])

results = []


def check(label, statement, expr_is_zero, tool="sympy"):
    """Record one check; tool names the machine that decides it (sympy: exact
    symbolic arithmetic; mpmath: high-precision numerics; gappa)."""
    ok = sp.simplify(expr_is_zero) == 0 if not isinstance(expr_is_zero, bool) else expr_is_zero
    if isinstance(ok, sp.MatrixBase):
        ok = all(sp.simplify(e) == 0 for e in ok)
    results.append((label, statement, bool(ok), tool))


def zero_matrix(M):
    return all(sp.simplify(e) == 0 for e in M)


def symbolic_checks(Pm=P, Qm=Q):
    G = sp.Matrix([[z / lx, 0, -x / lx], [0, z / ly, -y / ly], [0, 0, 1]])
    J = sp.diag(1, 1, -1)
    check("S-1", "Q = G^T J G", zero_matrix(G.T * J * G - Qm))
    check("S-1", "det Q = -z^4/(lx^2 ly^2)", sp.simplify(Qm.det() + z ** 4 / (a1 * a2)) == 0)
    check("S-1", "P Q = z^2 I (so P = z^2 Q^-1: same eigenvectors, p_i = z^2/q_i, same signs)",
          zero_matrix(Pm * Qm - z ** 2 * sp.eye(3)))
    # point p = (X, Y, 1) on the ray crossing the plane at t: the ellipse equation
    X, Y = sp.symbols("X Y", real=True)
    p = sp.Matrix([X, Y, 1])
    t = z  # the ray t p hits z_local = z when t = z (p_z = 1)
    u = t * X - x
    v = t * Y - y
    check("S-1", "p^T Q p = u^2/lx^2 + v^2/ly^2 - 1 at the crossing point (p_z = 1)",
          sp.simplify((p.T * Qm * p)[0] - (u ** 2 / a1 + v ** 2 / a2 - 1)) == 0)
    f = 1 - x ** 2 / (a1 - mu) - y ** 2 / (a2 - mu) - z ** 2 / (0 - mu)
    charp = (Pm - mu * sp.eye(3)).det()
    check("S-2", "det(P - mu I) = (a1 - mu)(a2 - mu)(-mu) f(mu)",
          sp.simplify(charp - (a1 - mu) * (a2 - mu) * (-mu) * f) == 0)
    check("S-3", "det P = -lx^2 ly^2 z^2", sp.simplify(Pm.det() + a1 * a2 * z ** 2) == 0)
    v = sp.Matrix([x / (a1 - mu), y / (a2 - mu), z / (0 - mu)])
    check("S-4", "(P - mu I) v = c f(mu) for v_i = c_i/(d_i - mu)",
          zero_matrix((Pm - mu * sp.eye(3)) * v - c * f))
    alpha, wa, w0 = sp.symbols("alpha w_a w_0", positive=True)
    two = 1 - wa / (alpha - mu) + w0 / mu
    check("S-7", "two-pole secular equation <=> mu^2 - (alpha - w_a - w_0) mu - alpha w_0 = 0",
          sp.simplify(two * (alpha - mu) * mu + (mu ** 2 - (alpha - wa - w0) * mu - alpha * w0)) == 0)
    # the deflated cases' sign structure: q(0) = -alpha w_0 < 0 <= q(alpha) = alpha w_a, q monic,
    # so one root in (0, alpha] and one below 0 (with the deflated eigenvalue alpha1 or alpha2 > 0:
    # signs (+, +, -), the brackets of S-2's deflated cases)
    q2 = lambda v: v ** 2 - (alpha - wa - w0) * v - alpha * w0
    check("S-7", "deflated sign structure: q(0) = -alpha w_0 < 0, q(alpha) = alpha w_a >= 0, so roots "
          "mu_neg < 0 < mu_pos <= alpha",
          sp.expand(q2(0) + alpha * w0) == 0 and sp.expand(q2(alpha) - alpha * wa) == 0)
    B = sp.Matrix([[a1 - x ** 2, -x * y], [-x * y, a2 - y ** 2]])
    check("S-8", "det B = (lx ly)^2 - (x ly)^2 - (y lx)^2",
          sp.simplify(B.det() - ((lx * ly) ** 2 - (x * ly) ** 2 - (y * lx) ** 2)) == 0)
    av = sp.Matrix(sp.symbols("a0:3", real=True))
    bv = sp.Matrix(sp.symbols("b0:3", real=True))
    aa, bb, ab = av.dot(av), bv.dot(bv), av.dot(bv)
    cr = av.cross(bv)
    check("S-9", "Lagrange: a.a b.b - (a.b)^2 = |a x b|^2", sp.expand(aa * bb - ab ** 2 - cr.dot(cr)) == 0)
    tr, det = aa + bb, aa * bb - ab ** 2
    check("S-9", "((a1 - a2)/2)^2 = (tr/2)^2 - det = ((a.a - b.b)/2)^2 + (a.b)^2",
          sp.expand((tr / 2) ** 2 - det - ((aa - bb) / 2) ** 2 - ab ** 2) == 0)


def derivation_checks():
    """The remaining steps of the derivation (S-1, S-7, S-10, S-12): the
    report's typo in Q, P = a a^T + b b^T - c c^T, the circle reduction, that
    the front-facing ellipse spans the same cone, and the degenerate limits."""
    # S-1: the report prints Q's (3,2) entry as -z y / lx^2; that matrix is not symmetric
    # and does not give the ellipse equation (the symmetric Q above does)
    typo = Q.copy()
    typo[2, 1] = -z * y / a1
    X, Y = sp.symbols("X Y", real=True)
    p_ = sp.Matrix([X, Y, 1])
    ell = (z * X - x) ** 2 / a1 + (z * Y - y) ** 2 / a2 - 1
    check("S-1", "the report's typo (Q32 = -z y/lx^2) breaks symmetry and the ellipse equation; Q does not",
          (typo - typo.T) != sp.zeros(3, 3) and sp.simplify((p_.T * typo * p_)[0] - ell) != 0
          and sp.simplify((p_.T * Q * p_)[0] - ell) == 0)
    av, bv = sp.Matrix([lx, 0, 0]), sp.Matrix([0, ly, 0])
    check("S-1", "P = a a^T + b b^T - c c^T with a = lx e1, b = ly e2 (the dual cone of the ellipse)",
          zero_matrix(av * av.T + bv * bv.T - c * c.T - P))
    # S-7: a circle (a1 = a2 = alpha) factors the characteristic polynomial
    al = sp.symbols("alpha", positive=True)
    Pc = sp.diag(al, al, 0) - c * c.T
    charp = sp.expand((Pc - mu * sp.eye(3)).det())
    two_pole = mu ** 2 - (al - (x ** 2 + y ** 2) - z ** 2) * mu - al * z ** 2
    check("S-7", "circle: det(P - mu I) = (alpha - mu)(mu^2 - (alpha - x^2 - y^2 - z^2) mu - alpha z^2)",
          sp.expand(charp - (al - mu) * two_pole) == 0)
    # S-10: the height below the underflow threshold: mu2 ~ z^2 a1 a2 / (-rim) to first order
    eps = sp.symbols("epsilon", positive=True)
    f_outside = 1 - x ** 2 / (a1 - mu) - y ** 2 / (a2 - mu) + (eps * z) ** 2 / mu
    rim = (lx * ly) ** 2 - (x * ly) ** 2 - (y * lx) ** 2
    mu2_first = eps ** 2 * z ** 2 * a1 * a2 / (-rim)
    resid = sp.series(f_outside.subs(mu, mu2_first * (1 + sp.Symbol("k") * eps ** 2)), eps, 0, 2).removeO()
    check("S-10", "f(z^2 a1 a2/(-rim) (1 + O(z^2))) = O(z^2): the first-order small root",
          sp.simplify(resid) == 0)
    # S-12: ly^2 -> 0: mu2 = alpha2 z^2/(y^2 + z^2) (1 + O(alpha2))
    a2s = sp.symbols("alpha_2", positive=True)
    t_ = z ** 2 / (y ** 2 + z ** 2)
    f_thin = 1 - x ** 2 / (a1 - mu) - y ** 2 / (a2s - mu) + z ** 2 / mu
    lead = sp.limit(sp.simplify(f_thin.subs(mu, a2s * t_) * a2s), a2s, 0)
    check("S-12", "a thin ellipse: alpha2 f(alpha2 z^2/(y^2+z^2)) -> 0 as alpha2 -> 0", sp.simplify(lead) == 0)


def secular_model_checks(beta_power=3):
    """S-5a: the far term w_f/(d_f - mu) expanded on the bracketing poles,
    c' + b_lo/(d_lo - mu) + b_hi/(d_hi - mu), with b_lo = w_f q_lo^3 k_lo and
    b_hi = w_f q_hi^3 k_hi (q_i = u_i/u_f, u_i = d_i - tau, k_lo = (d_hi -
    d_f)/gap, k_hi = (d_f - d_lo)/gap), matches the far term's value, slope and
    curvature at tau, and no more (the difference starts at (mu - tau)^3, so
    the model's root converges cubically); both weights are positive in the
    bracket on either side of the far pole, so the model has S-5's form; the
    refined start's constant needs only the far term; the factors the code
    groups are bounded. The self-test claims b = w_f q^2 k (first order)."""
    d_lo, d_hi, d_f, w_f, tau, mu = sp.symbols("d_lo d_hi d_f w_f tau mu", real=True)
    gap = d_hi - d_lo
    u_lo, u_hi, u_f = d_lo - tau, d_hi - tau, d_f - tau
    k_lo, k_hi = (d_hi - d_f) / gap, (d_f - d_lo) / gap
    b_lo = w_f * (u_lo / u_f) ** beta_power * k_lo
    b_hi = w_f * (u_hi / u_f) ** beta_power * k_hi
    phi = w_f / (d_f - mu)
    const = phi.subs(mu, tau) - b_lo / u_lo - b_hi / u_hi
    model = const + b_lo / (d_lo - mu) + b_hi / (d_hi - mu)
    coeffs = [sp.factor(sp.together(sp.diff(phi - model, mu, k).subs(mu, tau))) for k in range(4)]
    check("S-5a", "far term minus its expansion on the bracketing poles: the coefficients of "
          "(mu - tau)^0, ^1, ^2 vanish, that of ^3 does not (cubic convergence)",
          all(c == 0 for c in coeffs[:3]) and coeffs[3] != 0)
    # positivity: mu = tau in (d_lo, d_hi), the far pole below d_lo (mu1) or above d_hi (mu2)
    s_, g_, p_, wp = sp.symbols("s g p w", positive=True)
    inside = {d_lo: 0, d_hi: g_, tau: g_ * s_ / (1 + s_), w_f: wp}  # tau in (0, g) for s > 0
    below = [sp.factor(sp.simplify(b.subs(inside).subs(d_f, -p_))) for b in (b_lo, b_hi)]
    above = [sp.factor(sp.simplify(b.subs(inside).subs(d_f, g_ + p_))) for b in (b_lo, b_hi)]
    check("S-5a", "both weights of the expansion are > 0 in the bracket, with the far pole below "
          "it (mu1) and above it (mu2): %s" % (below + above),
          all(e.is_positive for e in below + above))
    # the refined start: c = f(tau) + (w_lo + b_lo)/u_lo + (w_hi + b_hi)/u_hi with
    # f = 1 - w_lo/u_lo - w_hi/u_hi - w_f/u_f, written without the bracketing terms
    w_lo, w_hi = sp.symbols("w_lo w_hi", positive=True)
    f_tau = 1 - w_lo / u_lo - w_hi / u_hi - w_f / u_f
    c_model = f_tau + (w_lo + b_lo) / u_lo + (w_hi + b_hi) / u_hi
    t_f, q_lo, q_hi = w_f / u_f, u_lo / u_f, u_hi / u_f
    check("S-5a", "the refined start's constant: f(tau) + (w_lo + b_lo)/u_lo + (w_hi + b_hi)/u_hi "
          "= 1 - t_f (1 - k_lo q_lo^2 - k_hi q_hi^2)",
          sp.simplify(c_model - (1 - t_f * (1 - k_lo * q_lo ** 2 - k_hi * q_hi ** 2))) == 0)
    # the grouping w_f q^2 (q k): |q k| <= 1 except q_lo k_lo of mu1 (< a1/a2), and
    # |q| < 1 except q_hi of mu1 (< gap/a2) and q_lo of mu2 (< a2/gap)
    a2_, g2_ = sp.symbols("a_2 gap", positive=True)
    t_ = sp.symbols("t", positive=True)
    mu1 = {d_lo: a2_, d_hi: a2_ + g2_, d_f: 0, tau: a2_ + g2_ * t_ / (1 + t_)}
    mu2 = {d_lo: 0, d_hi: a2_, d_f: a2_ + g2_, tau: a2_ * t_ / (1 + t_)}
    unit_factors = [sp.simplify(e.subs(root)) for e, root in (
        (u_hi / u_f * k_hi, mu1), (u_lo / u_f, mu1), (u_lo / u_f * k_lo, mu2),
        (u_hi / u_f * k_hi, mu2), (u_hi / u_f, mu2))]
    one_minus = [sp.factor(sp.simplify(1 - e)) for e in unit_factors]
    check("S-5a", "the grouped factors q_hi k_hi, q_lo (mu1) and q_lo k_lo, q_hi k_hi, q_hi (mu2) "
          "lie in (0, 1): 1 minus each is %s" % one_minus,
          all(e.is_positive for e in unit_factors) and all(e.is_positive for e in one_minus))
    growth = [sp.simplify(e) for e in (
        (a2_ / (a2_ + g2_)) * (u_lo / u_f * k_lo).subs(mu1),
        (a2_ / g2_) * (-(u_hi / u_f).subs(mu1)), (g2_ / a2_) * (-(u_lo / u_f).subs(mu2)))]
    # S-5b: the model root as a correction of the iterate s (two_pole_model_step)
    c_, wn, wo, s0, dl = sp.symbols("c w_n w_o s delta", real=True)
    gp = sp.symbols("g", positive=True)
    g_model = c_ + wn / (s0 + dl) - wo / (gp - s0 - dl)
    value = g_model.subs(dl, 0)
    beta_ = c_ * ((gp - s0) - s0) - wn - wo
    big_f = s0 * (gp - s0) * value
    quad = -c_ * dl ** 2 + beta_ * dl + big_f
    check("S-5b", "(s + delta)(gap - s - delta) g(s + delta) = -c delta^2 + beta delta + F with beta = "
          "c (gap - 2 s) - w_n - w_o, F = s (gap - s) g(s); its discriminant is S-5's (shift invariance)",
          sp.simplify((s0 + dl) * (gp - s0 - dl) * g_model - quad) == 0
          and sp.simplify((beta_ ** 2 + 4 * c_ * big_f)
                          - ((c_ * gp - wn - wo) ** 2 + 4 * c_ * wn * gp)) == 0)
    # the root S-5 takes, s* = (b + sqrt(D))/(2c), is s + (beta + sqrt(D))/(2c) = s - 2F/(beta - sqrt(D))
    Dsym = sp.symbols("D", positive=True)
    b_s5 = c_ * gp - wn - wo
    check("S-5b", "delta = (beta + sqrt D)/(2c) = 2F/(sqrt D - beta) is S-5's root minus s "
          "(the same root, shifted; the two forms agree when D = beta^2 + 4 c F)",
          sp.simplify((b_s5 + sp.sqrt(Dsym)) / (2 * c_) - s0 - (beta_ + sp.sqrt(Dsym)) / (2 * c_)) == 0
          and sp.simplify(((beta_ + sp.sqrt(Dsym)) / (2 * c_) - 2 * big_f / (sp.sqrt(Dsym) - beta_))
                          .subs(Dsym, beta_ ** 2 + 4 * c_ * big_f)) == 0)
    check("S-5a", "the others: |q_lo k_lo| < a1/a2, |q_hi| < gap/a2 (mu1), |q_lo| < a2/gap (mu2): "
          "each ratio to its bound is %s" % growth,
          all(e.is_positive and sp.simplify(1 - e).is_positive for e in growth))


def circle_checks(minor_claim=None):
    """S-7a: a circle's tangents from either root of its two-pole problem.
    With m = -mu_neg and Vieta's mu_pos m = alpha z^2, S-1 (eigenvalues alpha,
    mu_pos, -m) gives tan_major^2 = alpha/m = mu_pos/z^2 and tan_minor^2 =
    mu_pos/m, i.e. tan_minor = mu_pos/(l |z|) = l |z|/m (secular.c forms each
    from the root it has without cancellation). The self-test claims
    tan_minor = l |z| / mu_pos."""
    l, az, wxy = sp.symbols("l z_abs w_xy", positive=True)
    alpha = l ** 2
    beta = alpha - wxy - az ** 2
    sq = sp.sqrt(beta ** 2 + 4 * alpha * az ** 2)
    mu_pos, m = (beta + sq) / 2, (sq - beta) / 2
    two_pole = lambda v: v ** 2 - beta * v - alpha * az ** 2
    check("S-7a", "mu_pos and mu_neg = -m are the roots of the circle's two-pole quadratic",
          sp.expand(two_pole(mu_pos)) == 0 and sp.expand(two_pole(-m)) == 0)
    check("S-7a", "Vieta: mu_pos m = alpha z^2", sp.expand(mu_pos * m - alpha * az ** 2) == 0)
    # the identities below in M = mu_pos, with m = alpha z^2 / M from Vieta
    M = sp.Symbol("M", positive=True)
    mv = alpha * az ** 2 / M  # m from Vieta, M = mu_pos
    minor = (l * az / mv) if minor_claim is None else minor_claim(l, az, M, mv)
    check("S-7a", "tan_major^2 = alpha/m = mu_pos/z^2",
          sp.simplify(alpha / mv - M / az ** 2) == 0)
    check("S-7a", "tan_minor^2 = mu_pos/m = (mu_pos/(l |z|))^2 = (l |z|/m)^2",
          sp.simplify((M / (l * az)) ** 2 - M / mv) == 0 and sp.simplify(minor ** 2 - M / mv) == 0)
    check("S-7a", "dir scale: 1 + alpha/m = 1 + tan_major^2 (S-4's component z (1 + alpha/m))",
          sp.simplify((1 + alpha / mv) - (1 + M / az ** 2)) == 0)


def deflation_scale_checks(degree_claim=2):
    """S-7b: the exact deflation solved on its own scale. Scaling (l, coord,
    z) by s scales the two-pole quadratic's roots by s^2 and leaves the
    deflation's tangent formulas unchanged, so choosing s as a power of two
    changes no bit where nothing underflows. The self-test claims the roots
    scale by s (degree 1)."""
    l, a, az, s = sp.symbols("l a z_abs s", positive=True)

    def roots(l_, a_, z_):
        alpha, w_a, w_0 = l_ ** 2, a_ ** 2, z_ ** 2
        beta = alpha - w_a - w_0
        sq = sp.sqrt(beta ** 2 + 4 * alpha * w_0)
        return (beta + sq) / 2, (beta - sq) / 2

    (p0, n0), (p1, n1) = roots(l, a, az), roots(s * l, s * a, s * az)
    check("S-7b", "the two-pole roots are homogeneous of degree %d in (l, coord, z)" % degree_claim,
          sp.simplify(p1 - s ** degree_claim * p0) == 0 and sp.simplify(n1 - s ** degree_claim * n0) == 0)
    l1 = sp.Symbol("l1", positive=True)
    tangents = lambda lv, zv, mp_: (mp_ / (lv * zv), sp.sqrt(mp_) / zv)
    t0, t1 = tangents(l, az, p0), tangents(s * l, s * az, p1)
    check("S-7b", "the deflation's tangents mu_pos/(l |z|) and (l1/l) sqrt(mu_pos)/|z| are invariant",
          sp.simplify(t1[0] - t0[0]) == 0 and sp.simplify(l1 / l * (t1[1] - t0[1])) == 0)
    # the shipped thresholds: data at or above the rescaling threshold have
    # products (beta^2, 4 alpha w_0, of data within 2^2 of the largest... at
    # least the largest squared) that are normal; the deflation floor keeps
    # the product of the roots normal
    t_rescale = K.q("FFE_TWO_POLE_RESCALE_BELOW")
    normal_min = sp.Rational(1, 2 ** 1022)
    check("S-7b", "FFE_TWO_POLE_RESCALE_BELOW^2 = %s is a normal number (so is the largest datum's square)"
          % sp.log(t_rescale ** 2, 2), bool(t_rescale ** 2 >= normal_min))
    floor = K.q("FFE_DEFLATION_PRODUCT_FLOOR")
    check("S-7b", "FFE_DEFLATION_PRODUCT_FLOOR = 2^%s >= 2^-1022: the roots' product alpha z^2 is normal"
          % sp.log(floor, 2), bool(floor >= normal_min))


def exact_truncation_checks(extra_bits=0):
    """X-3: with eps = 2^-k, k = floor(q/D) + O (D = FFE_EXACT_RJ_STOP_DIVISOR,
    O = FFE_EXACT_RJ_STOP_OFFSET), Carlson's truncation 3 eps^6 / (1 - eps)^(3/2)
    is below 2^-(q + T) (T = FFE_EXACT_RJ_TRUNCATION_BITS) for every working
    precision q >= 64: 3 eps^6 2^(q + T) = 3 2^a with a = (q mod D) + T - D O
    when D = 6, so it suffices that 3 2^a < (1 - 2^-k)^2 (which is below
    (1 - eps)^(3/2)) for the largest a (q mod 6 = 5) and the smallest k (q =
    64); exact rationals. The self-test claims 5 more bits (22, the earlier,
    false statement: a = 3 at q = 2 mod 6)."""
    div, off = int(K.q("FFE_EXACT_RJ_STOP_DIVISOR")), int(K.q("FFE_EXACT_RJ_STOP_OFFSET"))
    tbits = int(K.q("FFE_EXACT_RJ_TRUNCATION_BITS")) + extra_bits
    k_min = 64 // div + off
    ok = div == 6
    worst = Fraction(0)
    for r in range(div):
        a = r + tbits - div * off
        lhs = 3 * Fraction(2) ** a
        rhs = (1 - Fraction(1, 2 ** k_min)) ** 2
        ok = ok and lhs < rhs
        worst = max(worst, lhs / rhs)
    check("X-3", "3 eps^6/(1-eps)^(3/2) < 2^-(q + %d) for every q >= 64 (worst residue: %.3f of it)"
          % (tbits, float(worst)), bool(ok))


def rim_sign_checks():
    """S-8a: the sentinel of a negative rim measure below the underflow is
    the smallest positive subnormal (its value carries only the sign); and
    the exact equality case: with l2 = |y|, rim = -(x l2)^2 (sympy)."""
    check("S-8a", "FFE_RIM_UNDERFLOW_SIGN is 2^-1074, the smallest subnormal",
          bool(K.q("FFE_RIM_UNDERFLOW_SIGN") == sp.Rational(1, 2 ** 1074)))
    l1, l2, x = sp.symbols("l1 l2 x", positive=True)
    rim = (l1 * l2) ** 2 - (x * l2) ** 2 - (l2 * l1) ** 2  # y = l2
    check("S-8a", "l2 = |y|: rim = -(x l2)^2", sp.expand(rim + (x * l2) ** 2) == 0)


def thin_checks(bound_factor=1):
    """S-12a: for r = alpha2 (1 + x^2/gap) / (y^2 + z^2) < 1 the root mu2 of
    the secular equation in (0, alpha2) is within r / (1 - r) of
    alpha2 z^2 / (y^2 + z^2) relatively (mpmath at 80 digits, random data with
    r from 2^-2 down to 2^-110; the root by bisection at 150 digits). The self-test claims r^2 / (1 - r)."""
    import random
    rng = random.Random(12)
    worst = 0.0
    ok = True
    with mp.workdps(150):
        for _ in range(200):
            a1 = mp.mpf(rng.uniform(0.3, 1.0))
            x, y, z = (mp.mpf(rng.uniform(-1, 1)) * mp.mpf(2) ** -rng.randint(0, 20) for _ in range(3))
            rho2 = y * y + z * z
            gap_guess = a1
            lowest = -int(mp.log(K.mp("FFE_THIN_RATIO_BOUND"), 2))  # the code's threshold: r down to it
            target = mp.mpf(2) ** -rng.randint(2, lowest)
            a2 = target * rho2 / (1 + x * x / gap_guess)
            gap = a1 - a2
            r = a2 * (1 + x * x / gap) / rho2
            f = lambda mu: 1 - x * x / (a1 - mu) - y * y / (a2 - mu) + z * z / mu
            lo, hi = mp.mpf(0), mp.mpf(1)  # bisection in t = mu / alpha2 (f decreases)
            for _ in range(420):
                mid = (lo + hi) / 2
                lo, hi = (mid, hi) if f(a2 * mid) > 0 else (lo, mid)
            mu2 = a2 * (lo + hi) / 2
            err = abs(a2 * z * z / rho2 - mu2) / mu2
            bound = r / (1 - r) if bound_factor == 1 else r * r / (1 - r)
            ok = ok and err <= bound
            worst = max(worst, float(err / bound))
    check("S-12a", "thin: |alpha2 z^2/rho^2 - mu2| <= r/(1-r) mu2 (200 cases, worst %.2f of the bound)" % worst, ok, "mpmath")
    rb = K.mp("FFE_THIN_RATIO_BOUND")
    check("S-12a", "at the shipped threshold r <= %s: r/(1-r) < 2^-100, far below u" % mp.nstr(rb, 3),
          bool(rb / (1 - rb) < mp.mpf(2) ** -100), "mpmath")


def far_pole_checks(delta_claim=None):
    """S-13: the far pole. For l1 in [1/2, 1], |x| <= l1/2 and l2, |y|, |z| <=
    FFE_FAR_POLE_RATIO l1, with c = 1 - x^2/alpha1: mu1 = alpha1 c to within a
    relative 2^-116 of the root in (alpha2, alpha1), and each root of the
    two-pole problem (alpha2, y^2/c, z^2/c) is an exact root of the secular
    equation with its constant 1 replaced by 1 + delta, |delta| <= 2^-118 (all
    weights scaled by 1/(1 + delta): a backward error of the center below
    2^-119 relative). mpmath at 200 digits, random data with the ratio from
    the shipped bound down to 2^-400, and at the bound itself. The
    self-test claims |delta| <= 2^-140."""
    import random
    rng = random.Random(13)
    ratio = K.mp("FFE_FAR_POLE_RATIO")
    claim = mp.mpf(2) ** -118 if delta_claim is None else delta_claim
    ok1 = ok2 = True
    worst1 = worst2 = 0.0
    with mp.workdps(200):
        for i in range(120):
            l1 = mp.mpf(rng.uniform(0.5, 1.0))
            x = l1 * mp.mpf(rng.uniform(-0.5, 0.5))
            k = ratio * l1 if i % 4 == 0 else ratio * l1 * mp.mpf(2) ** -rng.randint(0, 340)
            l2 = k * (mp.mpf(1) if i % 3 == 0 else mp.mpf(rng.uniform(0.01, 1)))
            y = k * mp.mpf(rng.uniform(-1, 1)) * (1 if i % 5 else mp.mpf(2) ** -rng.randint(1, 30))
            z = k * mp.mpf(rng.uniform(-1, 1)) * (1 if i % 7 else mp.mpf(2) ** -rng.randint(1, 30))
            a1, a2 = l1 * l1, l2 * l2
            c = 1 - x * x / a1
            f = lambda mu: 1 - x * x / (a1 - mu) - y * y / (a2 - mu) + z * z / mu
            lo, hi = a2, a1  # mu1 by bisection (f decreases on (alpha2, alpha1))
            for _ in range(700):
                mid = (lo + hi) / 2
                lo, hi = (mid, hi) if f(mid) > 0 else (lo, mid)
            mu1 = (lo + hi) / 2
            e1 = abs(a1 * c - mu1) / mu1
            ok1 = ok1 and e1 <= mp.mpf(2) ** -116
            worst1 = max(worst1, float(e1 / mp.mpf(2) ** -116))
            wa, w0 = y * y / c, z * z / c
            beta = a2 - wa - w0
            sq = mp.sqrt(beta * beta + 4 * a2 * w0)
            for mu in ((beta + sq) / 2, (beta - sq) / 2):
                delta = -f(mu)  # f with 1 + delta in place of 1 vanishes at mu
                ok2 = ok2 and abs(delta) <= claim
                worst2 = max(worst2, float(abs(delta) / claim))
    check("S-13", "far pole: |alpha1 c - mu1| <= 2^-116 mu1 (120 cases, worst %.3g of the bound)" % worst1, ok1, "mpmath")
    check("S-13", "far pole: the two-pole roots of (alpha2, y^2/c, z^2/c) solve the secular equation "
          "with 1 + delta, |delta| <= %s (worst %.3g of it)" % (mp.nstr(claim, 3), worst2), ok2, "mpmath")


def near_rim_checks(log2_claim=None):
    """S-13e, S-13f: FFE_NORMAL_MIN is the smallest normal number; the
    near-rim quadratic's roots A, B satisfy A B = (Q z)^2 and A - B = rim
    (sympy); at the switch (|z| Q/|rim|)^2 = 2^-FFE_NEAR_RIM_LOG2, S-10's mu2
    is within 2^-100 of the root, and at (|z| Q/|rim|)^2 = 1 the quadratic's is
    within 2^-100 (mpmath at 260 digits, heights 2^-300 to 2^-320, bisection).
    The self-test claims the switch at 2^-40 (S-10 then 2^-100-wrong)."""
    check("S-13e", "FFE_NORMAL_MIN = 2^-1022, the smallest normal binary64 number",
          bool(K.q("FFE_NORMAL_MIN") == sp.Rational(1, 2 ** 1022)))
    rim_s, q_s, z_s = sp.symbols("rim Q z", real=True)
    dd = sp.sqrt(rim_s ** 2 + 4 * q_s ** 2 * z_s ** 2)
    a_, b_ = (rim_s + dd) / 2, (dd - rim_s) / 2
    check("S-13f", "near rim: A B = (Q z)^2 and A - B = rim",
          sp.simplify(sp.expand(a_ * b_ - q_s ** 2 * z_s ** 2)) == 0 and sp.simplify(a_ - b_ - rim_s) == 0)
    import random
    rng = random.Random(14)
    log2 = K.mp("FFE_NEAR_RIM_LOG2") if log2_claim is None else mp.mpf(log2_claim)
    ok10 = okq = True
    worst10 = worstq = 0.0
    with mp.workdps(260):
        for _ in range(40):
            l1 = mp.mpf(rng.uniform(1.2, 2.0)); l2 = mp.mpf(rng.uniform(0.5, 1.0))
            a1, a2 = l1 * l1, l2 * l2
            phi = mp.mpf(rng.uniform(0.1, 1.4))
            z = mp.mpf(2) ** -rng.randint(300, 320)
            q_of = lambda x, y: mp.sqrt((x * a2) ** 2 + (y * a1) ** 2)
            for target, which in ((mp.mpf(2) ** -log2, "s10"), (mp.mpf(1), "quad")):
                # outside the rim along the normal at angle phi, at the distance giving the ratio
                x0, y0 = l1 * mp.cos(phi), l2 * mp.sin(phi)
                q0 = q_of(x0, y0)
                rim_wanted = -z * q0 / mp.sqrt(target)
                # rim(x0 (1 + t), y0 (1 + t)) = -alpha1 alpha2 (2t + t^2): solve for t
                g = -rim_wanted / (a1 * a2)
                t = -1 + mp.sqrt(1 + g)
                x, y = x0 * (1 + t), y0 * (1 + t)
                rim = (l1 * l2) ** 2 - (x * l2) ** 2 - (y * l1) ** 2
                qq = q_of(x, y)
                f = lambda mu: 1 - x * x / (a1 - mu) - y * y / (a2 - mu) + z * z / mu
                lo, hi = mp.mpf(0), a2
                for _ in range(800):
                    mid = (lo + hi) / 2
                    lo, hi = (mid, hi) if f(mid) > 0 else (lo, mid)
                mu2 = (lo + hi) / 2
                if which == "s10":
                    e = abs(z * z * a1 * a2 / -rim - mu2) / mu2
                    ok10 = ok10 and e <= mp.mpf(2) ** -100
                    worst10 = max(worst10, float(e / mp.mpf(2) ** -100))
                else:
                    dd_ = mp.sqrt(rim * rim + 4 * qq * qq * z * z)
                    e = abs(a1 * a2 * (rim + dd_) / 2 / qq ** 2 - mu2) / mu2
                    okq = okq and e <= mp.mpf(2) ** -100
                    worstq = max(worstq, float(e / mp.mpf(2) ** -100))
    check("S-13f", "S-10's mu2 within 2^-100 at the switch (|z| Q/|rim|)^2 = 2^-%s (40 cases, worst %.3g)"
          % (mp.nstr(log2, 4), worst10), ok10, "mpmath")
    check("S-13f", "the near-rim quadratic's mu2 within 2^-100 at |z| Q = |rim| (40 cases, worst %.3g)" % worstq,
          okq, "mpmath")


def negligible_y_checks(log2_claim=None):
    """S-13h: where the code's estimate of the eigenvalue shift,
    y^2 (1 + max(0, T_pos, T_neg)) ... (the shift terms of solve_negligible_y),
    is at most 2^-FFE_NEGLIGIBLE_Y_LOG2, the deflated eigenvalues (alpha2 and
    the two-pole roots of (alpha1, x^2, z^2)) are within 2^-(FFE_NEGLIGIBLE_Y_LOG2 - 4)
    of the eigenvalues of P (mpmath eigsy at 400 digits, 60 random cases with
    the estimate at the threshold or below). The self-test claims 2^-(L + 60)."""
    import random
    rng = random.Random(15)
    L = K.mp("FFE_NEGLIGIBLE_Y_LOG2")
    claim = mp.mpf(2) ** -(L - 4) if log2_claim is None else mp.mpf(2) ** -log2_claim
    ok, worst, n = True, 0.0, 0
    with mp.workdps(400):
        while n < 60:
            l1 = mp.mpf(rng.uniform(0.5, 1.0)); l2 = l1 * mp.mpf(2) ** -rng.randint(2, 120)
            x = mp.mpf(rng.choice((-1, 1)) * rng.uniform(0.05, 1.2)); z = mp.mpf(2) ** -rng.randint(1, 90)
            a1, a2 = l1 * l1, l2 * l2
            beta = a1 - x * x - z * z
            sq = mp.sqrt(beta * beta + 4 * a1 * z * z)
            mu_pos, mu_neg = (beta + sq) / 2, (beta - sq) / 2
            lg = lambda v: mp.log(abs(v), 2)
            lo, hi = min(lg(a2), lg(mu_pos)), max(lg(a2), lg(mu_pos))
            if hi - lo < 1:
                continue
            cu_pos = 2 * lg(mu_pos) - 2 * lg(z)
            cu_neg = min(2 * lg(mu_neg) - 2 * lg(z), lg(x * x + z * z))
            t_pos, t_neg = cu_pos - (hi - 1), cu_neg - lg(mu_neg)
            # y at the threshold (the largest shift estimate = -L), or 2^-k below
            budget = -L - max(max(t_pos, t_neg, 0) + 2 - lg(a2), t_pos - lg(mu_pos), t_neg - lg(mu_neg))
            y = mp.mpf(2) ** ((budget - rng.randint(0, 20) * (n % 2)) / 2)
            P = mp.matrix([[a1 - x * x, -x * y, -x * z], [-x * y, a2 - y * y, -y * z], [-x * z, -y * z, -z * z]])
            ev = sorted(mp.eigsy(P, eigvals_only=True))
            want = sorted([a2, mu_pos, mu_neg])
            e = max(abs(g - w) / abs(w) for g, w in zip(ev, want))
            ok = ok and e <= claim
            worst = max(worst, float(e / claim))
            n += 1
    check("S-13h", "negligible y: the deflated eigenvalues within %s of P's where the shift estimate is "
          "<= 2^-%s (60 cases, worst %.3g of the bound)" % (mp.nstr(claim, 3), mp.nstr(L, 4), worst), ok, "mpmath")


def same_cone_checks():
    """S-1/S-4: the front-facing ellipse (axis, principal directions, tangents
    from the eigen-decomposition of P) spans the same cone as the ellipse: its
    rim rays satisfy p^T Q p = 0 (mpmath, random ellipses)."""
    worst = mp.mpf(0)
    rng = __import__("random").Random(3)
    with mp.workdps(50):
        for _ in range(20):
            l1, l2 = mp.mpf(rng.uniform(0.2, 2)), mp.mpf(rng.uniform(0.05, 0.2))
            cx, cy, cz = (mp.mpf(rng.uniform(-2, 2)) for _ in range(3))
            Pm = mp.matrix([[l1 ** 2 - cx * cx, -cx * cy, -cx * cz], [-cx * cy, l2 ** 2 - cy * cy, -cy * cz],
                            [-cx * cz, -cy * cz, -cz * cz]])
            E, V = mp.eigsy(Pm)
            order = sorted(range(3), key=lambda k: -E[k])
            e1, e2, e3 = (V[:, k] for k in order)
            t1, t2 = mp.sqrt(E[order[0]] / -E[order[2]]), mp.sqrt(E[order[1]] / -E[order[2]])
            Qm = mp.matrix([[cz ** 2 / l1 ** 2, 0, -cz * cx / l1 ** 2], [0, cz ** 2 / l2 ** 2, -cz * cy / l2 ** 2],
                            [-cz * cx / l1 ** 2, -cz * cy / l2 ** 2, cx ** 2 / l1 ** 2 + cy ** 2 / l2 ** 2 - 1]])
            for k in range(8):
                phi = 2 * mp.pi * k / 8
                ray = e3 + t1 * mp.cos(phi) * e1 + t2 * mp.sin(phi) * e2
                val = (ray.T * Qm * ray)[0] / (ray.T * ray)[0] / mp.norm(Qm)
                worst = max(worst, abs(val))
    check("S-4", "the front-facing ellipse's rim rays lie on the cone p^T Q p = 0 (20 ellipses x 8 rays): %s"
          % mp.nstr(worst, 3), worst < mp.mpf(10) ** -40, tool="mpmath")


def omega_polar(A, B):
    """Omega = int_0^{2pi} (1 - 1/sqrt(1 + R(phi)^2)) dphi over the front-facing
    ellipse at unit distance (W-1), written as A B int dtheta/(s(1+s))."""
    f = lambda th: 1 / (mp.sqrt(1 + A ** 2 * mp.cos(th) ** 2 + B ** 2 * mp.sin(th) ** 2)
                        * (1 + mp.sqrt(1 + A ** 2 * mp.cos(th) ** 2 + B ** 2 * mp.sin(th) ** 2)))
    return 4 * A * B * mp.quad(f, mp.linspace(0, mp.pi / 2, 17))


def omega_textbook(A, B):
    """2 pi - 4B/(A sqrt(1+A^2)) PI(n|m), n = 1 - B^2/A^2, m = (A^2-B^2)/(1+A^2)
    (mpmath's ellippi(n, m) uses the same sign of n as this formula)."""
    n = 1 - B ** 2 / A ** 2
    m = (A ** 2 - B ** 2) / (1 + A ** 2)
    return 2 * mp.pi - 4 * B / (A * mp.sqrt(1 + A ** 2)) * mp.ellippi(n, m)


def numeric_checks(formula=None):
    formula = formula or (lambda A, B: 4 * A * B / 3 * mp.elliprj(0, 1 + A ** 2, 1 + B ** 2, 1))
    grid = [mp.mpf(10) ** e for e in (-6, -3, -1, 0, 1, 2)]
    worst_polar = worst_textbook = mp.mpf(0)
    with mp.workdps(40):
        for A in grid:
            for B in grid:
                if B > A:
                    continue
                for Bv in (B, B * mp.mpf("0.7")):
                    w = formula(A, Bv)
                    worst_polar = max(worst_polar, abs(w / omega_polar(A, Bv) - 1))
                    if A > Bv:
                        # the textbook form cancels (2 pi minus nearly 2 pi):
                        # evaluate it with 60 more digits
                        with mp.workdps(100):
                            t = omega_textbook(A, Bv)
                        worst_textbook = max(worst_textbook, abs(w / t - 1))
        check("W-3", "Omega = (4/3) A B R_J(0,1+A^2,1+B^2,1) equals the polar integral (grid, |rel| < 1e-30): %s"
              % mp.nstr(worst_polar, 3), worst_polar < mp.mpf(10) ** -30, tool="mpmath")
        check("W-2", "... and the textbook 2pi - (4B/(A sqrt(1+A^2))) PI(n|m) (grid, |rel| < 1e-25): %s"
              % mp.nstr(worst_textbook, 3), worst_textbook < mp.mpf(10) ** -25, tool="mpmath")
        # W-4: the wedge limit bound at the threshold A = 2^64
        worst = mp.mpf(0)
        for e in (-300, -20, -1, 0, 1, 20, 63):
            A = K.mp("FFE_WEDGE_THRESHOLD")
            Bv = mp.mpf(2) ** e
            rel = (4 * mp.atan(Bv) - formula(A, Bv)) / formula(A, Bv)
            bound = (4 + 2 * mp.log(2 * A)) / (mp.pi * A)
            if not (0 <= rel <= bound):
                worst = mp.inf
            worst = max(worst, rel)
        check("W-4", "0 <= 4 atan(B)/Omega - 1 <= (4 + 2 ln 2A)/(pi A) < 2^-58 at A = FFE_WEDGE_THRESHOLD = %s: "
              "max %s" % (mp.nstr(K.mp("FFE_WEDGE_THRESHOLD"), 3), mp.nstr(worst, 3)), worst < mp.mpf(2) ** -58, tool="mpmath")
        # W-6: the small-cone series at the threshold A <= 2^-26
        worst = mp.mpf(0)
        for e in (0, -1, -10, -40, -200):
            A = K.mp("FFE_SMALL_CONE_THRESHOLD")
            Bv = A * mp.mpf(2) ** e
            series = mp.pi * A * Bv * (1 - mp.mpf(3) / 8 * (A ** 2 + Bv ** 2))
            worst = max(worst, abs(series / formula(A, Bv) - 1))
        check("W-6", "small cones: |pi A B (1 - 3(A^2+B^2)/8) / Omega - 1| < FFE_SMALL_CONE_TRUNCATION = %s "
              "for A <= FFE_SMALL_CONE_THRESHOLD: %s"
              % (p2(K["FFE_SMALL_CONE_TRUNCATION"]), mp.nstr(worst, 3)),
              worst < K.mp("FFE_SMALL_CONE_TRUNCATION"), tool="mpmath")
        # W-7: the AGM form on the region (1+A^2)(1+B^2) <= 9, with the sequences scaled by
        # sqrt(1 + A^2) as in the code, and the stopping rule: at the first step n whose
        # exact values pass the code's three tests, the neglected tail sum_{k > n+1} Q_k is
        # at most |Q_{n+1} eps_{n+1}| and below 2^-56 of the sum
        worst = mp.mpf(0)
        min_sum = mp.mpf(2)
        worst_tail = mp.mpf(0)
        max_steps = 0
        for A in (mp.mpf("0.001"), mp.mpf("0.3"), mp.mpf(1), mp.mpf("1.5"), mp.mpf("2.8")):
            for r in (mp.mpf(1), mp.mpf("0.5"), mp.mpf("0.01"), mp.mpf(0)):
                Bv = A * r
                if (1 + A * A) * (1 + Bv * Bv) > K.mp("FFE_AGM_REGION") or Bv == 0:
                    continue
                a, g = mp.sqrt(1 + A * A), mp.sqrt(1 + Bv * Bv)
                pp = p = q = s = mp.mpf(1)
                terms, stop = [], None
                for n in range(40):
                    ag = a * g
                    eps = (pp - ag) / (pp + ag)
                    p = (pp + ag) / (2 * p)
                    pp = p * p
                    q *= eps / 2
                    s += q
                    terms.append(q)
                    a, g = (a + g) / 2, mp.sqrt(ag)
                    next_eps = (pp - a * g) / (pp + a * g)
                    if stop is None and abs(q) <= K.mp("FFE_AGM_TERM_BOUND") * s and \
                            abs(q * next_eps) <= K.mp("FFE_AGM_TAIL_BOUND") * s and \
                            a - g <= K.mp("FFE_AGM_GAP_BOUND") * a:
                        stop = (n, s, abs(q * next_eps))
                n, s_stop, tail_bound = stop
                max_steps = max(max_steps, n + 1)
                tail = abs(s - s_stop)
                if tail > tail_bound:
                    worst_tail = mp.inf
                worst_tail = max(worst_tail, tail / s)
                agm = mp.pi * A * Bv * s / a
                worst = max(worst, abs(agm / formula(A, Bv) - 1))
                min_sum = min(min_sum, s)
        check("W-7", "AGM form = (4/3) A B R_J on the region (|rel| < 1e-30): %s; sum Q >= 1/2: min %s"
              % (mp.nstr(worst, 3), mp.nstr(min_sum, 4)), worst < mp.mpf(10) ** -30 and min_sum >= 0.5, tool="mpmath")
        check("W-7", "AGM stopping rule: tail <= |Q_{n+1} eps_{n+1}| and < 2^-56 sum: max %s (%d steps at most)"
              % (mp.nstr(worst_tail, 3), max_steps), worst_tail < mp.mpf(2) ** -56, tool="mpmath")
        # W-5: R_C series truncation for |t| < 2^-10: remainder |t|^5/11 < 2^-53
        t_max = K.q("FFE_RC_SERIES_THRESHOLD")
        check("W-5", "R_C(1,1+t) series: |t|^5/11 < 2^-53 for |t| < FFE_RC_SERIES_THRESHOLD = %s" % t_max,
              bool(t_max ** 5 / 11 < sp.Rational(1, 2 ** 53)))


def far_field_checks(det_scale=1):
    """S-11: the basis (p, q) of the plane orthogonal to c and the matrix N of
    the projected axes; and, numerically, the relative model error <= eta."""
    rho, d = sp.symbols("rho d", positive=True)
    s_ = y ** 2 + z ** 2
    dd = sp.sqrt(x ** 2 + y ** 2 + z ** 2)
    p_ = sp.Matrix([0, z, -y]) / sp.sqrt(s_)
    q_ = sp.Matrix([-s_, x * y, x * z]) / (dd * sp.sqrt(s_))
    w_ = c / dd
    Dn = sp.diag(1, rho ** 2, 0)
    N = sp.Matrix([[(p_.T * Dn * p_)[0], (p_.T * Dn * q_)[0]], [(q_.T * Dn * p_)[0], (q_.T * Dn * q_)[0]]]) * dd ** 2
    claimed = sp.Matrix([[rho ** 2 * z ** 2 * dd ** 2 / s_, rho ** 2 * x * y * z * dd / s_],
                         [rho ** 2 * x * y * z * dd / s_, s_ + rho ** 2 * x ** 2 * y ** 2 / s_]])
    check("S-11", "(w, p, q) orthonormal, q = w x p, and N = d^2 [p q]^T diag(1, rho^2, 0) [p q] in closed form",
          zero_matrix(sp.Matrix([[p_.dot(p_) - 1, q_.dot(q_) - 1, p_.dot(q_), p_.dot(w_), q_.dot(w_)]]))
          and zero_matrix(w_.cross(p_) - q_) and zero_matrix(N - claimed))
    check("S-11", "tr N = (y^2+z^2) + rho^2 (x^2+z^2), det N = rho^2 z^2 d^2",
          sp.simplify(claimed.trace() - (s_ + rho ** 2 * (x ** 2 + z ** 2))) == 0
          and sp.simplify(claimed.det() - det_scale * rho ** 2 * z ** 2 * dd ** 2) == 0)
    worst = mp.mpf(0)
    with mp.workdps(60):
        rng = __import__("random").Random(11)
        for _ in range(40):
            l1 = mp.mpf(10) ** rng.uniform(-12, -1)
            l2 = l1 * rng.uniform(0.01, 1)
            cx, cy, cz = (mp.mpf(rng.uniform(-1, 1)) for _ in range(3))
            Pm = mp.matrix([[l1 ** 2 - cx * cx, -cx * cy, -cx * cz], [-cx * cy, l2 ** 2 - cy * cy, -cy * cz],
                            [-cx * cz, -cy * cz, -cz * cz]])
            E = sorted(mp.eigsy(Pm)[0], reverse=True)
            d2 = cx * cx + cy * cy + cz * cz
            eta = l1 ** 2 / (d2 - l1 ** 2)
            sy = cy * cy + cz * cz
            r2 = (l2 / l1) ** 2
            n11, n12, n22 = r2 * cz * cz * d2 / sy, r2 * cx * cy * cz * mp.sqrt(d2) / sy, sy + r2 * cx * cx * cy * cy / sy
            lam1 = (n11 + n22) / 2 + mp.sqrt(((n11 - n22) / 2) ** 2 + n12 ** 2)
            t_major = l1 * mp.sqrt(lam1) / d2
            t_minor = l2 * abs(cz) / (mp.sqrt(d2) * mp.sqrt(lam1))
            err = max(abs(t_major / mp.sqrt(E[0] / -E[2]) - 1), abs(t_minor / mp.sqrt(E[1] / -E[2]) - 1))
            worst = max(worst, err / eta)
    check("S-11", "closed-form tangents within 1.51 eta of the exact ones (40 cases, l1/d 1e-12..1e-1): "
          "max error/eta %s" % mp.nstr(worst, 3), worst <= mp.mpf("1.51"), tool="mpmath")


def bounds_checks(cap=None):
    """B-1..B-4: the area integral against the cone formula, the radius bound,
    the cap's cancellation-free form, the rounding margins."""
    cap = cap or (lambda s_: 2 * sp.pi * s_ ** 2 / (1 + sp.sqrt(1 - s_ ** 2)))
    s_ = sp.symbols("s", positive=True)
    # B-4: the rounded constants as src/ffe_constants.h ships them, compared with pi
    # exactly (a binary64 value is a rational)
    fl_pi, fl_2pi = K.q("FFE_PI"), K.q("FFE_TWO_PI")
    pi_up, two_pi_up = K.q("FFE_PI_UP"), K.q("FFE_TWO_PI_UP")
    check("B-4", "FFE_PI < pi < pi_up, FFE_TWO_PI < 2 pi < two_pi_up, each pair one ulp apart "
          "(the constants as the sources spell them)",
          bool(fl_pi < sp.pi < pi_up) and bool(fl_2pi < 2 * sp.pi < two_pi_up)
          and pi_up - fl_pi == sp.Rational(1, 2 ** 51) and two_pi_up - fl_2pi == sp.Rational(1, 2 ** 50))
    check("B-3", "2 pi (1 - sqrt(1 - s^2)) = 2 pi s^2 / (1 + sqrt(1 - s^2))",
          sp.simplify(sp.radsimp(2 * sp.pi * (1 - sp.sqrt(1 - s_ ** 2)) - cap(s_))) == 0)
    # B-2: R^2 <= m^2 (1 + 2 delta) for u^2 + v^2 <= 1 (the worst case is on the rim,
    # |u| = |v|): (u^2 + v^2)(1 + delta) + 2|uv| delta - (1 + 2 delta) <= 0
    u_, v_, dl = sp.symbols("u v delta", nonnegative=True)
    expr = (u_ ** 2 + v_ ** 2) * (1 + dl) + 2 * u_ * v_ * dl - (1 + 2 * dl)
    on_rim = sp.simplify(expr.subs(v_, sp.sqrt(1 - u_ ** 2)))
    worst = sp.maximum(on_rim.subs(dl, sp.Rational(1, 10 ** 6)), u_, sp.Interval(0, 1))
    check("B-2", "R^2 <= m^2 (1 + 2 delta) on the rim (max of the excess: %s) and "
          "sqrt(1 + 2e-6) <= 1 + 1e-6 < 1 + 2^-19" % worst,
          bool(worst <= 0) and bool(sp.sqrt(1 + sp.Rational(2, 10 ** 6)) <= 1 + sp.Rational(1, 10 ** 6))
          and bool(sp.Rational(1, 10 ** 6) * (1 + sp.Rational(1, 10 ** 6)) < K.q("FFE_RADIUS_WIDENING")))
    u = sp.Rational(1, 2 ** 53)
    check("B-4", "(1 + u)^16 - 1 < 2^-48 < FFE_BOUNDS_REL_MARGIN = %s" % K.q("FFE_BOUNDS_REL_MARGIN"),
          bool((1 + u) ** 16 - 1 < sp.Rational(1, 2 ** 48) < K.q("FFE_BOUNDS_REL_MARGIN")))
    check("B-4", "gamma_5 = 5u/(1 - 5u) < FFE_DET_ERROR_FACTOR (1 - 5u) (the determinant's error factor)",
          bool(5 * u / (1 - 5 * u) < K.q("FFE_DET_ERROR_FACTOR") * (1 - 5 * u)))
    # B-4: the absolute margin covers underflow: at most 2^-1070 per product (bounds.md),
    # carried through a chain of at most 8 products of operands <= 4
    check("B-4", "underflow in a chain of 8 products of operands <= 4: 8 * 4^8 * 2^-1070 < "
          "FFE_BOUNDS_ABS_MARGIN = %s" % p2(K.q("FFE_BOUNDS_ABS_MARGIN")),
          bool(8 * 4 ** 8 * sp.Rational(1, 2 ** 1070) < K.q("FFE_BOUNDS_ABS_MARGIN")))
    # B-1: the area integral equals the cone formula (W-3) on a few ellipses
    worst = mp.mpf(0)
    with mp.workdps(25):
        for case in (("0.3", "-0.2", "1.5", "1.0", "0.5"), ("2.0", "1.0", "0.7", "1.2", "0.2")):
            cx, cy, cz, l1, l2 = (mp.mpf(t) for t in case)
            def inner(phi):
                # radial integral of h / r^3 over the ellipse (u, v) = rho (cos phi, sin phi)
                f = lambda rho: cz * rho * l1 * l2 / ((cx + rho * l1 * mp.cos(phi)) ** 2
                                                      + (cy + rho * l2 * mp.sin(phi)) ** 2 + cz ** 2) ** 1.5
                return mp.quad(f, [0, 1])
            area_integral = mp.quad(inner, mp.linspace(0, 2 * mp.pi, 9))
            P_ = mp.matrix([[l1 ** 2 - cx * cx, -cx * cy, -cx * cz], [-cx * cy, l2 ** 2 - cy * cy, -cy * cz],
                            [-cx * cz, -cy * cz, -cz * cz]])
            E_ = sorted(mp.eigsy(P_)[0], reverse=True)
            A_, B_ = mp.sqrt(E_[0] / -E_[2]), mp.sqrt(E_[1] / -E_[2])
            cone = 4 * A_ * B_ / 3 * mp.elliprj(0, 1 + A_ ** 2, 1 + B_ ** 2, 1)
            worst = max(worst, abs(area_integral / cone - 1))
    check("B-1", "Omega = int_E h / r^3 dA equals the cone formula (2 ellipses, |rel| < 1e-20): %s"
          % mp.nstr(worst, 3), worst < mp.mpf(10) ** -20, tool="mpmath")


def rounding_model():
    """The standard model of floating-point arithmetic (Higham 2.2): each
    rounding multiplies its exact result by a fresh factor (1 + delta), |delta|
    <= u (barring underflow). Returns rnd and the list of its deltas."""
    deltas = []

    def rnd(e):
        d = sp.Symbol("delta%d" % len(deltas))
        deltas.append(d)
        return sp.expand(e * (1 + d))
    return rnd, deltas


def second_order_bound(err, variables, deltas):
    """err is the model's computed-minus-exact value, a sum of monomials of
    `variables` with polynomial coefficients in the deltas. Returns (lowest
    delta degree, K) with |err| <= K sum |monomial| for all |delta| <= u:
    K is the largest sum over a coefficient's terms of |c| u^degree (exact)."""
    u = sp.Rational(1, 2 ** 53)
    lowest, worst = None, sp.Integer(0)
    for _, coeff in sp.Poly(err, *variables).terms():
        k = sp.Integer(0)
        for powers, c in sp.Poly(coeff, *deltas).terms():
            degree = sum(powers)
            lowest = degree if lowest is None else min(lowest, degree)
            k += abs(c) * u ** degree
        worst = max(worst, k)
    return lowest, worst


def eft5_model_checks(dot_claim=sp.Rational(701, 100), det_claim=sp.Rational(2201, 100)):
    """EFT-5: the compensated stages of accurate_dot3 and accurate_det3
    (src/ffe.c) in the rounding model, with the error-free transformations
    exact (EFT-1, EFT-2; proofs/eft.v): ph = fl(P), pl = P - ph, and so on.
    The computed sum before its final rounding minus the exact value has no
    first-order term, and its second-order bound K (|err| <= K A, A the sum of
    the exact |products|) is below the claim; with the final rounding,
    |r - exact| <= u |r| / (1 - u) + K A. The code's magnitude is at least
    (1 - u)^3 (dot: each |p_i| one rounding, two sums) or (1 - u)^5 (det: the
    same five roundings as B-4's magnitude) of A, so the filters 2^-98 and
    2^-97 cover K. The self-test claims 6.9 and the earlier hand count 21.1."""
    FILTER = globals()["K"]  # the shipped constants (K is this function's bound below)
    u = sp.Rational(1, 2 ** 53)
    # Dot2 for three products P_i = a_i b_i
    rnd, deltas = rounding_model()
    P = sp.symbols("P0:3", real=True)
    p_ = [rnd(P[i]) for i in range(3)]
    e_ = [P[i] - p_[i] for i in range(3)]
    s1 = rnd(p_[0] + p_[1])
    q1 = p_[0] + p_[1] - s1
    s2 = rnd(s1 + p_[2])
    q2 = s1 + p_[2] - s2
    small = rnd(rnd(rnd(e_[0] + e_[1]) + e_[2]) + rnd(q1 + q2))
    lowest, K = second_order_bound(sp.expand(s2 + small - sum(P)), P, deltas)
    check("EFT-5", "accurate_dot3 stage 1 in the rounding model: lowest order %d, |r - a.b| <= u |r|/(1 - u) + %.4g u^2 A "
          "<= %s u^2 A <= 2^-98 (1 - u)^3 A" % (lowest, float(K / u ** 2), float(dot_claim)),
          lowest == 2 and bool(K <= dot_claim * u ** 2)
          and bool(dot_claim * u ** 2 <= FILTER.q("FFE_DOT_FILTER") * (1 - u) ** 3))
    # the det stage: per term i, P = u_j v_k and Q = u_k v_j as double-doubles, c_i times
    rnd, deltas = rounding_model()
    c_ = sp.symbols("c0:3", real=True)
    P = sp.symbols("PH0:3", real=True)
    Q_ = sp.symbols("QH0:3", real=True)
    res_hi = res_err = small = 0
    for i in range(3):
        ph = rnd(P[i])
        qh = rnd(Q_[i])
        nh = rnd(ph - qh)
        nl = rnd(rnd((P[i] - ph) - (Q_[i] - qh)) + ((ph - qh) - nh))
        h = rnd(c_[i] * nh)
        e = c_[i] * nh - h
        if i == 0:  # 0 + h, 0 + (e + 0) and 0 + x are exact
            res_hi, res_err, small = h, e, rnd(c_[i] * nl)
        else:
            new = rnd(res_hi + h)
            q = res_hi + h - new
            res_hi = new
            res_err = rnd(res_err + rnd(e + q))
            small = rnd(small + rnd(c_[i] * nl))
    z = sum(c_[i] * (P[i] - Q_[i]) for i in range(3))
    lowest, K = second_order_bound(sp.expand(res_hi + rnd(res_err + small) - z), c_ + P + Q_, deltas)
    check("EFT-5", "accurate_det3 stage 1 in the rounding model: lowest order %d, |r - z| <= u |r|/(1 - u) + %.4g u^2 A "
          "<= %s u^2 A <= 2^-97 (1 - u)^5 A" % (lowest, float(K / u ** 2), float(det_claim)),
          lowest == 2 and bool(K <= det_claim * u ** 2)
          and bool(det_claim * u ** 2 <= FILTER.q("FFE_DET_FILTER") * (1 - u) ** 5))


def rounding_count_checks(claimed=5):
    """B-4: the rounding count behind det_error_factor in src/bounds.c. The
    code's evaluation of det[c, Vx, Vy] and of its magnitude is modelled with
    one factor (1 + delta_k) per rounding (the standard model, Higham 2.2; the
    sums start from an exact 0 + t_0). Expanded, every monomial c_i u_j v_k of
    the determinant, and every |c_i u_j v_k| of the magnitude, must carry a
    product of at most `claimed` distinct factors (1 + delta): then
    |fl(det) - det| <= gamma_claimed * mag and fl(mag) >= (1 - u)^claimed mag
    (Higham, Lemma 3.1). claimed = 4 (the lemma's earlier miscount) must fail."""
    cs = sp.symbols("c0:3", real=True)
    us = sp.symbols("u0:3", real=True)
    vs = sp.symbols("v0:3", real=True)
    rnd, deltas = rounding_model()

    det = 0
    mag = 0
    absolute = {}
    for i in range(3):
        j, k = (i + 1) % 3, (i + 2) % 3
        dp, dq = len(deltas), len(deltas) + 1
        p_ = rnd(us[j] * vs[k])
        q_ = rnd(us[k] * vs[j])
        term = rnd(cs[i] * rnd(p_ - q_))
        det = term if i == 0 else rnd(det + term)
        # the magnitude uses the same rounded products: |p| = |u_j v_k| (1 + delta_p)
        P_, Q_, C_ = (sp.Symbol("m%d%s" % (i, t), positive=True) for t in "pqc")
        absolute[P_], absolute[Q_] = (dp, us[j] * vs[k]), (dq, us[k] * vs[j])
        mterm = rnd(C_ * rnd(P_ * (1 + deltas[dp]) + Q_ * (1 + deltas[dq])))
        mag = mterm if i == 0 else rnd(mag + mterm)

    def factor_counts(expr, variables):
        """For each monomial in `variables`, the number of (1 + delta) factors of
        its coefficient, or None if the coefficient is not such a product."""
        poly = sp.Poly(sp.expand(expr), *variables)
        counts = []
        for _, coeff in poly.terms():
            present = sorted(coeff.free_symbols, key=str)
            sign = coeff.subs({d: 0 for d in present})
            ok = sp.expand(coeff - sign * sp.Mul(*[(1 + d) for d in present])) == 0 and abs(sign) == 1
            counts.append(len(present) if ok else None)
        return counts

    det_counts = factor_counts(det, cs + us + vs)
    mag_counts = factor_counts(mag, sorted(absolute, key=str) + [s_ for s_ in mag.free_symbols
                                                               if str(s_).endswith("c")])
    ok = len(det_counts) == 6 and None not in det_counts and max(det_counts) <= claimed
    check("B-4", "det[c, Vx, Vy] as bounds.c evaluates it: each of its 6 monomials carries at most %d "
          "rounding factors (found %s), so |fl(det) - det| <= gamma_%d mag"
          % (claimed, max(c_ for c_ in det_counts if c_ is not None), claimed), ok)
    ok = None not in mag_counts and max(mag_counts) <= claimed
    check("B-4", "its computed magnitude: each term carries at most %d rounding factors (found %s), so "
          "fl(mag) >= (1 - u)^%d mag" % (claimed, max(c_ for c_ in mag_counts if c_ is not None), claimed), ok)
    u = sp.Rational(1, 2 ** 53)
    check("B-4", "gamma_%d = %du/(1 - %du) <= 2^-50 (1 - u)^%d (det_error_factor = 2^-50 times the computed "
          "magnitude bounds the error)" % (claimed, claimed, claimed, claimed),
          bool(claimed * u / (1 - claimed * u) <= K.q("FFE_DET_ERROR_FACTOR") * (1 - u) ** claimed))


def agm_propagation(u, n_max, tail_bound, term_bound, gap_bound, sum_low=Fraction(1, 2)):
    """W-8 (d)'s propagation of omega_agm's rounding errors (agm_rounding_checks),
    for operations each within u relatively: u = 2^-53 for solid_angle.c's
    binary64 loop, u = FFE_DD_OP_ERROR for stage (b)'s double-double one (CR-7,
    the same operations in the same order); tail_bound, term_bound, gap_bound:
    the loop's stopping tests; sum_low: a lower bound of the exact sum of the Q_n
    (1/2 in W-7's region). Returns the bound for n = 1..n_max steps."""
    F = Fraction
    mul = functools.partial(err_mul, u=u)
    quo = functools.partial(err_quo, u=u)
    root = functools.partial(err_root, u=u)
    add = functools.partial(err_add, u=u)
    bounds = []
    for steps in range(1, n_max + 1):
        ra = rg = root(add(u, F(0)))     # a0 = fl(sqrt(fl(1 + fl(A A)))), g0 alike
        rp, eq, es = F(0), F(0), F(0)    # p0 = 1, Q0 = 1, sum = 1: exact
        for j in range(steps):
            rG = mul(ra, rg)                                  # ag = fl(a g)
            rP = mul(rp, rp)                                  # pp = fl(p p)
            e0 = (rP + rG) / (2 * (1 - max(rP, rG)))          # R-eps, before eps's own roundings
            E = e0 + (1 + e0) * ((1 + u) ** 2 / (1 - u) - 1)  # eps = fl(fl(pp - ag)/fl(pp + ag))
            rp = (1 + max((1 + rp) * (1 + u) - 1, (1 + rG) / (1 - rp) - 1)) * (1 + u) ** 2 - 1  # R-p
            q_mag = F(1, 2 ** j)                              # |Q_j| <= 2^-j (|eps| < 1)
            eq = (eq * (1 + E) + q_mag * E) / 2 + u * (q_mag + eq) * (1 + E) / 2   # q *= 0.5 eps
            es = es + eq + u * (2 + es + eq)                  # sum += q, |sum| <= 2
            ra, rg = add(ra, rg), root(rG)                    # a = fl(a + g)/2, g = fl(sqrt(ag))
        # the stopping test, evaluated in floating point: |q||pp - ag| <= 2^-57 sum (pp + ag)
        # and |q| <= 2^-20 sum on the computed values; the tail is at most |Q eps| (W-7)
        rG, rP = mul(ra, rg), mul(rp, rp)
        e0 = (rP + rG) / (2 * (1 - max(rP, rG)))
        test = tail_bound * (1 + u) ** 2 / (1 - u) ** 2
        # the exact sum is at least 1 + eps_0 >= 1/2 (W-7) for (1 + A^2)(1 + B^2) <= 9; the
        # region test is itself rounded (three roundings), which moves eps_0 by at most 4u
        inv_sum = 1 / (sum_low - 4 * u)
        s_hi = 1 + inv_sum * es + F(1, 2 ** 50)               # computed sum / exact sum (tail included)
        tail = (test + term_bound * (1 + u) * e0) * s_hi + inv_sum * eq * (1 + e0)
        rel_sum = inv_sum * es + tail
        # M: the computed a, g within ra, rg of the exact AGM iterates (homogeneity and
        # monotonicity carry that to M = M(a_n, g_n)). The test fl(a - g) <= 2^-27 a gives
        # d = (a - g)/a <= 2^-27 (1 + ra)/(1 - u) + ra + rg for the exact iterates, and then
        # (a + g)/2 - M <= a' - g' = (a - g)^2 / (2 (sqrt a + sqrt g)^2) <= (a - g)^2 / (8 g) with
        # M >= g: relatively at most (d / (1 - d))^2 / 8; m = fl(a + g)/2
        d = gap_bound * (1 + ra) / (1 - u) + ra + rg
        rm = (1 + add(ra, rg)) * (1 + (d / (1 - d)) ** 2 / 8) - 1
        # Omega = fl(fl(fl(fl(pi) A) B) sum) / m: fl(pi) within u of pi, four roundings
        total = (1 + u) ** 5 * (1 + rel_sum) / (1 - rm) - 1
        bounds.append(total)
    return bounds


def agm_rounding_checks(claim=None):
    """W-8 (d), the AGM branch of solid_angle.c, as rigorous error propagation:
    every quantity carries a bound on its relative error (positive quantities)
    or absolute error (eps, Q, the sum), propagated through omega_agm's
    operations by the rules below, in exact rationals, second-order terms kept.
    Each rule rests on an identity or inequality that sympy proves first; the
    mathematical inputs are W-7's (|eps_n| < 1, the sum >= 1/2, the tail after
    the stopping test below |Q_n eps_n|, M within (a - g)^2/(8a) of the mean;
    checked there by mpmath) and the homogeneity and monotonicity of the AGM.
    The resulting bound for n steps must lie below agm_error(n) =
    (6 n^2 + 50 n + 60) u + 2^-56 for every n the loop allows (1..12). The
    self-test claims (n^2 + 5 n + 10) u + 2^-56, below the propagated bound."""
    F = Fraction
    th, th2, dl, w, Pv, Gv, pv, r = sp.symbols("theta theta_2 delta w P G p r", real=True)
    # R-eps: the exact error of eps = (P - G)/(P + G) under relative perturbations of P, G
    lhs = (Pv * (1 + th) - Gv * (1 + th2)) / (Pv * (1 + th) + Gv * (1 + th2)) - (Pv - Gv) / (Pv + Gv)
    rhs = 2 * Pv * Gv * (th - th2) / ((Pv + Gv) * (Pv * (1 + th) + Gv * (1 + th2)))
    check("W-8", "R-eps: eps~ - eps = 2PG(theta_P - theta_G)/((P + G)(P~ + G~)), and 4PG <= (P + G)^2",
          sp.simplify(lhs - rhs) == 0 and sp.expand((Pv + Gv) ** 2 - 4 * Pv * Gv - (Pv - Gv) ** 2) == 0)
    # R-p: p' = (p^2 + G)/(2p) from perturbed p, pp = fl(p p), G: a convex combination
    pp_t = pv ** 2 * (1 + th) ** 2 * (1 + dl)
    ratio = ((pp_t + Gv * (1 + th2)) / (2 * pv * (1 + th))) / ((pv ** 2 + Gv) / (2 * pv))
    wv = pv ** 2 / (pv ** 2 + Gv)
    check("W-8", "R-p: p~'/p' = w (1 + theta_p)(1 + delta) + (1 - w)(1 + theta_G)/(1 + theta_p), w = p^2/(p^2 + G)",
          sp.simplify(ratio - (wv * (1 + th) * (1 + dl) + (1 - wv) * (1 + th2) / (1 + th))) == 0)
    # R-sqrt: |sqrt(1 + t) - 1| = |t| / (1 + sqrt(1 + t)) <= r / (1 + sqrt(1 - r)) <= r / (2 - r)
    rr = sp.symbols("r", positive=True)
    check("W-8", "R-sqrt: sqrt(1 - r) >= 1 - r on [0, 1], so |sqrt(1 + t) - 1| <= r/(2 - r) for |t| <= r",
          sp.simplify(sp.expand((1 - rr) - (1 - rr) ** 2 - rr * (1 - rr))) == 0)
    claim = claim or (lambda n: (K["FFE_AGM_ERROR_QUADRATIC"] * n * n + K["FFE_AGM_ERROR_LINEAR"] * n
                                 + K["FFE_AGM_ERROR_BASE"]) * U + K["FFE_AGM_ERROR_TAIL"])
    n_max = K["FFE_AGM_MAX_STEPS"]
    bounds = agm_propagation(U, n_max, K["FFE_AGM_TAIL_BOUND"], K["FFE_AGM_TERM_BOUND"], K["FFE_AGM_GAP_BOUND"])
    u = U
    worst = max(b / claim(n + 1) for n, b in enumerate(bounds))
    check("W-8", "(d) AGM: the propagated bound for n = 1..%d steps (FFE_AGM_MAX_STEPS) lies below agm_error(n) "
          "= (%d n^2 + %d n + %d) u + %s (n = 1: %.1f u, 4: %.1f u, %d: %.1f u; at most %.3f of the code's)"
          % (n_max, K["FFE_AGM_ERROR_QUADRATIC"], K["FFE_AGM_ERROR_LINEAR"], K["FFE_AGM_ERROR_BASE"],
             p2(K["FFE_AGM_ERROR_TAIL"]), float(bounds[0] / u), float(bounds[min(3, n_max - 1)] / u), n_max,
             float(bounds[-1] / u), float(worst)),
          worst <= 1)


def cr_agm_checks(claim=None, sensitivity_claim=1):
    """CR-7 (proofs/cr.md): stage (b)'s AGM for moderate cones. (i) The data:
    Omega(A, B) = int over the unit disk of A B (1 + A^2 u^2 + B^2 v^2)^(-3/2)
    (the cone's solid angle through its section z = 1; mpmath against W-2's
    4 A B R_J(0, 1 + A^2, 1 + B^2, 1)/3); A d/dA of the integrand is the integrand
    times 1 - 3 A^2 u^2/D <= 1 (sympy), and Omega grows with A (nested cones),
    so 0 <= d log Omega / d log A <= 1 (measured on a grid of the region by
    mpmath; the self-test claims 1/2), and A, B within rel relatively move
    Omega by at most 2.01 rel (rel <= 2^-60, exact rationals). (ii) The
    operations: W-8 (d)'s propagation (agm_propagation) with u = eps =
    FFE_DD_OP_ERROR and the tests at FFE_CR_AGM_TAIL_BOUND and
    FFE_CR_AGM_GAP_BOUND lies below ((6 n^2 + 50 n + 60) eps + FFE_CR_AGM_ERROR_TAIL) 2^k
    for n = 1..FFE_CR_AGM_MAX_STEPS on the regions (1 + A^2)(1 + B^2) <= 9 * 4^k,
    k = 0..FFE_CR_AGM_REGION_STEPS (the self-test claims (n^2 + 5 n + 10) eps +
    2^-103). (iii) The tests evaluated in binary64 on the hi parts: at most
    eight factors (1 + 2^-52) (a hi part against its dd, a rounding), which the
    margin 1 - FFE_CR_STOP_MARGIN covers."""
    F = Fraction
    Av, Bv, uv, vv = sp.symbols("A B u v", positive=True)
    D = 1 + Av ** 2 * uv ** 2 + Bv ** 2 * vv ** 2
    integrand = Av * Bv * D ** sp.Rational(-3, 2)
    check("CR-7", "A d/dA [A B D^(-3/2)] = A B D^(-3/2) (1 - 3 A^2 u^2 / D), D = 1 + A^2 u^2 + B^2 v^2",
          sp.simplify(Av * sp.diff(integrand, Av) - integrand * (1 - 3 * Av ** 2 * uv ** 2 / D)) == 0)

    def omega(a, b):
        return 4 * a * b * mp.elliprj(0, 1 + a * a, 1 + b * b, 1) / 3

    def omega_disk(a, b):  # the section z = 1 in polar coordinates, integrated in r
        def f(t):
            c = a * a * mp.cos(t) ** 2 + b * b * mp.sin(t) ** 2
            return a * b * (1 - 1 / mp.sqrt(1 + c)) / c
        return mp.quad(f, [0, mp.pi / 2, mp.pi, 3 * mp.pi / 2, 2 * mp.pi])

    worst_rep, lo_sens, hi_sens = mp.mpf(0), mp.mpf(1), mp.mpf(0)
    with mp.workdps(30):
        grid = []
        for a in (mp.mpf(2) ** -12, mp.mpf("0.01"), mp.mpf("0.1"), mp.mpf("0.5"), 1, mp.mpf("1.5"), 2,
                  mp.mpf("2.5"), mp.mpf("2.8"), 10, 100, 1000):
            for frac in (mp.mpf(1) / 1000, mp.mpf("0.1"), mp.mpf("0.5"), mp.mpf("0.9"), 1):
                b = a * frac
                if (1 + a * a) * (1 + b * b) <= 9 * 4 ** K["FFE_CR_AGM_REGION_STEPS"]:
                    grid.append((a, b))
        for a, b in grid[::3]:
            worst_rep = max(worst_rep, abs(omega_disk(a, b) / omega(a, b) - 1))
        for a, b in grid:
            for x, y, which in ((a, b, 0), (b, a, 1)):  # the log-derivative in either tangent
                sens = mp.diff(lambda s_: mp.log(omega(x * mp.exp(s_), y) if which == 0 else
                                                 omega(y, x * mp.exp(s_))), 0)
                lo_sens, hi_sens = min(lo_sens, sens), max(hi_sens, sens)
    check("CR-7", "Omega(A, B) is the integral over the unit disk of A B (1 + A^2 u^2 + B^2 v^2)^(-3/2): "
          "within %s of W-2's R_J form on the grid (mpmath)" % mp.nstr(worst_rep, 3),
          worst_rep < mp.mpf(10) ** -20, tool="mpmath")
    check("CR-7", "0 <= d log Omega / d log A, d log Omega / d log B <= %s on a grid of stage (b)'s AGM regions "
          "(measured: %s .. %s; mpmath)" % (sensitivity_claim, mp.nstr(lo_sens, 4), mp.nstr(hi_sens, 4)),
          lo_sens >= 0 and hi_sens <= sensitivity_claim, tool="mpmath")
    rel = F(1, 2 ** 60)
    x = 2 * rel / (1 - rel)  # |log A*/A| + |log B*/B|, each log-derivative at most 1
    check("CR-7", "the data: exp(x) - 1 <= x/(1 - x) <= 2.01 rel for x = 2 rel/(1 - rel), rel <= 2^-60",
          x / (1 - x) <= F(201, 100) * rel)
    eps = K["FFE_DD_OP_ERROR"]
    claim = claim or (lambda n: (K["FFE_AGM_ERROR_QUADRATIC"] * n * n + K["FFE_AGM_ERROR_LINEAR"] * n
                                 + K["FFE_AGM_ERROR_BASE"]) * eps + K["FFE_CR_AGM_ERROR_TAIL"])
    n_max = K["FFE_CR_AGM_MAX_STEPS"]
    # the region (1 + A^2)(1 + B^2) <= 9 * 4^k: R = sqrt of it <= 3 * 2^k, eps_0 = (1 - R)/(1 + R),
    # and the sum is at least 1 + eps_0 = 2/(1 + R) (W-7: |sum of the Q_n, n >= 1| <= |eps_0|)
    worst, first = F(0), None
    for k in range(K["FFE_CR_AGM_REGION_STEPS"] + 1):
        sum_low = F(2, 1 + 3 * 2 ** k)
        bounds = agm_propagation(eps, n_max, K["FFE_CR_AGM_TAIL_BOUND"], K["FFE_AGM_TERM_BOUND"],
                                 K["FFE_CR_AGM_GAP_BOUND"], sum_low)
        first = first or bounds
        worst = max([worst] + [b / (claim(n + 1) * 2 ** k) for n, b in enumerate(bounds)])
    check("CR-7", "the dd AGM: the propagated bound for n = 1..%d steps at eps = %s, on the regions "
          "(1 + A^2)(1 + B^2) <= 9 * 4^k, k = 0..%d, lies below ((%d n^2 + %d n + %d) eps + %s) 2^k "
          "(k = 0, n = 1: %.1f eps, n = %d: %.1f eps; at most %.3f of it)"
          % (n_max, p2(eps), K["FFE_CR_AGM_REGION_STEPS"], K["FFE_AGM_ERROR_QUADRATIC"], K["FFE_AGM_ERROR_LINEAR"],
             K["FFE_AGM_ERROR_BASE"], p2(K["FFE_CR_AGM_ERROR_TAIL"]), float(first[0] / eps), n_max,
             float(first[-1] / eps), float(worst)),
          worst <= 1)
    margin = K["FFE_CR_STOP_MARGIN"]
    check("CR-7", "the stopping and region tests on the hi parts: (1 + 2^-52)^8 (1 - %s) <= 1" % p2(margin),
          (1 + F(1, 2 ** 52)) ** 8 * (1 - margin) <= 1)


def agm_positive_propagation(u, n_max, term_bound, tail_bound, gap_bound):
    """CR-7b's rounding bound of the positive-term AGM (src/cr_stage.c,
    agm_positive_solid_angle) for n = 2..n_max computed eps_j, operations each
    within u. The forward rules are W-8 (d)'s (agm_propagation: a, g, p, P = pp,
    G = ag relatively, eps absolutely within E); 1 + eps = 2P/(P + G) and
    1 - eps = 2G/(P + G) are quotients of positive numbers. Backward, each of
    S_j, D_j is other + t with other in {1, 1 + eps_j, 1 - eps_j} (relatively
    within r_pm) and t = |eps_j| X/2, X in {S_(j+1), D_(j+1)} (within rho): the
    exact T = other + t is at least X/4 (|eps| >= 1/2) or 1/2 (|eps| < 1/2, also
    when the computed sign is not the exact one, |eps| <= E), so E X/2 <= 2 E T,
    |t| <= T and other + |t| <= (1 + 4E) T; hence rho_j <= (1 + u)(1 +
    max(r_pm, rho)(1 + 4E) + 2E(1 + rho) + u(1 + 2E)(1 + rho)) - 1. The start:
    S_N = 1 + eps_N/2 (one rounding) is within E_N/2 + |eps_N eps_(N+1)|/2 of
    the exact S_N = 1 + eps_N S_(N+1)/2 (|S_(N+1) - 1| <= |eps_(N+1)|), with
    |eps~_N| <= term_bound, |eps~_N eps~_(N+1)| <= tail_bound (the tests) and
    |eps~_(N+1)| <= 1 + E_(N+1); S_N >= 1 - term_bound - E_N. Then M and the
    final roundings as agm_propagation."""
    mul = functools.partial(err_mul, u=u)
    quo = functools.partial(err_quo, u=u)
    root = functools.partial(err_root, u=u)
    add = functools.partial(err_add, u=u)
    ra = rg = root(add(u, Fraction(0)))
    rp = Fraction(0)
    E, rpm, rag = [], [], []
    for j in range(n_max):
        rG, rP = mul(ra, rg), mul(rp, rp)
        e0 = (rP + rG) / (2 * (1 - max(rP, rG)))
        E.append(_up(e0 + (1 + e0) * ((1 + u) ** 2 / (1 - u) - 1)))
        rs = add(rP, rG)
        rpm.append(max(quo(rP, rs), quo(rG, rs)))
        rp = _up((1 + max((1 + rp) * (1 + u) - 1, (1 + rG) / (1 - rp) - 1)) * (1 + u) ** 2 - 1)
        ra, rg = add(ra, rg), root(rG)
        rag.append((ra, rg))
    bounds = {}
    for n in range(2, n_max + 1):
        N = n - 2
        prod = tail_bound + term_bound * E[N + 1] + E[N] * (1 + E[N + 1]) + E[N] * E[N + 1]
        low = 1 - term_bound - E[N]
        rho = _up((E[N] / 2 + prod / 2 + u * (1 + term_bound) * (1 + u)) / low)
        for j in range(N - 1, -1, -1):
            e = E[j]
            rho = _up((1 + u) * (1 + max(rpm[j], rho) * (1 + 4 * e) + 2 * e * (1 + rho)
                                 + u * (1 + 2 * e) * (1 + rho)) - 1)
        ra, rg = rag[n - 1]
        d = gap_bound * (1 + ra) / (1 - u) + ra + rg
        rm = (1 + add(ra, rg)) * (1 + (d / (1 - d)) ** 2 / 8) - 1
        bounds[n] = (1 + u) ** 5 * (1 + rho) / (1 - rm) - 1
    return bounds


def cr_agm_positive_checks(claim=None):
    """CR-7b (proofs/cr.md): stage (b)'s AGM beyond CR-7's regions, its sum of
    the Q_n taken backward in positive terms. (i) sympy: the recursions of S_n
    and D_n = 2 - S_n in either sign of eps, and 1 +- eps = 2P/(P + G),
    2G/(P + G). (ii) mpmath at 60 digits: the recursion with the code's stopping
    tests gives W-2's R_J form on wide cones (A to 1e15, B to A) within 2^-105,
    in at most FFE_CR_AGM_POSITIVE_MAX_STEPS steps. (iii) exact rationals:
    agm_positive_propagation at eps = FFE_DD_OP_ERROR lies below (n^3 + 10 n^2 +
    50 n + 60) eps for n = 2..FFE_CR_AGM_POSITIVE_MAX_STEPS (the self-test
    claims (n^2 + 50 n + 60) eps)."""
    F = Fraction
    e, Sv, Pv, Gv = sp.symbols("eps S P G", real=True)
    S_n = 1 + e * Sv / 2
    ok = (sp.expand((1 - e) + e * (2 - Sv) / 2 - (2 - S_n)) == 0          # D_n, eps >= 0
          and sp.expand((1 + e) + (-e) * (2 - Sv) / 2 - S_n) == 0           # S_n, eps < 0
          and sp.expand(1 + (-e) * Sv / 2 - (2 - S_n)) == 0)                # D_n, eps < 0
    epq = (Pv - Gv) / (Pv + Gv)
    ok = ok and sp.simplify(1 + epq - 2 * Pv / (Pv + Gv)) == 0 and sp.simplify(1 - epq - 2 * Gv / (Pv + Gv)) == 0
    check("CR-7b", "S_n = 1 + eps S'/2 = (1 + eps) + |eps| D'/2 (eps < 0), D_n = 2 - S_n = (1 - eps) + eps D'/2 "
          "(eps >= 0) = 1 + |eps| S'/2 (eps < 0), D' = 2 - S'; 1 +- eps = 2P/(P + G), 2G/(P + G)", ok)
    n_max = K["FFE_CR_AGM_POSITIVE_MAX_STEPS"]
    term, tail, gap = K["FFE_AGM_TERM_BOUND"], K["FFE_CR_AGM_TAIL_BOUND"], K["FFE_CR_AGM_GAP_BOUND"]
    worst_rep, most = mp.mpf(0), 0
    with mp.workdps(60):
        term_m, tail_m, gap_m = (mp.mpf(v.numerator) / v.denominator for v in (term, tail, gap))
        for A, B in ((mp.mpf(10) ** 6, 1), (mp.mpf(10) ** 9, mp.mpf(10) ** 6), (mp.mpf(10) ** 15, mp.mpf(10) ** 15),
                     (mp.mpf(10) ** 15, mp.mpf("0.001")), (mp.mpf(10) ** 7, mp.mpf(10) ** 7), (3000, 2000),
                     (mp.mpf(10) ** 12, 5), (mp.mpf(10) ** 9, mp.mpf("0.003"))):
            a, g, p, pp = mp.sqrt(1 + A * A), mp.sqrt(1 + B * B), mp.mpf(1), mp.mpf(1)
            eps, plus, minus, last = [], [], [], None
            for n in range(n_max):
                ag = a * g
                eps.append((pp - ag) / (pp + ag))
                plus.append(2 * pp / (pp + ag))
                minus.append(2 * ag / (pp + ag))
                p = (pp + ag) / (2 * p)
                pp = p * p
                a, g = (a + g) / 2, mp.sqrt(a * g)
                if n >= 1 and abs(eps[n - 1]) <= term_m and abs(eps[n - 1] * eps[n]) <= tail_m and a - g <= gap_m * a:
                    last = n - 1
                    break
            if last is None:
                worst_rep = mp.inf
                continue
            most = max(most, last + 2)
            S, D = 1 + eps[last] / 2, 1 - eps[last] / 2
            for j in range(last - 1, -1, -1):
                if eps[j] >= 0:
                    S, D = 1 + eps[j] * S / 2, minus[j] + eps[j] * D / 2
                else:
                    S, D = plus[j] - eps[j] * D / 2, 1 - eps[j] * S / 2
            om = mp.pi * A * B * S / ((a + g) / 2)
            ref = 4 * A * B * mp.elliprj(0, 1 + A * A, 1 + B * B, 1) / 3
            worst_rep = max(worst_rep, abs(om / ref - 1))
    check("CR-7b", "the backward positive-term sum with the stopping tests gives W-2's R_J form on wide cones "
          "(A to 1e15) within %s <= 2^-105 (the tail |eps_N eps_(N+1)|/2 and M's 2^-107), in at most %d of "
          "FFE_CR_AGM_POSITIVE_MAX_STEPS = %d steps (mpmath, 60 digits)"
          % (mp.nstr(worst_rep, 3), most, n_max), worst_rep <= mp.mpf(2) ** -105 and most <= n_max, tool="mpmath")
    eps_u = K["FFE_DD_OP_ERROR"]
    claim = claim or (lambda n: (((K["FFE_CR_AGM_POSITIVE_ERROR_CUBIC"] * n + K["FFE_CR_AGM_POSITIVE_ERROR_QUADRATIC"])
                                  * n + K["FFE_AGM_ERROR_LINEAR"]) * n + K["FFE_AGM_ERROR_BASE"]) * eps_u)
    bounds = agm_positive_propagation(eps_u, n_max, term, tail, gap)
    worst = max(b / claim(n) for n, b in bounds.items())
    check("CR-7b", "the positive-term dd AGM: the propagated bound for n = 2..%d computed eps_j at eps = %s lies "
          "below (%d n^3 + %d n^2 + %d n + %d) eps (n = 2: %.1f eps, 16: %.0f eps, %d: %.0f eps; at most %.3f of it)"
          % (n_max, p2(eps_u), K["FFE_CR_AGM_POSITIVE_ERROR_CUBIC"], K["FFE_CR_AGM_POSITIVE_ERROR_QUADRATIC"],
             K["FFE_AGM_ERROR_LINEAR"], K["FFE_AGM_ERROR_BASE"], float(bounds[2] / eps_u), float(bounds[16] / eps_u),
             n_max, float(bounds[n_max] / eps_u), float(worst)),
          worst <= 1, tool="fractions")


def carlson_rounding_checks(claim=None):
    """W-8 (c), Carlson's duplication in solid_angle.c (carlson_rj0 with
    x = 0, y = fl(1 + fl(B^2)), z = fl(1 + fl(A^2)), p = 1, delta =
    fl(fl(A^2) fl(B^2))), by the same rigorous propagation as W-8 (d): every
    quantity of the duplication is positive, so each carries a relative error
    bound against the exact algorithm on the exact arguments; R_C(1, 1 + e)
    has |d log R_C / d log e| <= 1/2 (proved below) and is evaluated within 4u
    (glibc's atan within 1 ulp, its documented bound, one square root, one
    division; the series branch within 3u + 2^-53.4); the final series in the
    normalized deviations, |X| <= 2^-10 at the stopping test, carries absolute
    errors; its truncation is Carlson's 3 r^6 / (1 - r)^(3/2) (1995), which
    mpmath confirms on random deviation vectors. The bound for m steps must lie
    below carlson_error(m) = (40 m + 130) u + 2^-58 for m = 0..200 (the loop's
    bound). The self-test claims (10 m + 20) u + 2^-58."""
    F = Fraction
    sv = sp.symbols("s", positive=True)
    # R_C(1, 1 + s^2) = atan(s)/s: d log R_C / d log t = (s/((1 + s^2) atan s) - 1)/2 in [-1/2, 0]
    # because 0 < s/(1 + s^2) <= atan s: g = atan s - s/(1 + s^2) has g(0) = 0, g' = 2 s^2/(1 + s^2)^2 >= 0
    g = sp.atan(sv) - sv / (1 + sv ** 2)
    check("W-8", "R_C sensitivity: atan s - s/(1 + s^2) vanishes at 0 with derivative 2 s^2/(1 + s^2)^2 >= 0, "
          "so |d log R_C(1, 1 + e) / d log e| <= 1/2",
          g.subs(sv, 0) == 0 and sp.simplify(sp.diff(g, sv) - 2 * sv ** 2 / (1 + sv ** 2) ** 2) == 0)
    # Carlson's truncation bound against mpmath at the largest normalized deviation 2^-10
    rng = __import__("random").Random(5)
    worst_rem = mp.mpf(0)
    with mp.workdps(50):
        r0 = K.mp("FFE_RJ_DEVIATION_BOUND")
        for _ in range(300):
            v = [mp.mpf(rng.uniform(-1, 1)) for _ in range(3)]
            scale = r0 / max(abs(v[0]), abs(v[1]), abs(v[2]), abs(-(v[0] + v[1] + v[2]) / 2))
            X, Y, Z = (t * scale for t in v)
            P = -(X + Y + Z) / 2
            e2 = X * Y + X * Z + Y * Z - 3 * P * P
            e3 = X * Y * Z + 2 * e2 * P + 4 * P ** 3
            e4 = (2 * X * Y * Z + e2 * P + 3 * P ** 3) * P
            e5 = X * Y * Z * P * P
            series = 1 - 3 * e2 / 14 + e3 / 6 + 9 * e2 * e2 / 88 - 3 * e4 / 22 - 9 * e2 * e3 / 52 + 3 * e5 / 26
            worst_rem = max(worst_rem, abs(series / mp.elliprj(1 - X, 1 - Y, 1 - Z, 1 - P) - 1))
        carlson_bound = 3 * r0 ** 6 / (1 - r0) ** 1.5
    check("W-8", "R_J's fifth-order series at max |X| = 2^-10: remainder %s <= Carlson's 3 r^6/(1 - r)^(3/2) = %s "
          "< 2^-58 (300 random deviation vectors, mpmath)" % (mp.nstr(worst_rem, 3), mp.nstr(carlson_bound, 3)),
          worst_rem <= carlson_bound < mp.mpf(2) ** -58, tool="mpmath")
    u, mul, quo, add = U, err_mul, err_quo, err_add
    claim = claim or (lambda m: (K["FFE_CARLSON_ERROR_PER_STEP"] * m + K["FFE_CARLSON_ERROR_BASE"]) * u
                      + K["FFE_CARLSON_ERROR_TAIL"])
    m_max = K["FFE_CARLSON_MAX_STEPS"]
    worst, bounds = F(0), []
    r_arg0 = {"x": F(0), "y": add(u, F(0)), "z": add(u, F(0)), "p": F(0)}
    r_a0 = quo(add(add(r_arg0["y"], r_arg0["z"]), F(0)), F(0))   # fl(fl(fl(y + z) + 2p)/5)
    for steps, r_arg, r_a, r_sum in _carlson_steps(r_arg0, r_a0, mul(u, u), m_max):
        r_inv = quo(F(0), r_a)
        # (the series and the final products, for a loop that stops after this step:)
        # the stopping test 4^-m dev <= 2^-10 a on computed values: the exact normalized
        # deviation is at most r_norm; a0 <= dev (x = 0) and y0, z0, p0 <= 2 dev
        r_norm = K["FFE_RJ_DEVIATION_BOUND"] * (1 + r_a) / (1 - 2 * (r_a0 + r_arg["y"]) - u)
        dX = r_norm * ((r_a0 + 2 * add(u, F(0))) * (1 + u) * (1 + r_inv) + u * (1 + r_inv) + r_inv) * 2
        total = (1 + u) ** 4 * (1 + _carlson_final(r_norm, dX, r_a, r_sum)) - 1  # fl(fl(fl(4/3) A) B) rj
        bounds.append(total)
        worst = max(worst, total / claim(steps))
    check("W-8", "(c) Carlson: the propagated bound for m = 0..%d steps (FFE_CARLSON_MAX_STEPS) lies below "
          "carlson_error(m) = (%d m + %d) u + %s (m = 0: %.1f u, 10: %.1f u, 50: %.1f u, %d: %.1f u; at most %.3f "
          "of the code's)" % tuple([m_max, K["FFE_CARLSON_ERROR_PER_STEP"], K["FFE_CARLSON_ERROR_BASE"],
                                   p2(K["FFE_CARLSON_ERROR_TAIL"])]
                                  + [float(bounds[min(k, m_max)] / u) for k in (0, 10, 50)]
                                  + [m_max, float(bounds[-1] / u), float(worst)]), worst <= 1)


def _carlson_steps(r_arg, r_a0, r_delta, m_max):
    """W-8's propagation through Carlson's duplication loop (src/solid_angle.c,
    ffei_carlson_rj): relative error bounds of every positive quantity, from
    those of the arguments (r_arg), of a0 and of delta; yields (m, r_arg, r_a,
    r_sum) after m = 0..m_max steps."""
    u, mul, quo, root, add = U, err_mul, err_quo, err_root, err_add
    rc_eval = (1 + u / (1 - u)) * (1 + 2 * u) * (1 + u) - 1        # atan branch; the series' 3u + 2^-53.4 is less
    r_a, r_sum = r_a0, Fraction(0)
    for steps in range(0, m_max + 1):
        if steps > 0:  # one more duplication step
            rs = {k: root(v) for k, v in r_arg.items()}
            r_lambda = add(add(mul(rs["x"], rs["y"]), mul(rs["x"], rs["z"])), mul(rs["y"], rs["z"]))
            r_d = mul(mul(add(rs["p"], rs["x"]), add(rs["p"], rs["y"])), add(rs["p"], rs["z"]))
            r_e = quo(r_delta, mul(r_d, r_d))                 # scale^3 delta exact (a power of 2 times delta)
            x_ = r_e / (2 * (1 - r_e))                        # |log e~ - log e| <= r_e/(1 - r_e), halved
            r_rc = _up((1 + x_ / (1 - x_)) * (1 + rc_eval) - 1)
            r_sum = add(r_sum, quo(r_rc, r_d))                # sum += fl(scale rc / d), positive terms
            r_arg = {k: add(v, r_lambda) for k, v in r_arg.items()}   # v = fl(v + lambda)/4
            r_a = add(r_a, r_lambda)
        yield steps, r_arg, r_a, r_sum


def _carlson_final(r_norm, dX, r_a, r_sum):
    """W-8's bound of R_J after the loop stops (both argument sets): the fifth-order
    series at normalized deviations within r_norm, each computed within dX
    (absolute), scale series / fl(a sqrt a) + 6 sum, and Carlson's truncation."""
    u, mul, quo, root, add = U, err_mul, err_quo, err_root, err_add
    F = Fraction
    # the series: six additions near 1, its terms below 2^-15 in sum, its gradient below 8 r_norm
    d_series = 6 * u * (1 + F(1, 2 ** 15)) + 20 * u * F(1, 2 ** 15) + 8 * r_norm * dX
    r_series = d_series / (1 - F(1, 2 ** 15))
    r_part1 = quo(r_series, mul(r_a, root(r_a)))          # scale series / fl(a sqrt a)
    r_part2 = (1 + r_sum) * (1 + u) - 1                   # 6 sum
    r_rj = add(r_part1, r_part2)
    trunc = F(3) * r_norm ** 6 / (1 - r_norm) ** 2        # (1 - r)^(3/2) >= (1 - r)^2
    return (1 + r_rj) * (1 + trunc) - 1


def carlson_shifted_rounding_checks(claim=None):
    """W-8 (c) for the sampler's shifted arguments (proofs/sampling.md SA-6):
    ffei_carlson_rj(omega, fl(fl(1 + fl(a^2)) + omega), fl(fl(1 + fl(b^2)) +
    omega), fl(1 + omega), fl(fl(a^2) fl(b^2))) against R_J at omega and the
    exact shifted arguments, by the same propagation as carlson_rounding_checks
    (every quantity positive), with x = omega > 0: one more addition in a0, and
    the normalized deviations bounded without W-8's x = 0 relation a0 <= dev.
    For the exact algorithm the arguments keep their order x <= p <= z <= y,
    x_m grows (x_(m+1) - x_m = (lambda_m - 3 x_m)/4 >= 0) and a_m - x_m =
    4^-m (a0 - x0), so with inv = 4^-m/a_m: x0 inv <= 4^-m <= 1, a0 inv <= 1 +
    |X| and v0 inv <= 1 + 2 r_norm for every argument v. The bound for m steps
    must lie below carlson_error(m) for m = 0..FFE_CARLSON_MAX_STEPS (no final
    products: SA-6 counts the quotient by R_J(0, alpha, beta, 1) in its 16 u).
    The self-test claims (10 m + 20) u + 2^-58."""
    F = Fraction
    u, mul, quo, add = U, err_mul, err_quo, err_add
    claim = claim or (lambda m: (K["FFE_CARLSON_ERROR_PER_STEP"] * m + K["FFE_CARLSON_ERROR_BASE"]) * u
                      + K["FFE_CARLSON_ERROR_TAIL"])
    m_max = K["FFE_CARLSON_MAX_STEPS"]
    r_alpha = add(u, F(0))                                   # fl(1 + fl(a^2))
    r_arg0 = {"x": F(0), "y": add(r_alpha, F(0)), "z": add(r_alpha, F(0)), "p": add(F(0), F(0))}
    # a0 = fl(fl(fl(fl(x + y) + z) + 2 p)/5)
    r_a0 = quo(add(add(add(r_arg0["x"], r_arg0["y"]), r_arg0["z"]), r_arg0["p"]), F(0))
    r_max = max(r_arg0.values())
    worst, bounds = F(0), []
    for steps, r_arg, r_a, r_sum in _carlson_steps(r_arg0, r_a0, mul(u, u), m_max):
        r_inv = quo(F(0), r_a)
        # the exact normalized deviation, given the computed test 4^-m fl(dev) <= 2^-10 fl(a):
        # |fl(a0~ - v~) - (a0 - v)| <= (r_a0 a0 + r_v v)(1 + u) + u |a0 - v|, normalized by 4^m a_m
        e_dev = r_a0 + r_max
        r_norm = ((K["FFE_RJ_DEVIATION_BOUND"] * (1 + r_a) * (1 + u) / (1 - u) + e_dev * (1 + u))
                  / (1 - (r_a0 + 2 * r_max) * (1 + u) - u))
        # the computed deviations X, Y, Z = fl(fl(a0~ - v~) inv~): absolute errors at most dXv; P =
        # -fl(fl(X + Y) + Z)/2 within 1.5 dXv + 1.5 u (3 r_norm)(1 + u)/2 <= 2 dXv (dXv >= 3 u r_norm)
        dXv = (((r_a0 * (1 + r_norm) + r_max * (1 + 2 * r_norm)) * (1 + u) + u * r_norm) * (1 + r_inv) * (1 + u)
               + r_norm * ((1 + r_inv) * (1 + u) - 1))
        assert dXv >= 3 * u * r_norm * (1 + u)
        dX = 2 * dXv
        total = _carlson_final(r_norm, dX, r_a, r_sum)
        bounds.append(total)
        worst = max(worst, total / claim(steps))
    check("W-8", "(c) Carlson with the sampler's shifted arguments (x = omega > 0, SA-6): the propagated bound for "
          "m = 0..%d steps lies below carlson_error(m) (m = 0: %.1f u, 10: %.1f u, 50: %.1f u; at most %.3f of "
          "the code's)" % (m_max, float(bounds[0] / u), float(bounds[10] / u), float(bounds[50] / u), float(worst)),
          worst <= 1)


U = Fraction(1, 2 ** 53)


def _up(r):
    """r rounded up to a multiple of 2^-300 (keeps the rationals of long
    propagations small; every rule below is increasing in its inputs, so a
    bound stays a bound)."""
    return Fraction(-((-r.numerator * 2 ** 300) // r.denominator), 2 ** 300)


# Rigorous propagation rules for relative error bounds r >= 0 (x~ = x (1 + t), |t| <= r),
# each followed by the operation's own rounding (1 + delta), |delta| <= U: the shared
# machinery of agm_rounding_checks and carlson_rounding_checks (W-8).
def err_mul(*rs, u=U):
    """a product, rounded (u: the unit of one operation; U for binary64)"""
    out = 1 + u
    for r in rs:
        out *= 1 + r
    return _up(out - 1)


def err_quo(r1, r2, u=U):
    """a quotient, rounded"""
    return _up((1 + r1) * (1 + u) / (1 - r2) - 1)


def err_root(r1, u=U):
    """a square root, rounded (R-sqrt: |sqrt(1 + t) - 1| <= r/(2 - r))"""
    return _up((1 + r1 / (2 - r1)) * (1 + u) - 1)


def err_add(*rs, u=U):
    """a sum of positive terms, rounded"""
    return _up((1 + max(rs)) * (1 + u) - 1)


def certify_checks(rule_shift=0, widen=None, power=2):
    """C-1, C-3, C-5 (proofs/certify.md). rule_shift, widen and power make the
    statements wrong for the self-test: the counting rule shifted by one, the
    outward step 2^-53 instead of 2^-51, the scaling exponent 1 instead of 2."""
    import random
    rng = random.Random(1)
    widen = float(K["FFE_OUTWARD_REL"]) if widen is None else widen
    step = float(K["FFE_OUTWARD_ABS"])
    # C-1: N(mu) = n_D(mu) + [f(mu) < 0] on exact rational data (eigenvalues by
    # sympy's exact real-root isolation), zero weights and equal poles included
    bad = 0
    for trial in range(60):
        q = lambda: sp.Rational(rng.randint(-9, 9), rng.randint(1, 5))
        dd = [sp.Rational(rng.randint(1, 9), rng.randint(1, 3)) for _ in range(2)]
        dd.sort(reverse=True)
        if trial % 5 == 0:
            dd[1] = dd[0]
        cc = [q(), q() if trial % 7 else 0, q() or 1]
        Pn = sp.diag(dd[0], dd[1], 0) - sp.Matrix(cc) * sp.Matrix(cc).T
        lam = sp.symbols("lam")
        roots = sp.Poly((Pn - lam * sp.eye(3)).det(), lam).real_roots()
        for _ in range(6):
            m_ = sp.Rational(rng.randint(-40, 40), rng.randint(1, 7))
            if m_ in (dd[0], dd[1], 0):
                continue
            fv = 1 - sum(ci ** 2 / (di - m_) for ci, di in zip(cc, dd + [0]))
            if fv == 0:
                continue
            n_d = sum(1 for di in dd + [0] if di < m_)
            predicted = n_d + (1 if fv < 0 else 0) + rule_shift * (1 if fv > 0 else 0)
            actual = sum(1 for r in roots if r < m_)
            bad += predicted != actual
    check("C-1", "eigenvalues below mu = #poles below mu + [f(mu) < 0] (360 exact rational cases)",
          bad == 0)
    # C-3: down(fl(r)) <= r <= up(fl(r)) for exact rationals r near and across
    # doubles, subnormals included (Fraction: exact)
    def down(v):
        return v - (abs(v) * widen + step)
    def up(v):
        return v + (abs(v) * widen + step)
    bad = 0
    for k in range(20000):
        e = rng.choice([0, -3, 40, -1000, -1022, -1060, -1074, 1000])
        v = rng.uniform(1, 2) * 2.0 ** e * rng.choice([1, -1])
        frac = Fraction(rng.randint(-2 ** 20, 2 ** 20), 2 ** 21)  # within half an ulp
        ulp = Fraction(math.ulp(v))
        r = Fraction(v) + frac * ulp
        x_ = float(r)
        bad += not (Fraction(down(x_)) <= r <= Fraction(up(x_)))
    check("C-3", "down(fl(r)) <= r <= up(fl(r)) on 20000 exact rationals (normal and subnormal)",
          bad == 0)
    # C-5: Omega(s A, s B) <= s^2 Omega(A, B) for s >= 1 (and >= for s <= 1)
    om = lambda A, B: 4 * A * B / 3 * mp.elliprj(0, 1 + A ** 2, 1 + B ** 2, 1)
    worst = mp.mpf(-1)
    with mp.workdps(30):
        for A in (mp.mpf("1e-3"), mp.mpf("0.5"), mp.mpf(2), mp.mpf(50)):
            for ratio in (mp.mpf(1), mp.mpf("0.3"), mp.mpf("1e-4")):
                for s_ in (mp.mpf("1.001"), mp.mpf("1.5"), mp.mpf(3), mp.mpf("0.999"), mp.mpf("0.4")):
                    B = A * ratio
                    lhs, rhs = om(s_ * A, s_ * B), s_ ** power * om(A, B)
                    worst = max(worst, (lhs - rhs) if s_ > 1 else (rhs - lhs))
    check("C-5", "Omega(sR) <= s^2 Omega(R) for s > 1, >= for s < 1 (60 grid points)",
          worst <= 0, tool="mpmath")


# src/dd.h, operation by operation (binary64 by Python floats, fma exact in
# rationals and rounded once), on dd pairs (hi, lo): dd_emul_fast is Fast2Sum,
# the others are named as in src/dd.h and src/eft.h
def dd_emul_fma(a, b, c_):
    return float(Fraction(a) * Fraction(b) + Fraction(c_))  # exact, rounded once


def dd_emul_two_sum(a, b):
    s_ = a + b
    bb = s_ - a
    return s_, (a - (s_ - bb)) + (b - bb)


def dd_emul_fast(a, b):
    h = a + b
    return h, b - (h - a)


def dd_emul_two_prod(a, b):
    p_ = a * b
    return p_, dd_emul_fma(a, b, -p_)


def dd_emul_add(x_, y_):
    s_, e = dd_emul_two_sum(x_[0], y_[0])
    t, f = dd_emul_two_sum(x_[1], y_[1])
    v = dd_emul_fast(s_, e + t)
    return dd_emul_fast(v[0], f + v[1])


def dd_emul_add_d(x_, y_):
    s_, e = dd_emul_two_sum(x_[0], y_)
    return dd_emul_fast(s_, x_[1] + e)


def dd_emul_mul(x_, y_):
    p_, e = dd_emul_two_prod(x_[0], y_[0])
    t = dd_emul_fma(x_[1], y_[0], x_[0] * y_[1])
    return dd_emul_fast(p_, e + t)


def dd_emul_div(x_, y_):
    q_ = x_[0] / y_[0]
    r = dd_emul_mul(y_, (q_, 0.0))
    d_ = (x_[0] - r[0]) + (x_[1] - r[1])
    return dd_emul_fast(q_, d_ / y_[0])


def dd_emul_sqrt(x_):
    s_ = math.sqrt(x_[0])
    p_, e = dd_emul_two_prod(s_, s_)
    r = (x_[0] - p_) - e + x_[1]
    return dd_emul_fast(s_, r / (2.0 * s_))


DD_EMULATION = (dd_emul_fma, dd_emul_two_sum, dd_emul_fast, dd_emul_two_prod, dd_emul_add, dd_emul_add_d,
                dd_emul_mul, dd_emul_div, dd_emul_sqrt)


def cr_checks(op_claim=None, half_gap=Fraction(1, 2), data_claim=4):
    """CR-1, CR-2, CR-5 (proofs/cr.md). op_claim, half_gap and data_claim make
    the statements wrong for the self-test: an operation bound of 2u^2, the
    decision rule with the whole gap instead of half of it, the second-order
    coefficient 0."""
    import random
    rng = random.Random(20)
    eps = K["FFE_DD_OP_ERROR"]
    measured = Fraction(16, 2 ** 106) if op_claim is None else op_claim  # 16 u^2, half of eps
    U2 = Fraction(1, 2 ** 106)

    fma, two_sum, fast, two_prod, add, add_d, mul, div, sqrt_ = DD_EMULATION

    def rand_dd(scale=0):
        h = rng.uniform(1, 2) * 2.0 ** rng.randint(-60 + scale, 60 + scale) * rng.choice([1, -1])
        lo = float(Fraction(h) * Fraction(rng.randint(-2 ** 52, 2 ** 52), 2 ** 106))
        return fast(h, lo)

    def val(v):
        return Fraction(v[0]) + Fraction(v[1])

    worst = {"add": 0, "add_d": 0, "mul": 0, "div": 0, "sqrt": 0}
    normalized = True
    for k in range(4000):
        x_, y_ = rand_dd(), rand_dd()
        if k % 3 == 0:  # cancellation: y close to -x
            y_ = fast(-x_[0] * (1 + rng.choice([0, 2.0 ** -52, 2.0 ** -30, 2.0 ** -10])),
                      float(Fraction(x_[0]) * Fraction(rng.randint(-2 ** 52, 2 ** 52), 2 ** 106)))
        cases = (("add", add(x_, y_), val(x_) + val(y_)),
                 ("add_d", add_d(x_, y_[0]), val(x_) + Fraction(y_[0])),
                 ("mul", mul(x_, y_), val(x_) * val(y_)),
                 ("div", div(x_, y_), val(x_) / val(y_)))
        xs = (abs(x_[0]), abs(x_[1]) if abs(x_[1]) <= math.ulp(abs(x_[0])) / 2 else 0.0)
        xs = fast(*xs)
        r = sqrt_(xs)
        for name, got, exact in cases:
            if exact != 0:
                worst[name] = max(worst[name], abs(val(got) - exact) / abs(exact))
            normalized &= got[0] == got[0] + got[1]
        # sqrt: |r^2 - x| / x relative error of r is about half of it; bounded exactly:
        # |r - sqrt(x)| / sqrt(x) <= |r^2 - x| / (x (1 + r/sqrt(x))) <= |r^2 - x| / x
        vx = val(xs)
        worst["sqrt"] = max(worst["sqrt"], abs(val(r) ** 2 - vx) / vx)
        normalized &= r[0] == r[0] + r[1]
    check("CR-2", "dd sum, sum with a double, product, quotient, square root of src/dd.h within "
          "16 u^2 on 4000 random and cancelling operands (max %s u^2), results normalized; "
          "FFE_DD_OP_ERROR = %s >= 2 x 16 u^2"
          % (", ".join("%s %.2f" % (n, float(w / U2)) for n, w in sorted(worst.items())), p2(eps)),
          all(w <= measured for w in worst.values()) and normalized and eps >= 2 * Fraction(16, 2 ** 106),
          tool="fractions")

    # CR-2's range: a product or quotient of up to three magnitudes in
    # [min, max] has error terms (>= 2^-106 of it) in the normal range, and
    # does not overflow
    lo_mag, hi_mag = K["FFE_DD_MIN_MAGNITUDE"], K["FFE_DD_MAX_MAGNITUDE"]
    check("CR-2", "range: (%s)^3 * 2^-106 >= 2^-1022 (error terms normal), (%s)^3 <= 2^900"
          % (p2(lo_mag), p2(hi_mag)),
          lo_mag ** 3 * Fraction(1, 2 ** 106) >= Fraction(1, 2 ** 1022) and hi_mag ** 3 <= 2 ** 900,
          tool="fractions")

    # CR-6: pi as a double-double
    with mp.workdps(60):
        pi_err = abs(mp.pi - mp.mpf(K["FFE_PI"].numerator) / K["FFE_PI"].denominator
                     - mp.mpf(K["FFE_PI_LO"].numerator) / K["FFE_PI_LO"].denominator) / mp.pi
        check("CR-6", "|pi - (FFE_PI + FFE_PI_LO)| / pi = 2^%.2f < 2^-109" % float(mp.log(pi_err, 2)),
              pi_err < mp.mpf(2) ** -109, tool="mpmath")

    # CR-1: rounds_to_hi's rule, on dd values near midpoints: when it accepts,
    # both ends v - R, v + R round to hi (exact rationals, round to nearest even)
    def rounds_to_hi(v, rad):
        hi, lo = v
        up_half = float(half_gap * Fraction(math.nextafter(hi, math.inf) - hi))
        down_half = float(half_gap * Fraction(hi - math.nextafter(hi, 0.0)))
        r = rad * (1.0 + 2.0 ** -50)
        return lo + r < up_half * (1.0 - 2.0 ** -50) and r - lo < down_half * (1.0 - 2.0 ** -50)

    bad = accepted = 0
    for k in range(20000):
        hi = rng.uniform(1, 2) * 2.0 ** rng.randint(-30, 30)
        if k % 4 == 0:
            hi = 2.0 ** rng.randint(-30, 30)  # a power of two: unequal gaps
        ulp_ = Fraction(math.ulp(hi))
        lo = float(ulp_ * Fraction(rng.randint(-2 ** 20, 2 ** 20), 2 ** 21))
        v = fast(hi, lo)
        rad = float(ulp_ * Fraction(rng.randint(0, 2 ** 20), 2 ** 22))
        if rounds_to_hi(v, rad):
            accepted += 1
            for end in (val(v) - Fraction(rad), val(v) + Fraction(rad)):
                bad += float(end) != v[0]
    check("CR-1", "a dd ball accepted by rounds_to_hi rounds to its hi part at both ends "
          "(%d of 20000 near-midpoint cases accepted, exact rationals)" % accepted, bad == 0 and accepted > 0,
          tool="fractions")

    # CR-5: (1 + l)^(3/2)/(1 - r) - 1 and 1 - (1 - l)^(3/2)/(1 + r) below
    # 1.5 l + r + 4 (l + r)^2 for l, r in [0, 1/4] (mpmath on a grid, 30 digits)
    worst5 = mp.mpf(-1)
    with mp.workdps(30):
        for i in range(41):
            for j in range(41):
                l_ = mp.mpf(i) / 160 if i < 40 else mp.mpf(2) ** -60
                r_ = mp.mpf(j) / 160 if j < 40 else mp.mpf(2) ** -60
                bound = 1.5 * l_ + r_ + data_claim * (l_ + r_) ** 2
                up_ = (1 + l_) ** 1.5 / (1 - r_) - 1
                dn_ = 1 - (1 - l_) ** 1.5 / (1 + r_)
                worst5 = max(worst5, up_ - bound, dn_ - bound)
    check("CR-5", "|(1 +- l)^(3/2)/(1 -+ r) - 1| <= 1.5 l + r + 4 (l + r)^2 for l, r in [0, 1/4] "
          "(1681 grid points)", worst5 <= 0, tool="mpmath")


def slope_replay(ws, den, den_abs, den_rad, f_hi_part, rad, x_abs, x_q, direction=1.0, newton_claim=1,
                 from_start=False):
    """CR-4b's steps 1.-4. and 6. as slope_from_distances in src/cr_stage.c
    computes them (binary64 by Python floats; the weights exact doubles), from
    the distances den (hi parts), their bounds den_abs and radii den_rad, f's
    hi part and radius at the point x (|x.hi| = x_abs, exact value x_q; mu, or
    CR-4c's t with direction -1). None if the enclosure is not accepted, else
    (h, the interval Newton step's new point, exact, and its half-width h2).
    from_start: the code's newton = 2 (CR-4b 7.), the width checked only on
    the enclosure returned (h2's when it narrows, else h)."""
    reach, margin, widest = (float(K["FFE_CR_SLOPE_REACH"]), float(K["FFE_CR_SLOPE_MARGIN"]),
                             float(K["FFE_CR_SLOPE_WIDEST"]))
    e_, i_ = float(K["FFE_DD_OP_ERROR"]), float(K["FFE_RADIUS_INFLATION"])
    nearest, slope = math.inf, 0.0
    for wv, v, a, r in zip(ws, den, den_abs, den_rad):
        dist_lo = (a - r) * (1.0 - 2.0 ** -50)
        dist_up = (abs(v) * (1.0 + 2.0 ** -52) + r) * (1.0 + 2.0 ** -50)
        nearest = min(nearest, dist_lo)
        w_lo = wv * (1.0 - 2.0 ** -52) - 0.0
        term = (w_lo / dist_up) / dist_up if w_lo >= 2.0 ** -900 else 0.0
        if term >= 2.0 ** -1000:
            slope += term
    m = slope * margin
    phi = (abs(f_hi_part) * (1.0 + 2.0 ** -52) + rad) * i_  # as the code: |f.hi| up, plus the radius
    h = phi / m * i_
    rel = h / (x_abs * (1.0 - 2.0 ** -52)) * i_
    if not (h <= reach * nearest and (from_start or rel <= widest)):
        return None
    # 6.: the interval Newton step, as the code computes it (the weights exact)
    lo_sum = up_sum = 0.0
    for wv, v, a, r in zip(ws, den, den_abs, den_rad):
        dist_lo = (a - r) * (1.0 - 2.0 ** -50)
        dist_up = (abs(v) * (1.0 + 2.0 ** -52) + r) * (1.0 + 2.0 ** -50)
        up, low = dist_up + h, dist_lo - h
        w_lo = wv * (1.0 - 2.0 ** -52) - 0.0
        t_lo = (w_lo / up) / up if w_lo >= 2.0 ** -900 else 0.0
        lo_sum += t_lo if t_lo >= 2.0 ** -1000 else 0.0
        t_up = ((wv * (1.0 + 2.0 ** -52) + 0.0) / low) / low
        up_sum += t_up if t_up >= 2.0 ** -1000 else 2.0 ** -999
    m2, big_m2 = lo_sum * (1.0 - 2.0 ** -48) * newton_claim, up_sum * (1.0 + 2.0 ** -48)
    f_rad = (abs(f_hi_part) * 2.0 ** -52 + rad) * (1.0 + 2.0 ** -50)
    f_lo, f_hi = f_hi_part - f_rad, f_hi_part + f_rad
    if f_lo > 0:
        a, b = f_lo / big_m2, f_hi / m2
    elif f_hi < 0:
        a, b = f_lo / m2, f_hi / big_m2
    else:
        a, b = f_lo / m2, f_hi / m2
    a -= abs(a) * 2.0 ** -50
    b += abs(b) * 2.0 ** -50
    step = 0.5 * (a + b)
    mid_q = x_q + Fraction(direction * step)  # the code's dd_add_d, within eps of this; eps is in h2
    h2 = (0.5 * (b - a) + abs(step) * 2.0 ** -52 + e_ * abs(float(mid_q)) * (1.0 + 2.0 ** -49)) * i_
    if from_start:
        final = h2 / (abs(float(mid_q)) * (1.0 - 2.0 ** -52)) * i_ if h2 < h else rel
        if not final <= widest:
            return None
    return h, mid_q, h2


def cr_shifted_checks(samples=300, direction=-1.0):
    """CR-4c (proofs/cr.md): the near circles' lambda1 enclosed in the shifted
    variable t = d_k - mu. On random secular problems with poles 1 - l2/l1 =
    2^-20 .. 2^-56 apart and t a dd up to 2^-60 relatively (or a few units of
    its last place) off the exact distance of the major root to its nearest
    pole, the code's steps in binary64 (shifted_distances: delta_i and
    den_i = delta_i + t by src/dd.h's sum, as DD_EMULATION replays it;
    plain_value's dd evaluation and radius; slope_from_distances by
    slope_replay): (a) each den_i within den_rad of the exact d_i - mu, in
    exact rationals; (b) every accepted enclosure [t - h, t + h] and the
    interval Newton step's [t' - h2, t' + h2] bracket the exact root's t (F
    increases in t). The self-test's direction = +1 moves t the wrong way."""
    import random
    rng = random.Random(43)
    e_, i_ = float(K["FFE_DD_OP_ERROR"]), float(K["FFE_RADIUS_INFLATION"])
    add, div = dd_emul_add, dd_emul_div

    def F(ws, ds, mu):
        return 1 - sum(Fraction(w) / (Fraction(d) - mu) for w, d in zip(ws, ds))

    accepted = bad = tighter = bad2 = den_bad = best_rel = 0
    for n in range(samples):
        a1 = rng.uniform(0.2, 1.0)
        a2 = a1 * (1 - rng.uniform(1, 2) * 2.0 ** -rng.randint(20, 56))
        if not a2 < a1:
            continue
        ws = [rng.uniform(0.01, 1) ** 2 * 10.0 ** rng.randint(-4, 0) for _ in range(3)]
        ds = [a1, a2, 0.0]
        lo_, hi_ = Fraction(a2), Fraction(a1)  # the major root, in (a2, a1)
        width = (hi_ - lo_) * Fraction(1, 2 ** 140)
        while hi_ - lo_ > width:
            mid = (lo_ + hi_) / 2
            if F(ws, ds, mid) > 0:
                lo_ = mid
            else:
                hi_ = mid
        lam = lo_
        k = 0 if Fraction(a1) - lam <= lam - Fraction(a2) else 1
        t_exact = Fraction(ds[k]) - lam
        target = t_exact * (1 + Fraction(rng.choice((-1, 1)), 2 ** rng.randint(60, 104))) if n % 2 else t_exact
        th = float(target)
        tl = float(target - Fraction(th))
        for _ in range(rng.randint(0, 8)):
            tl = math.nextafter(tl, math.inf if n % 4 < 2 else -math.inf)
        t = (th, tl)
        t_q = Fraction(th) + Fraction(tl)
        # shifted_distances, as the code computes them
        den, den_abs, den_rad = [], [], []
        for i, d in enumerate(ds):
            if i == k:
                v, r = t, 0.0
            else:
                delta = (-ds[k], 0.0) if d == 0.0 else add((d, 0.0), (-ds[k], 0.0))
                delta_rad = 0.0 if d == 0.0 else e_ * (abs(delta[0]) * (1.0 + 2.0 ** -52)) * i_
                v = add(delta, t)
                r = (delta_rad + e_ * (abs(v[0]) * (1.0 + 2.0 ** -52))) * i_
            den.append(v)
            den_abs.append(abs(v[0]) * (1.0 - 2.0 ** -52))
            den_rad.append(r)
            exact = Fraction(d) - (Fraction(ds[k]) - t_q)
            den_bad += abs(exact - Fraction(v[0]) - Fraction(v[1])) > Fraction(r)
        if not all(r < 0.5 * a for r, a in zip(den_rad, den_abs)) or sum(v[0] < 0 for v in den) != 2:
            continue
        # plain_value in dd with its radius (the weights exact doubles)
        f, rad, abs_sum = (1.0, 0.0), 0.0, 0.0
        for w, v, a, r in zip(ws, den, den_abs, den_rad):
            term = div((w, 0.0), v)
            at = abs(term[0]) * (1.0 + 2.0 ** -52)
            rel_den = r / a
            rad += (0.0 + (w * (1.0 + 2.0 ** -52)) * rel_den) / (a * (1.0 - rel_den)) + e_ * at
            abs_sum += at
            f = add(f, (-term[0], -term[1]))
        rad = (rad + 3.0 * e_ * (1.0 + abs_sum) * (1.0 + 2.0 ** -50)) * i_
        got = slope_replay(ws, [v[0] for v in den], den_abs, den_rad, f[0], rad, abs(th), t_q, direction)
        if got is None:
            continue
        h, mid_q, h2 = got

        def Ft(tv):
            return F(ws, ds, Fraction(ds[k]) - tv)

        accepted += 1
        bad += not (Ft(t_q - Fraction(h)) <= 0 <= Ft(t_q + Fraction(h)))
        if h2 < h:
            tighter += 1
            bad2 += not (Ft(mid_q - Fraction(h2)) <= 0 <= Ft(mid_q + Fraction(h2)))
            best_rel = max(best_rel, float(Fraction(h2) / abs(t_exact)))
    check("CR-4c", "shifted_distances on %d near-circle secular problems (poles 2^-20 .. 2^-56 apart): every den_i "
          "within den_rad of the exact d_i - mu (%d violations, exact rationals)" % (samples, den_bad),
          den_bad == 0, tool="fractions")
    check("CR-4c", "slope_from_distances in t = d_k - mu: every accepted [t - h, t + h] (%d accepted, %d failures) "
          "and interval Newton [t' - h2, t' + h2] (%d tighter, %d failures; the widest h2 / t %s) brackets the "
          "exact root's t, exact rationals" % (accepted, bad, tighter, bad2, p2(best_rel) if best_rel else "0"),
          bad == 0 and bad2 == 0 and accepted >= samples * 3 // 4 and tighter >= accepted // 3, tool="fractions")


def cr_slope_checks(samples=400, newton_claim=1):
    """CR-4b (proofs/cr.md), the enclosure of a root by the slope: (a) the
    margin's inequality in exact rationals; (b) the code's binary64 steps
    (slope_enclosure in src/cr_stage.c, Python floats are binary64) on random
    secular problems with mu a few ulps from a root, the enclosure [mu - h,
    mu + h] checked to change F's sign in exact rationals. The self-test
    changes FFE_CR_SLOPE_MARGIN (SHIPPED_MUTATIONS): a margin above 1 leaves
    h short of the root; and newton_claim = 1 + 2^-30 makes the interval
    Newton step's slope bound too large."""
    import random
    rng = random.Random(41)
    eps = K["FFE_DD_OP_ERROR"]
    reach, margin, widest = K["FFE_CR_SLOPE_REACH"], K["FFE_CR_SLOPE_MARGIN"], K["FFE_CR_SLOPE_WIDEST"]
    infl = K["FFE_RADIUS_INFLATION"]
    U = Fraction(1, 2 ** 53)
    check("CR-4b", "FFE_CR_SLOPE_MARGIN = 1 - 2^%.2f <= (1 + %s)^-2 (1 + u)^-9, and FFE_CR_SLOPE_WIDEST = %s <= 2^-60"
          % (math.log2(float(1 - margin)) if margin < 1 else 0.0, p2(reach), p2(widest)),
          margin * (1 + reach) ** 2 * (1 + U) ** 9 <= 1 and widest <= Fraction(1, 2 ** 60) and reach < 1,
          tool="fractions")
    e_, i_ = float(eps), float(infl)

    def F(ws, ds, mu):
        return 1 - sum(Fraction(w) / (Fraction(d) - mu) for w, d in zip(ws, ds))

    def problem(k):
        """a random secular problem and its j-th root (exact, to about 2^-110)"""
        a1 = rng.uniform(0.2, 1.0)
        a2 = a1 * (rng.uniform(0.01, 0.999) if k % 3 else 1 - 2.0 ** -rng.randint(10, 40))
        ws = [rng.uniform(0, 1) ** 2 * 10.0 ** rng.randint(-6, 0) for _ in range(3)]
        ds = [a1, a2, 0.0]
        j = k % 2  # the j-th positive root, ascending: (0, a2) or (a2, a1)
        lo_, hi_ = (Fraction(0), Fraction(a2)) if j == 0 else (Fraction(a2), Fraction(a1))
        for _ in range(240):  # bisection in exact rationals down to about 2^-110 (dyadic ends)
            mid = (lo_ + hi_) / 2
            if F(ws, ds, mid) > 0:
                lo_ = mid
            else:
                hi_ = mid
            if hi_ - lo_ <= lo_ * Fraction(1, 2 ** 110):
                break
        return ws, ds, j, lo_

    def replay(ws, ds, j, hi, lo, from_start=False):
        """slope_enclosure's steps at mu = hi + lo: None, or (mu, h, mid, h2)"""
        mu_q = Fraction(hi) + Fraction(lo)
        if any(Fraction(d) == mu_q for d in ds):
            return None  # on a pole: the code's den = 0 is outside CR-2's range
        fm = F(ws, ds, mu_q)
        # the evaluation's radius as CR-4's plain form gives it: 3 eps (1 + sum |t_i|)
        # and the rounding of f to its hi part
        f_hi_part = float(fm)
        rad = (3 * e_ * (1 + sum(abs(float(Fraction(w) / (Fraction(d) - mu_q))) for w, d in zip(ws, ds)))
               + float(abs(fm - Fraction(f_hi_part))) * 2) * i_
        # the code's steps, den = d - mu rounded to nearest with CR-4's radius
        den = [float(Fraction(d) - mu_q) for d in ds]
        den_abs = [abs(v) * (1.0 - 2.0 ** -52) for v in den]
        den_rad = [e_ * (abs(v) * (1.0 + 2.0 ** -52)) * i_ if d != 0.0 else 0.0 for v, d in zip(den, ds)]
        if not all(r < 0.5 * a for r, a in zip(den_rad, den_abs)) or sum(v < 0 for v in den) != j + 1:
            return None
        got = slope_replay(ws, den, den_abs, den_rad, f_hi_part, rad, abs(hi), mu_q, 1.0, newton_claim,
                           from_start)
        return None if got is None else (mu_q,) + got

    def brackets(ws, ds, centre, half):
        return F(ws, ds, centre - Fraction(half)) >= 0 >= F(ws, ds, centre + Fraction(half))

    accepted = bad = tighter = bad2 = 0
    for k in range(samples):
        ws, ds, j, root = problem(k)
        # mu: a dd near the root (hi + lo), a few units of lo's last place off, or
        # (every other sample) 2^-60 .. 2^-100 off, as Newton's iterate near a pole
        target = root
        if k % 2:
            target = root * (1 + Fraction(rng.choice((-1, 1)), 2 ** rng.randint(60, 100)))
        hi = float(target)
        lo = float(target - Fraction(hi))
        for _ in range(rng.randint(0, 8)):
            lo = math.nextafter(lo, math.inf if k % 4 < 2 else -math.inf)
        got = replay(ws, ds, j, hi, lo)
        if got is None:
            continue
        mu_q, h, mid_q, h2 = got
        accepted += 1
        bad += not brackets(ws, ds, mu_q, h)
        if h2 < h:
            tighter += 1
            bad2 += not brackets(ws, ds, mid_q, h2)
    # CR-4b 7.: from the float start (a double 2^-44 .. 2^-53 off the root, as
    # the roots implied by the robust tangents), newton = 2
    started = bad3 = 0
    for k in range(samples):
        ws, ds, j, root = problem(k)
        hi = float(root * (1 + Fraction(rng.choice((-1, 1)), 2 ** rng.randint(44, 53))))
        got = replay(ws, ds, j, hi, 0.0, from_start=True)
        if got is None:
            continue
        mu_q, h, mid_q, h2 = got
        started += 1
        bad3 += not brackets(ws, ds, mu_q, h) or (h2 < h and not brackets(ws, ds, mid_q, h2))
    check("CR-4b", "slope_enclosure's steps in binary64 on %d secular problems (mu a dd 0-8 units of its lo part's last place, or 2^-60 .. 2^-100, from a root): "
          "every accepted [mu - h, mu + h] brackets the root (%d accepted, exact rationals)" % (samples, accepted),
          bad == 0 and accepted >= samples // 2, tool="fractions")
    check("CR-4b", "the interval Newton step's [mid - h2, mid + h2] brackets the root too (%d of them tighter than "
          "h, %d failures, exact rationals)" % (tighter, bad2), bad2 == 0 and tighter >= accepted // 3, tool="fractions")
    check("CR-4b", "7.: from a double start 2^-44 .. 2^-53 off the root (newton = 2, the width checked after the "
          "step): every accepted enclosure and interval Newton step brackets the root (%d of %d accepted, %d "
          "failures, exact rationals)" % (started, samples, bad3),
          bad3 == 0 and started >= samples // 2, tool="fractions")


def cr_ball_checks(op_share=1, samples=1500):
    """CR-9 (proofs/cr.md): the radius rules of src/cr_stage.c's ball_add,
    ball_mul, ball_div and ball_sqrt, computed in binary64 as the code does
    (Python floats), against exact rationals: operands at the ends of their
    balls and inside, the dd result displaced by eps either way (the most
    CR-2 allows). op_share = 0 (the self-test) drops the operation's own
    error from the radius."""
    import random
    rng = random.Random(9)
    eps = K["FFE_DD_OP_ERROR"]
    e_, i_ = float(eps), float(K["FFE_RADIUS_INFLATION"])

    def dd_of(q):
        hi = float(q)
        return hi, float(q - Fraction(hi))

    def val(d):
        return Fraction(d[0]) + Fraction(d[1])

    def abs_up(d):
        return abs(d[0]) * (1.0 + 2.0 ** -52)

    def op_rad(m):
        return op_share * e_ * abs_up(m) * (1.0 + 2.0 ** -50)

    under = 2.0 ** -1000  # ball_rad's term for underflowed roundings (none here)

    def rand_ball(positive=False):
        mag = rng.uniform(0.5, 2.0) * 2.0 ** rng.randint(-40, 40)
        q = Fraction(mag) * (1 + Fraction(rng.randint(-2 ** 40, 2 ** 40), 2 ** 95))
        if not positive and rng.random() < 0.5:
            q = -q
        d = dd_of(q)
        rad = abs(d[0]) * 2.0 ** -rng.randint(60, 104) if rng.random() < 0.8 else 0.0
        return d, rad

    def points(d, rad):
        c = val(d)
        r = Fraction(rad)
        return (c - r, c, c + r, c + r * Fraction(rng.randint(-2 ** 20, 2 ** 20), 2 ** 20))

    bad = {"add": 0, "mul": 0, "div": 0, "sqrt": 0}
    for k in range(samples):
        (a, ra), (b, rb) = rand_ball(), rand_ball()
        for name in ("add", "mul", "div"):
            exact_mid = {"add": val(a) + val(b), "mul": val(a) * val(b), "div": val(a) / val(b)}[name]
            for side in (-1, 1):
                m = dd_of(exact_mid * (1 + side * eps * Fraction(15, 16)))  # within eps, after its own rounding to a dd
                if name == "add":
                    rad = (ra + rb + op_rad(m)) * i_ + under
                elif name == "mul":
                    rad = (abs_up(a) * rb + abs_up(b) * ra + ra * rb + op_rad(m)) * i_ + under
                else:
                    b_low = abs(b[0]) * (1.0 - 2.0 ** -52)
                    q = abs_up(m) * (1.0 + 2.0 ** -50)
                    rad = ((ra + q * rb) / (b_low - rb) + op_rad(m)) * i_ + under
                for x in points(a, ra):
                    for y in points(b, rb):
                        v = {"add": x + y, "mul": x * y, "div": x / y}[name]
                        bad[name] += abs(v - val(m)) > Fraction(rad)
        (p_, rp) = rand_ball(positive=True)
        a_low = p_[0] * (1.0 - 2.0 ** -52)
        q_ = val(p_)
        root = Fraction(math.isqrt(q_.numerator * 2 ** 400 // q_.denominator), 2 ** 200)  # within 2^-200 of sqrt
        for side in (-1, 1):
            m = dd_of(root * (1 + side * eps * Fraction(15, 16)))  # within eps of the exact root
            rad = Fraction((rp / math.sqrt(a_low) + op_rad(m)) * i_ + under)
            lo_, hi_ = val(m) - rad, val(m) + rad
            for x in points(p_, rp):  # sqrt(x) in [lo_, hi_] iff lo_^2 <= x <= hi_^2 (lo_ > 0)
                bad["sqrt"] += not (lo_ > 0 and lo_ * lo_ <= x <= hi_ * hi_)
    check("CR-9", "the ball rules (sum, product, quotient, square root) in binary64 contain every exact "
          "result of operands in their balls, the dd result eps off (%d samples each; failures %s)"
          % (samples, ", ".join("%s %d" % kv for kv in sorted(bad.items()))),
          not any(bad.values()), tool="fractions")


def cr_rim_checks(rim_sign=-1, keep=3, bound_rest=True, div_claim=Fraction(201, 100), samples=600):
    """CR-8 (proofs/cr.md), the rim form. rim_sign, keep/bound_rest and
    div_claim make the statements wrong for the self-test: E + mu S instead of
    E - mu S, two kept doubles with the rest not bounded, a quotient bound of
    1.01 eps."""
    import random
    rng = random.Random(8)
    eps = K["FFE_DD_OP_ERROR"]
    # (a) the identity: f = 1 - sum w_i / (d_i - mu) = E - mu S + w_n / mu
    w1, w2, w3, d1, d2, m_ = sp.symbols("w1 w2 w3 d1 d2 mu", positive=True)
    plain = 1 - w1 / (d1 - m_) - w2 / (d2 - m_) - w3 / (0 - m_)
    E = 1 - w1 / d1 - w2 / d2
    S = w1 / (d1 * (d1 - m_)) + w2 / (d2 * (d2 - m_))
    check("CR-8", "1 - sum w_i/(d_i - mu) - w_n/(0 - mu) = E + (%d) mu S + w_n/mu, E = 1 - sum w_i/d_i, "
          "S = sum w_i/(d_i (d_i - mu))" % rim_sign,
          sp.simplify(plain - (E + rim_sign * m_ * S + w3 / m_)) == 0)
    merged = (1 - (w1 + w2) / d1) - (1 - w1 / d1 - w2 / d2).subs(d2, d1)
    check("CR-8", "equal poles (CR-4's deflation): the merged weight gives the same E", sp.simplify(merged) == 0)

    # (b) the radii's inequalities, exact rationals at the ends (each side is
    # increasing in r: checking r = 0 and r at its largest covers the interval)
    ok_e = ok_q = True
    for r in (Fraction(0), Fraction(1, 2 ** 60)):
        lhs = (1 + r) * (1 + eps) / (1 - eps) - 1
        ok_e &= lhs <= (r + div_claim * eps) * (1 + Fraction(1, 2 ** 50))
    for r in (Fraction(0), Fraction(1, 2 ** 70), Fraction(1, 4), Fraction(1, 2)):
        ok_q &= (1 + r) / (1 - eps) - 1 <= (r + eps) * (1 + Fraction(1, 2 ** 50))
    check("CR-8", "E's relative radius: (1 + rel_N)(1 + eps)/(1 - eps) - 1 <= (rel_N + 2.01 eps)(1 + 2^-50) "
          "for rel_N <= 2^-60", ok_e, tool="fractions")
    check("CR-8", "q = d den's relative radius: (1 + rel_den)/(1 - eps) - 1 <= (rel_den + eps)(1 + 2^-50) "
          "for rel_den <= 1/2", ok_q, tool="fractions")

    # (c) rim_ball's expansion, operation by operation (binary64 by Python
    # floats, fma exact in rationals): the exact N minus the kept terms is
    # within the bound of the terms left out, on near-rim data
    def two_prod(a, b):
        p_ = a * b
        return p_, float(Fraction(a) * Fraction(b) - Fraction(p_))

    def two_sum(a, b):
        s_ = a + b
        bb = s_ - a
        return s_, (a - (s_ - bb)) + (b - bb)

    def product(terms, a, b, sign, dropped):
        if a == 0.0 or b == 0.0:
            return dropped
        p_, e = two_prod(a, b)
        if not abs(p_) >= 2.0 ** -900:
            return dropped + abs(p_) * (1.0 + 2.0 ** -50) + 2.0 ** -1074
        terms += [sign * p_, sign * e]
        return dropped

    def square(terms, t, l_, sign, dropped):
        v = []
        rest = 0.0
        for ti in t:
            rest = product(v, ti, l_, 1.0, rest)
        zs = [0.0, 0.0, 0.0]
        if v:
            for _ in range(4):
                for i in range(1, len(v)):
                    s_, e = two_sum(v[i - 1], v[i])
                    v[i], v[i - 1] = s_, e
            tail = 0.0
            for i in range(len(v) - keep):
                tail += abs(v[i])
            rest += tail * (1.0 + 2.0 ** -48) if bound_rest else 0.0
            for k in range(min(keep, len(v))):
                zs[k] = v[len(v) - 1 - k]
        for i in range(3):
            dropped = product(terms, zs[i], zs[i], sign, dropped)
            for j in range(i + 1, 3):
                dropped = product(terms, 2.0 * zs[i], zs[j], sign, dropped)
        abs_z = (abs(zs[0]) + abs(zs[1]) + abs(zs[2])) * (1.0 + 2.0 ** -51)
        return dropped + rest * (2.0 * abs_z + rest) * (1.0 + 2.0 ** -50)

    bad = zero_rest = 0
    for k in range(samples):
        l1 = rng.uniform(0.25, 1.0)
        l2 = l1 * rng.uniform(0.05, 1.0)
        if k % 5 == 0:
            l2 = l1  # a disk
        phi = rng.uniform(0, 2 * math.pi)
        off = 10.0 ** rng.uniform(-15, -3) * rng.choice([-1, 1])
        # exact expansions of x and y: three products each (dot_ball's t[])
        tx, ty = [], []
        for t_, target in ((tx, l1 * math.cos(phi) * (1 + off)), (ty, l2 * math.sin(phi) * (1 + off))):
            for _ in range(3):
                a, b = rng.uniform(-1, 1), rng.uniform(-1, 1)
                p_, e = two_prod(a, b)
                t_ += [p_, e]
            t_ += [target]  # a seventh double: any exact expansion will do
        xs, ys = sum(map(Fraction, tx)), sum(map(Fraction, ty))
        terms, dropped = [], 0.0
        pll, pl = two_prod(l1, l2)
        dropped = product(terms, pll, pll, 1.0, dropped)
        dropped = product(terms, 2.0 * pll, pl, 1.0, dropped)
        dropped = product(terms, pl, pl, 1.0, dropped)
        before = dropped
        dropped = square(terms, tx, l2, -1.0, dropped)
        dropped = square(terms, ty, l1, -1.0, dropped)
        zero_rest += dropped == before
        exact_n = (Fraction(l1) * Fraction(l2)) ** 2 - (xs * Fraction(l2)) ** 2 - (ys * Fraction(l1)) ** 2
        bad += abs(exact_n - sum(map(Fraction, terms))) > Fraction(dropped)
    check("CR-8", "rim_ball's expansion of N = (l1 l2)^2 - (x l2)^2 - (y l1)^2: the exact N minus the kept "
          "terms within the bound of those left out, on %d near-rim and disk inputs (exact rationals; "
          "after four passes nothing was left out in %d)" % (samples, zero_rest), bad == 0, tool="fractions")


def shipped_constant_checks():
    """The remaining constants of src/ffe_constants.h against the statements of
    their lemmas, in exact rationals (each value as the header ships it; the
    Gappa templates read theirs directly)."""
    u = sp.Rational(1, 2 ** 53)
    check("C-3", "FFE_UNIT_ROUNDOFF = u = 2^-53, binary64's unit roundoff (round to nearest)",
          K.q("FFE_UNIT_ROUNDOFF") == u)
    # S-6: three roundings per term (gamma_3 per term: proofs/secular.g) and two in the sum
    check("S-6", "FFE_SECULAR_RESIDUAL_BOUND = (3 + 2) u, the first-order count of S-6: %s u"
          % (K.q("FFE_SECULAR_RESIDUAL_BOUND") / u), K.q("FFE_SECULAR_RESIDUAL_BOUND") == 5 * u)
    check("S-5", "FFE_SECULAR_MAX_ITERATIONS = %d > 64 bisection steps (enough to exhaust a binary64 bracket)"
          % K["FFE_SECULAR_MAX_ITERATIONS"], K["FFE_SECULAR_MAX_ITERATIONS"] > 64)
    # S-11: at the threshold, with the distance d >= 1/2 after scaling
    t = K.q("FFE_FAR_FIELD_THRESHOLD")
    eta = t ** 2 / (sp.Rational(1, 4) - t ** 2)
    check("S-11", "eta = l1^2/(d^2 - l1^2) < 2^-57.9 for l1 <= FFE_FAR_FIELD_THRESHOLD = %s, d >= 1/2" % t,
          bool(eta ** 10 < sp.Rational(1, 2 ** 579)))
    # EFT-4: each pass that does not stop moves the rest below the last term by at least
    # 53 bits (written argument of EFT-4): the passes must span the exponent range
    check("EFT-4", "FFE_SUM_MAX_PASSES = %d passes x 53 bits >= 2098, binary64's exponent range"
          % K["FFE_SUM_MAX_PASSES"], K["FFE_SUM_MAX_PASSES"] * 53 >= 1024 + 1074)
    # W-8 (a): Gappa's 3.89e-16 for the series' roundings, fl(pi) within u/8 of pi, truncation 2^-100
    total = (1 + sp.Rational("3.89e-16")) * (1 + u / 8) * (1 + sp.Rational(1, 2 ** 100)) - 1
    check("W-8", "(a) closed forms: (1 + 3.89e-16)(1 + u/8)(1 + 2^-100) - 1 = %.3g u <= FFE_CLOSED_FORM_ERROR = %s"
          % (float(total / u), p2(K.q("FFE_CLOSED_FORM_ERROR"))), bool(total <= K.q("FFE_CLOSED_FORM_ERROR")))
    # C-3: the coordinates' radius and the certificate's secular sum
    check("C-3", "coordinates: (u + 2^-56)/(1 - u) < 1.2u <= FFE_COORDINATE_REL_ERROR = %s u; underflow "
          "24 * 2^-1075 < 2^-1060 <= FFE_COORDINATE_ABS_ERROR" % (K.q("FFE_COORDINATE_REL_ERROR") / u),
          bool((u + sp.Rational(1, 2 ** 56)) / (1 - u) < sp.Rational(6, 5) * u <= K.q("FFE_COORDINATE_REL_ERROR"))
          and bool(24 * sp.Rational(1, 2 ** 1075) < sp.Rational(1, 2 ** 1060) <= K.q("FFE_COORDINATE_ABS_ERROR")))
    per_term = sp.Rational("2.2205e-16") / u  # proofs/certify.g: fl(w fl(1/den)) within 2.2205e-16
    check("C-3", "secular sum: the terms' %.5f u (Gappa) + 3 u (1 + u)^3 <= FFE_CERTIFY_TERM_ROUNDINGS u = %.4g u, "
          "and 3 (1 + u)^3 <= FFE_CERTIFY_SUM_ROUNDINGS = %.4g" % (float(per_term), float(K.q("FFE_CERTIFY_TERM_ROUNDINGS")),
                                                                  float(K.q("FFE_CERTIFY_SUM_ROUNDINGS"))),
          bool(per_term + 3 * (1 + u) ** 3 <= K.q("FFE_CERTIFY_TERM_ROUNDINGS"))
          and bool(3 * (1 + u) ** 3 <= K.q("FFE_CERTIFY_SUM_ROUNDINGS")))
    check("C-3", "radius inflation: (1 + u)^k <= FFE_RADIUS_INFLATION = 1 + %s for every chain of k <= 2^30 roundings"
          % p2(K.q("FFE_RADIUS_INFLATION") - 1), bool(1 + 2 * 2 ** 30 * u <= K.q("FFE_RADIUS_INFLATION")))
    # C-5: the solid angle's bound (K + 2 eps + eps^2)/(1 - eps)^2 stays below 2^-8 for eps < the cap
    e = K.q("FFE_CERTIFY_MAX_EPS")
    check("C-5", "for eps < FFE_CERTIFY_MAX_EPS = %s: (2 eps + eps^2)/(1 - eps)^2 < 2^-8 (a meaningful bound) and "
          "FFE_CERTIFIED_MAX_TOLERANCE <= FFE_CERTIFY_MAX_EPS" % e,
          bool((2 * e + e ** 2) / (1 - e) ** 2 < sp.Rational(1, 2 ** 8))
          and bool(K.q("FFE_CERTIFIED_MAX_TOLERANCE") <= e))
    check("C-6", "FFE_CERTIFIED_MIN_TOLERANCE = %s >= u: a correctly rounded value (the exact fallback) meets it"
          % p2(K.q("FFE_CERTIFIED_MIN_TOLERANCE")), bool(K.q("FFE_CERTIFIED_MIN_TOLERANCE") >= u))
    # X-4: the products the exact path forms from float64 inputs stay below the size limit
    check("X-4", "FFE_EXACT_MAX_RATIONAL_BITS = %d > 2 (2 * 1074 + 53) * 4 = %d bits (the largest products of "
          "float64 inputs the exact path forms)" % (K["FFE_EXACT_MAX_RATIONAL_BITS"], 2 * (2 * 1074 + 53) * 4),
          K["FFE_EXACT_MAX_RATIONAL_BITS"] > 2 * (2 * 1074 + 53) * 4)
    check("X-2", "FFE_EXACT_MIN_BITS = %d > 2 * 53 + 1 (Ziv's first step can decide a binary64 rounding) and "
          "FFE_EXACT_MAX_BITS_LIMIT = 2^%d" % (K["FFE_EXACT_MIN_BITS"], K["FFE_EXACT_MAX_BITS_LIMIT"].bit_length() - 1),
          K["FFE_EXACT_MIN_BITS"] > 2 * 53 + 1 and K["FFE_EXACT_MAX_BITS_LIMIT"] == 2 ** 20)


def tolerance_checks(k_omega=None, far_share=None):
    """C-7, C-8, C-9 (proofs/certify.md): the tolerance entry's widths are tight
    enough, C-5's bound holds for every eps < 1, and the far-field trial's
    eigenvalues fall inside the enclosure. k_omega and far_share make the
    statements wrong for the self-test."""
    u = sp.Rational(1, 2 ** 53)
    share = K.q("FFE_TOL_ENCLOSURE_SHARE")
    min_delta = K.q("FFE_TOL_MIN_DELTA")
    kernel = (6 * 16 + 50 * 4 + 60) * u if k_omega is None else k_omega  # agm_error(4), W-8
    worst = 0
    ok = True
    k = 3
    while sp.Rational(1, 2 ** k) >= 4 * min_delta:
        tol = sp.Rational(1, 2 ** k)
        delta = share * tol
        # the tangent's interval has relative width (1 + delta)^(3/2) / (1 - delta)^(3/2) - 1
        # <= 3 delta sqrt(1 + delta) / (1 - delta)^(3/2) <= 3 delta / (1 - delta)^2; the computed
        # tangent at its centre is within half of it, plus 2^-48 for the data radii (C-3)
        e = 3 * delta / (1 - delta) ** 2 / 2 + sp.Rational(1, 2 ** 48)
        omega = (kernel + 2 * e + e ** 2) / (1 - e) ** 2
        ok = ok and e <= tol / 2 and omega <= tol
        worst = max(worst, omega / tol)
        k += 1
    check("C-7", "tol = 2^-3 .. 2^-%d, the computed tangent at its interval's centre: tangents within tol/2 and the solid angle's (K + 2e + e^2)/(1 - e)^2 "
          "<= tol (worst %.3f tol) at delta = FFE_TOL_ENCLOSURE_SHARE tol = %s tol" % (k - 1, float(worst), share),
          ok and k - 1 >= 40)
    eps, kk = sp.symbols("eps K", nonnegative=True)
    lhs = (kk + 2 * eps + eps ** 2) / (1 - eps) ** 2
    rhs = 2 * eps + eps ** 2 + kk * (1 + eps) ** 2
    diff = sp.factor(sp.together((lhs - rhs) * (1 - eps) ** 2))
    # (lhs - rhs)(1 - eps)^2 = K (1 - (1 - eps^2)^2) + (2 eps + eps^2)(1 - (1 - eps)^2) >= 0 on [0, 1)
    expected = kk * (1 - (1 - eps ** 2) ** 2) + (2 * eps + eps ** 2) * (1 - (1 - eps) ** 2)
    check("C-8", "(K + 2 eps + eps^2)/(1 - eps)^2 - (2 eps + eps^2 + K (1 + eps)^2) = [K (1 - (1 - eps^2)^2) "
          "+ (2 eps + eps^2)(1 - (1 - eps)^2)] / (1 - eps)^2 >= 0 for 0 <= eps < 1", sp.expand(diff - expected))
    fs = K.q("FFE_TOL_FAR_FIELD_SHARE") if far_share is None else far_share
    bad = 0
    with mp.workdps(40):
        for j in range(5, 60):
            delta = mp.mpf(2) ** -j
            e = mp.mpf("1.51") * mp.mpf(fs.p) / fs.q * delta
            moved = (1 + e) ** 2 / (1 - e) ** (mp.mpf(4) / 3) - 1
            bad += not moved < delta / 3
    check("C-9", "far field: eta <= FFE_TOL_FAR_FIELD_SHARE delta = %s delta moves the implied eigenvalues by "
          "(1 + 1.51 eta)^2/(1 - 1.51 eta)^(4/3) - 1 < delta/3 (delta = 2^-5 .. 2^-59)" % p2(fs), bad == 0,
          tool="mpmath")


def tol_plain_coordinate_checks(radius_claim=None, samples=4000):
    """C-10 (proofs/certify.md): the tolerance entry's plain double coordinates
    x = c.a, y = c.b, z = c.fl(a x b) of the scaled center (|c_i| < 1) are
    within FFE_TOL_PLAIN_COORD_RADIUS of the exact c.a, c.b, det[c, a, b]:
    the written bound against the constant in exact rationals, and the exact
    error of sampled binary64 evaluations (in the C code's order, with
    cancellation forced) against it. radius_claim replaces the constant for
    the self-test."""
    import random
    u = Fraction(1, 2 ** 53)
    R = Fraction(K["FFE_TOL_PLAIN_COORD_RADIUS"]) if radius_claim is None else radius_claim
    tol_axis = Fraction(1e-6)  # FFE_AXIS_TOLERANCE (include/ffe.h) as the binary64 the C test compares with
    gamma = lambda n: n * u / (1 - n * u)
    # |a|^2 as checked (fl(|a|^2) within gamma_3 of it) is at most (1 + 1e-6)/(1 - gamma_3)
    norm2 = (1 + tol_axis) / (1 - gamma(3))
    # underflow: 2^-1075 per product that underflows (at most 9 for z) and per subnormal scaled center
    # component (3, each times |a_i| or |n_i| < 1.01): below 16 * 2^-1075
    under = 16 * Fraction(1, 2 ** 1075)
    # x: gamma_3 |c| |a| <= gamma_3 sqrt(3 norm2); z: gamma_5 |c| sqrt(2) |a| |b| <= gamma_5 sqrt(6) norm2
    ok_x = R > under and (R - under) ** 2 >= gamma(3) ** 2 * 3 * norm2
    ok_z = R > under and (R - under) ** 2 >= gamma(5) ** 2 * 6 * norm2 ** 2
    check("C-10", "gamma_3 sqrt(3 (1 + 1e-6)/(1 - gamma_3)) and gamma_5 sqrt(6) (1 + 1e-6)/(1 - gamma_3), plus "
          "16 * 2^-1075 of underflow, are at most FFE_TOL_PLAIN_COORD_RADIUS = %s" % p2(R), bool(ok_x and ok_z),
          tool="fractions")
    rng = random.Random(19)
    worst = Fraction(0)
    bad = 0
    for i in range(samples):
        # an orthonormal pair perturbed by up to 1e-6 (the accepted axes), a center in (-1, 1)^3
        while True:
            a = [rng.uniform(-1, 1) for _ in range(3)]
            n = math.sqrt(sum(t * t for t in a))
            if n > 0.1:
                break
        a = [t / n for t in a]
        r = [rng.uniform(-1, 1) for _ in range(3)]
        d = sum(s_ * t for s_, t in zip(a, r))
        b = [t - d * s_ for s_, t in zip(a, r)]
        nb = math.sqrt(sum(t * t for t in b))
        b = [t / nb for t in b]
        a = [t * (1 + rng.uniform(-4e-7, 4e-7)) for t in a]
        b = [t + rng.uniform(-2e-7, 2e-7) for t in b]
        fa = [Fraction(t) for t in a]
        fb = [Fraction(t) for t in b]
        if abs(sum(t * t for t in fa) - 1) > tol_axis or abs(sum(t * t for t in fb) - 1) > tol_axis \
                or abs(sum(s_ * t for s_, t in zip(fa, fb))) > tol_axis:
            continue
        nrm = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
        # a center nearly in the plane (z cancels) or nearly orthogonal to a (x cancels), |c_i| < 1
        h = rng.choice([0.0, 1e-3, 1e-8, 1e-14, 0.5])
        c_ = [rng.uniform(-1, 1) * t for t in (1, 1, 1)]
        if i % 2:
            c_ = [0.9 * (rng.uniform(-1, 1) * s_ + rng.uniform(-1, 1) * t) / 2 + h * w for s_, t, w in zip(a, b, nrm)]
        else:
            c_ = [0.9 * (rng.uniform(-1, 1) * t) / 2 + h * s_ + rng.uniform(-1, 1) * w * 0.45 for s_, t, w in zip(a, b, nrm)]
        if max(abs(t) for t in c_) >= 1:
            continue
        px = (c_[0] * a[0] + c_[1] * a[1]) + c_[2] * a[2]
        pz = (c_[0] * nrm[0] + c_[1] * nrm[1]) + c_[2] * nrm[2]
        fc = [Fraction(t) for t in c_]
        ex = sum(s_ * t for s_, t in zip(fc, fa))
        ez = (fc[0] * (fa[1] * fb[2] - fa[2] * fb[1]) + fc[1] * (fa[2] * fb[0] - fa[0] * fb[2])
              + fc[2] * (fa[0] * fb[1] - fa[1] * fb[0]))
        e = max(abs(Fraction(px) - ex), abs(Fraction(pz) - ez))
        worst = max(worst, e)
        bad += e > R
    check("C-10", "sampled plain coordinates (%d inputs, cancellation forced): exact error at most %.3g u <= "
          "FFE_TOL_PLAIN_COORD_RADIUS = %s" % (samples, float(worst / u), p2(R)), bad == 0 and worst > 0,
          tool="fractions")


def tol_root_bound_checks(rounding_claim=None, samples=3000):
    """C-11 (proofs/certify.md): for tangents that are solve_generic's S-3
    formulas at mu, evaluated in binary64, and exact eigenvalues within a
    relative delta of mu and a height within rho of z, the relative error is at
    most (1 + gamma_5)(1 + rho)/(1 - delta)^(3/2) - 1: gamma_5 against the
    constant, the other side's bound below it (mpmath on a grid), and sampled
    evaluations in exact rationals at the enclosures' corners (and at delta =
    rho = 0, where only the roundings remain). rounding_claim replaces the
    constant for the self-test."""
    import random
    u = Fraction(1, 2 ** 53)
    g = Fraction(K["FFE_TOL_TANGENT_ROUNDING"]) if rounding_claim is None else rounding_claim
    r_ = sp.symbols("r", nonnegative=True)
    c12 = sp.factor((1 + 2 * r_) * (1 - r_) - 1)
    check("C-12", "(1 + 2r)(1 - r) - 1 = %s >= 0 for 0 <= r <= 1/2: 1/(1 - r) <= 1 + 2r" % c12,
          sp.expand(c12 - r_ * (1 - 2 * r_)))
    check("C-11", "gamma_5 = 5u/(1 - 5u) <= FFE_TOL_TANGENT_ROUNDING = %s u" % float(g / u),
          bool(5 * u / (1 - 5 * u) <= g), tool="fractions")
    # the range: mu1 >= mu2 >= m, l2 >= m, |z| >= m, mu1, l1 <= 1 and |z| <= 2 keep every intermediate of
    # ((mu1/l1)(sqrt(mu2)/l2))/|z| and ((mu2/l2)(sqrt(mu1)/l1))/|z| at least m^(3/2)/2 (normal: each
    # rounding relative) and the product below m^-2 (finite; a final overflow is an infinite tangent)
    m = Fraction(K["FFE_TOL_ROOTS_MIN"])
    check("C-11", "FFE_TOL_ROOTS_MIN = %s: (m^(3/2)/2)^2 >= 2^-2044 (normal) and m^-2 < 2^1024" % p2(m),
          bool(m ** 3 / 4 >= Fraction(1, 2 ** 2044) and 1 / m ** 2 < 2 ** 1024), tool="fractions")
    worst_other = mp.mpf(0)
    with mp.workdps(40):
        gg = mp.mpf(g.numerator) / g.denominator
        for i in range(0, 50):
            for j in range(0, 50):
                dl, rh = mp.mpf(i) / 100, mp.mpf(j) / 100
                one = (1 + gg) * (1 + rh) / (1 - dl) ** 1.5 - 1
                other = 1 - (1 - gg) * (1 - rh) / (1 + dl) ** 1.5
                worst_other = max(worst_other, other - one)
    check("C-11", "1 - (1 - g)(1 - rho)/(1 + delta)^(3/2) <= (1 + g)(1 + rho)/(1 - delta)^(3/2) - 1 for "
          "delta, rho in [0, 1/2) (grid of 2500, worst difference %.3g)" % float(worst_other),
          worst_other <= mp.mpf(10) ** -30, tool="mpmath")
    # tightness (not soundness): with the plain coordinates' rho <= FFE_TOL_PLAIN_COORD_SHARE delta and the
    # enclosures' half-width delta = FFE_TOL_ENCLOSURE_SHARE tol (plus its rounding), C-11's bound leaves the
    # solid angle's (K + 2e + e^2)/(1 - e)^2 within tol, every tol = 2^-3 .. 2^-42
    share = Fraction(K["FFE_TOL_ENCLOSURE_SHARE"])
    plain = Fraction(K["FFE_TOL_PLAIN_COORD_SHARE"])
    kernel = (6 * 16 + 50 * 4 + 60) * u  # agm_error(4), W-8
    fits = True
    with mp.workdps(40):
        for k in range(3, 43):
            delta = mp.mpf(share.numerator) / share.denominator * mp.mpf(2) ** -k * (1 + mp.mpf(2) ** -40)
            rho = mp.mpf(plain.numerator) / plain.denominator * delta
            e = (1 + mp.mpf(g.numerator) / g.denominator) * (1 + rho) / (1 - delta) ** 1.5 - 1
            kk = mp.mpf(kernel.numerator) / kernel.denominator
            fits = fits and e <= mp.mpf(2) ** -k / 2 and (kk + 2 * e + e * e) / (1 - e) ** 2 <= mp.mpf(2) ** -k
    check("C-11", "tightness: with rho <= FFE_TOL_PLAIN_COORD_SHARE delta, C-11's bound is within tol/2 and the "
          "solid angle's within tol for tol = 2^-3 .. 2^-42", fits, tool="mpmath")
    rng = random.Random(11)
    bad = 0
    tight = 0
    for i in range(samples):
        l1 = rng.uniform(0.05, 1.0)
        l2 = l1 * rng.uniform(0.05, 0.999)
        mu1 = rng.uniform(l2 * l2, l1 * l1)
        mu2 = rng.uniform(0.0, l2 * l2) or l2 * l2 / 2
        z = rng.choice([-1, 1]) * rng.uniform(1e-3, 1.0)
        az = abs(z)
        t = (((mu1 / l1) * (math.sqrt(mu2) / l2)) / az, ((mu2 / l2) * (math.sqrt(mu1) / l1)) / az)
        delta = Fraction(rng.choice([0, 2 ** -10, 2 ** -20, 2 ** -40]))
        rho = Fraction(rng.choice([0, 2 ** -16, 2 ** -30]))
        with mp.workdps(60):
            e = (1 + mp.mpf(g.numerator) / g.denominator) * (1 + mp.mpf(rho.numerator) / rho.denominator) \
                / (1 - mp.mpf(delta.numerator) / delta.denominator) ** 1.5 - 1
            e = Fraction(mp.nstr(e * (1 + mp.mpf(10) ** -40), 50))
        F = [Fraction(v) for v in (mu1, mu2, l1, l2, az)]
        for s1 in (-1, 1):
            for s2 in (-1, 1):
                for sz in (-1, 1):
                    lam1, lam2 = F[0] * (1 + s1 * delta), F[1] * (1 + s2 * delta)
                    zz = F[4] * (1 + sz * rho)
                    # squares of the exact tangents lambda1 sqrt(lambda2)/(l1 l2 |z|), lambda2 sqrt(lambda1)/(...)
                    exact2 = (lam1 ** 2 * lam2 / (F[2] * F[3] * zz) ** 2, lam2 ** 2 * lam1 / (F[2] * F[3] * zz) ** 2)
                    for k in range(2):
                        tk = Fraction(t[k])
                        ok = tk ** 2 <= (1 + e) ** 2 * exact2[k] and tk ** 2 >= (1 - e) ** 2 * exact2[k]
                        bad += not ok
                        if delta == 0 and rho == 0 and tk ** 2 != exact2[k]:
                            tight += 1
    check("C-11", "sampled S-3 tangents (%d problems x 8 enclosure corners x 2 tangents, exact rationals): within "
          "(1 + FFE_TOL_TANGENT_ROUNDING)(1 + rho)/(1 - delta)^(3/2) - 1 of the exact ones (%d rounding-only cases "
          "inexact)" % (samples, tight), bad == 0 and tight > 0, tool="fractions")


GAPPA_FILES = ("secular.g", "bounds.g", "certify.g", "solid_angle.g", "eft.g", "ffe.g")

# For the self-test: in each file, a replacement that makes a proved statement false
# (a bound tightened below the truth, or the outward step of C-3 made too small); a
# list gives one variant per property, each checked on its own.
GAPPA_TIGHTEN = {
    "secular.g": ("3.3307e-16", "3.30e-16"),
    "bounds.g": ("3.3307e-16", "3.30e-16"),
    "certify.g": ("0x1p-51;", "0x1p-60;"),
    "solid_angle.g": ("3.89e-16", "3.8e-16"),
    "eft.g": ("in [0, 9.01]", "in [0, 9.0]"),
    "ffe.g": [("small - SMALL in [-1b-103, 1b-103]", "small - SMALL in [-1b-104, 1b-104]"),
              ("hs3 + fin - DET in [-1b-99, 1b-99]", "hs3 + fin - DET in [-1b-100, 1b-100]")],
}


def external_checks(tool, program, files, tighten_map, tighten, argv, success, install_hint):
    """Run an external prover on each of proofs/FILES, copied into a scratch
    directory (with its tighten_map replacement, a false statement, when
    tighten is set); argv(name) is the command line, success the message."""
    import re
    import shutil
    import subprocess
    import tempfile
    here = os.path.dirname(os.path.abspath(__file__))
    exe = shutil.which(program)
    for name in files:
        # the Gappa inputs are templates: their ${FFE_...} fields take the shipped values
        original = constants.substitute(open(os.path.join(here, name)).read(), K.table)
        for field in re.findall(r"\$\{(FFE_\w+)\}", open(os.path.join(here, name)).read()):
            K[field]  # recorded as read by this check
        variants = [None]
        if tighten:
            variants = tighten_map[name] if isinstance(tighten_map[name], list) else [tighten_map[name]]
        for variant in variants:
            text = original
            if variant:
                old, new = variant
                assert old in text, (name, old)
                text = text.replace(old, new)
            if exe is None:
                check(tool, "%s: %s is not installed (%s)" % (name, program, install_hint), False, tool=tool)
                continue
            with tempfile.TemporaryDirectory() as d:
                with open(os.path.join(d, name), "w") as f:
                    f.write(text)
                r = subprocess.run([exe] + argv(name), cwd=d, capture_output=True, text=True, timeout=600)
            lines = (r.stdout + r.stderr).strip().splitlines()
            errors = [ln for ln in lines if ln.startswith("Error") or ln.startswith("  BND")]
            detail = success if r.returncode == 0 else (errors or lines or ["failed"])[-1]
            check(tool, "%s: %s" % (name, detail), r.returncode == 0, tool=tool)


def gappa_checks(tighten=False):
    """The Gappa proofs (proofs/*.g): each must be proved by gappa; with
    tighten=True each carries its GAPPA_TIGHTEN false statement."""
    external_checks("gappa", "gappa", GAPPA_FILES, GAPPA_TIGHTEN, tighten, lambda n: [n],
                    "all properties proved", "make setup installs it")


COQ_FILES = ("eft.v", "secular.v")
# For the self-test: a false statement in each Coq file (the TwoSum identity off
# by the smallest subnormal), which coqc must refuse.
COQ_TIGHTEN = {"eft.v": ("  s + e = a + b.", "  s + e = a + b + bpow radix2 emin."),
               # the negative root claimed positive
               "secular.v": ("exists r1 r2 r3, r3 < 0 /\\ 0 < r2", "exists r1 r2 r3, 0 < r3 /\\ 0 < r2")}


def coq_checks(tighten=False):
    """The Coq/Flocq proofs (proofs/*.v), compiled by coqc; with tighten=True
    each carries its COQ_TIGHTEN false statement."""
    external_checks("coq", "coqc", COQ_FILES, COQ_TIGHTEN, tighten, lambda n: ["-q", n],
                    "all theorems proved", "make setup installs coq and libcoq-flocq")


def sampling_local_stop_checks(drop_edge_term=False, slope_roundings=None, samples=400):
    """proofs/sampling.md SA-5b: the local stop's residual bound. (i) sympy:
    X/(a^2 cos^2 chi) = X/((a - X)(a + X)), and |T'| decreases on [0, a)
    (d|T'|/dX = |T'| L with L the negative of a sum of nonnegative terms for
    b <= a). (ii) The bound of sup |d ln|T'|/dX| over a step [x1, x2] that
    src/sample.c's local_residual_bound computes (replayed in binary64) lies
    above mpmath's |L| on 33 points of the step, and |T'| there below
    |T'(X)|/(1 - L step), on random cones and steps up to 2^-16 X, a quarter of
    them within 2^-20 .. 2^-32 a of the edge (the self-test drops the edge term
    X/((a - X)(a + X)) and fails). (iii) The slope's rounding: strip_slope
    replayed in binary64 (the center's R_J exact) within (x/(a - x) +
    FFE_SAMPLE_SLOPE_ROUNDINGS) u of mpmath's value (the self-test claims 1 u
    and fails). The L of (ii) is checked against mpmath's derivative of
    log |T'| at one step in eight."""
    import random
    Xs, As, Bs = sp.symbols("X a b", positive=True)
    check("SA-5b", "X/(a^2 cos^2 chi) = X/((a - X)(a + X)) with cos^2 chi = 1 - X^2/a^2",
          sp.simplify(Xs / (As ** 2 * (1 - Xs ** 2 / As ** 2)) - Xs / ((As - Xs) * (As + Xs))) == 0)
    rng = random.Random(21)
    u = 2.0 ** -53
    rounds = K["FFE_SAMPLE_SLOPE_ROUNDINGS"] if slope_roundings is None else slope_roundings
    worst_l, worst_t, worst_s, worst_d, n_checked = 0.0, 0.0, 0.0, 0.0, 0
    with mp.workdps(40):
        def slope_mp(a, b, x):  # |T'(x)| R_J(0, alpha, beta, 1)
            a, b, x = mp.mpf(a), mp.mpf(b), mp.mpf(x)
            c2 = 1 - (x / a) ** 2
            return 3 * mp.sqrt(c2) / (a * (1 + x * x) * mp.sqrt(1 + x * x + b * b * c2))

        def curv_mp(a, b, x):  # |d ln|T'| / dX|
            a, b, x = mp.mpf(a), mp.mpf(b), mp.mpf(x)
            c2 = 1 - (x / a) ** 2
            return x / (a * a * c2) + 2 * x / (1 + x * x) + x * (1 - b * b / (a * a)) / (1 + x * x + b * b * c2)

        for i in range(samples):
            a = 10.0 ** rng.uniform(-2, 3)
            b = a * 10.0 ** rng.uniform(-3, 0)
            if i % 4 == 0:
                X = a * (1.0 - 2.0 ** rng.uniform(-32, -20))
            else:
                X = a * rng.uniform(0.0, 1.0)
            step_signed = X * 2.0 ** rng.uniform(-40, -16) * (1 if rng.random() < 0.5 else -1)
            nxt = X + step_signed
            x1, x2 = min(X, nxt), max(X, nxt)
            step = x2 - x1
            if not (x2 < a) or not (step > 0):
                continue
            # local_residual_bound's L, in binary64 as the code evaluates it
            rr = b / a
            k = (1.0 - rr) * (1.0 + rr)
            rest = x2 * (2.0 + k) if x2 < 0.5 else 1.0 + 0.5 * k
            edge_term = 0.0 if drop_edge_term else x2 / ((a - x2) * (a + x2))
            curv = (edge_term + rest) * (1.0 + 2.0 ** -40)
            if not (curv * step < 0.5):
                continue
            n_checked += 1
            s0 = slope_mp(a, b, X)
            if n_checked % 8 == 1:  # the hand-written L against the derivative of log |T'|
                worst_d = max(worst_d, float(abs(curv_mp(a, b, X) + mp.diff(lambda t: mp.log(slope_mp(a, b, t)), X))
                                             / curv_mp(a, b, X)))
            for j in range(33):
                t = mp.mpf(x1) + (mp.mpf(x2) - mp.mpf(x1)) * j / 32
                worst_l = max(worst_l, float(curv_mp(a, b, t) / curv))
                allowed = 1 / (1 - mp.mpf(curv) * mp.mpf(step)) - 1  # the growth of |T'| the bound allows
                worst_t = max(worst_t, float((slope_mp(a, b, t) / s0 - 1) / allowed))
            # strip_slope in binary64 with the center's R_J = 1 (exact)
            sigma = min(X / a, 1.0)
            c2 = (1.0 - sigma) * (1.0 + sigma)
            e = 1.0 + X * X
            g = e + (b * b) * c2
            sl = 3.0 * math.sqrt(c2) / (a * 1.0 * e * math.sqrt(g))
            allowed = (X / (a - X) + rounds) * u
            worst_s = max(worst_s, float(abs(mp.mpf(sl) / slope_mp(a, b, X) - 1) / allowed))
    check("SA-5b", "the local stop's L bounds |d ln|T'|/dX| over the step, and |T'| there grows by at most "
          "1/(1 - L step) - 1: %d random steps (a quarter within 2^-20..2^-32 a of the edge), the largest ratios to "
          "the bounds 1 - %.1e and 1 - %.1e (tight at x2 near the edge; mpmath, 33 points each)"
          % (n_checked, 1 - worst_l, 1 - worst_t),
          n_checked >= samples // 2 and worst_l <= 1 and worst_t <= 1, tool="mpmath")
    check("SA-5b", "L = X/(a^2 cos^2 chi) + 2X/(1 + X^2) + X k/(1 + X^2 + b^2 cos^2 chi) is -d log|T'|/dX "
          "(mpmath's numerical derivative at %d of the steps: within %.1e)" % ((n_checked + 7) // 8, worst_d),
          worst_d < 1e-20, tool="mpmath")
    check("SA-5b", "strip_slope's roundings (binary64 replay, the center's R_J exact) within (x/(a - x) + %d) u of "
          "mpmath's slope on the same steps: at most %.3f of it" % (rounds, worst_s),
          worst_s <= 1, tool="mpmath")


def sampling_checks(tail_claim=None):
    """proofs/sampling.md SA-1..SA-10: the strip map's measure, its tail in
    Carlson's shifted form, the slope, the in-slab and closed-form maps, the
    lune's law, and the ranges of the sampling constants."""
    xi, g, X, Y, A, B, q, u2, t = sp.symbols("xi g X Y A B q u2 t", positive=True)
    d = sp.Matrix([sp.cos(g) * sp.sin(xi), sp.sin(g), sp.cos(g) * sp.cos(xi)])
    n = d.diff(xi).cross(d.diff(g))
    check("SA-2", "slab coordinates: |d_xi d x d_g d|^2 = cos^2 g (the measure d(sin g) dxi)",
          sp.simplify(n.dot(n) - sp.cos(g) ** 2))
    Xs = sp.tan(xi)
    check("SA-2", "sin g_Y = Y/sqrt(1 + X^2 + Y^2) = q/sqrt(1 + q^2) with X = tan xi, q = Y cos xi",
          sp.simplify((Y / sp.sqrt(1 + Xs ** 2 + Y ** 2)) ** 2 - ((Y * sp.cos(xi)) ** 2 / (1 + (Y * sp.cos(xi)) ** 2))))
    yy = sp.symbols("y", real=True)
    pr = sp.Matrix([X, yy, 1]) / sp.sqrt(1 + X ** 2 + yy ** 2)
    npr = pr.diff(X).cross(pr.diff(yy))
    check("SA-1", "the tangent-plane measure: |d_X d x d_y d|^2 = (1 + X^2 + y^2)^-3 for d = (X, y, 1)/norm",
          sp.simplify(npr.dot(npr) - (1 + X ** 2 + yy ** 2) ** -3))
    # SA-5: the logarithmic derivative of the slope cos chi cos xi / sqrt(1 + q^2)
    Xt = sp.tan(xi)
    cchi = sp.sqrt(1 - Xt ** 2 / A ** 2)
    qq = B * cchi * sp.cos(xi)
    slope = cchi * sp.cos(xi) / sp.sqrt(1 + qq ** 2)
    L = -Xt * (1 + Xt ** 2) / (A ** 2 * cchi ** 2) - Xt
    check("SA-5", "Halley's curvature: d ln(cos chi cos xi / sqrt(1 + q^2))/dxi = L/(1 + q^2), "
          "L = -X (1 + X^2)/(a^2 cos^2 chi) - X",
          sp.simplify(sp.diff(sp.log(slope), xi) - L / (1 + qq ** 2)))
    # SA-5 in X = tan xi (the iteration's variable): |dT/dX| = |dT/dxi| cos^2 xi and its logarithmic derivative
    Xv, ch = sp.symbols("X_v chi", positive=True)
    cchi_x = sp.sqrt(1 - Xv ** 2 / A ** 2)
    slope_xi_x = 3 * cchi_x / sp.sqrt(1 + Xv ** 2) / (A * sp.sqrt(1 + (B * cchi_x / sp.sqrt(1 + Xv ** 2)) ** 2))
    slope_X = 3 * cchi_x / (A * (1 + Xv ** 2) * sp.sqrt(1 + Xv ** 2 + B ** 2 * cchi_x ** 2))
    check("SA-5", "|dT/dX| = |dT/dxi| cos^2 xi = 3 cos chi/(a R_J (1 + X^2) sqrt(1 + X^2 + b^2 cos^2 chi)) (R_J = 1)",
          sp.simplify(slope_xi_x / (1 + Xv ** 2) - slope_X))
    L_X = (-Xv / (A ** 2 * cchi_x ** 2) - 2 * Xv / (1 + Xv ** 2)
           - Xv * (1 - B ** 2 / A ** 2) / (1 + Xv ** 2 + B ** 2 * cchi_x ** 2))
    check("SA-5", "Halley's curvature in X: d ln|dT/dX|/dX = -X/(a^2 cos^2 chi) - 2X/(1 + X^2) "
          "- X (1 - b^2/a^2)/(1 + X^2 + b^2 cos^2 chi)", sp.simplify(sp.diff(sp.log(slope_X), Xv) - L_X))
    # SA-10: the density in chi, its logarithmic derivative, and the series' tail
    s_c, c_c = sp.sin(ch), sp.cos(ch)
    e_c = 1 + A ** 2 * s_c ** 2
    g_c = e_c + B ** 2 * c_c ** 2
    dens = c_c ** 2 / (e_c * sp.sqrt(g_c))
    dchi_gap = slope_X.subs(Xv, A * s_c) * A * c_c - 3 * dens  # zero for 0 < chi < pi/2 (|cos chi| = cos chi)
    worst_dchi = max(abs(sp.N(dchi_gap.subs({ch: sp.Rational(cv, 17), A: sp.Rational(av, 5), B: sp.Rational(bv, 9)}), 50))
                     for cv in (1, 9, 26) for av, bv in ((1, 1), (4, 2), (30, 1)))
    check("SA-10", "dT/dchi = |dT/dX| dX/dchi = 3 f/R_J with X = a sin chi, f = cos^2 chi/((1 + a^2 sin^2 chi) "
          "sqrt(1 + a^2 sin^2 chi + b^2 cos^2 chi)) (exact substitution at 9 points, 50 digits: %.1e)" % worst_dchi,
          bool(worst_dchi < 1e-40))
    check("SA-10", "f'/f = -sin chi (2/cos chi + cos chi (2 a^2/e + (a^2 - b^2)/g)) (each term >= 0 for a >= b: "
          "f decreases on [0, pi/2], T is convex in chi)",
          sp.simplify(sp.diff(sp.log(dens), ch) + s_c * (2 / c_c + c_c * (2 * A ** 2 / e_c + (A ** 2 - B ** 2) / g_c))))
    kk = sp.symbols("k", positive=True, integer=True)
    check("SA-10", "integral_chi^(pi/2) cos(2 k t) dt = -sin(2 k chi)/(2 k) for k >= 1 (the series' tail)",
          sp.simplify(sp.integrate(sp.cos(2 * kk * t), (t, ch, sp.pi / 2)) + sp.sin(2 * kk * ch) / (2 * kk)))
    th = sp.symbols("theta")
    check("SA-10", "the density's pole in cos(theta), theta = 2 chi: 1 + a^2 (1 - cos theta)/2 = 0 at cos theta = 1 + 2/a^2",
          sp.simplify((1 + A ** 2 * (1 - (1 + 2 / A ** 2)) / 2)))
    check("SA-10", "the center's tangent: T'(0) = -2 f(0)/(A_0 pi), f(0) = 1/sqrt(beta)",
          sp.simplify(dens.subs(ch, 0) - 1 / sp.sqrt(1 + B ** 2)))
    eps = sp.symbols("epsilon", positive=True)
    check("SA-10", "the edge's cubic: f(pi/2 - eps) = eps^2/alpha^(3/2) + O(eps^4)",
          sp.simplify(sp.limit(dens.subs(ch, sp.pi / 2 - eps) / eps ** 2, eps, 0) - (1 + A ** 2) ** sp.Rational(-3, 2)))
    sg = (2 * u2 - 1) * q / sp.sqrt(1 + q ** 2)
    check("SA-4", "cos^2 g = (1 + 4 u2 (1 - u2) q^2)/(1 + q^2) = 1 - sin^2 g",
          sp.simplify(1 - sg ** 2 - (1 + 4 * u2 * (1 - u2) * q ** 2) / (1 + q ** 2)))
    s_ = sp.sqrt(1 + A ** 2)
    check("SA-8", "cap height 1 - 1/sqrt(1 + a^2) = a^2/(s (1 + s))", sp.simplify(1 - 1 / s_ - A ** 2 / (s_ * (1 + s_))))
    # SA-6: rj_center = 3 Omega/(4 a b) within K + FFE_SAMPLE_CENTER_ROUNDINGS u for K <= 2^-40
    uf = Fraction(1, 2 ** 53)
    n_center = K["FFE_SAMPLE_CENTER_ROUNDINGS"]
    center_ok = all((1 + kk) * (1 + uf) ** 4 / (1 - uf) <= 1 + kk + n_center * uf
                    for kk in (Fraction(0), Fraction(1, 2 ** 56), Fraction(1, 2 ** 50), Fraction(1, 2 ** 40)))
    check("SA-6", "rj_center from the solid angle: (1 + K)(1 + u)^4/(1 - u) <= 1 + K + %d u for K = 0 .. 2^-40 "
          "(exact rationals; the left side minus K is increasing in K)" % n_center, center_ok, "fractions")
    uu = B * Xv / sp.sqrt(1 + B ** 2 + Xv ** 2)
    check("SA-10", "the wide cone's start: d/dX atan(b X/sqrt(1 + b^2 + X^2)) = b/((1 + X^2) sqrt(1 + b^2 + X^2)) "
          "(the slope of SA-5 as a -> inf, up to its constant)",
          sp.simplify(sp.diff(sp.atan(uu), Xv) - B / ((1 + Xv ** 2) * sp.sqrt(1 + B ** 2 + Xv ** 2))))
    tau_w = sp.symbols("tau", positive=True)
    X_tau = tau_w * sp.sqrt((1 + B ** 2) / (B ** 2 - tau_w ** 2))
    check("SA-10", "its inverse: u^2 = tau^2 at X = tau sqrt((1 + b^2)/(b^2 - tau^2)) (0 < tau < b; u, tau > 0)",
          sp.simplify(sp.together(uu.subs(Xv, X_tau) ** 2 - tau_w ** 2)))
    lune = 2 * sp.asin(sp.sin(xi) / sp.sqrt(2))
    check("SA-9", "the lune's slab law: d/dxi 2 asin(sin xi/sqrt 2) = 2 cos xi/sqrt(1 + cos^2 xi)",
          sp.simplify(sp.diff(lune, xi) ** 2 - (2 * sp.cos(xi) / sp.sqrt(1 + sp.cos(xi) ** 2)) ** 2))

    # SA-3, SA-5, SA-6 numerically (mpmath, 40 digits): the tail against the quadrature of
    # SA-2, the slope against the derivative, and the sensitivity bound
    tail = tail_claim or (lambda a, b, om: mp.mpf(2) / 3 * a * b * mp.elliprj(om, 1 + a * a + om, 1 + b * b + om, 1 + om))
    worst_tail = worst_slope = worst_sens = mp.mpf(0)
    with mp.workdps(40):
        for a, b in ((mp.mpf("0.5"), mp.mpf("0.2")), (mp.mpf("1e-12"), mp.mpf("3e-13")),
                     (mp.mpf("0.3"), mp.mpf("3e-13")), (mp.mpf("1e12"), mp.mpf("4e11")), (mp.mpf(3), mp.mpf(3) / 2)):
            alpha = 1 + a * a

            def S(x):  # sin g_Y at slab angle x, integrated in chi (X = a sin chi), scaled by 1/(a b)
                return 2 * mp.cos(x) ** 2 / (mp.sqrt(1 + (a * mp.sin(x)) ** 2 + (b * mp.cos(x)) ** 2)
                                             * (1 + (a * mp.sin(x)) ** 2))
            for sigma in (mp.mpf(0), mp.mpf("0.1"), mp.mpf("0.5"), mp.mpf("0.9"), mp.mpf("0.999")):
                om = alpha * sigma ** 2 / (1 - sigma ** 2)
                chi0 = mp.asin(sigma)
                pts = [chi0] + [mp.asin(mp.mpf(10) ** k / a) for k in range(-3, 14)
                                if chi0 < mp.asin(min(1, mp.mpf(10) ** k / a)) < mp.pi / 2] + [mp.pi / 2]
                s0 = S(chi0)  # scale to O(1): quad's accuracy is absolute
                ref = a * b * s0 * mp.quad(lambda x: S(x) / s0, pts)
                worst_tail = max(worst_tail, abs(tail(a, b, om) / ref - 1))
                # sensitivity |omega dT/domega / T|
                if sigma > 0:
                    der = mp.diff(lambda o: tail(a, b, o), om)
                    worst_sens = max(worst_sens, abs(om * der / tail(a, b, om)))
                # the slope dT/dxi of SA-5 against the derivative of the tail in xi
                xi0 = mp.atan(a * sigma)
                T = lambda x: tail(a, b, alpha * (mp.tan(x) / a) ** 2 / (1 - (mp.tan(x) / a) ** 2)) / tail(a, b, 0)
                cchi, cx = mp.sqrt(1 - sigma ** 2), mp.cos(xi0)
                qq = b * cchi * cx
                slope = -3 * cchi * cx / (a * mp.elliprj(0, alpha, 1 + b * b, 1) * mp.sqrt(1 + qq * qq))
                if 0 < sigma < mp.mpf("0.99"):
                    worst_slope = max(worst_slope, abs(mp.diff(T, xi0) / slope - 1))
    check("SA-3", "Tail = (2/3) a b R_J(omega, alpha + omega, beta + omega, 1 + omega) equals the slab "
          "quadrature of SA-2 (25 points from a = 1e-12 to 1e12, b/a to 3e-13): worst %.1e" % worst_tail,
          bool(worst_tail < mp.mpf("1e-30")), "mpmath")
    check("SA-5", "the slope dT/dxi = -3 cos chi cos xi/(a R_J(0, alpha, beta, 1) sqrt(1 + q^2)): worst %.1e"
          % worst_slope, bool(worst_slope < mp.mpf("1e-20")), "mpmath")
    check("SA-6", "sensitivity |omega T'(omega)/T| <= 3/2 on the grid (worst %.4f)" % worst_sens,
          bool(worst_sens <= mp.mpf(3) / 2), "mpmath")
    # SA-10 numerically: the n-term interpolant of the code's rule n = ceil(NATS/acosh(1 + 2/a^2)) against
    # the exact normalized tail (mpmath quadrature), and the rule's size limit
    nats, nmax = K["FFE_SAMPLE_SERIES_NATS"], K["FFE_SAMPLE_SERIES_MAX_TERMS"]
    worst_series = mp.mpf(0)
    with mp.workdps(30):
        for a, b in ((mp.mpf("0.01"), mp.mpf("0.005")), (mp.mpf("0.25"), mp.mpf("0.02")),
                     (mp.mpf("0.67"), mp.mpf("0.33")), (mp.mpf(1), mp.mpf("1e-6")), (mp.mpf(2), mp.mpf("1.5"))):
            nterm = max(2, int(mp.ceil(nats / mp.acosh(1 + 2 / a ** 2))))
            fth = lambda c_th: (1 + c_th) / 2 / ((1 + a * a * (1 - c_th) / 2)
                                                 * mp.sqrt(1 + a * a * (1 - c_th) / 2 + b * b * (1 + c_th) / 2))
            fj = [fth(mp.cos(j * mp.pi / nterm)) for j in range(nterm + 1)]
            fj[0] /= 2
            fj[-1] /= 2
            coef = []
            for k in range(nterm + 1):
                v = 2 * mp.fsum(fj[j] * mp.cos(k * j * mp.pi / nterm) for j in range(nterm + 1)) / nterm
                coef.append(v / 2 if k in (0, nterm) else v)
            tot = mp.quad(lambda x: fth(mp.cos(2 * x)), [0, mp.pi / 2])
            for chi_v in (mp.mpf("0.1"), mp.mpf("0.7"), mp.mpf("1.2"), mp.mpf("1.5")):
                exact = mp.quad(lambda x: fth(mp.cos(2 * x)), [chi_v, mp.pi / 2]) / tot
                approx = (coef[0] * (mp.pi - 2 * chi_v) - mp.fsum(coef[k] / k * mp.sin(2 * k * chi_v)
                                                                  for k in range(1, nterm + 1))) / (coef[0] * mp.pi)
                worst_series = max(worst_series, abs(approx - exact))
    check("SA-10", "the start's series (n from FFE_SAMPLE_SERIES_NATS = %d, a = 0.01 .. 2) is within %.1e of T "
          "(a start: one tail evaluation then suffices)" % (nats, worst_series), bool(worst_series < mp.mpf("1e-9")),
          "mpmath")
    a_lim = mp.sqrt(2 / (mp.cosh(mp.mpf(nats) / nmax) - 1))
    check("SA-10", "FFE_SAMPLE_SERIES_MAX_TERMS = %d terms cover tan_major <= %.2f" % (nmax, a_lim),
          bool(a_lim > 2), "mpmath")
    u = sp.Rational(1, 2 ** 53)
    check("SA-6", "FFE_SAMPLE_TAIL_ROUNDINGS = %s >= 8 (omega) x 3/2 (sensitivity) + 4 (tan, quotient)"
          % K.q("FFE_SAMPLE_TAIL_ROUNDINGS"), bool(K.q("FFE_SAMPLE_TAIL_ROUNDINGS") >= 16))
    amax = K.q("FFE_SAMPLE_MAX_TANGENT")
    check("SA-3", "FFE_SAMPLE_MAX_TANGENT: a^2 b^2 <= a^4 <= 2^1000 and alpha + omega finite",
          bool(amax ** 4 <= sp.Integer(2) ** 1000))
    amin = K.q("FFE_SAMPLE_MIN_TANGENT")
    check("SA-3", "FFE_SAMPLE_MIN_TANGENT: 3/(a R_J) finite: 1/a <= 2^960 < 2^1020",
          bool(1 / amin <= sp.Integer(2) ** 960))
    steps = K["FFE_SAMPLE_MAX_STEPS"]
    check("SA-5", "FFE_SAMPLE_MAX_STEPS = %d halvings of [0, a] reach an ulp (2^-52 X) of any X >= 2^-48 a" % steps,
          bool(sp.Integer(2) ** -steps <= sp.Rational(1, 2 ** 52) / 2 ** 48))
    check("SA-5", "FFE_SAMPLE_STEP_RATIO = 2^-52: one ulp of the slab angle",
          K.q("FFE_SAMPLE_STEP_RATIO") == sp.Rational(1, 2 ** 52))
    check("SA-5", "FFE_SAMPLE_LOCAL_RESIDUAL = 2^-55 = u/4: the local stop's remainder is below a quarter ulp of w in [1/2, 1]",
          K.q("FFE_SAMPLE_LOCAL_RESIDUAL") == u / 4)
    check("SA-7", "FFE_SAMPLE_INSIDE_SLACK = %s >= 8 u (a unit vector's rounding in the tangent plane)"
          % K.q("FFE_SAMPLE_INSIDE_SLACK"), bool(K.q("FFE_SAMPLE_INSIDE_SLACK") >= 8 * u))


CHECKS = (symbolic_checks, derivation_checks, secular_model_checks, circle_checks, deflation_scale_checks, rim_sign_checks, thin_checks,
          far_pole_checks, near_rim_checks, negligible_y_checks,
          exact_truncation_checks,
          same_cone_checks, numeric_checks, bounds_checks,
          far_field_checks, certify_checks, tolerance_checks, tol_plain_coordinate_checks,
          tol_root_bound_checks, cr_checks, cr_agm_checks, cr_agm_positive_checks, cr_rim_checks, cr_slope_checks, cr_shifted_checks, cr_ball_checks, shipped_constant_checks, agm_rounding_checks,
          carlson_rounding_checks, carlson_shifted_rounding_checks, rounding_count_checks, eft5_model_checks,
          sampling_checks, sampling_local_stop_checks, gappa_checks, coq_checks)

# For the self-test: changes of *shipped* values, each written into a copy of
# src/ffe_constants.h; the checks that read the constant run against the copy and at
# least one must fail (a proof that checked a copy of the number would not notice).
SHIPPED_MUTATIONS = (
    ("FFE_DOT_FILTER", "0x1p-104"),             # below the Dot2 stage's 7.01 u^2 (EFT-5)
    ("FFE_CARLSON_ERROR_PER_STEP", "10"),       # below the propagated duplication bound (W-8)
    ("FFE_SMALL_CONE_THRESHOLD", "0x1p-20"),    # the series no longer within 2^-100 (W-6)
    ("FFE_OUTWARD_REL", "0x1p-60"),             # outward rounding too small (C-3)
    ("FFE_TOL_PLAIN_COORD_RADIUS", "0x1p-56"),  # below the plain coordinates' errors (C-10)
    ("FFE_TOL_TANGENT_ROUNDING", "0x1p-53"),    # below gamma_5 (C-11)
    ("FFE_NEGLIGIBLE_SQUARE", "0x1p-1100"),     # weights into the subnormal range (S-6, Gappa)
    ("FFE_EXACT_MAX_RATIONAL_BITS", "4000"),    # below the exact path's products (X-4)
    ("FFE_DD_OP_ERROR", "0x1p-106"),            # below the dd operations' measured errors (CR-2)
    ("FFE_CR_AGM_TAIL_BOUND", "0x1p-90"),       # the dd AGM stopping with a tail above its bound (CR-7)
    ("FFE_CR_SLOPE_MARGIN", "0x1.004p+0"),      # the slope's lower bound above the slope (CR-4b)
    ("FFE_CR_AGM_POSITIVE_ERROR_QUADRATIC", "0"),  # the positive-term AGM's bound below its propagation (CR-7b)
)


def run_checks(functions):
    """Run the check functions, recording which constants each reads."""
    for fn in functions:
        K.reader = fn.__name__
        fn()
    K.reader = None


def mutated_header(name, literal, directory):
    """A copy of src/ffe_constants.h with NAME's value replaced; its path."""
    import re
    path = os.path.join(constants.ROOT, constants.HEADERS[0])
    text = open(path).read()
    new, n = re.subn(r"^(#define %s )\S+" % name, r"\g<1>%s" % literal, text, flags=re.M)
    assert n == 1, name
    out = os.path.join(directory, "ffe_constants.h")
    with open(out, "w") as f:
        f.write(new)
    return out


def shipped_mutation_self_test():
    """Each SHIPPED_MUTATIONS entry against the checks that read it; returns
    the lines to print and whether every mutation was caught."""
    global K
    import tempfile
    shipped = K
    run_checks(CHECKS)  # the normal run, to learn which check reads which constant
    normal_lines = report_normal_run()
    results.clear()
    lines, caught = [], True
    for name, literal in SHIPPED_MUTATIONS:
        readers = [fn for fn in CHECKS if fn.__name__ in shipped.readers.get(name, ())]
        with tempfile.TemporaryDirectory() as d:
            K = ShippedConstants(constants.load({constants.HEADERS[0]: mutated_header(name, literal, d)}))
            run_checks(readers)
        failed = [r for r in results if not r[2]]
        caught = caught and bool(failed)
        lines.append("  %s %s -> %s: %d of %d checks fail (%s)" % (
            name, shipped.table[name].text, literal, len(failed), len(results),
            ", ".join(sorted(set("%s %s" % (r[3], r[1].split(":")[0] if r[3] in ("gappa", "coq") else r[0])
                                 for r in failed))) or "NOT CAUGHT"))
        results.clear()
    K = shipped
    return normal_lines, lines, caught


def report_normal_run():
    """The lines of the normal run's report (every check, the constants read,
    the counts); results and K.readers are those of run_checks(CHECKS)."""
    lines = ["%-5s %-6s %-5s %s" % (label, tool, "ok" if ok else "FAIL", statement)
             for label, statement, ok, tool in results]
    unread = sorted(set(K.table) - set(K.readers))
    lines.append("shipped constants read by the checks: %d of %d (not read: %s)"
                 % (len(K.table) - len(unread), len(K.table), ", ".join(unread) or "none"))
    nfail = sum(1 for r in results if not r[2])
    lines.append("%d passed, %d failed" % (len(results) - nfail, nfail))
    return lines


def main():
    if "--emit" in sys.argv:
        # the Gappa inputs with the shipped values filled in, to run gappa by hand
        d = sys.argv[sys.argv.index("--emit") + 1]
        os.makedirs(d, exist_ok=True)
        here = os.path.dirname(os.path.abspath(__file__))
        for name in GAPPA_FILES:
            with open(os.path.join(d, name), "w") as f:
                f.write(constants.substitute(open(os.path.join(here, name)).read(), K.table))
        print("wrote %s to %s" % (", ".join(GAPPA_FILES), d))
        return 0
    if "--self-test" in sys.argv:
        # A changed shipped constant must fail the checks that read it.
        # It starts with the normal run (printed first, so that one run of
        # --self-test shows both) to learn which check reads which constant.
        normal_lines, mutation_lines, caught = shipped_mutation_self_test()
        normal_ok = normal_lines[-1].endswith(" 0 failed")
        print("\n".join(normal_lines))
        # A wrong statement must fail: a sign flipped in Q's (3,3) entry, a
        # wrong solid-angle formula (2/3 instead of 4/3), a wrong cap form, a
        # wrong determinant (S-11) and rounding bounds below gamma_3 (gappa).
        bad_Q = Q.copy()
        bad_Q[2, 2] = x ** 2 / a1 + y ** 2 / a2 + 1
        symbolic_checks(Qm=bad_Q)
        numeric_checks(lambda A, B: 2 * A * B / 3 * mp.elliprj(0, 1 + A ** 2, 1 + B ** 2, 1))
        bounds_checks(cap=lambda s_: 2 * sp.pi * s_ ** 2 / (2 + sp.sqrt(1 - s_ ** 2)))
        far_field_checks(det_scale=2)
        circle_checks(minor_claim=lambda l, az, M, mv: l * az / M)
        deflation_scale_checks(degree_claim=1)
        thin_checks(bound_factor=2)
        secular_model_checks(beta_power=2)
        far_pole_checks(delta_claim=mp.mpf(2) ** -140)
        near_rim_checks(log2_claim=40)
        negligible_y_checks(log2_claim=160)
        exact_truncation_checks(extra_bits=5)
        certify_checks(rule_shift=1, widen=2.0 ** -60, power=1)
        tolerance_checks(k_omega=sp.Rational(1, 2 ** 40), far_share=sp.Rational(1, 2))
        tol_plain_coordinate_checks(radius_claim=Fraction(1, 2 ** 56), samples=400)
        tol_root_bound_checks(rounding_claim=Fraction(0), samples=300)
        cr_checks(op_claim=Fraction(2, 2 ** 106), half_gap=Fraction(1), data_claim=0)
        agm_rounding_checks(claim=lambda n: (n * n + 5 * n + 10) * U + Fraction(1, 2 ** 56))
        cr_agm_checks(claim=lambda n: (n * n + 5 * n + 10) * Fraction(1, 2 ** 101) + Fraction(1, 2 ** 103),
                      sensitivity_claim=0.5)
        cr_agm_positive_checks(claim=lambda n: (n * n + 50 * n + 60) * Fraction(1, 2 ** 101))
        cr_rim_checks(rim_sign=1, keep=2, bound_rest=False, div_claim=Fraction(101, 100), samples=200)
        cr_ball_checks(op_share=0, samples=300)
        cr_slope_checks(samples=200, newton_claim=1 + 2.0 ** -30)
        cr_shifted_checks(samples=150, direction=1.0)
        carlson_rounding_checks(claim=lambda m: (10 * m + 20) * U + Fraction(1, 2 ** 58))
        carlson_shifted_rounding_checks(claim=lambda m: (10 * m + 20) * U + Fraction(1, 2 ** 58))
        rounding_count_checks(claimed=4)
        eft5_model_checks(dot_claim=sp.Rational(69, 10), det_claim=sp.Rational(211, 10))
        # SA-3 without the shift of p: R_J(omega, alpha + omega, beta + omega, 1)
        sampling_checks(tail_claim=lambda a, b, om: mp.mpf(2) / 3 * a * b * mp.elliprj(om, 1 + a * a + om,
                                                                                       1 + b * b + om, 1))
        sampling_local_stop_checks(drop_edge_term=True, slope_roundings=1, samples=200)
        gappa_checks(tighten=True)
        coq_checks(tighten=True)
        failed = [r for r in results if not r[2]]
        per_tool = {}
        for r in results:
            n_fail, n = per_tool.get(r[3], (0, 0))
            per_tool[r[3]] = (n_fail + (not r[2]), n + 1)
        print("self-test: %d of %d checks fail on the wrong statements (%s)" % (
            len(failed), len(results),
            ", ".join("%s %d of %d" % (t, f, n) for t, (f, n) in sorted(per_tool.items()))))
        print("self-test: changed shipped constants (a copy of src/ffe_constants.h each):")
        print("\n".join(mutation_lines))
        # the normal run must pass, every tool must reject at least one of its
        # wrong statements, and every changed shipped constant at least one check
        return 0 if normal_ok and all(f > 0 for f, _ in per_tool.values()) and caught else 1
    run_checks(CHECKS)
    lines = report_normal_run()
    print("\n".join(lines))
    return 0 if lines[-1].endswith(" 0 failed") else 1


if __name__ == "__main__":
    sys.exit(main())
