// SPDX-License-Identifier: GPL-3.0-or-later
// The exact path (include/ffe_exact.h): certified classification in filtered
// stages, correctly rounded tangents and a solid angle with a justified
// enclosure. Lemmas: proofs/exact.md (X-1 .. X-4).
// (classification X-1, Ziv rounding X-2, the solid angle bound X-3, limits X-4)
#include <CGAL/Algebraic_kernel_d_1.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>
#include <CGAL/Interval_nt.h>
#include <mpfr.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

extern "C" {
#include "ffe_exact.h"
}
#include "ffe_constants.h"  // the proved numbers, each with its lemma (X-2 .. X-5)
#include "internal.h"       // the reading of the ellipse (ffei_principal_frame_of), shared with the robust path

namespace {

typedef CGAL::Interval_nt<true> Iv;  // protected: sets and restores the rounding mode itself
typedef CGAL::Gmpq Q;
typedef CGAL::Algebraic_kernel_d_1<CGAL::Gmpz> AK;
typedef AK::Polynomial_1 Poly;
typedef AK::Algebraic_real_1 Root;
typedef AK::Bound Bound;

// Size limit on the exact rationals: the bits of a numerator or a
// denominator. Products of the inputs stay far below it for any finite
// input (at most ~2 * (2 * 1074 + 53) * 4 bits); it bounds the work of a call.
const size_t max_rational_bits = FFE_EXACT_MAX_RATIONAL_BITS;

template <class T>
struct Local {
    T x, y, z, l1, l2;
};

// The local problem in T (intervals or exact rationals), read as the robust
// path reads it (src/internal.h: ffei_principal_frame_of gives the principal
// order E1, E2 of the axes and the half-lengths; x = C.E1, y = C.E2,
// z = det[C, E1, E2], evaluated in T).
template <class T>
Local<T> local_coordinates(const double c[3], const double u[3], const double v[3], double lx, double ly)
{
    ffei_principal_frame f = ffei_principal_frame_of(u, v, lx, ly);
    T C[3] = {T(c[0]), T(c[1]), T(c[2])}, U[3] = {T(f.e1[0]), T(f.e1[1]), T(f.e1[2])},
      V[3] = {T(f.e2[0]), T(f.e2[1]), T(f.e2[2])};
    T n0 = U[1] * V[2] - U[2] * V[1], n1 = U[2] * V[0] - U[0] * V[2], n2 = U[0] * V[1] - U[1] * V[0];
    Local<T> L;
    L.x = C[0] * U[0] + C[1] * U[1] + C[2] * U[2];
    L.y = C[0] * V[0] + C[1] * V[1] + C[2] * V[2];
    L.z = C[0] * n0 + C[1] * n1 + C[2] * n2;
    L.l1 = T(f.l1);
    L.l2 = T(f.l2);
    return L;
}

// the rim measure (l1 l2)^2 - (x l2)^2 - (y l1)^2 (S-8)
template <class T>
T rim_measure(const Local<T> &L)
{
    T a = L.l1 * L.l2, b = L.x * L.l2, c = L.y * L.l1;
    return a * a - b * b - c * c;
}

// coefficients of det(mu I - P) = mu^3 + c2 mu^2 + c1 mu + c0, P = diag(l1^2, l2^2, 0) - c c^T
template <class T>
void char_poly(const Local<T> &L, T &c2, T &c1, T &c0)
{
    T a1 = L.l1 * L.l1, a2 = L.l2 * L.l2;
    T p00 = a1 - L.x * L.x, p11 = a2 - L.y * L.y, p22 = -(L.z * L.z);
    T p01 = -(L.x * L.y), p02 = -(L.x * L.z), p12 = -(L.y * L.z);
    T tr = p00 + p11 + p22;
    T m2 = (p00 * p11 - p01 * p01) + (p00 * p22 - p02 * p02) + (p11 * p22 - p12 * p12);
    T det = -(a1 * a2 * L.z * L.z);
    c2 = -tr;
    c1 = m2;
    c0 = -det;
}

template <class T>
T cubic_discriminant(const T &c2, const T &c1, const T &c0)
{
    // of mu^3 + c2 mu^2 + c1 mu + c0
    return T(18) * c2 * c1 * c0 - T(4) * c2 * c2 * c2 * c0 + c2 * c2 * c1 * c1 - T(4) * c1 * c1 * c1
           - T(27) * c0 * c0;
}

int sign_iv(const Iv &v)
{
    if (v.inf() > 0) return 1;
    if (v.sup() < 0) return -1;
    return 2;  // undecided
}

int sign_q(const Q &v)
{
    return CGAL::sign(v) == CGAL::POSITIVE ? 1 : (CGAL::sign(v) == CGAL::NEGATIVE ? -1 : 0);
}

bool too_big(const Q &v)
{
    return mpz_sizeinbase(mpq_numref(v.mpq()), 2) > max_rational_bits
           || mpz_sizeinbase(mpq_denref(v.mpq()), 2) > max_rational_bits;
}

struct Classified {
    ffe_exact_classification c;
    bool limit;
};

Classified classify(const double c[3], const double u[3], const double v[3], double lx, double ly)
{
    Classified r;
    r.limit = false;
    ffe_exact_classification &o = r.c;
    o.exact_circle = lx == ly && lx > 0;
    o.stage_rim = 0;
    o.stage_circular = 0;
    o.stage_height = FFE_STAGE_INTERVAL;
    if (std::max(lx, ly) == 0) { o.kind = FFE_KIND_POINT; o.stage = FFE_STAGE_INTERVAL; return r; }
    if (std::min(lx, ly) == 0) { o.kind = FFE_KIND_SEGMENT; o.stage = FFE_STAGE_INTERVAL; return r; }
    Local<Iv> Li = local_coordinates<Iv>(c, u, v, lx, ly);
    int sz = sign_iv(Li.z);
    Local<Q> Lq;
    bool have_q = false;
    if (sz == 2) {
        Lq = local_coordinates<Q>(c, u, v, lx, ly);
        have_q = true;
        sz = sign_q(Lq.z);
        o.stage_height = FFE_STAGE_EXACT;
    }
    if (sz == 0) {
        int sr = sign_iv(rim_measure(Li));
        o.stage_rim = FFE_STAGE_INTERVAL;
        if (sr == 2) {
            if (!have_q) { Lq = local_coordinates<Q>(c, u, v, lx, ly); have_q = true; }
            sr = sign_q(rim_measure(Lq));
            o.stage_rim = FFE_STAGE_EXACT;
        }
        o.kind = sr > 0 ? FFE_KIND_OBSERVER_INSIDE : (sr == 0 ? FFE_KIND_OBSERVER_ON_RIM : FFE_KIND_EDGE_ON);
    } else {
        Iv c2, c1, c0;
        char_poly(Li, c2, c1, c0);
        int sd = sign_iv(cubic_discriminant(c2, c1, c0));
        o.stage_circular = FFE_STAGE_INTERVAL;
        if (sd == 2) {
            if (!have_q) { Lq = local_coordinates<Q>(c, u, v, lx, ly); have_q = true; }
            Q q2, q1, q0;
            char_poly(Lq, q2, q1, q0);
            Q disc = cubic_discriminant(q2, q1, q0);
            r.limit = too_big(disc);
            sd = sign_q(disc);
            o.stage_circular = FFE_STAGE_EXACT;
        }
        // the discriminant of the characteristic polynomial of a symmetric
        // matrix is >= 0; zero iff a repeated eigenvalue, here the positive one
        o.kind = sd == 0 ? FFE_KIND_CIRCULAR_CONE : FFE_KIND_GENERIC;
    }
    o.stage = std::max(o.stage_height, std::max(o.stage_rim, o.stage_circular));
    return r;
}

// ---------------------------------------------------------------- rounding

struct Mp {
    mpfr_t v;
    explicit Mp(int bits) { mpfr_init2(v, bits); }
    ~Mp() { mpfr_clear(v); }
    Mp(const Mp &) = delete;
    Mp &operator=(const Mp &) = delete;
};

void set_q(mpfr_t out, const Q &q, mpfr_rnd_t rnd) { mpfr_set_q(out, q.mpq(), rnd); }

// An enclosure [lo, hi] of a positive real and whether its rounding to
// nearest binary64 is decided.
struct Enclosure {
    double lo, hi, nearest;
    bool decided;
};

Enclosure decide(const mpfr_t lo, const mpfr_t hi)
{
    Enclosure e;
    e.lo = mpfr_get_d(lo, MPFR_RNDD);
    e.hi = mpfr_get_d(hi, MPFR_RNDU);
    double a = mpfr_get_d(lo, MPFR_RNDN), b = mpfr_get_d(hi, MPFR_RNDN);
    e.decided = a == b;  // RN is monotonic: the exact value in [lo, hi] rounds to it too
    e.nearest = a;
    return e;
}

// sqrt(num / den) for rational enclosures num in [nl, nh], den in [dl, dh], all > 0
Enclosure sqrt_ratio(const Q &nl, const Q &nh, const Q &dl, const Q &dh, int bits)
{
    Q qlo = nl / dh, qhi = nh / dl;
    Mp lo(bits), hi(bits);
    set_q(lo.v, qlo, MPFR_RNDD);
    set_q(hi.v, qhi, MPFR_RNDU);
    mpfr_sqrt(lo.v, lo.v, MPFR_RNDD);
    mpfr_sqrt(hi.v, hi.v, MPFR_RNDU);
    return decide(lo.v, hi.v);
}

// Carlson's R_J(0, y, z, p) in MPFR at `bits` bits (the algorithm of
// src/solid_angle.c), and the number of duplication steps it took.
void carlson_rj0(mpfr_t out, const mpfr_t y0, const mpfr_t z0, const mpfr_t p0, const mpfr_t delta,
                 int bits, int *steps)
{
    Mp x(bits), y(bits), z(bits), p(bits), a(bits), a0(bits), sum(bits), scale(bits), t(bits), sx(bits),
        sy(bits), sz(bits), sp(bits), lam(bits), d(bits), e(bits), dev(bits), rc(bits), s(bits);
    mpfr_set_ui(x.v, 0, MPFR_RNDN);
    mpfr_set(y.v, y0, MPFR_RNDN);
    mpfr_set(z.v, z0, MPFR_RNDN);
    mpfr_set(p.v, p0, MPFR_RNDN);
    // a0 = (y + z + 2p) / 5
    mpfr_add(a0.v, y.v, z.v, MPFR_RNDN);
    mpfr_add(a0.v, a0.v, p.v, MPFR_RNDN);
    mpfr_add(a0.v, a0.v, p.v, MPFR_RNDN);
    mpfr_div_ui(a0.v, a0.v, 5, MPFR_RNDN);
    mpfr_set(a.v, a0.v, MPFR_RNDN);
    // dev = max |a0 - v|
    mpfr_set(dev.v, a0.v, MPFR_RNDN);  // |a0 - 0|
    for (mpfr_srcptr w : {y.v, z.v, p.v}) {
        mpfr_sub(t.v, a0.v, w, MPFR_RNDN);
        mpfr_abs(t.v, t.v, MPFR_RNDN);
        mpfr_max(dev.v, dev.v, t.v, MPFR_RNDN);
    }
    mpfr_set_ui(sum.v, 0, MPFR_RNDN);
    mpfr_set_ui(scale.v, 1, MPFR_RNDN);
    const long stop_exp = -(bits / FFE_EXACT_RJ_STOP_DIVISOR + FFE_EXACT_RJ_STOP_OFFSET);  // deviations below 2^stop_exp of A
    int m = 0;
    for (; m < FFE_EXACT_CARLSON_MAX_STEPS; ++m) {
        mpfr_mul(t.v, scale.v, dev.v, MPFR_RNDN);
        mpfr_div(t.v, t.v, a.v, MPFR_RNDN);
        if (mpfr_cmp_si_2exp(t.v, 1, stop_exp) <= 0)
            break;
        mpfr_sqrt(sx.v, x.v, MPFR_RNDN);
        mpfr_sqrt(sy.v, y.v, MPFR_RNDN);
        mpfr_sqrt(sz.v, z.v, MPFR_RNDN);
        mpfr_sqrt(sp.v, p.v, MPFR_RNDN);
        mpfr_mul(lam.v, sx.v, sy.v, MPFR_RNDN);
        mpfr_fma(lam.v, sx.v, sz.v, lam.v, MPFR_RNDN);
        mpfr_fma(lam.v, sy.v, sz.v, lam.v, MPFR_RNDN);
        mpfr_add(d.v, sp.v, sx.v, MPFR_RNDN);
        mpfr_add(t.v, sp.v, sy.v, MPFR_RNDN);
        mpfr_mul(d.v, d.v, t.v, MPFR_RNDN);
        mpfr_add(t.v, sp.v, sz.v, MPFR_RNDN);
        mpfr_mul(d.v, d.v, t.v, MPFR_RNDN);
        // e = scale^3 delta / d^2, R_C(1, 1 + e) = atan(sqrt e) / sqrt e (e > 0)
        mpfr_mul(e.v, scale.v, scale.v, MPFR_RNDN);
        mpfr_mul(e.v, e.v, scale.v, MPFR_RNDN);
        mpfr_mul(e.v, e.v, delta, MPFR_RNDN);
        mpfr_div(e.v, e.v, d.v, MPFR_RNDN);
        mpfr_div(e.v, e.v, d.v, MPFR_RNDN);
        if (mpfr_zero_p(e.v)) {
            mpfr_set_ui(rc.v, 1, MPFR_RNDN);
        } else {
            mpfr_sqrt(s.v, e.v, MPFR_RNDN);
            mpfr_atan(rc.v, s.v, MPFR_RNDN);
            mpfr_div(rc.v, rc.v, s.v, MPFR_RNDN);
        }
        mpfr_mul(t.v, scale.v, rc.v, MPFR_RNDN);
        mpfr_div(t.v, t.v, d.v, MPFR_RNDN);
        mpfr_add(sum.v, sum.v, t.v, MPFR_RNDN);
        for (mpfr_ptr w : {a.v, x.v, y.v, z.v, p.v}) {
            mpfr_add(w, w, lam.v, MPFR_RNDN);
            mpfr_div_ui(w, w, 4, MPFR_RNDN);
        }
        mpfr_div_ui(scale.v, scale.v, 4, MPFR_RNDN);
    }
    *steps = m;
    // the fifth-order series in X, Y, Z, P (Carlson 1995)
    Mp inv(bits), X(bits), Y(bits), Z(bits), P(bits), E2(bits), E3(bits), E4(bits), E5(bits), ser(bits),
        u(bits);
    mpfr_div(inv.v, scale.v, a.v, MPFR_RNDN);
    mpfr_mul(X.v, a0.v, inv.v, MPFR_RNDN);  // (a0 - x0) inv with x0 = 0
    mpfr_sub(Y.v, a0.v, y0, MPFR_RNDN);
    mpfr_mul(Y.v, Y.v, inv.v, MPFR_RNDN);
    mpfr_sub(Z.v, a0.v, z0, MPFR_RNDN);
    mpfr_mul(Z.v, Z.v, inv.v, MPFR_RNDN);
    mpfr_add(P.v, X.v, Y.v, MPFR_RNDN);
    mpfr_add(P.v, P.v, Z.v, MPFR_RNDN);
    mpfr_div_si(P.v, P.v, -2, MPFR_RNDN);
    // E2 = XY + XZ + YZ - 3P^2
    mpfr_mul(E2.v, X.v, Y.v, MPFR_RNDN);
    mpfr_fma(E2.v, X.v, Z.v, E2.v, MPFR_RNDN);
    mpfr_fma(E2.v, Y.v, Z.v, E2.v, MPFR_RNDN);
    mpfr_sqr(u.v, P.v, MPFR_RNDN);
    mpfr_mul_ui(u.v, u.v, 3, MPFR_RNDN);
    mpfr_sub(E2.v, E2.v, u.v, MPFR_RNDN);
    // xyz = X Y Z; E3 = xyz + 2 E2 P + 4 P^3
    Mp xyz(bits), p3(bits);
    mpfr_mul(xyz.v, X.v, Y.v, MPFR_RNDN);
    mpfr_mul(xyz.v, xyz.v, Z.v, MPFR_RNDN);
    mpfr_sqr(p3.v, P.v, MPFR_RNDN);
    mpfr_mul(p3.v, p3.v, P.v, MPFR_RNDN);
    mpfr_mul(E3.v, E2.v, P.v, MPFR_RNDN);
    mpfr_mul_ui(E3.v, E3.v, 2, MPFR_RNDN);
    mpfr_add(E3.v, E3.v, xyz.v, MPFR_RNDN);
    mpfr_mul_ui(u.v, p3.v, 4, MPFR_RNDN);
    mpfr_add(E3.v, E3.v, u.v, MPFR_RNDN);
    // E4 = (2 xyz + E2 P + 3 P^3) P
    mpfr_mul_ui(E4.v, xyz.v, 2, MPFR_RNDN);
    mpfr_fma(E4.v, E2.v, P.v, E4.v, MPFR_RNDN);
    mpfr_mul_ui(u.v, p3.v, 3, MPFR_RNDN);
    mpfr_add(E4.v, E4.v, u.v, MPFR_RNDN);
    mpfr_mul(E4.v, E4.v, P.v, MPFR_RNDN);
    // E5 = xyz P^2
    mpfr_sqr(E5.v, P.v, MPFR_RNDN);
    mpfr_mul(E5.v, E5.v, xyz.v, MPFR_RNDN);
    // series = 1 - 3E2/14 + E3/6 + 9E2^2/88 - 3E4/22 - 9E2E3/52 + 3E5/26
    mpfr_set_ui(ser.v, 1, MPFR_RNDN);
    mpfr_mul_si(u.v, E2.v, -3, MPFR_RNDN); mpfr_div_ui(u.v, u.v, 14, MPFR_RNDN); mpfr_add(ser.v, ser.v, u.v, MPFR_RNDN);
    mpfr_div_ui(u.v, E3.v, 6, MPFR_RNDN); mpfr_add(ser.v, ser.v, u.v, MPFR_RNDN);
    mpfr_sqr(u.v, E2.v, MPFR_RNDN); mpfr_mul_ui(u.v, u.v, 9, MPFR_RNDN); mpfr_div_ui(u.v, u.v, 88, MPFR_RNDN);
    mpfr_add(ser.v, ser.v, u.v, MPFR_RNDN);
    mpfr_mul_si(u.v, E4.v, -3, MPFR_RNDN); mpfr_div_ui(u.v, u.v, 22, MPFR_RNDN); mpfr_add(ser.v, ser.v, u.v, MPFR_RNDN);
    mpfr_mul(u.v, E2.v, E3.v, MPFR_RNDN); mpfr_mul_si(u.v, u.v, -9, MPFR_RNDN); mpfr_div_ui(u.v, u.v, 52, MPFR_RNDN);
    mpfr_add(ser.v, ser.v, u.v, MPFR_RNDN);
    mpfr_mul_ui(u.v, E5.v, 3, MPFR_RNDN); mpfr_div_ui(u.v, u.v, 26, MPFR_RNDN); mpfr_add(ser.v, ser.v, u.v, MPFR_RNDN);
    // out = scale series / (a sqrt a) + 6 sum
    mpfr_sqrt(u.v, a.v, MPFR_RNDN);
    mpfr_mul(u.v, u.v, a.v, MPFR_RNDN);
    mpfr_mul(out, scale.v, ser.v, MPFR_RNDN);
    mpfr_div(out, out, u.v, MPFR_RNDN);
    mpfr_mul_ui(t.v, sum.v, 6, MPFR_RNDN);
    mpfr_add(out, out, t.v, MPFR_RNDN);
}

// Omega(A, B) = (4/3) A B R_J(0, 1 + A^2, 1 + B^2, 1) for the float-free
// MPFR values A >= B > 0, with the relative error radius of X-3.
void omega_mpfr(mpfr_t out, const mpfr_t A, const mpfr_t B, int bits, double *radius)
{
    Mp y(bits), z(bits), p(bits), delta(bits), t(bits);
    mpfr_sqr(y.v, B, MPFR_RNDN);
    mpfr_add_ui(y.v, y.v, 1, MPFR_RNDN);
    mpfr_sqr(z.v, A, MPFR_RNDN);
    mpfr_add_ui(z.v, z.v, 1, MPFR_RNDN);
    mpfr_set_ui(p.v, 1, MPFR_RNDN);
    mpfr_mul(delta.v, A, B, MPFR_RNDN);
    mpfr_sqr(delta.v, delta.v, MPFR_RNDN);
    int steps = 0;
    carlson_rj0(t.v, y.v, z.v, p.v, delta.v, bits, &steps);
    mpfr_mul(out, A, B, MPFR_RNDN);
    mpfr_mul(out, out, t.v, MPFR_RNDN);
    mpfr_mul_ui(out, out, 4, MPFR_RNDN);
    mpfr_div_ui(out, out, 3, MPFR_RNDN);
    // 40 roundings per duplication step and 120 for the rest, each at most
    // 2^-bits relative, on positive terms (the series is 1 + O(2^-4)); the
    // truncation of the series is below 3.01 eps^6 <= 2^-(bits + 17) for every bits
    *radius = std::ldexp(FFE_EXACT_RJ_ROUNDINGS_PER_STEP * (double)steps + FFE_EXACT_RJ_ROUNDINGS_BASE, -bits)
              + std::ldexp(1.0, -(bits + FFE_EXACT_RJ_TRUNCATION_BITS));
}

void set_constant(ffe_exact_cone *o, double tmaj, double tmin, double om)
{
    o->tan_major = o->tan_major_lo = o->tan_major_hi = tmaj;
    o->tan_minor = o->tan_minor_lo = o->tan_minor_hi = tmin;
    o->solid_angle = o->solid_angle_lo = o->solid_angle_hi = om;
    // pi and 2 pi are not doubles: fl(pi) < pi < next double, likewise 2 pi
    if (om == FFE_PI || om == FFE_TWO_PI)
        o->solid_angle_hi = std::nextafter(om, INFINITY);
}

std::vector<std::pair<Root, unsigned>> real_roots(const Q &c2, const Q &c1, const Q &c0, int degree)
{
    // clear the denominators (powers of two for float-derived rationals)
    mpz_t l, n;
    mpz_init_set_ui(l, 1);
    mpz_init(n);
    for (const Q *q : {&c2, &c1, &c0})
        mpz_lcm(l, l, mpq_denref(q->mpq()));
    auto num = [&](const Q &q) {
        mpz_divexact(n, l, mpq_denref(q.mpq()));
        mpz_mul(n, n, mpq_numref(q.mpq()));
        CGAL::Gmpz g;
        mpz_set(g.mpz(), n);
        return g;
    };
    CGAL::Gmpz lead;
    mpz_set(lead.mpz(), l);
    std::vector<CGAL::Gmpz> coeffs;
    if (degree == 3)
        coeffs = {num(c0), num(c1), num(c2), lead};
    else
        coeffs = {num(c0), num(c1), lead};  // mu^2 + c1 mu + c0
    mpz_clear(l);
    mpz_clear(n);
    typedef CGAL::Polynomial_traits_d<Poly> PT;
    Poly poly = PT::Construct_polynomial()(coeffs.begin(), coeffs.end());
    std::vector<std::pair<Root, unsigned>> roots;
    AK ak;
    ak.solve_1_object()(poly, std::back_inserter(roots));
    return roots;
}

std::pair<Q, Q> approx(const Root &r, int bits)
{
    AK ak;
    std::pair<Bound, Bound> iv = ak.approximate_relative_1_object()(r, bits);
    return std::make_pair(Q(iv.first), Q(iv.second));
}


// ------------------------------------------------------------- directions

// Intervals with MPFR endpoints rounded outward (down for lo, up for hi) at a
// working precision: the direction formulas in rational arithmetic spend
// their time in the gcds of the canonical fractions; outward-rounded MPFR
// endpoints enclose the same values at a fraction of the cost.
struct QI {
    mpfr_t lo, hi;
    explicit QI(int prec = 128) { mpfr_init2(lo, prec); mpfr_init2(hi, prec); }
    QI(const QI &o) : QI((int)mpfr_get_prec(o.lo)) { mpfr_set(lo, o.lo, MPFR_RNDD); mpfr_set(hi, o.hi, MPFR_RNDU); }
    QI &operator=(const QI &o)
    {
        mpfr_set_prec(lo, mpfr_get_prec(o.lo));
        mpfr_set_prec(hi, mpfr_get_prec(o.hi));
        mpfr_set(lo, o.lo, MPFR_RNDD);
        mpfr_set(hi, o.hi, MPFR_RNDU);
        return *this;
    }
    ~QI() { mpfr_clear(lo); mpfr_clear(hi); }
    int prec() const { return (int)mpfr_get_prec(lo); }
};
QI qi(const Q &a, int prec)
{
    QI r(prec);
    set_q(r.lo, a, MPFR_RNDD);
    set_q(r.hi, a, MPFR_RNDU);
    return r;
}
QI qi2(const Q &lo, const Q &hi, int prec)
{
    QI r(prec);
    set_q(r.lo, lo, MPFR_RNDD);
    set_q(r.hi, hi, MPFR_RNDU);
    return r;
}
QI operator+(const QI &a, const QI &b)
{
    QI r(a.prec());
    mpfr_add(r.lo, a.lo, b.lo, MPFR_RNDD);
    mpfr_add(r.hi, a.hi, b.hi, MPFR_RNDU);
    return r;
}
QI operator-(const QI &a, const QI &b)
{
    QI r(a.prec());
    mpfr_sub(r.lo, a.lo, b.hi, MPFR_RNDD);
    mpfr_sub(r.hi, a.hi, b.lo, MPFR_RNDU);
    return r;
}
QI operator*(const QI &a, const QI &b)
{
    QI r(a.prec());
    Mp t(a.prec());
    const mpfr_ptr x[2] = {const_cast<mpfr_ptr>(a.lo), const_cast<mpfr_ptr>(a.hi)};
    const mpfr_ptr y[2] = {const_cast<mpfr_ptr>(b.lo), const_cast<mpfr_ptr>(b.hi)};
    bool first = true;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
            mpfr_mul(t.v, x[i], y[j], MPFR_RNDD);
            if (first || mpfr_less_p(t.v, r.lo)) mpfr_set(r.lo, t.v, MPFR_RNDD);
            mpfr_mul(t.v, x[i], y[j], MPFR_RNDU);
            if (first || mpfr_greater_p(t.v, r.hi)) mpfr_set(r.hi, t.v, MPFR_RNDU);
            first = false;
        }
    return r;
}
bool contains_zero(const QI &a) { return !(mpfr_sgn(a.lo) > 0 || mpfr_sgn(a.hi) < 0); }
bool is_zero(const QI &a) { return mpfr_zero_p(a.lo) && mpfr_zero_p(a.hi); }
QI inverse(const QI &a)  // 0 not in a
{
    QI r(a.prec());
    mpfr_ui_div(r.lo, 1, a.hi, MPFR_RNDD);
    mpfr_ui_div(r.hi, 1, a.lo, MPFR_RNDU);
    return r;
}

typedef std::array<QI, 3> QV;
QI dot(const QV &a, const QV &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
QV cross(const QV &a, const QV &b)
{
    return QV{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Round each component of n / sqrt(s) (n a vector of rational intervals,
// s > 0 an interval) to nearest; false if a rounding is not decided.
bool round_unit(const QV &n, const QI &s, int bits, double out[3], double lo_out[3], double hi_out[3])
{
    if (!(mpfr_sgn(s.lo) > 0))
        return false;
    Mp rlo(bits), rhi(bits), lo(bits), hi(bits);
    mpfr_sqrt(rlo.v, s.lo, MPFR_RNDD);
    mpfr_sqrt(rhi.v, s.hi, MPFR_RNDU);
    for (int j = 0; j < 3; ++j) {
        if (is_zero(n[j])) {
            out[j] = lo_out[j] = hi_out[j] = 0.0;
            continue;
        }
        if (contains_zero(n[j]))
            return false;
        // dividing by the larger root moves a positive end down, a negative one up
        mpfr_div(lo.v, n[j].lo, mpfr_sgn(n[j].lo) > 0 ? rhi.v : rlo.v, MPFR_RNDD);
        mpfr_div(hi.v, n[j].hi, mpfr_sgn(n[j].hi) > 0 ? rlo.v : rhi.v, MPFR_RNDU);
        double a = mpfr_get_d(lo.v, MPFR_RNDN), b = mpfr_get_d(hi.v, MPFR_RNDN);
        if (a != b)
            return false;
        out[j] = a;
        lo_out[j] = mpfr_get_d(lo.v, MPFR_RNDD);
        hi_out[j] = mpfr_get_d(hi.v, MPFR_RNDU);
    }
    return true;
}

// The robust path's frame as exact rationals: E1, E2 the axes in principal
// order (ffei_principal_frame_of) and E3 = E1 x E2, with the local
// coordinates c_i = C . E_i of the same reading (L).
struct Frame {
    Q e[3][3];  // e[i][j]: component j of E_i
    Q c[3], d[3];
};

Frame exact_frame(const double u[3], const double v[3], double lx, double ly, const Local<Q> &L)
{
    Frame f;
    ffei_principal_frame pf = ffei_principal_frame_of(u, v, lx, ly);
    for (int j = 0; j < 3; ++j) {
        f.e[0][j] = Q(pf.e1[j]);
        f.e[1][j] = Q(pf.e2[j]);
    }
    for (int j = 0; j < 3; ++j) {
        int k = (j + 1) % 3, l = (j + 2) % 3;
        f.e[2][j] = f.e[0][k] * f.e[1][l] - f.e[0][l] * f.e[1][k];
    }
    f.c[0] = L.x;
    f.c[1] = L.y;
    f.c[2] = L.z;
    f.d[0] = L.l1 * L.l1;
    f.d[1] = L.l2 * L.l2;
    f.d[2] = Q(0);
    return f;
}

// Local eigenvector of the eigenvalue in m (S-4: v_i = c_i/(d_i - mu));
// `deflated` (deflated_index): e_i, or (c_2, -c_1, 0) for the double pole of
// a circle; false if a denominator is not yet separated from zero.
bool eigenvector(const Frame &f, const QI &m, int deflated, QV &v)
{
    int prec = m.prec();
    if (deflated == 3) {
        v = QV{qi(f.c[1], prec), qi(-f.c[0], prec), qi(Q(0), prec)};
        return true;
    }
    for (int i = 0; i < 3; ++i) {
        if (deflated >= 0) {
            v[i] = qi(Q(i == deflated ? 1 : 0), prec);
            continue;
        }
        if (f.c[i] == 0) {
            v[i] = qi(Q(0), prec);
            continue;
        }
        QI den = qi(f.d[i], prec) - m;
        if (contains_zero(den))
            return false;
        v[i] = qi(f.c[i], prec) * inverse(den);
    }
    return true;
}

QV to_world(const Frame &f, const QV &v)
{
    int prec = v[0].prec();
    QV w{QI(prec), QI(prec), QI(prec)};
    for (int j = 0; j < 3; ++j)
        w[j] = v[0] * qi(f.e[0][j], prec) + v[1] * qi(f.e[1][j], prec) + v[2] * qi(f.e[2][j], prec);
    return w;
}

// The index i with c_i = 0 and d_i equal to the root r (a deflated
// eigenvalue with eigenvector e_i); 3 for the double pole d_1 = d_2 of a
// circle, which by interlacing is always the top eigenvalue, with the
// in-plane eigenvector orthogonal to (c_1, c_2) (S-7); or -1.
int deflated_index(const Frame &f, const Root &r)
{
    if (f.d[0] != f.d[1] && f.c[0] != 0 && f.c[1] != 0 && f.c[2] != 0)
        return -1;  // no zero weight and no double pole: nothing to compare
    AK ak;
    if (f.d[0] == f.d[1] && !(f.c[0] == 0 && f.c[1] == 0) &&
        ak.compare_1_object()(r, ak.construct_algebraic_real_1_object()(Bound(f.d[0]))) == CGAL::EQUAL)
        return 3;
    for (int i = 0; i < 3; ++i)
        if (f.c[i] == 0 && ak.compare_1_object()(r, ak.construct_algebraic_real_1_object()(Bound(f.d[i]))) == CGAL::EQUAL)
            return i;
    return -1;
}

// dir (eigenvector of mu3, toward C), major (of mu1, orthogonalized against
// dir in world coordinates as the robust path does) and minor = dir x major,
// each component correctly rounded. major and minor only if mu1 is
// simple. Returns 0 if undecided at max_bits.
int exact_directions(const Frame &f, const Root &mu3, const Root &mu1, bool mu1_simple, int bits,
                     int max_bits, ffe_exact_cone *o)
{
    int defl1 = mu1_simple ? deflated_index(f, mu1) : -1;
    for (; bits <= max_bits; bits *= 2) {
        int prec = bits + FFE_EXACT_DIRECTION_GUARD_BITS;
        std::pair<Q, Q> a3 = approx(mu3, bits);
        QV v3{QI(prec), QI(prec), QI(prec)}, v1{QI(prec), QI(prec), QI(prec)};
        if (!eigenvector(f, qi2(a3.first, a3.second, prec), -1, v3))
            continue;
        QV w = to_world(f, v3);
        QI ww = dot(w, w);
        double dir[3], major[3], minor[3], lo[3][3], hi[3][3];
        if (!round_unit(w, ww, bits + FFE_EXACT_TANGENT_GUARD_BITS, dir, lo[0], hi[0]))
            continue;
        if (mu1_simple) {
            // (round_unit succeeded, so ww > 0 and its inverse is defined)
            std::pair<Q, Q> a1 = approx(mu1, bits);
            if (!eigenvector(f, qi2(a1.first, a1.second, prec), defl1, v1))
                continue;
            QV m = to_world(f, v1);
            QI k = dot(m, w) * inverse(ww);
            QV mp{m[0] - k * w[0], m[1] - k * w[1], m[2] - k * w[2]};  // m - (m.w / w.w) w
            QI mm = dot(mp, mp);
            if (!round_unit(mp, mm, bits + FFE_EXACT_TANGENT_GUARD_BITS, major, lo[1], hi[1]))
                continue;
            if (!round_unit(cross(w, mp), ww * mm, bits + FFE_EXACT_TANGENT_GUARD_BITS, minor, lo[2], hi[2]))
                continue;
        }
        for (int j = 0; j < 3; ++j) {
            o->dir[j] = dir[j];
            o->dir_lo[j] = lo[0][j];
            o->dir_hi[j] = hi[0][j];
            o->major[j] = mu1_simple ? major[j] : NAN;
            o->major_lo[j] = mu1_simple ? lo[1][j] : NAN;
            o->major_hi[j] = mu1_simple ? hi[1][j] : NAN;
            o->minor[j] = mu1_simple ? minor[j] : NAN;
            o->minor_lo[j] = mu1_simple ? lo[2][j] : NAN;
            o->minor_hi[j] = mu1_simple ? hi[2][j] : NAN;
        }
        o->directions = mu1_simple ? 2 : 1;
        return 1;
    }
    return 0;
}

}  // namespace

extern "C" ffe_status ffe_exact_classify(const double center[3], const double axis_x[3],
                                         const double axis_y[3], double len_x, double len_y,
                                         ffe_exact_classification *out)
{
    ffe_status st = ffe_check_ellipse(center, axis_x, axis_y, len_x, len_y, nullptr);
    if (st != FFE_OK)
        return st;
    if (!out)
        return FFE_ERR_NULL_POINTER;
    try {
        Classified c = classify(center, axis_x, axis_y, len_x, len_y);
        if (c.limit)
            return FFE_ERR_EXACT_LIMIT;
        *out = c.c;
    } catch (...) {
        return FFE_ERR_EXACT_LIMIT;
    }
    return FFE_OK;
}

extern "C" ffe_status ffe_exact_front_facing(const double center[3], const double axis_x[3],
                                             const double axis_y[3], double len_x, double len_y,
                                             int max_bits, ffe_exact_cone *out)
{
    ffe_status st = ffe_check_ellipse(center, axis_x, axis_y, len_x, len_y, nullptr);
    if (st != FFE_OK)
        return st;
    if (!out)
        return FFE_ERR_NULL_POINTER;
    if (max_bits < FFE_EXACT_MIN_BITS || max_bits > FFE_EXACT_MAX_BITS_LIMIT)
        return FFE_ERR_BAD_OPTION;
    try {
        Classified cl = classify(center, axis_x, axis_y, len_x, len_y);
        if (cl.limit)
            return FFE_ERR_EXACT_LIMIT;
        ffe_exact_cone o;
        o.kind = cl.c.kind;
        o.stage = cl.c.stage;
        o.bits = 0;
        o.directions = 0;
        for (int j = 0; j < 3; ++j)
            o.dir[j] = o.major[j] = o.minor[j] = o.dir_lo[j] = o.dir_hi[j] = o.major_lo[j] =
                o.major_hi[j] = o.minor_lo[j] = o.minor_hi[j] = NAN;
        const double two_pi = FFE_TWO_PI, pi = FFE_PI;
        switch (o.kind) {
        case FFE_KIND_POINT: set_constant(&o, 0, 0, 0); *out = o; return FFE_OK;
        case FFE_KIND_OBSERVER_INSIDE: set_constant(&o, INFINITY, INFINITY, two_pi); *out = o; return FFE_OK;
        case FFE_KIND_OBSERVER_ON_RIM: set_constant(&o, INFINITY, 1.0, pi); *out = o; return FFE_OK;
        default: break;
        }
        Local<Q> L = local_coordinates<Q>(center, axis_x, axis_y, len_x, len_y);
        if (o.kind == FFE_KIND_SEGMENT || o.kind == FFE_KIND_EDGE_ON) {
            // flat kinds: tan_minor = 0, solid angle 0; tan_major from the 2x2 problem:
            // segment: mu^2 - (a1 - x^2 - rho^2) mu - a1 rho^2 = 0, tan = mu+ / (l1 rho);
            // edge-on: mu^2 - tr B mu + det B = 0,  tan = mu+ / sqrt(-det B)
            Q a1 = L.l1 * L.l1, lin, cst, norm2;
            if (o.kind == FFE_KIND_SEGMENT) {
                Q rho2 = L.y * L.y + L.z * L.z;
                if (CGAL::sign(rho2) == CGAL::ZERO) {  // on the segment's line
                    bool outside = CGAL::abs(L.x) > L.l1;
                    set_constant(&o, outside ? 0.0 : INFINITY, 0, 0);
                    *out = o;
                    return FFE_OK;
                }
                lin = -(a1 - L.x * L.x - rho2);
                cst = -(a1 * rho2);
                norm2 = a1 * rho2;
            } else {
                Q a2 = L.l2 * L.l2;
                Q detB = (a1 - L.x * L.x) * (a2 - L.y * L.y) - (L.x * L.y) * (L.x * L.y);
                lin = -((a1 - L.x * L.x) + (a2 - L.y * L.y));
                cst = detB;
                norm2 = -detB;
            }
            auto roots = real_roots(Q(0), lin, cst, 2);
            const Root &pos = roots.back().first;  // the largest root: mu+ > 0
            for (int bits = FFE_EXACT_MIN_BITS; bits <= max_bits; bits *= 2) {
                std::pair<Q, Q> m = approx(pos, bits);
                // tan^2 = mu+^2 / norm2
                Enclosure e = sqrt_ratio(m.first * m.first, m.second * m.second, norm2, norm2, bits + FFE_EXACT_TANGENT_GUARD_BITS);
                if (e.decided) {
                    o.tan_major = e.nearest; o.tan_major_lo = e.lo; o.tan_major_hi = e.hi;
                    o.tan_minor = o.tan_minor_lo = o.tan_minor_hi = 0;
                    o.solid_angle = o.solid_angle_lo = o.solid_angle_hi = 0;
                    o.bits = bits;
                    *out = o;
                    return FFE_OK;
                }
            }
            return FFE_ERR_EXACT_LIMIT;
        }
        // generic and circular cones: the roots of det(mu I - P)
        Q c2, c1, c0;
        char_poly(L, c2, c1, c0);
        if (too_big(c2) || too_big(c1) || too_big(c0))
            return FFE_ERR_EXACT_LIMIT;  // X-4 (not reached by finite float64 inputs)
        auto roots = real_roots(c2, c1, c0, 3);
        // order: mu3 < 0 < mu2 <= mu1
        std::vector<Root> mu;
        for (auto &r : roots)
            for (unsigned k = 0; k < r.second; ++k)
                mu.push_back(r.first);
        if (mu.size() != 3)
            return FFE_ERR_EXACT_LIMIT;  // unreachable: three real roots (S-2)
        for (int bits = FFE_EXACT_MIN_BITS; bits <= max_bits; bits *= 2) {
            std::pair<Q, Q> m3 = approx(mu[0], bits), m2 = approx(mu[1], bits), m1 = approx(mu[2], bits);
            Q n3lo = -m3.second, n3hi = -m3.first;  // -mu3 in [n3lo, n3hi], > 0
            if (CGAL::sign(n3lo) != CGAL::POSITIVE || CGAL::sign(m2.first) != CGAL::POSITIVE)
                continue;  // not yet separated from 0 at this precision
            Enclosure tmaj = sqrt_ratio(m1.first, m1.second, n3lo, n3hi, bits + FFE_EXACT_TANGENT_GUARD_BITS);
            Enclosure tmin = sqrt_ratio(m2.first, m2.second, n3lo, n3hi, bits + FFE_EXACT_TANGENT_GUARD_BITS);
            // the solid angle, increasing in A and B: Omega(lo, lo) .. Omega(hi, hi)
            int wb = bits + FFE_EXACT_OMEGA_GUARD_BITS;
            Mp Alo(wb), Ahi(wb), Blo(wb), Bhi(wb), olo(wb), ohi(wb);
            set_q(Alo.v, m1.first / n3hi, MPFR_RNDD); mpfr_sqrt(Alo.v, Alo.v, MPFR_RNDD);
            set_q(Ahi.v, m1.second / n3lo, MPFR_RNDU); mpfr_sqrt(Ahi.v, Ahi.v, MPFR_RNDU);
            set_q(Blo.v, m2.first / n3hi, MPFR_RNDD); mpfr_sqrt(Blo.v, Blo.v, MPFR_RNDD);
            set_q(Bhi.v, m2.second / n3lo, MPFR_RNDU); mpfr_sqrt(Bhi.v, Bhi.v, MPFR_RNDU);
            double rlo = 0, rhi = 0;
            omega_mpfr(olo.v, Alo.v, Blo.v, wb, &rlo);
            omega_mpfr(ohi.v, Ahi.v, Bhi.v, wb, &rhi);
            // widen by the radius of X-3 (and one more ulp of the working precision)
            Mp w(wb);
            mpfr_mul_d(w.v, olo.v, -(rlo + std::ldexp(1.0, -wb + 1)), MPFR_RNDD);
            mpfr_add(olo.v, olo.v, w.v, MPFR_RNDD);
            mpfr_mul_d(w.v, ohi.v, rhi + std::ldexp(1.0, -wb + 1), MPFR_RNDU);
            mpfr_add(ohi.v, ohi.v, w.v, MPFR_RNDU);
            Enclosure om = decide(olo.v, ohi.v);
            if (tmaj.decided && tmin.decided && om.decided) {
                o.tan_major = tmaj.nearest; o.tan_major_lo = tmaj.lo; o.tan_major_hi = tmaj.hi;
                o.tan_minor = tmin.nearest; o.tan_minor_lo = tmin.lo; o.tan_minor_hi = tmin.hi;
                o.solid_angle = om.nearest; o.solid_angle_lo = om.lo; o.solid_angle_hi = om.hi;
                o.bits = bits;
                // the directions, best effort (o.directions = 0 if undecided)
                Frame f = exact_frame(axis_x, axis_y, len_x, len_y, L);
                exact_directions(f, mu[0], mu[2], o.kind == FFE_KIND_GENERIC, bits, max_bits, &o);
                *out = o;
                return FFE_OK;
            }
        }
        return FFE_ERR_EXACT_LIMIT;
    } catch (...) {
        return FFE_ERR_EXACT_LIMIT;
    }
}

// The certified path: the float result if its certificate proves the
// tolerance (proofs/certify.md), else the exact path's kind and values.
extern "C" FFE_API ffe_status ffe_front_facing_certified(const double center[3], const double axis_x[3],
                                                  const double axis_y[3], double len_x, double len_y,
                                                  double tolerance, ffe_cone *out,
                                                  ffe_certified_info *info)
{
    // the bounded entry validates the inputs and out first (the same statuses,
    // in the same order, as every entry); the tolerance comes after them
    ffe_cone cone;
    ffe_error_bound b;
    ffe_status st = ffe_front_facing_bounded(center, axis_x, axis_y, len_x, len_y,
                                             out ? &cone : nullptr, &b);
    if (st != FFE_OK)
        return st;
    if (tolerance == 0.0)
        tolerance = FFE_CERTIFIED_DEFAULT_TOLERANCE;
    if (!(tolerance >= FFE_CERTIFIED_MIN_TOLERANCE && tolerance <= FFE_CERTIFIED_MAX_TOLERANCE))
        return FFE_ERR_BAD_OPTION;
    if (b.certified && b.tan_major <= tolerance && b.tan_minor <= tolerance &&
        b.solid_angle <= tolerance) {
        *out = cone;
        if (info) {
            info->bound = b;
            info->fallback = 0;
        }
        return FFE_OK;
    }
    ffe_exact_cone e;
    st = ffe_exact_front_facing(center, axis_x, axis_y, len_x, len_y, FFE_EXACT_DEFAULT_MAX_BITS, &e);
    if (st != FFE_OK)
        return st;
    cone.kind = e.kind;
    for (int j = 0; j < 3 && e.directions >= 1; ++j) {
        cone.dir[j] = e.dir[j];
        if (e.directions >= 2) {
            cone.major[j] = e.major[j];
            cone.minor[j] = e.minor[j];
        }
    }
    cone.tan_major = e.tan_major;
    cone.tan_minor = e.tan_minor;
    cone.solid_angle = e.solid_angle;
    if (info) {
        // correctly rounded: |fl(t) - t| <= 2^-53 |t| for t in the normal range (0 for the
        // exact constants 0 and inf); outside it no 2^-53 holds: a finite t above the range
        // rounds to +inf (enclosure [DBL_MAX, inf]) and a t below DBL_MIN is rounded with
        // absolute error 2^-1075, so 2^-1075 / lo, and +inf when lo = 0 (t below the
        // subnormals, rounded to 0);
        // the solid angle: the rounding of a value in [lo, hi] against any value in it
        auto rounded = [](double lo, double hi) {
            if (lo == hi)
                return 0.0;
            if (std::isinf(hi) || lo == 0.0)
                return static_cast<double>(INFINITY);
            if (lo < DBL_MIN)
                return std::nextafter(std::fmax(FFE_UNIT_ROUNDOFF, 0.5 * (std::numeric_limits<double>::denorm_min() / lo)), INFINITY);
            return FFE_UNIT_ROUNDOFF;
        };
        info->bound.certified = 1;
        info->bound.tan_major = rounded(e.tan_major_lo, e.tan_major_hi);
        info->bound.tan_minor = rounded(e.tan_minor_lo, e.tan_minor_hi);
        double w = 0.0;
        if (e.solid_angle_hi > e.solid_angle_lo) {
            w = std::fmax(e.solid_angle - e.solid_angle_lo, e.solid_angle_hi - e.solid_angle) /
                e.solid_angle_lo;
            w = std::nextafter(w, INFINITY);
        }
        info->bound.solid_angle = w;
        info->fallback = 1;
    }
    *out = cone;
    return FFE_OK;
}

// ---- Correctly rounded results in stages (include/ffe_exact.h; proofs/cr.md) ----


extern "C" FFE_API ffe_status ffe_front_facing_correctly_rounded_want(
    const double center[3], const double axis_x[3], const double axis_y[3], double len_x,
    double len_y, unsigned want, ffe_cone *out, ffe_cr_info *info)
{
    // the robust call validates the inputs and out first (the statuses of every
    // entry, in the same order); want comes after them. Only the tangents (the
    // starts of stage (b)): the robust solid angle is never returned (stage (b)
    // or (c) decides it), and the robust directions only where the exact path
    // defines none (a second call below, rare: each value of a want subset is
    // the full call's, so the result is the same as asking for them here)
    ffe_cone cone;
    ffe_status st = ffe_front_facing_want(center, axis_x, axis_y, len_x, len_y, FFE_WANT_TANGENTS,
                                          out ? &cone : nullptr);
    if (st != FFE_OK)
        return st;
    if (want & ~FFE_WANT_ALL)
        return FFE_ERR_BAD_OPTION;
    ffe_cr_info in = {FFE_CR_STAGE_NONE, FFE_CR_STAGE_NONE, FFE_CR_STAGE_NONE,
                      FFE_CR_STAGE_NONE, FFE_CR_STAGE_NONE, 0};
    const bool tangents = want & FFE_WANT_TANGENTS, omega = want & FFE_WANT_SOLID_ANGLE,
               vectors = want & (FFE_WANT_DIR | FFE_WANT_AXES);
    // stage (b) first (proofs/cr.md CR-1): stage (a)'s enclosures are doubles at least
    // 2^-46 wide, so they decide no value; (b) proves the kind generic as well. The
    // local problem in double-double (src/cr_stage.c) when the robust kind is generic
    if (cone.kind == FFE_KIND_GENERIC) {
        ffei_cr_values v;
        ffei_cr_tangents_dd(center, axis_x, axis_y, len_x, len_y, cone.tan_major, cone.tan_minor, omega,
                            vectors, &v);
        if (v.kind_generic)
            in.kind = FFE_CR_STAGE_DD;
        if (v.kind_generic && tangents && v.tan_major_decided) {
            cone.tan_major = v.tan_major;
            in.tan_major = FFE_CR_STAGE_DD;
        }
        if (v.kind_generic && tangents && v.tan_minor_decided) {
            cone.tan_minor = v.tan_minor;
            in.tan_minor = FFE_CR_STAGE_DD;
        }
        if (v.kind_generic && omega && v.solid_angle_decided) {
            cone.solid_angle = v.solid_angle;
            in.solid_angle = FFE_CR_STAGE_DD;
        }
        // CR-9: dir, major and minor, every component decided (the generic kind:
        // the exact path defines all three, directions = 2)
        if (v.kind_generic && vectors && v.directions_decided) {
            for (int j = 0; j < 3; ++j) {
                cone.dir[j] = v.dir[j];
                cone.major[j] = v.major[j];
                cone.minor[j] = v.minor[j];
            }
            in.dir = FFE_CR_STAGE_DD;
            in.directions = 2;
        }
        // stage (a), only where it can still spare the exact stage: the kind is the
        // one thing left and (b) did not prove it (C-6 certifies the generic kind)
        if (!in.kind && !(tangents || omega || vectors)) {
            ffe_cone a;
            ffe_error_bound b;
            if (ffe_front_facing_bounded(center, axis_x, axis_y, len_x, len_y, &a, &b) == FFE_OK &&
                b.certified)
                in.kind = FFE_CR_STAGE_FLOAT;
        }
    }
    // stage (c): the exact path, for the kind and for whatever is left
    bool left = !in.kind || (tangents && (!in.tan_major || !in.tan_minor)) ||
                (omega && !in.solid_angle) || (vectors && !in.dir);
    if (left) {
        ffe_exact_cone e;
        st = ffe_exact_front_facing(center, axis_x, axis_y, len_x, len_y,
                                    FFE_EXACT_DEFAULT_MAX_BITS, &e);
        if (st != FFE_OK)
            return st;
        if (!in.kind) {
            cone.kind = e.kind;
            in.kind = FFE_CR_STAGE_EXACT;
        }
        if (tangents && !in.tan_major) {
            cone.tan_major = e.tan_major;
            in.tan_major = FFE_CR_STAGE_EXACT;
        }
        if (tangents && !in.tan_minor) {
            cone.tan_minor = e.tan_minor;
            in.tan_minor = FFE_CR_STAGE_EXACT;
        }
        if (omega && !in.solid_angle) {
            cone.solid_angle = e.solid_angle;
            in.solid_angle = FFE_CR_STAGE_EXACT;
        }
        if (vectors && !in.dir && e.directions < 2) { // the robust directions where the exact path has none
            ffe_cone r;
            st = ffe_front_facing_want(center, axis_x, axis_y, len_x, len_y,
                                       FFE_WANT_TANGENTS | (want & (FFE_WANT_DIR | FFE_WANT_AXES)), &r);
            if (st != FFE_OK)
                return st;
            for (int j = 0; j < 3; ++j) { // only what the call wrote (want's subset)
                if (want & FFE_WANT_DIR)
                    cone.dir[j] = r.dir[j];
                if (want & FFE_WANT_AXES) {
                    cone.major[j] = r.major[j];
                    cone.minor[j] = r.minor[j];
                }
            }
        }
        if (vectors && !in.dir && e.directions >= 1) {
            in.dir = FFE_CR_STAGE_EXACT;
            in.directions = e.directions;
            for (int j = 0; j < 3; ++j) {
                cone.dir[j] = e.dir[j];
                if (e.directions >= 2) {
                    cone.major[j] = e.major[j];
                    cone.minor[j] = e.minor[j];
                }
            }
        }
    }
    // write only what was selected (kind always), after every input was read
    out->kind = cone.kind;
    if (tangents) {
        out->tan_major = cone.tan_major;
        out->tan_minor = cone.tan_minor;
    }
    if (omega)
        out->solid_angle = cone.solid_angle;
    for (int j = 0; j < 3; ++j) {
        if (want & FFE_WANT_DIR)
            out->dir[j] = cone.dir[j];
        if (want & FFE_WANT_AXES) {
            out->major[j] = cone.major[j];
            out->minor[j] = cone.minor[j];
        }
    }
    if (info)
        *info = in;
    return FFE_OK;
}

extern "C" FFE_API ffe_status ffe_front_facing_correctly_rounded(const double center[3], const double axis_x[3],
                                                          const double axis_y[3], double len_x,
                                                          double len_y, ffe_cone *out, ffe_cr_info *info)
{
    return ffe_front_facing_correctly_rounded_want(center, axis_x, axis_y, len_x, len_y,
                                                   FFE_WANT_ALL, out, info);
}
