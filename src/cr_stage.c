/* SPDX-License-Identifier: MIT */
/*
 * Stage (b) of the correctly rounded path (include/ffe_exact.h,
 * ffe_front_facing_correctly_rounded; proofs/cr.md CR-1..CR-7): the local
 * problem in double-double with proved radii, the secular roots refined by
 * Newton's method and enclosed by sign tests of the secular function (the
 * method of src/certify.c at about 2^-100 instead of 2^-43), the tangents
 * from the enclosed roots, the solid angle from them (the series of small
 * cones, W-7's AGM for the others up to (1 + A^2)(1 + B^2) = 9 * 4^20 and
 * its sum in positive terms beyond, CR-7b), and
 * the rounding decided when the enclosure of an exact value holds no rounding
 * midpoint (CR-1).
 *
 * Nothing here changes a default result: the values are either proved to be
 * the correctly rounded ones or not returned (decided = 0), and the exact
 * stage then answers. No allocation, no global state.
 *
 * Two builds of this file (proofs/cr.md CR-2): here, with the fma() calls of
 * src/eft.h and src/dd.h through libm (ffei_cr_tangents_dd_portable), and in
 * src/cr_stage_fma.c, which includes this file with the hardware FMA
 * instruction enabled (x86 with GNU C: ffei_cr_tangents_dd_fma). fma is
 * correctly rounded either way, and the two builds perform the same
 * operations in the same order (-ffp-contract=off: no other product is
 * fused), so they return identical results; ffei_cr_tangents_dd chooses the
 * FMA build at run time when the processor has FMA (tests/test_cr_variants.c
 * checks both give the same bits).
 */
#include <math.h>
#include "dd.h"
#include "internal.h"
#include "vec3.h"


/* proofs/cr.md CR-2: the relative error of one double-double operation (src/dd.h). */
static const double dd_op_error = FFE_DD_OP_ERROR;
/* proofs/cr.md CR-2: the magnitudes inside which the dd bounds hold (no underflow of a lo
 * part, no overflow); a quantity outside them sends the input to the exact stage. */
static const double dd_min_magnitude = FFE_DD_MIN_MAGNITUDE;
static const double dd_max_magnitude = FFE_DD_MAX_MAGNITUDE;
/* proofs/certify.md C-3: the inflation of a radius for the roundings of its own evaluation. */
static const double radius_inflation = FFE_RADIUS_INFLATION;

/* A dd midpoint with an absolute radius: the exact value lies within rad of
 * mid.hi + mid.lo. */
typedef struct dd_ball { dd mid; double rad; } dd_ball;

static int in_range(double v)
{
    double a = fabs(v);
    return a >= dd_min_magnitude && a <= dd_max_magnitude;
}

/* |x| rounded up, for a normalized dd (|lo| <= u |hi|). */
static double dd_abs_up(dd x) { return fabs(x.hi) * (1.0 + 0x1p-52); /* proofs/cr.md CR-2: |lo| <= u |hi| */ }

/*
 * CR-3: the exact sum of n doubles t[] (an exact expansion of a coordinate)
 * as a dd ball. Two error-free VecSum passes (EFT-4's distillation) move the
 * sum into t[n-1] without changing it, then the sequential dd sum adds at most
 * n * FFE_DD_OP_ERROR * sum |t_i| (each partial sum is at most sum |t_i| in
 * magnitude). slack: the underflow of the products that formed t[].
 */
static dd_ball dd_sum_ball(const double *t, int n, double slack)
{
    dd s = dd_from(t[n - 1]);
    double abs_sum = fabs(t[n - 1]);
    for (int i = n - 2; i >= 0; --i) {
        s = dd_add_d(s, t[i]);
        abs_sum += fabs(t[i]);
    }
    /* an add whose partial sum underflows errs by at most 2^-1074 more (n of
     * them); none when every term is zero */
    if (abs_sum != 0.0)
        slack += (double)n * 0x1p-1074; /* proofs/cr.md CR-3 */
    dd_ball b;
    b.mid = s;
    b.rad = ((double)n * dd_op_error * abs_sum * (1.0 + 0x1p-50) + slack) * radius_inflation; /* proofs/cr.md CR-3: abs_sum's own n roundings */
    return b;
}

static dd_ball expansion_sum(double *t, int n, double slack)
{
    /* without cancellation the plain sum is enough (tuning: either ball is proved) */
    dd_ball b = dd_sum_ball(t, n, slack);
    if (b.rad <= 0x1p-80 * fabs(b.mid.hi)) /* proofs/cr.md CR-3: tuning only */
        return b;
    for (int pass = 0; pass < 2; ++pass)
        for (int i = 1; i < n; ++i) {
            double e;
            double s = eft_two_sum(t[i - 1], t[i], &e);
            t[i] = s;
            t[i - 1] = e;
        }
    return dd_sum_ball(t, n, slack);
}

/* x = C.E: three exact products (EFT-2), 6 doubles, left in t[] (a
 * distillation keeps their sum: t[] is x exactly when *exact, CR-8 uses it).
 * The slack of a product is 0 when it is exact: a factor is 0, or
 * |c e| >= 2^-900 (its error term is then normal: CR-3), so an exactly zero x
 * has radius 0 (proofs/cr.md CR-3: 6 doubles). */
static dd_ball dot_ball(const double c[3], const double e[3], double t[6], int *exact)
{
    int inexact = 0; /* proofs/cr.md CR-3: the 6 products of x = C.E */
    for (int i = 0; i < 3; ++i) {
        t[2 * i] = eft_two_prod(c[i], e[i], &t[2 * i + 1]);
        inexact += c[i] != 0.0 && e[i] != 0.0 && !(fabs(t[2 * i]) >= dd_min_magnitude);
    }
    *exact = inexact == 0;
    dd_ball b = expansion_sum(t, 6, inexact * 0x1p-1074); /* proofs/cr.md CR-3: one underflow per product */
    return b; /* radius 0 exactly when every product is exact and zero (CR-3) */
}

/*
 * CR-8, the rim form: E = 1 - x^2/d1 - y^2/d2 as a dd ball, from the exact
 * expansions of x and y (dot_ball's t[]). E is the rim measure
 * N = (l1 l2)^2 - (x l2)^2 - (y l1)^2 over d1 d2: N is summed from an exact
 * expansion of its terms, each coordinate times its l compressed to three
 * doubles with a bound on the rest, so E keeps a small relative radius where
 * f's constant 1 and its sum cancel (the observer near the rim and the plane).
 */
typedef struct rim_terms {
    double t[40]; /* proofs/cr.md CR-8: at most 30 doubles */
    int n;
    double dropped; /* a bound on the exact value of the terms left out */
} rim_terms;

/* The exact product a b appended as two doubles (EFT-2), or, where its
 * rounding is below 2^-900 (its error term might not be representable),
 * left out with the bound |fl(a b)| (1 + 2^-50) + 2^-1074 of |a b|. */
static void rim_product(rim_terms *r, double a, double b, double sign)
{
    if (a == 0.0 || b == 0.0)
        return;
    double e, p = eft_two_prod(a, b, &e);
    if (!(fabs(p) >= 0x1p-900)) { /* proofs/cr.md CR-8: the exact range of EFT-2 (CR-3) */
        r->dropped += fabs(p) * (1.0 + 0x1p-50) + 0x1p-1074; /* proofs/cr.md CR-8 */
        return;
    }
    r->t[r->n++] = sign * p;
    r->t[r->n++] = sign * e;
}

/* sign (v l)^2 appended to r, v the exact sum of t[0..5]: the 12 doubles of
 * v l (EFT-2) distilled four times (error-free; after two, about nine terms
 * of u^2 |v l| are left below the top two, after four the top three are
 * normally v l exactly), the largest three Z kept and the others bounded by R, then Z^2 as 6 exact products and (Z + R')^2 - Z^2
 * bounded by R (2 |Z| + R) (proofs/cr.md CR-8: six doubles in, twelve products). */
static void rim_square(rim_terms *r, const double t[6], double l, double sign)
{
    rim_terms v;
    v.n = 0;
    v.dropped = 0.0;
    for (int i = 0; i < 6; ++i) /* proofs/cr.md CR-8 */
        rim_product(&v, t[i], l, 1.0);
    double rest = v.dropped;
    double z[3] = {0.0, 0.0, 0.0};
    if (v.n > 0) {
        for (int pass = 0; pass < 4; ++pass) /* proofs/cr.md CR-8: tuning (any count is exact) */
            for (int i = 1; i < v.n; ++i) {
                double e, s = eft_two_sum(v.t[i - 1], v.t[i], &e);
                v.t[i] = s;
                v.t[i - 1] = e;
            }
        double tail = 0.0;
        for (int i = 0; i < v.n - 3; ++i)
            tail += fabs(v.t[i]);
        rest += tail * (1.0 + 0x1p-48); /* proofs/cr.md CR-8: at most 11 roundings of a sum of magnitudes */
        for (int k = 0; k < 3 && k < v.n; ++k)
            z[k] = v.t[v.n - 1 - k];
    }
    for (int i = 0; i < 3; ++i) {
        rim_product(r, z[i], z[i], sign);
        for (int j = i + 1; j < 3; ++j)
            rim_product(r, 2.0 * z[i], z[j], sign); /* 2 z_i: exact (no overflow in range) */
    }
    double abs_z = (fabs(z[0]) + fabs(z[1]) + fabs(z[2])) * (1.0 + 0x1p-51); /* proofs/cr.md CR-8: two roundings */
    r->dropped += rest * (2.0 * abs_z + rest) * (1.0 + 0x1p-50); /* proofs/cr.md CR-8: (Z + R)^2 - Z^2 */
}

/* E = N / (d1 d2) as a dd ball (CR-8); 0 when N's ball is not tight (relative
 * radius above 2^-60) or a value leaves CR-2's range (proofs/cr.md CR-8: x, y as six doubles each). */
static int rim_ball(const double tx[6], const double ty[6], double l1, double l2, dd d1, dd d2,
                    dd_ball *out)
{
    rim_terms r;
    r.n = 0;
    r.dropped = 0.0;
    double pl, pll = eft_two_prod(l1, l2, &pl); /* l1 l2 = pll + pl exactly (CR-3's range) */
    rim_product(&r, pll, pll, 1.0);
    rim_product(&r, 2.0 * pll, pl, 1.0);
    rim_product(&r, pl, pl, 1.0);
    rim_square(&r, tx, l2, -1.0);
    rim_square(&r, ty, l1, -1.0);
    if (r.n == 0)
        return 0;
    dd_ball n = expansion_sum(r.t, r.n, r.dropped * (1.0 + 0x1p-50)); /* proofs/cr.md CR-8: the bound's own roundings */
    double abs_n = fabs(n.mid.hi);
    if (!in_range(abs_n) || !(n.rad < 0x1p-60 * abs_n)) /* proofs/cr.md CR-8: rel_N <= 2^-60 */
        return 0;
    double rel_n = n.rad / (abs_n * (1.0 - 0x1p-52)); /* proofs/cr.md CR-2: |N| >= |N.hi| (1 - u) */
    dd p = dd_mul(d1, d2);
    if (!in_range(p.hi))
        return 0;
    out->mid = dd_div(n.mid, p);
    if (!in_range(out->mid.hi))
        return 0;
    /* N* / (d1 d2) against fl(N / fl(d1 d2)): (1 + rel_N)(1 + eps)/(1 - eps) - 1 (CR-8) */
    double rel = (rel_n + 2.01 * dd_op_error) * (1.0 + 0x1p-50); /* proofs/cr.md CR-8 */
    out->rad = rel * dd_abs_up(out->mid) * radius_inflation;
    return 1;
}

/* z = det[C, E1, E2] = C.(E1 x E2): each component of E1 x E2 as four
 * doubles (EFT-3), each times C_k exactly (EFT-2): 24 doubles. */
static dd_ball det_ball(const double c[3], const double e1[3], const double e2[3])
{
    double t[24], n[4]; /* proofs/cr.md CR-3: 24 products, E1 x E2 by EFT-3 in 4 doubles */
    int k = 0;
    for (int i = 0; i < 3; ++i) {
        int a = (i + 1) % 3, b = (i + 2) % 3;
        eft_det2(e1[a], e2[b], e1[b], e2[a], n);
        for (int j = 0; j < 4; ++j) { /* proofs/cr.md CR-3 (EFT-3: four doubles) */
            t[k] = eft_two_prod(c[i], n[j], &t[k + 1]);
            k += 2;
        }
    }
    return expansion_sum(t, 24, 36 * 0x1p-1074); /* proofs/cr.md CR-3: 12 products in EFT-3, 24 here */
}

/* The secular data in dd after deflation (CR-4): n terms with weights w_i
 * within w_rad[i] and exact poles d_i (distinct; the last is the height's
 * pole 0). */
typedef struct secular_dd {
    int n;
    dd w[3], d[3];
    double w_rad[3];
} secular_dd;

/* den = d - mu in dd, exact for the pole 0 */
static dd pole_distance(dd d, dd mu) { return d.hi == 0.0 ? dd_neg(mu) : dd_sub(d, mu); }

/* f(mu) = 1 - sum w_i / (d_i - mu) in dd (no bound: Newton's iterate), or,
 * given the rim measure E (CR-8), the same function in the rim form
 * E - mu sum' w_i / (d_i (d_i - mu)) + w_n / mu (sum' over the nonzero poles,
 * w_n the height's weight, at the pole 0). */
static dd secular_value(const secular_dd *s, const dd_ball *rim, dd mu, double *slope)
{
    dd f = rim ? rim->mid : dd_from(1.0), sum = dd_from(0.0);
    double df = 0.0;
    for (int i = 0; i < s->n; ++i) {
        dd den = pole_distance(s->d[i], mu);
        dd t = dd_div(s->w[i], den);
        df -= t.hi / den.hi;
        if (!rim)
            f = dd_sub(f, t);
        else if (s->d[i].hi != 0.0)
            sum = dd_add(sum, dd_div(s->w[i], dd_mul(s->d[i], den)));
        else
            f = dd_sub(f, t); /* the pole 0: - w_n / (0 - mu) */
    }
    if (rim)
        f = dd_sub(f, dd_mul(mu, sum));
    *slope = df;
    return f;
}

/* A start for a root near the pole d_k (tuning: any start is valid, CR-4
 * and CR-4b enclose whatever the iterates give): f(mu) = 0 with f = g -
 * w_k / (d_k - mu) and g, the other terms, nearly constant near d_k gives
 * d_k - mu = w_k / g(d_k), in double. Where a root is within about the float
 * start's error of its pole (a tiny weight: the observer near the plane of
 * an axis), the float start may lie on the pole or beyond it, and Newton's
 * steps toward a root that hugs a pole converge slowly; this start is then
 * within about (d_k - lambda)^2 / (distance to the other poles) of it. 0 if
 * g is not usable. */
static int pole_model_start(const secular_dd *s, int k, dd *mu)
{
    double g = 1.0, other = INFINITY; /* other: the distance to the nearest other pole */
    for (int i = 0; i < s->n; ++i)
        if (i != k) {
            double gap = s->d[i].hi - s->d[k].hi;
            g -= s->w[i].hi / gap;
            other = fabs(gap) < other ? fabs(gap) : other;
        }
    double t = s->w[k].hi / g;
    /* the model holds where the root is far nearer its pole than the other
     * poles are (near circles' two close poles: not) */
    if (!(fabs(t) > 0.0) || !(fabs(t) < 0x1p-26 * fabs(s->d[k].hi)) || /* proofs/cr.md CR-4b: tuning */
        !(fabs(t) < 0x1p-8 * other))                                   /* proofs/cr.md CR-4b: tuning */
        return 0;
    *mu = dd_sub(s->d[k], dd_from(t));
    return 1;
}

/* Newton's method on f from a float root, safeguarded by the bracket
 * (below, above) of the root that interlacing gives (f decreases from +inf to
 * -inf between consecutive poles): an iterate outside the bracket is replaced
 * by its midpoint, and each evaluated sign shrinks it (the iterates need no
 * analysis: CR-4 encloses whatever they give). 0 if it left the finite range. */
static int refine_root(const secular_dd *s, const dd_ball *rim, dd start, dd below, dd above,
                       int iterations, double tolerance, dd *root)
{
    dd mu = start;
    for (int it = 0; it < iterations; ++it) {
        if (!(dd_sub(mu, below).hi > 0.0) || !(dd_sub(above, mu).hi > 0.0)) {
            dd sum = dd_add(below, above);
            mu.hi = 0.5 * sum.hi; /* the midpoint (exact halving) */
            mu.lo = 0.5 * sum.lo;
        }
        double slope;
        dd f = secular_value(s, rim, mu, &slope);
        if (!(slope < 0.0) || !(fabs(f.hi) < INFINITY))
            return 0;
        if (f.hi > 0.0)
            below = mu;
        else if (f.hi < 0.0)
            above = mu;
        dd step = dd_div(f, dd_from(slope));
        /* converged: the step below tolerance times |mu|, or, for a root
         * within 2^-20 |mu| of a pole, times that distance (the scale of
         * Newton's quadratic convergence there: the near circles' lambda1
         * would otherwise leave its steps to the next attempt), but never
         * below 2^-100 |mu|, where dd's rounding makes f's sign noise
         * (tuning only: CR-4 and CR-4b enclose whatever the iterates give) */
        int converged = fabs(step.hi) <= tolerance * fabs(mu.hi);
        for (int i = 0; converged && i + 1 < s->n; ++i) { /* the nonzero poles (the last is 0: |mu|) */
            double dist = fabs(s->d[i].hi - mu.hi), floor = 0x1p-100 * fabs(mu.hi); /* proofs/cr.md CR-4: tuning */
            if (dist < 0x1p-20 * fabs(mu.hi)) /* proofs/cr.md CR-4: tuning */
                converged = fabs(step.hi) <= (tolerance * dist > floor ? tolerance * dist : floor);
        }
        mu = dd_sub(mu, step);
        if (!(fabs(mu.hi) < INFINITY))
            return 0;
        if (converged)
            break; /* (a converged iterate may sit on the end of the bracket it just set) */
        if (!(dd_sub(mu, below).hi > 0.0) || !(dd_sub(above, mu).hi > 0.0))
            continue; /* outside the bracket: its midpoint next */
    }
    *root = mu;
    return 1;
}

/* CR-4: f(mu) = 1 - sum w_i / den_i in dd and its radius *rad. */
static dd plain_value(const secular_dd *s, const dd den[3], const double den_abs[3],
                      const double den_rad[3], double *rad_out)
{
    dd f = dd_from(1.0);
    double rad = 0.0, abs_sum = 0.0;
    for (int i = 0; i < s->n; ++i) {
        if (s->w[i].hi == 0.0 && s->w_rad[i] == 0.0)
            continue; /* an exactly zero weight: the term is 0 */
        dd t = dd_div(s->w[i], den[i]);
        double at = dd_abs_up(t);
        double rel_den = den_rad[i] / den_abs[i];
        /* the exact term minus w/den: (w_rad + |w| rel_den) / (|den| (1 - rel_den)) (C-3),
         * plus the division's own error */
        rad += (s->w_rad[i] + dd_abs_up(s->w[i]) * rel_den) / (den_abs[i] * (1.0 - rel_den)) +
               dd_op_error * at;
        abs_sum += at;
        f = dd_sub(f, t);
    }
    /* the three subtractions: each within FFE_DD_OP_ERROR of a result at most 1 + sum |t_i| */
    *rad_out = (rad + 3.0 * dd_op_error * (1.0 + abs_sum) * (1.0 + 0x1p-50)) * radius_inflation; /* proofs/cr.md CR-4 */
    return f;
}

/* CR-8: the same f(mu) in the rim form E - mu S + H, S = sum' w_i / (d_i den_i)
 * over the nonzero poles, H = w_n / mu the height's term (its den is -mu,
 * exact), and its radius *rad: each term as in CR-4 with den_i replaced by
 * q_i = d_i den_i (relative radius rel_den + eps), the sums and the product
 * by mu within eps of their results, E's own radius. */
static dd rim_form_value(const secular_dd *s, const dd_ball *rim, dd mu, const dd den[3],
                         const double den_abs[3], const double den_rad[3], double *rad_out)
{
    dd sum = dd_from(0.0), h = dd_from(0.0);
    double sum_rad = 0.0, sum_abs = 0.0, h_rad = 0.0;
    for (int i = 0; i < s->n; ++i) {
        if (s->w[i].hi == 0.0 && s->w_rad[i] == 0.0)
            continue; /* an exactly zero weight: the term is 0 */
        if (s->d[i].hi == 0.0) {
            h = dd_div(s->w[i], mu);
            h_rad = s->w_rad[i] / den_abs[i] + dd_op_error * dd_abs_up(h);
            continue;
        }
        dd q = dd_mul(s->d[i], den[i]);
        double q_abs = fabs(q.hi) * (1.0 - 0x1p-52); /* proofs/cr.md CR-2: a lower bound of |q| */
        double rel_q = (den_rad[i] / den_abs[i] + dd_op_error) * (1.0 + 0x1p-50); /* proofs/cr.md CR-8 */
        if (!in_range(q.hi) || !(rel_q < 0.5)) {
            *rad_out = INFINITY; /* not proved */
            return dd_from(0.0);
        }
        dd t = dd_div(s->w[i], q);
        double at = dd_abs_up(t);
        sum_rad += (s->w_rad[i] + dd_abs_up(s->w[i]) * rel_q) / (q_abs * (1.0 - rel_q)) + dd_op_error * at;
        sum_abs += at;
        sum = dd_add(sum, t);
    }
    /* the two sums of S: each within eps of a partial sum at most sum |t_i| */
    sum_rad += 2.0 * dd_op_error * sum_abs * (1.0 + 0x1p-50); /* proofs/cr.md CR-8 */
    dd m = dd_mul(mu, sum);
    if (!(m.hi == 0.0 || in_range(m.hi))) { /* proofs/cr.md CR-8: mu S is a product of four (CR-2's range) */
        *rad_out = INFINITY;
        return dd_from(0.0);
    }
    double m_rad = dd_abs_up(mu) * sum_rad + dd_op_error * dd_abs_up(m); /* proofs/cr.md CR-8 */
    dd f = dd_add(dd_sub(rim->mid, m), h);
    /* the two additions: each within eps of a result at most |E| + |m| + |h| */
    double ops = 2.0 * dd_op_error * (dd_abs_up(rim->mid) + dd_abs_up(m) + dd_abs_up(h)); /* proofs/cr.md CR-8 */
    *rad_out = (rim->rad + m_rad + h_rad + ops) * (1.0 + 0x1p-50) * radius_inflation; /* proofs/cr.md CR-8 */
    return f;
}

/* CR-4: den_i = d_i - mu in dd, a lower bound den_abs[i] of |den_i| and the
 * radius den_rad[i] of den_i about the exact d_i - mu; *poles: the number of
 * poles below mu. 0 (a pole may be too close to mu: the count is not exact)
 * unless every den_rad < den_abs / 2 and every |den| lies in CR-2's range. */
static int pole_distances(const secular_dd *s, dd mu, dd den[3], double den_abs[3],
                          double den_rad[3], int *poles)
{
    *poles = 0;
    for (int i = 0; i < s->n; ++i) {
        den[i] = pole_distance(s->d[i], mu);
        den_abs[i] = fabs(den[i].hi) * (1.0 - 0x1p-52); /* proofs/cr.md CR-2: a lower bound of |den| */
        den_rad[i] = s->d[i].hi != 0.0 ? dd_op_error * dd_abs_up(den[i]) * radius_inflation : 0.0;
        if (!(den_rad[i] < 0.5 * den_abs[i]) || !in_range(den[i].hi))
            return 0;
        *poles += den[i].hi < 0.0;
    }
    return 1;
}

/*
 * CR-4 (C-1 in dd): is the number of eigenvalues below the test point mu at
 * most (at_most = 1) or at least (at_most = 0) bound? 1 if proved. Each dd
 * operation contributes FFE_DD_OP_ERROR of its result; the data radii are
 * propagated as in C-3.
 */
static int count_test_dd(const secular_dd *s, const dd_ball *rim, dd mu, int bound, int at_most)
{
    dd den[3];
    double den_abs[3], den_rad[3];
    int poles;
    if (!pole_distances(s, mu, den, den_abs, den_rad, &poles))
        return 0; /* a pole may be too close to mu */
    int decided = ffei_pole_count_decides(poles, bound, at_most);
    if (decided >= 0)
        return decided;
    dd f;
    double rad;
    if (rim)
        f = rim_form_value(s, rim, mu, den, den_abs, den_rad, &rad);
    else
        f = plain_value(s, den, den_abs, den_rad, &rad);
    double f_low = fabs(f.hi) * (1.0 - 0x1p-52); /* proofs/cr.md CR-2: |f| >= |f.hi| (1 - u) */
    if (!(rad < INFINITY) || !(f_low > rad))
        return 0;
    if (at_most)
        return f.hi > 0.0 && poles <= bound;
    return f.hi < 0.0 && poles + 1 >= bound;
}

/* proofs/cr.md CR-4b: the slope's reach, the margin of its lower bound, the
 * widest relative enclosure it gives. */
static const double slope_reach = FFE_CR_SLOPE_REACH;
static const double slope_margin = FFE_CR_SLOPE_MARGIN;
static const double slope_widest = FFE_CR_SLOPE_WIDEST;

/*
 * CR-4b: the j-th positive root (ascending) enclosed from one evaluation at
 * the refined mu, by the slope: f decreases with |f'| >= m between the poles,
 * so |f(mu)| <= phi puts the root within phi / m of mu when that is at most
 * slope_reach of every pole's distance. 1 (*half: an absolute half-width,
 * *rel: a bound of it over |mu|) if proved; 0 sends the root to CR-4's count
 * tests. rim: f's rim form (CR-8), as in count_test_dd. With newton, the
 * interval Newton step (6.) may move *mu_io and narrow the enclosure; with
 * newton = 2 (mu the float start, CR-4b 7.) the enclosure before the step
 * may be wider than slope_widest, the one returned may not.
 */
/* inlined into both callers where the compiler allows (GNU C): out of line,
 * the call costs CR-4b's path about 100 instructions per input */
#if defined(__GNUC__)
#define SLOPE_INLINE static inline __attribute__((always_inline))
#else
#define SLOPE_INLINE static
#endif
SLOPE_INLINE int slope_from_distances(const secular_dd *s, const dd_ball *rim, dd mu, const dd den[3],
                                      const double den_abs[3], const double den_rad[3], int newton,
                                      double direction, dd *x_io, double *half, double *rel);

static int slope_enclosure(const secular_dd *s, const dd_ball *rim, dd *mu_io, int j, int newton,
                           double *half, double *rel)
{
    dd den[3];
    double den_abs[3], den_rad[3];
    int poles;
    if (!pole_distances(s, *mu_io, den, den_abs, den_rad, &poles) || poles != j + 1)
        return 0; /* not inside the j-th root's pole interval */
    return slope_from_distances(s, rim, *mu_io, den, den_abs, den_rad, newton, 1.0, mu_io, half, rel);
}

/* CR-4b's steps 1.-4. and 6. from the distances den_i of the evaluation
 * point mu to the poles (radii den_rad about the exact d_i - mu): the
 * enclosure's absolute half-width *half, *rel = *half / |x| for the point x
 * (*x_io) in its own variable: mu itself (direction 1), or CR-4c's
 * t = d_k - mu (direction -1), which the interval Newton step moves by
 * direction times its step. rim: f's rim form at mu (CR-8), or NULL. */
SLOPE_INLINE int slope_from_distances(const secular_dd *s, const dd_ball *rim, dd mu, const dd den[3],
                                      const double den_abs[3], const double den_rad[3], int newton,
                                      double direction, dd *x_io, double *half, double *rel)
{
    dd x = *x_io;
    double dist_lo[3], dist_up[3], w_lo[3];
    double nearest = INFINITY, slope = 0.0;
    for (int i = 0; i < s->n; ++i) {
        dist_lo[i] = (den_abs[i] - den_rad[i]) * (1.0 - 0x1p-50); /* proofs/cr.md CR-4b: rounded down */
        dist_up[i] = (dd_abs_up(den[i]) + den_rad[i]) * (1.0 + 0x1p-50); /* proofs/cr.md CR-4b: rounded up */
        nearest = dist_lo[i] < nearest ? dist_lo[i] : nearest;
        /* a lower bound of the exact weight; a term that could have
         * underflowed is dropped (a lower bound still) */
        w_lo[i] = s->w[i].hi * (1.0 - 0x1p-52) - s->w_rad[i]; /* proofs/cr.md CR-2: |w| >= |w.hi| (1 - u) */
        double term = w_lo[i] >= 0x1p-900 ? (w_lo[i] / dist_up[i]) / dist_up[i] : 0.0; /* proofs/cr.md CR-4b: no underflow */
        if (term >= 0x1p-1000) /* proofs/cr.md CR-4b: every intermediate normal */
            slope += term;
    }
    double m = slope * slope_margin;
    if (!(m > 0.0))
        return 0;
    double rad;
    dd f = rim ? rim_form_value(s, rim, mu, den, den_abs, den_rad, &rad)
               : plain_value(s, den, den_abs, den_rad, &rad);
    double phi = (dd_abs_up(f) + rad) * radius_inflation;
    double h = phi / m * radius_inflation;
    double r = h / (fabs(x.hi) * (1.0 - 0x1p-52)) * radius_inflation; /* proofs/cr.md CR-2: |x| >= |x.hi| (1 - u) */
    /* newton = 2 (from the float start): the width is checked after the step */
    if (!(h <= slope_reach * nearest) || !(newton == 2 || r <= slope_widest))
        return 0;
    *half = h;
    *rel = r;
    if (!newton)
        return 1;
    /* CR-4b, 6.: the interval Newton step (for the directions, CR-9: the
     * tangents' roundings rarely need it, and it costs about 200
     * instructions per root). On [mu - h, mu + h], which holds
     * the root, |f'| lies in [m2, M2] (the distances within h of their
     * bounds, the weights within their radii); f(mu) in [f_lo, f_hi]; so
     * lambda - mu = f(mu) / |f'(xi)| lies in [a, b], each end rounded
     * outward by 2^-50 of itself. */
    double lo_sum = 0.0, up_sum = 0.0;
    for (int i = 0; i < s->n; ++i) {
        double up = dist_up[i] + h, low = dist_lo[i] - h; /* proofs/cr.md CR-4b: h <= 2^-20 dist_lo */
        double t_lo = w_lo[i] >= 0x1p-900 ? (w_lo[i] / up) / up : 0.0; /* proofs/cr.md CR-4b: no underflow */
        if (t_lo >= 0x1p-1000) /* proofs/cr.md CR-4b: every intermediate normal */
            lo_sum += t_lo;
        double w_up = s->w[i].hi * (1.0 + 0x1p-52) + s->w_rad[i]; /* proofs/cr.md CR-2: |w| <= |w.hi| (1 + u) */
        w_up = w_up > 0x1p-900 ? w_up : 0x1p-900; /* proofs/cr.md CR-4b: larger, so that no intermediate underflows */
        double t_up = (w_up / low) / low;
        up_sum += t_up >= 0x1p-1000 ? t_up : 0x1p-999; /* proofs/cr.md CR-4b: above an underflowed term */
    }
    double m2 = lo_sum * (1.0 - 0x1p-48), big_m2 = up_sum * (1.0 + 0x1p-48); /* proofs/cr.md CR-4b: eight roundings */
    double f_rad = (fabs(f.hi) * 0x1p-52 + rad) * (1.0 + 0x1p-50); /* proofs/cr.md CR-4b: |f - f.hi| + rad, rounded up */
    double f_lo = f.hi - f_rad, f_hi = f.hi + f_rad;
    double a, b;
    if (f_lo > 0.0) {
        a = f_lo / big_m2;
        b = f_hi / m2;
    } else if (f_hi < 0.0) {
        a = f_lo / m2;
        b = f_hi / big_m2;
    } else {
        a = f_lo / m2;
        b = f_hi / m2;
    }
    a -= fabs(a) * 0x1p-50; /* proofs/cr.md CR-4b: outward, for at most six roundings */
    b += fabs(b) * 0x1p-50; /* proofs/cr.md CR-4b: outward */
    double step = 0.5 * (a + b);
    dd mid = dd_add_d(x, direction * step); /* exact product: direction is +-1 */
    double h2 = (0.5 * (b - a) + fabs(step) * 0x1p-52 + dd_op_error * dd_abs_up(mid) * (1.0 + 0x1p-50)) *
                radius_inflation; /* proofs/cr.md CR-4b: step's rounding, the sum's */
    if (!(m2 > 0.0) || !(big_m2 < INFINITY) || !(h2 < h) || !in_range(mid.hi))
        return r <= slope_widest; /* the first enclosure stands */
    *x_io = mid;
    *half = h2;
    *rel = h2 / (fabs(mid.hi) * (1.0 - 0x1p-52)) * radius_inflation; /* proofs/cr.md CR-2 */
    return *rel <= slope_widest;
}

/*
 * CR-4c: the distances d_i - mu at mu = d_k - t, from the pole d_k: den_k =
 * t exactly, den_i = delta_i + t with delta_i = d_i - d_k (a dd within
 * delta_rad[i] of the exact difference; the pole 0's -d_k is exact), so
 * within delta_rad[i] + eps |den_i| of the exact d_i - mu (CR-2: a sum's
 * error is relative to its result, however much it cancels). The
 * conditions and *poles as pole_distances'.
 */
static int shifted_distances(const secular_dd *s, int k, const dd delta[3], const double delta_rad[3], dd t,
                             dd den[3], double den_abs[3], double den_rad[3], int *poles)
{
    *poles = 0;
    for (int i = 0; i < s->n; ++i) {
        if (i == k) {
            den[i] = t;
            den_rad[i] = 0.0;
        } else {
            den[i] = dd_add(delta[i], t);
            den_rad[i] = (delta_rad[i] + dd_op_error * dd_abs_up(den[i])) * radius_inflation;
        }
        den_abs[i] = fabs(den[i].hi) * (1.0 - 0x1p-52); /* proofs/cr.md CR-2: a lower bound of |den| */
        if (!(den_rad[i] < 0.5 * den_abs[i]) || !in_range(den[i].hi))
            return 0;
        *poles += den[i].hi < 0.0;
    }
    return 1;
}

/* proofs/cr.md CR-4: the relative half-widths of the test brackets (any width is sound). */
static const double bracket_widths[] = {0x1p-96, 0x1p-88, 0x1p-80, 0x1p-72, 0x1p-64};

/* The enclosure of an eigenvalue around the refined root mu: mu (1 -+ delta)
 * computed in dd (any dd is a valid test point); *rel: a bound of
 * |lambda - mu| / |mu| (CR-4: delta (1 + 2^-50) + 2 FFE_DD_OP_ERROR). */
static dd test_point(dd mu, double delta, int side)
{
    dd step = {mu.hi * delta, mu.lo * delta}; /* exact: delta is a power of two */
    return side > 0 ? dd_add(mu, step) : dd_sub(mu, step);
}

/* The neighbours of a positive finite double below DBL_MAX, from its bits:
 * nextafter(v, INFINITY) and nextafter(v, 0), without the call into libm. */
static double next_up(double v)
{
    union { unsigned long long u; double d; } b;
    b.d = v;
    b.u += 1;
    return b.d;
}

static double next_down(double v)
{
    union { unsigned long long u; double d; } b;
    b.d = v;
    b.u -= 1;
    return b.d;
}

/*
 * CR-1 for a dd ball: the exact value within rad of v (normalized, v.hi
 * positive and normal) rounds to v.hi when v.lo + rad is below half the gap
 * to the successor of v.hi and -v.lo + rad below half the gap to its
 * predecessor (the midpoints), with a relative margin of 2^-50 for the
 * roundings of the test.
 */
static int rounds_to_hi(dd v, double rad)
{
    if (!(v.hi > 0.0) || !in_range(v.hi) || !(rad >= 0.0) || !(rad < INFINITY))
        return 0;
    double up_half = 0.5 * (next_up(v.hi) - v.hi);
    double down_half = 0.5 * (v.hi - next_down(v.hi));
    double r = rad * (1.0 + 0x1p-50); /* proofs/cr.md CR-1: the margin for the two additions below */
    return v.lo + r < up_half * (1.0 - 0x1p-50) && r - v.lo < down_half * (1.0 - 0x1p-50);
}

/* proofs/solid_angle.md W-6: the small cones, and the series' truncation there. */
static const double small_cone_threshold = FFE_SMALL_CONE_THRESHOLD;
static const double small_cone_truncation = FFE_SMALL_CONE_TRUNCATION;

/*
 * CR-6: the solid angle of a small cone, A* <= 2^-26, from the tangents' dd
 * values A, B (each within rel of the exact one, relatively): the series
 * Omega = pi A B (1 - 3 (A^2 + B^2)/8) within 2^-100 (W-6), evaluated in eight
 * dd operations with pi as a dd (FFE_PI + FFE_PI_LO).
 */
static void small_cone_solid_angle(dd A, dd B, double rel, ffei_cr_values *out)
{
    if (!(A.hi * (1.0 + 0x1p-50) < small_cone_threshold) || !(B.hi > 0.0) || !in_range(B.hi) || /* proofs/cr.md CR-6: A* < 2^-26 */
        !(rel < 0x1p-60)) /* proofs/cr.md CR-6 */
        return;
    dd pi = {FFE_PI, FFE_PI_LO};
    dd pab = dd_mul(pi, dd_mul(A, B));
    dd s = dd_mul_d(dd_add(dd_mul(A, A), dd_mul(B, B)), 3.0);
    dd q = {0.125 * s.hi, 0.125 * s.lo}; /* proofs/cr.md CR-6: 3 (A^2 + B^2)/8, the division by 8 exact */
    dd om = dd_mul(pab, dd_add_d(dd_neg(q), 1.0));
    /* the operations (6.01 eps with pi's 2^-109), the data (2.01 rel) and the
     * truncation, with their products absorbed by the inflation */
    double rad = (6.01 * dd_op_error + 2.01 * rel + small_cone_truncation) * (1.0 + 0x1p-40) * /* proofs/cr.md CR-6 */
                 radius_inflation;
    if (rounds_to_hi(om, rad * dd_abs_up(om))) {
        out->solid_angle = om.hi;
        out->solid_angle_decided = 1;
    }
}

/* proofs/solid_angle.md W-7 and proofs/cr.md CR-7: the AGM in dd, inside W-7's region and beyond. */
static const double agm_region = FFE_AGM_REGION;
static const double agm_term_bound = FFE_AGM_TERM_BOUND;
static const double cr_agm_tail_bound = FFE_CR_AGM_TAIL_BOUND;
static const double cr_agm_gap_bound = FFE_CR_AGM_GAP_BOUND;
static const double stop_strict = 1.0 - FFE_CR_STOP_MARGIN;

/* 0, or of a magnitude inside CR-2's range (the dd bounds hold) */
static int dd_in_range_or_zero(dd x) { return x.hi == 0.0 || in_range(x.hi); }

static dd dd_half(dd x)
{
    dd r = {0.5 * x.hi, 0.5 * x.lo}; /* exact: no operand here is near the subnormals (CR-2's range) */
    return r;
}

/*
 * CR-9: midpoint-radius arithmetic on dd balls (the exact value within rad of
 * mid). Each operation adds its own FFE_DD_OP_ERROR of the result to the
 * propagated radius; the radii are rounded up by C-3's inflation. Every mid
 * is 0 or in CR-2's range: a sum (exact where it underflows, so its bound
 * holds down to 0) that comes out below the range becomes the ball of mid 0
 * that holds it; a product or quotient of a zero mid is exactly 0. *ok is
 * cleared when a result leaves the range otherwise (the bounds then do not
 * hold) or a divisor or a square root's argument is not proved away from 0.
 */
static inline dd_ball ball_of(dd v, double rad)
{
    dd_ball b;
    b.mid = v;
    b.rad = rad;
    return b;
}

/* |mid|, rounded up, of an op's result: its error eps |exact| <= eps |mid| (1 + 2^-50) */
static double op_rad(dd mid) { return dd_op_error * dd_abs_up(mid) * (1.0 + 0x1p-50); /* proofs/cr.md CR-9 */ }

/* a product's or quotient's mid: 0 (from a zero operand) or in range */
static void check_mid(dd m, int *ok) { *ok &= m.hi == 0.0 || in_range(m.hi); }

/* a ball that is exactly 0 */
static int exact_zero(dd_ball a) { return a.mid.hi == 0.0 && a.rad == 0.0; }

/* An op's radius r rounded up: C-3's inflation for its roundings, and 2^-1000
 * for any of them that underflowed (each at most 2^-1074, a handful per
 * radius); 0 when the result is exactly 0 (a product or quotient of an exact
 * zero, a sum of exact operands that is 0). */
static double ball_rad(double r, int exact)
{
    return exact ? 0.0 : r * radius_inflation + 0x1p-1000; /* proofs/cr.md CR-9: underflowed roundings */
}

static inline dd_ball ball_add(dd_ball a, dd_ball b, int *ok)
{
    dd m = dd_add(a.mid, b.mid);
    int exact = a.rad == 0.0 && b.rad == 0.0 && m.hi == 0.0;
    double rad = ball_rad(a.rad + b.rad + op_rad(m), exact);
    if (!(fabs(m.hi) <= dd_max_magnitude)) {
        *ok = 0;
        return ball_of(m, INFINITY);
    }
    if (fabs(m.hi) < dd_min_magnitude) /* below the range: the ball of mid 0 that holds it */
        return ball_of(dd_from(0.0), ball_rad(rad + dd_abs_up(m), exact));
    return ball_of(m, rad);
}

static inline dd_ball ball_sub(dd_ball a, dd_ball b, int *ok)
{
    return ball_add(a, ball_of(dd_neg(b.mid), b.rad), ok);
}

static inline dd_ball ball_mul(dd_ball a, dd_ball b, int *ok)
{
    dd m = dd_mul(a.mid, b.mid);
    check_mid(m, ok);
    return ball_of(m, ball_rad(dd_abs_up(a.mid) * b.rad + dd_abs_up(b.mid) * a.rad + a.rad * b.rad + op_rad(m),
                               exact_zero(a) || exact_zero(b)));
}

/* a times an exact double e (in CR-2's range): the product's rule with R_e = 0 */
static inline dd_ball ball_mul_d(dd_ball a, double e, int *ok)
{
    dd m = dd_mul_d(a.mid, e);
    check_mid(m, ok);
    return ball_of(m, ball_rad(fabs(e) * a.rad + op_rad(m), exact_zero(a)));
}

/* |a/b - mid| <= (a.rad + |a/b| b.rad) / (|b| - b.rad) + the quotient's error */
static inline dd_ball ball_div(dd_ball a, dd_ball b, int *ok)
{
    double b_low = fabs(b.mid.hi) * (1.0 - 0x1p-52); /* proofs/cr.md CR-2: a lower bound of |b| */
    if (!in_range(b.mid.hi) || !(b.rad < 0.5 * b_low)) {
        *ok = 0;
        return ball_of(dd_from(0.0), INFINITY);
    }
    dd m = dd_div(a.mid, b.mid);
    check_mid(m, ok);
    double q = dd_abs_up(m) * (1.0 + 0x1p-50); /* proofs/cr.md CR-9: |a/b| <= |m| (1 + eps) */
    return ball_of(m, ball_rad((a.rad + q * b.rad) / (b_low - b.rad) + op_rad(m), exact_zero(a)));
}

/* |sqrt(a) - mid| <= a.rad / sqrt(|a|) + the square root's error (a > 0) */
static dd_ball ball_sqrt(dd_ball a, int *ok)
{
    double a_low = a.mid.hi * (1.0 - 0x1p-52); /* proofs/cr.md CR-2: a lower bound of a */
    if (!(a.mid.hi > 0.0) || !(a.rad < 0.5 * a_low)) {
        *ok = 0;
        return ball_of(dd_from(1.0), INFINITY);
    }
    dd m = dd_sqrt(a.mid);
    *ok &= in_range(m.hi);
    return ball_of(m, ball_rad(a.rad / sqrt(a_low) + op_rad(m), 0));
}

/* sum_i v_i E_i[k] for the world component k: a term whose frame component
 * or v_i is exactly 0 is exactly 0 and left out (the frame's components are
 * doubles, E3's a ball) */
static dd_ball to_world_component(const dd_ball v[3], const double *e1, const double *e2,
                                  const dd_ball e3[3], int k, int *ok)
{
    dd_ball sum = ball_of(dd_from(0.0), 0.0);
    int terms = 0;
    const double frame[2] = {e1[k], e2[k]};
    for (int i = 0; i < 3; ++i) {
        int zero_e = i < 2 ? frame[i] == 0.0 : e3[k].mid.hi == 0.0 && e3[k].rad == 0.0;
        if (zero_e || (v[i].mid.hi == 0.0 && v[i].rad == 0.0))
            continue;
        check_mid(i < 2 ? dd_from(frame[i]) : e3[k].mid, ok); /* a subnormal axis component: the exact stage */
        dd_ball t = i < 2 ? ball_mul_d(v[i], frame[i], ok) : ball_mul(v[i], e3[k], ok);
        sum = terms++ ? ball_add(sum, t, ok) : t;
    }
    return sum;
}

/* CR-9 with CR-1: each component of u / sqrt(norm2) rounded to nearest, when
 * its ball holds no rounding midpoint (a component is then nonzero). 1 if all
 * three are decided. */
static int round_unit(const dd_ball u[3], dd_ball norm2, double out[3])
{
    int ok = 1;
    dd_ball len = ball_sqrt(norm2, &ok);
    for (int k = 0; k < 3 && ok; ++k) {
        if (u[k].mid.hi == 0.0 && u[k].rad == 0.0) { /* exactly 0 (a deflated coordinate's term) */
            out[k] = 0.0;
            continue;
        }
        dd_ball q = ball_div(u[k], len, &ok);
        if (!ok)
            break;
        /* a negative component: its magnitude rounds as the positive one */
        if ((q.mid.hi > 0.0 && rounds_to_hi(q.mid, q.rad)) ||
            (q.mid.hi < 0.0 && rounds_to_hi(dd_neg(q.mid), q.rad)))
            out[k] = q.mid.hi;
        else
            ok = 0;
    }
    return ok;
}

/* |v|^2 of a ball vector */
static dd_ball norm2_ball(const dd_ball v[3], int *ok)
{
    dd_ball s = ball_mul(v[0], v[0], ok);
    s = ball_add(s, ball_mul(v[1], v[1], ok), ok);
    return ball_add(s, ball_mul(v[2], v[2], ok), ok);
}

static dd_ball dot_balls(const dd_ball a[3], const dd_ball b[3], int *ok)
{
    dd_ball s = ball_mul(a[0], b[0], ok);
    s = ball_add(s, ball_mul(a[1], b[1], ok), ok);
    return ball_add(s, ball_mul(a[2], b[2], ok), ok);
}

/*
 * CR-4c: the distances to the poles of s's positive root j (ascending),
 * lambda1 here, when it lies near a nonzero pole d_k (the near circles'
 * major eigenvalue, within 10^-15 of both poles: lambda1's own enclosure,
 * a few units of its dd's last place, leaves d_k - lambda1 uncertain in its
 * 17th digit, and major's eigenvector c_i / (d_i - lambda1) with it). In
 * the variable t = d_k - mu the distances are shifted_distances', accurate
 * relatively to themselves: Newton's method in t (dF/dt = sum w_i / den_i^2;
 * tuning, its iterates need no analysis), then CR-4b's enclosure of t from
 * them (plain form; the interval Newton step moves t by minus its step).
 * lambda1_rel: lambda1's own relative radius. dist[i]: the ball of d_i -
 * lambda1 for each i of s; *lambda1_out, *lambda1_rel_out: lambda1 = d_k - t
 * as a point and relative radius where that is narrower (left as they are
 * otherwise). 0 when not needed or not proved (the caller keeps lambda1's own
 * ball).
 */
static int shifted_root_distances(const secular_dd *s, int j, dd lambda1, double lambda1_rel, dd_ball dist[3],
                                  dd *lambda1_out, double *lambda1_rel_out)
{
    int k = -1;
    double nearest = 0x1p-20 * fabs(lambda1.hi); /* proofs/cr.md CR-4c: tuning, near a pole */
    for (int i = 0; i + 1 < s->n; ++i) { /* the nonzero poles (the last is 0) */
        double d = fabs(dd_sub(s->d[i], lambda1).hi);
        if (d < nearest) {
            nearest = d;
            k = i;
        }
    }
    /* tuning: where lambda1's own ball leaves d_k - lambda1 a relative radius
     * below 2^-80, it decides major's roundings as well (no shift) */
    if (k < 0 || lambda1_rel * fabs(lambda1.hi) <= 0x1p-80 * nearest) /* proofs/cr.md CR-4c: tuning */
        return 0;
    dd delta[3];
    double delta_rad[3];
    for (int i = 0; i < s->n; ++i) {
        delta[i] = i == k ? dd_from(0.0) : s->d[i].hi == 0.0 ? dd_neg(s->d[k]) : dd_sub(s->d[i], s->d[k]);
        delta_rad[i] = i == k || s->d[i].hi == 0.0 ? 0.0 : dd_op_error * dd_abs_up(delta[i]) * radius_inflation;
    }
    dd t = dd_sub(s->d[k], lambda1), den[3];
    double den_abs[3], den_rad[3], rad, half, rel;
    int poles;
    for (int it = 0; it < 3; ++it) { /* proofs/cr.md CR-4c: tuning */
        if (!shifted_distances(s, k, delta, delta_rad, t, den, den_abs, den_rad, &poles) || poles != j + 1)
            return 0;
        dd f = plain_value(s, den, den_abs, den_rad, &rad);
        double slope = 0.0;
        for (int i = 0; i < s->n; ++i)
            slope += s->w[i].hi / den[i].hi / den[i].hi;
        if (!(slope > 0.0) || !(fabs(f.hi) < INFINITY))
            return 0;
        dd step = dd_div(f, dd_from(slope));
        t = dd_sub(t, step);
        if (fabs(step.hi) <= 0x1p-60 * fabs(t.hi)) /* proofs/cr.md CR-4c: tuning */
            break;
    }
    if (!shifted_distances(s, k, delta, delta_rad, t, den, den_abs, den_rad, &poles) || poles != j + 1 ||
        !slope_from_distances(s, NULL, lambda1, den, den_abs, den_rad, 1, -1.0, &t, &half, &rel) ||
        !shifted_distances(s, k, delta, delta_rad, t, den, den_abs, den_rad, &poles) || poles != j + 1)
        return 0;
    for (int i = 0; i < s->n; ++i) /* proofs/cr.md CR-4c: |(d_i - lambda1) - den_i| <= den_rad + half */
        dist[i] = ball_of(den[i], ball_rad(den_rad[i] + half, 0));
    /* lambda1 = d_k - t itself, within half and the subtraction's eps of
     * d_k - t (CR-4c 4.): usually far narrower than its own enclosure */
    dd mid = dd_sub(s->d[k], t);
    double r = (half + dd_op_error * dd_abs_up(mid) * (1.0 + 0x1p-50)) * radius_inflation; /* proofs/cr.md CR-4c */
    double r_rel = r / (fabs(mid.hi) * (1.0 - 0x1p-52)) * radius_inflation; /* proofs/cr.md CR-2 */
    if (in_range(mid.hi) && r_rel < lambda1_rel) {
        *lambda1_out = mid;
        *lambda1_rel_out = r_rel;
    }
    return 1;
}

/*
 * CR-9: dir, major and minor correctly rounded per component, as the exact
 * path defines them (proofs/exact.md X-5), from the enclosed eigenvalues
 * lambda1 > lambda2 > 0 (relative radii rel[]) of the undeflated problem:
 * -lambda3 = m3 = d1 d2 z^2 / (lambda1 lambda2) (S-3), dir's eigenvector
 * v_i = c_i / (d_i + m3), major's c_i / (d_i - lambda1) (major_axis -1; a
 * circle's, major_axis 3: (y, -x, 0), lambda1 = d1 = d2 exactly; a deflated
 * lambda1 = d_i of c_i = 0, major_axis i: e_i), mapped through the
 * exact frame E1, E2, E3 = E1 x E2, major orthogonalized against dir's w,
 * minor = w x m'. Nothing is written unless all nine are decided.
 */
static void cr_directions(const dd_ball coord[3], const dd pole[2], const dd root[2], const double rel[2],
                          int major_axis, const dd_ball *major_dist, const double *e1, const double *e2,
                          ffei_cr_values *out)
{
    int ok = 1;
    for (int i = 0; i < 3; ++i)
        check_mid(coord[i].mid, &ok); /* a tiny coordinate (CR-3): the exact stage */
    if (!ok)
        return;
    dd_ball d1 = ball_of(pole[0], 0.0), d2 = ball_of(pole[1], 0.0);
    dd_ball lam1 = ball_of(root[0], rel[0] * dd_abs_up(root[0]) * (1.0 + 0x1p-50)); /* proofs/cr.md CR-9 */
    dd_ball lam2 = ball_of(root[1], rel[1] * dd_abs_up(root[1]) * (1.0 + 0x1p-50)); /* proofs/cr.md CR-9 */
    dd_ball zz = ball_mul(coord[2], coord[2], &ok);
    dd_ball m3 = ball_div(ball_mul(ball_mul(d1, d2, &ok), zz, &ok), ball_mul(lam1, lam2, &ok), &ok);
    /* the exact frame's normal E3 = E1 x E2: each component an exact sum of
     * four doubles (EFT-3), as a ball (CR-3) */
    dd_ball e3[3];
    for (int k = 0; k < 3 && ok; ++k) {
        int a = (k + 1) % 3, b = (k + 2) % 3;
        double t[4]; /* proofs/eft.md EFT-3: four doubles */
        eft_det2(e1[a], e2[b], e1[b], e2[a], t);
        /* CR-3's slack: a product with a zero factor, or of magnitude at least
         * CR-2's minimum, is exact (so an exactly zero component, as in an
         * axis-aligned frame, has radius 0) */
        int inexact = (e1[a] != 0.0 && e2[b] != 0.0 && !(fabs(t[0]) >= dd_min_magnitude)) +
                      (e1[b] != 0.0 && e2[a] != 0.0 && !(fabs(t[2]) >= dd_min_magnitude));
        if (inexact) {
            e3[k] = expansion_sum(t, 4, inexact * 0x1p-1074); /* proofs/cr.md CR-3: one underflow per product */
            continue;
        }
        /* both products exact as dd: their difference, one dd sum (CR-9's rule) */
        dd p = {t[0], t[1]}, q = {t[2], t[3]};
        e3[k] = ball_add(ball_of(p, 0.0), ball_of(q, 0.0), &ok);
    }
    if (!ok)
        return;
    dd_ball v[3], w[3], vm[3], wm[3];
    v[0] = ball_div(coord[0], ball_add(d1, m3, &ok), &ok);
    v[1] = ball_div(coord[1], ball_add(d2, m3, &ok), &ok);
    v[2] = ball_div(coord[2], m3, &ok);
    if (major_axis == 3) { /* lambda1 = d1 = d2, major's v = (y, -x, 0), orthogonal to c */
        vm[0] = coord[1];
        vm[1] = ball_of(dd_neg(coord[0].mid), coord[0].rad);
        vm[2] = ball_of(dd_from(0.0), 0.0);
    } else if (major_axis >= 0) { /* lambda1 = d_i deflated (c_i = 0): v = e_i */
        for (int i = 0; i < 3; ++i)
            vm[i] = ball_of(dd_from(i == major_axis ? 1.0 : 0.0), 0.0);
    } else { /* v_i = c_i / (d_i - lambda1); exactly 0 where c_i is (lambda1 != d_i) */
        dd_ball den[3];
        if (major_dist) { /* CR-4c's, near a pole */
            for (int i = 0; i < 3; ++i)
                den[i] = major_dist[i];
        } else {
            den[0] = ball_sub(d1, lam1, &ok);
            den[1] = ball_sub(d2, lam1, &ok);
            den[2] = ball_of(dd_neg(lam1.mid), lam1.rad);
        }
        for (int i = 0; i < 3; ++i)
            vm[i] = coord[i].mid.hi == 0.0 && coord[i].rad == 0.0 ? coord[i] : ball_div(coord[i], den[i], &ok);
    }
    for (int k = 0; k < 3 && ok; ++k) {
        w[k] = to_world_component(v, e1, e2, e3, k, &ok);
        wm[k] = to_world_component(vm, e1, e2, e3, k, &ok);
    }
    if (!ok)
        return;
    dd_ball ww = norm2_ball(w, &ok);
    dd_ball kk = ball_div(dot_balls(wm, w, &ok), ww, &ok);
    dd_ball mp[3], cr[3];
    for (int k = 0; k < 3; ++k)
        mp[k] = ball_sub(wm[k], ball_mul(kk, w[k], &ok), &ok);
    for (int k = 0; k < 3; ++k) {
        int a = (k + 1) % 3, b = (k + 2) % 3;
        cr[k] = ball_sub(ball_mul(w[a], mp[b], &ok), ball_mul(w[b], mp[a], &ok), &ok);
    }
    dd_ball mm = norm2_ball(mp, &ok);
    dd_ball wwmm = ball_mul(ww, mm, &ok);
    double dir[3], major[3], minor[3];
    if (!ok || !round_unit(w, ww, dir) || !round_unit(mp, mm, major) || !round_unit(cr, wwmm, minor))
        return;
    for (int k = 0; k < 3; ++k) {
        out->dir[k] = dir[k];
        out->major[k] = major[k];
        out->minor[k] = minor[k];
    }
    out->directions_decided = 1;
}

/* W-7's AGM in dd (CR-7; CR-7b runs the same operations): the scaled start
 * a0 = sqrt(1 + A^2), g0 = sqrt(1 + B^2) and a0 g0 (p0 = pp0 = 1); */
static void agm_start(dd A, dd B, dd *a, dd *g, dd *ag)
{
    *a = dd_sqrt(dd_add_d(dd_mul(A, A), 1.0));
    *g = dd_sqrt(dd_add_d(dd_mul(B, B), 1.0));
    *ag = dd_mul(*a, *g);
}

/* and, after a step's eps from tot = pp + ag, the rest of the step:
 * p = tot/(2p), pp = p p, a, g = (a + g)/2, sqrt(a g), ag = a g. */
static void agm_advance(dd tot, dd *p, dd *pp, dd *a, dd *g, dd *ag)
{
    dd twice_p = {2.0 * p->hi, 2.0 * p->lo};
    *p = dd_div(tot, twice_p);
    *pp = dd_mul(*p, *p);
    dd an = dd_half(dd_add(*a, *g));
    *g = dd_sqrt(*ag);
    *a = an;
    *ag = dd_mul(*a, *g);
}

/* CR-7 and CR-7b: Omega = ((pi A) B) sum / ((a + g)/2), pi as a dd, decided
 * (CR-1) with the radius of the operations' bound ops and the data's 2.01 rel,
 * their product absorbed by the inflation. */
static void agm_decide(dd A, dd B, dd sum, dd a, dd g, double ops, double rel, ffei_cr_values *out)
{
    dd m = dd_half(dd_add(a, g));
    dd pi = {FFE_PI, FFE_PI_LO};
    dd om = dd_div(dd_mul(dd_mul(dd_mul(pi, A), B), sum), m);
    double rad = (ops + 2.01 * rel) * (1.0 + 0x1p-40) * radius_inflation; /* proofs/cr.md CR-7, CR-7b */
    if (rounds_to_hi(om, rad * dd_abs_up(om))) {
        out->solid_angle = om.hi;
        out->solid_angle_decided = 1;
    }
}

/*
 * CR-7b: beyond CR-7's regions, W-7's AGM with its sum of the Q_n taken
 * backward in positive terms, whose bound does not grow with the cancellation.
 * With S_n = sum_(k >= n) Q_k / Q_n = 1 + eps_n S_(n+1)/2 and D_n = 2 - S_n
 * (both in (0, 2)): S_n = 1 + eps_n S_(n+1)/2, D_n = (1 - eps_n) + eps_n D_(n+1)/2
 * for eps_n >= 0, and S_n = (1 + eps_n) + |eps_n| D_(n+1)/2, D_n = 1 + |eps_n|
 * S_(n+1)/2 otherwise, with 1 + eps = 2 pp/(pp + ag) and 1 - eps = 2 ag/(pp + ag)
 * formed as quotients of positive numbers. The forward loop is CR-7's; it stops
 * once |eps_N| <= 2^-20, |eps_N eps_(N+1)| <= 2^-106 and a - g <= 2^-52 a, and
 * the backward sum starts from S_N = 1 + eps_N/2, D_N = 1 - eps_N/2 (within
 * |eps_N eps_(N+1)|/2). Omega = ((pi A) B) S_0 / ((a + g)/2), within
 * (n^3 + 10 n^2 + 50 n + 60) eps for n computed eps_j, plus the data's 2.01 rel.
 */
static void agm_positive_solid_angle(dd A, dd B, double rel, ffei_cr_values *out)
{
    dd eps[FFE_CR_AGM_POSITIVE_MAX_STEPS], one_plus[FFE_CR_AGM_POSITIVE_MAX_STEPS],
        one_minus[FFE_CR_AGM_POSITIVE_MAX_STEPS];
    dd a, g, ag, p = dd_from(1.0), pp = dd_from(1.0);
    agm_start(A, B, &a, &g, &ag);
    int last = -1; /* N: the last eps_j the backward sum reads */
    for (int n = 0; n < FFE_CR_AGM_POSITIVE_MAX_STEPS; ++n) {
        if (!in_range(pp.hi) || !in_range(ag.hi))
            return;
        dd tot = dd_add(pp, ag), dif = dd_sub(pp, ag);
        if (!dd_in_range_or_zero(dif))
            return;
        eps[n] = dd_div(dif, tot);
        dd twice_pp = {2.0 * pp.hi, 2.0 * pp.lo}, twice_ag = {2.0 * ag.hi, 2.0 * ag.lo};
        one_plus[n] = dd_div(twice_pp, tot);
        one_minus[n] = dd_div(twice_ag, tot);
        if (!dd_in_range_or_zero(eps[n]) || !in_range(one_plus[n].hi) || !in_range(one_minus[n].hi))
            return;
        agm_advance(tot, &p, &pp, &a, &g, &ag);
        /* the tests on the hi parts, stricter by the margin (CR-7) */
        if (n >= 1) {
            double e_prev = fabs(eps[n - 1].hi), e_now = fabs(eps[n].hi);
            if (e_prev <= agm_term_bound * stop_strict && e_prev * e_now <= cr_agm_tail_bound * stop_strict &&
                dd_sub(a, g).hi <= cr_agm_gap_bound * stop_strict * a.hi) {
                last = n - 1;
                break;
            }
        }
    }
    if (last < 0)
        return;
    dd half_eps = dd_half(eps[last]);
    dd s = dd_add_d(half_eps, 1.0), d = dd_add_d(dd_neg(half_eps), 1.0);
    for (int j = last - 1; j >= 0; --j) {
        dd e = eps[j];
        int negative = e.hi < 0.0;
        dd mag = negative ? dd_neg(e) : e;
        dd es = dd_half(dd_mul(mag, s)), ed = dd_half(dd_mul(mag, d));
        if (!dd_in_range_or_zero(es) || !dd_in_range_or_zero(ed))
            return;
        dd s_next = negative ? dd_add(one_plus[j], ed) : dd_add_d(es, 1.0);
        dd d_next = negative ? dd_add_d(es, 1.0) : dd_add(one_minus[j], ed);
        s = s_next;
        d = d_next;
        if (!in_range(s.hi) || !in_range(d.hi))
            return;
    }
    double n = (double)(last + 2); /* the eps_j computed: eps_0 .. eps_(N+1) */
    double ops = (((FFE_CR_AGM_POSITIVE_ERROR_CUBIC * n + FFE_CR_AGM_POSITIVE_ERROR_QUADRATIC) * n +
                   FFE_AGM_ERROR_LINEAR) * n + FFE_AGM_ERROR_BASE) * dd_op_error;
    agm_decide(A, B, s, a, g, ops, rel, out);
}

/*
 * CR-7: the solid angle of a cone with (1 + A^2)(1 + B^2) <= 9 * 4^k, k <= 20,
 * by W-7's AGM (solid_angle.c's omega_agm, operation for operation) in dd, from
 * the tangents' dd values A, B (each within rel of the exact one,
 * relatively). The rounding bound of n steps, ((6 n^2 + 50 n + 60) eps +
 * 2^-103) 2^k (W-8 (d)'s propagation at eps, with the stopping tests at 2^-106
 * and 2^-52; 2^k for the cancellation in the sum beyond W-7's region), plus the
 * data's 2.01 rel (0 <= d log Omega / d log A <= 1).
 */
static void agm_solid_angle(dd A, dd B, double rel, ffei_cr_values *out)
{
    if (!(rel < 0x1p-60) || !in_range(A.hi) || !in_range(B.hi)) /* proofs/cr.md CR-7 (as CR-6) */
        return;
    /* the region of the dd values A, B themselves, (1 + A^2)(1 + B^2) <= 9 * 4^k
     * for the least k (the hi parts within 2^-52 and three roundings, covered by
     * the margin): the exact sum is then at least 2/(1 + 3 * 2^k) and the bound
     * of the operations 2^k times that of k = 0 (CR-7) */
    double region = (1.0 + A.hi * A.hi) * (1.0 + B.hi * B.hi), region_bound = agm_region * stop_strict;
    double cancellation = 1.0;
    for (int k = 0; !(region <= region_bound); ++k) {
        if (k == FFE_CR_AGM_REGION_STEPS) {
            agm_positive_solid_angle(A, B, rel, out);
            return;
        }
        region_bound *= 4.0; /* proofs/cr.md CR-7: the next region, 9 * 4^(k + 1) */
        cancellation *= 2.0;
    }
    dd a, g, ag, pp = dd_from(1.0), p = dd_from(1.0), q = dd_from(1.0), sum = dd_from(1.0);
    agm_start(A, B, &a, &g, &ag);
    int steps = 0;
    dd dif = dd_sub(pp, ag), tot = dd_add(pp, ag);
    for (int n = 0; n < FFE_CR_AGM_MAX_STEPS; ++n) {
        if (!dd_in_range_or_zero(dif))
            return;
        dd eps = dd_div(dif, tot);
        q = dd_half(dd_mul(q, eps));
        if (!dd_in_range_or_zero(eps) || !dd_in_range_or_zero(q))
            return;
        sum = dd_add(sum, q);
        agm_advance(tot, &p, &pp, &a, &g, &ag);
        /* W-7's three tests at dd precision, in binary64 on the hi parts, made
         * stricter by the margin (CR-7); the next step's difference and sum,
         * computed once for the tests and for that step */
        dif = dd_sub(pp, ag);
        tot = dd_add(pp, ag);
        double next_dif = fabs(dif.hi), next_tot = tot.hi;
        int term_small = fabs(q.hi) <= agm_term_bound * stop_strict * sum.hi;
        int tail_small = fabs(q.hi) * next_dif <= cr_agm_tail_bound * stop_strict * sum.hi * next_tot;
        int gap_small = dd_sub(a, g).hi <= cr_agm_gap_bound * stop_strict * a.hi;
        if (term_small && tail_small && gap_small) {
            steps = n + 1;
            break;
        }
    }
    if (!steps)
        return;
    double ops = (FFE_AGM_ERROR_QUADRATIC * (double)steps * steps + FFE_AGM_ERROR_LINEAR * (double)steps +
                  FFE_AGM_ERROR_BASE) * dd_op_error * cancellation + FFE_CR_AGM_ERROR_TAIL * cancellation;
    agm_decide(A, B, sum, a, g, ops, rel, out);
}

static void cr_stage(const double center[3], const double axis_x[3], const double axis_y[3], double len_x,
                     double len_y, double tan_major, double tan_minor, int solid_angle, int directions,
                     ffei_cr_values *out)
{
    out->kind_generic = 0;
    out->tan_major_decided = out->tan_minor_decided = out->solid_angle_decided = 0;
    out->directions_decided = 0;
    out->tan_major = out->tan_minor = out->solid_angle = 0.0;
    if (!(len_x > 0.0) || !(len_y > 0.0) || !(tan_minor > 0.0) || !(tan_major >= tan_minor) ||
        !(tan_major < INFINITY))
        return;
    /* the reading of the exact path (internal.h): the principal frame of the
     * inputs as given, the coordinates of the center scaled by a power of two
     * (exact: every scaled value is checked to stay normal below) */
    ffei_principal_frame fr = ffei_principal_frame_of(axis_x, axis_y, len_x, len_y);
    double m = vec3_max2(vec3_max_abs(center), fr.l1); /* the inputs are finite (checked): fmax's value */
    int e;
    frexp(m, &e);
    double c[3];
    for (int i = 0; i < 3; ++i) {
        c[i] = scale1(center[i], -e); /* ldexp's value, by an exact power of two where it can */
        if (c[i] != 0.0 && !in_range(c[i]))
            return;
    }
    double l1 = scale1(fr.l1, -e), l2 = scale1(fr.l2, -e);
    if (!in_range(l2) || !in_range(l1))
        return;
    dd_ball coord[3];
    double tx[6], ty[6]; /* proofs/cr.md CR-3: x and y as exact expansions (CR-8) */
    int x_exact, y_exact;
    coord[0] = dot_ball(c, fr.e1, tx, &x_exact);
    coord[1] = dot_ball(c, fr.e2, ty, &y_exact);
    coord[2] = det_ball(c, fr.e1, fr.e2);
    /* CR-3: the height must be proved nonzero, with a small relative radius */
    double abs_z = fabs(coord[2].mid.hi);
    if (!in_range(abs_z) || !(coord[2].rad < 0x1p-60 * abs_z)) /* proofs/cr.md CR-5: rho <= 2^-60 */
        return;
    double rho = coord[2].rad / (abs_z * (1.0 - 0x1p-52)) * radius_inflation; /* |z*| >= |z| - rad */

    /* the weights: c_i^2 in dd with their radii (CR-3); exact: an exactly zero
     * coordinate (radius 0, see dot_ball), whose weight is exactly 0 */
    dd w[3];
    double w_rad[3];
    int zero[3];
    for (int i = 0; i < 3; ++i) {
        dd x = coord[i].mid;
        double r = coord[i].rad, ax = dd_abs_up(x);
        zero[i] = x.hi == 0.0 && r == 0.0;
        if (zero[i]) {
            w[i] = dd_from(0.0);
            w_rad[i] = 0.0;
            continue;
        }
        if (ax < 0x1p-400) { /* proofs/cr.md CR-3: a tiny coordinate, weight 0 */
            /* tiny: w* in [0, (|x| + r)^2], taken as 0 with that radius */
            if (!(r < 0x1p-400)) /* proofs/cr.md CR-3: keeps the square normal or zero */
                return;
            double b = (ax + r) * (1.0 + 0x1p-52); /* proofs/cr.md CR-2 */
            w[i] = dd_from(0.0);
            w_rad[i] = b * b * (1.0 + 0x1p-50) + 0x1p-1074; /* proofs/cr.md CR-3 */
            continue;
        }
        w[i] = dd_mul(x, x);
        /* |x*^2 - w| <= r (2|x| + r) + FFE_DD_OP_ERROR |w| (CR-3) */
        w_rad[i] = (r * (2.0 * ax + r) + dd_op_error * dd_abs_up(w[i])) * radius_inflation;
    }
    if (zero[2])
        return;
    dd pole[2];
    double pl1, pl2;
    pole[0].hi = eft_two_prod(l1, l1, &pl1);
    pole[0].lo = pl1;
    pole[1].hi = eft_two_prod(l2, l2, &pl2);
    pole[1].lo = pl2;

    /* CR-4, deflation: a pole of exactly zero weight is an eigenvalue (its
     * axis is an eigenvector of P); equal poles l1 == l2 give the eigenvalue
     * l1^2 (the direction of the plane orthogonal to (x, y)) and one pole of
     * weight w1 + w2. The positive eigenvalues: exact[] and the positive
     * roots of what is left. */
    secular_dd s;
    s.n = 0;
    dd exact[2];
    int n_exact = 0, exact_axis[2] = {0, 0}; /* the coordinate of each deflated pole */
    if (l1 == l2) {
        if (zero[0] && zero[1])
            return; /* lambda1 = lambda2 = l1^2: a circular cone, for the exact stage */
        exact[n_exact++] = pole[0];
        s.w[0] = dd_add(w[0], w[1]);
        s.w_rad[0] = (w_rad[0] + w_rad[1] + dd_op_error * dd_abs_up(s.w[0])) * radius_inflation;
        s.d[0] = pole[0];
        s.n = 1;
    } else {
        for (int i = 0; i < 2; ++i) {
            if (zero[i]) {
                exact_axis[n_exact] = i;
                exact[n_exact++] = pole[i];
                continue;
            }
            s.w[s.n] = w[i];
            s.w_rad[s.n] = w_rad[i];
            s.d[s.n] = pole[i];
            ++s.n;
        }
    }
    s.w[s.n] = w[2];
    s.w_rad[s.n] = w_rad[2];
    s.d[s.n] = dd_from(0.0);
    ++s.n;
    int n_roots = s.n - 1; /* the positive roots of the deflated problem */

    /* the float roots implied by the float tangents (C-2): -lambda3 = m3 =
     * (l1 l2 |z| / (t1 t2))^(2/3), lambda_i = t_i^2 m3; ascending, and with one
     * root left, the start farther (relatively) from the deflated eigenvalue */
    double q = (l1 / tan_major) * (l2 / tan_minor) * abs_z;
    double cq = cbrt(q), m3 = cq * cq;
    double start[2] = {tan_minor * tan_minor * m3, tan_major * tan_major * m3};
    if (!(m3 > 0.0) || !in_range(start[0]) || !in_range(start[1]))
        return;
    if (n_roots == 1) {
        double e0 = exact[0].hi;
        if (fabs(start[1] - e0) > fabs(start[0] - e0))
            start[0] = start[1];
    }
    /* interlacing (C-1): the j-th positive root lies between the (j-1)-th and
     * the j-th nonzero pole of the deflated problem, ascending (the 0-th is 0) */
    dd pole_up[2];
    for (int j = 0; j < n_roots; ++j)
        pole_up[j] = s.d[n_roots - 1 - j];
    /* CR-4: the j-th positive root (ascending, j = 1, 2) in [a, b): N(a) <= j
     * and N(b) >= j + 1 (the negative eigenvalue is the first); a test point
     * beyond the poles around the root is replaced by that pole (interlacing).
     * Two attempts (tuning only: the iterates need no analysis): Newton until
     * its step is below 2^-50 (quadratic convergence then leaves about 2^-100
     * when the roots are well separated from the poles), then, if no bracket
     * is proved, up to 16 more (safeguarded) steps down to 2^-100. A third
     * (CR-8): the smallest root by f's rim form in Newton's steps and in its
     * count tests, the other as in the second (the observer near the rim and
     * the plane, where f's constant 1 and its sum cancel); near the rim it
     * comes first. */
    static const int newton_steps[3] = {4, 16, 16};                  /* proofs/cr.md CR-4: caps (tuning) */
    static const double newton_tolerance[3] = {0x1p-50, 0x1p-100, 0x1p-100}; /* proofs/cr.md CR-4: tuning */
    dd root[2], lo[2], hi[2];
    int by_slope[2] = {0, 0};
    double slope_half[2], slope_rel[2];
    dd_ball rim_measure;
    const dd_ball *rim = NULL;
    double delta = 0.0;
    int found = n_roots == 0;
    /* near the rim (tuning: f's constant cancels, |1 - sum' w_i/d_i| <= 2^-16
     * in double) the rim form first */
    double e_est = 1.0;
    for (int i = 0; i + 1 < s.n; ++i)
        e_est -= s.w[i].hi / s.d[i].hi;
    int near_rim = fabs(e_est) <= 0x1p-16; /* proofs/cr.md CR-8: tuning */
    int order[3] = {near_rim ? 2 : 0, near_rim ? 0 : 1, near_rim ? 1 : 2};
    /* CR-4b 7.: first each root enclosed at its float start by the slope and
     * the interval Newton step, with no dd Newton step before it (tuning:
     * one dd evaluation per root where it succeeds; near the rim not the
     * smallest root, whose plain form's radius is too wide there) */
    int direct[2] = {0, 0};
    if (n_roots > 0) {
        found = 1;
        for (int j = 0; j < n_roots; ++j) {
            root[j] = dd_from(start[j]);
            if (near_rim && j == 0) {
                found = 0;
                continue;
            }
            direct[j] = by_slope[j] = slope_enclosure(&s, NULL, &root[j], j, 2, &slope_half[j], &slope_rel[j]);
            /* not enclosed, from a float start within 2^-26 of a nonzero pole
             * of its interval (s's index up above it, up + 1 below): again
             * from the one-pole model's start, better there (tuning); the
             * attempts below start from it too */
            int up = n_roots - 1 - j;
            for (int k = up; !direct[j] && k <= up + 1 && k + 1 < s.n; ++k)
                if (fabs(start[j] - s.d[k].hi) <= 0x1p-26 * s.d[k].hi && /* proofs/cr.md CR-4b: tuning */
                    pole_model_start(&s, k, &root[j])) {
                    direct[j] = by_slope[j] = slope_enclosure(&s, NULL, &root[j], j, 2, &slope_half[j], &slope_rel[j]);
                    break;
                }
            found &= direct[j];
            /* the directions' cancellations want about the dd's own width:
             * a second interval Newton step where the first left more
             * (tuning: beyond 2^-90; 1-5% of the roots of make bench-cr's
             * scenes, a quarter of the near circles') */
            double half2, rel2;
            dd again = root[j];
            if (direct[j] && directions && slope_rel[j] > 0x1p-90 && /* proofs/cr.md CR-4b: tuning */
                slope_enclosure(&s, NULL, &again, j, 1, &half2, &rel2) && rel2 < slope_rel[j]) {
                root[j] = again;
                slope_half[j] = half2;
                slope_rel[j] = rel2;
            }
        }
    }
    for (int k = 0; k < 3 && !found; ++k) {
        int attempt = order[k];
        if (attempt == 2 && !rim) {
            if (!x_exact || !y_exact || !rim_ball(tx, ty, l1, l2, pole[0], pole[1], &rim_measure))
                continue;
            rim = &rim_measure;
        }
        const dd_ball *rim_j0 = attempt == 2 ? rim : NULL; /* the rim form for the smallest root only */
        for (int j = 0; j < n_roots; ++j) {
            if (direct[j])
                continue; /* enclosed at its float start */
            /* a root that Newton cannot separate from its pole is the pole
             * (within dd precision): enclosed below it, the pole above */
            dd from = root[j]; /* the direct attempt's point, or the previous attempt's iterate */
            dd below = j == 0 ? dd_from(0.0) : pole_up[j - 1];
            if (!refine_root(&s, j == 0 ? rim_j0 : NULL, from, below, pole_up[j], newton_steps[attempt],
                             newton_tolerance[attempt], &root[j]) ||
                !(dd_sub(pole_up[j], root[j]).hi > 0.0))
                root[j] = pole_up[j];
            if (!in_range(root[j].hi) || !(root[j].hi > 0.0))
                return;
        }
        /* CR-4b first: a root enclosed by the slope needs no count test */
        for (int j = 0; j < n_roots; ++j)
            if (!direct[j])
                by_slope[j] = slope_enclosure(&s, j == 0 ? rim_j0 : NULL, &root[j], j, directions,
                                              &slope_half[j], &slope_rel[j]);
        for (size_t i = 0; i < sizeof bracket_widths / sizeof bracket_widths[0] && !found; ++i) {
            delta = bracket_widths[i];
            found = 1;
            for (int j = 0; j < n_roots && found; ++j) {
                if (by_slope[j])
                    continue;
                dd pole_down = j == 0 ? dd_from(0.0) : pole_up[j - 1];
                lo[j] = test_point(root[j], delta, -1);
                hi[j] = test_point(root[j], delta, 1);
                if (dd_sub(lo[j], pole_down).hi <= 0.0)
                    lo[j] = pole_down;
                else
                    found = count_test_dd(&s, j == 0 ? rim_j0 : NULL, lo[j], j + 1, 1);
                if (dd_sub(pole_up[j], hi[j]).hi <= 0.0)
                    hi[j] = pole_up[j];
                else
                    found = found && count_test_dd(&s, j == 0 ? rim_j0 : NULL, hi[j], j + 2, 0);
            }
        }
    }
    if (!found)
        return;
    /* lam_rel: the largest relative radius of the enclosures, CR-4's brackets
     * or CR-4b's slopes */
    double count_rel = (delta * (1.0 + 0x1p-50) + 2.0 * dd_op_error) * radius_inflation; /* proofs/cr.md CR-4 */
    double lam_rel = 0.0;
    int any_slope = 0;
    for (int j = 0; j < n_roots; ++j) {
        double r = by_slope[j] ? slope_rel[j] : count_rel;
        lam_rel = r > lam_rel ? r : lam_rel;
        any_slope |= by_slope[j];
    }
    if (!any_slope)
        lam_rel = count_rel; /* as CR-4 alone (also with every eigenvalue deflated) */
    /* the two positive eigenvalues, each a point (deflated) or an enclosure */
    dd mid[2], low[2], high[2];
    double half[2] = {0.0, 0.0}; /* CR-4b's absolute half-widths (0: a point) */
    for (int j = 0; j < n_exact; ++j)
        mid[j] = low[j] = high[j] = exact[j];
    for (int j = 0; j < n_roots; ++j) {
        mid[n_exact + j] = root[j];
        low[n_exact + j] = lo[j];
        high[n_exact + j] = hi[j];
        if (by_slope[j])
            half[n_exact + j] = slope_half[j];
        else if (any_slope) /* CR-4's bracket within count_rel |mu| of mu */
            half[n_exact + j] = count_rel * dd_abs_up(root[j]) * (1.0 + 0x1p-50); /* proofs/cr.md CR-4b: rounded up */
    }
    int big = dd_sub(mid[0], mid[1]).hi > 0.0 ? 0 : 1;
    /* lambda1 >= low[big] > high[other] >= lambda2 proves lambda1 != lambda2: with
     * z != 0 and l1, l2 > 0, the exact kind is generic (X-1, C-2); with a
     * slope's enclosure, mid[big] - mid[other] above the two half-widths
     * (CR-4b: the dd difference within eps of itself) */
    if (!any_slope && !(dd_sub(low[big], high[1 - big]).hi > 0.0))
        return;
    double gap_low = dd_sub(mid[big], mid[1 - big]).hi * (1.0 - 0x1p-48); /* proofs/cr.md CR-4b: below the difference */
    double widths = (half[big] + half[1 - big]) * (1.0 + 0x1p-50); /* proofs/cr.md CR-4b: rounded up */
    if (any_slope && !(gap_low > widths))
        return;
    out->kind_generic = 1;
    dd lambda1 = mid[big], lambda2 = mid[1 - big];
    root[0] = lambda1;
    root[1] = lambda2;
    /* each eigenvalue's own relative radius, for the directions (CR-9): 0 for
     * a deflated one, else its enclosure's (at most lam_rel) */
    double own_rel[2] = {0.0, 0.0};
    for (int j = 0; j < n_roots; ++j)
        own_rel[n_exact + j] = by_slope[j] ? slope_rel[j] : count_rel;
    double lambda_rel[2] = {own_rel[big], own_rel[1 - big]};

    /* CR-5: tan_major = lambda1 sqrt(lambda2) / (l1 l2 |z|), tan_minor =
     * lambda2 sqrt(lambda1) / (l1 l2 |z|), evaluated at the refined roots in
     * five dd operations (the product l1 l2 is exact by EFT-2) */
    double pl;
    dd l12;
    l12.hi = eft_two_prod(l1, l2, &pl);
    l12.lo = pl;
    dd zabs = coord[2].mid.hi > 0.0 ? coord[2].mid : dd_neg(coord[2].mid);
    dd denom = dd_mul(l12, zabs);
    dd sq1 = dd_sqrt(root[0]), sq2 = dd_sqrt(root[1]); /* root[0] = lambda1, root[1] = lambda2 */
    dd tmaj = dd_div(dd_mul(root[0], sq2), denom);
    dd tmin = dd_div(dd_mul(root[1], sq1), denom);
    /* relative radius: the data (1.5 lam_rel + rho + 2^-110, CR-5) and the
     * five operations (5.01 FFE_DD_OP_ERROR), with their product term */
    double data = (1.5 * lam_rel + rho) * (1.0 + 0x1p-50) + 0x1p-110; /* proofs/cr.md CR-5 */
    double ops = 5.01 * dd_op_error; /* proofs/cr.md CR-5: (1 + eps)^5 / (1 - eps) - 1 < 6.01 eps; 5 ops, division by (1 - ops) below */
    double rel = (data + ops + data * ops) / (1.0 - 6.01 * dd_op_error) * radius_inflation; /* proofs/cr.md CR-5 */
    if (rounds_to_hi(tmaj, rel * dd_abs_up(tmaj))) {
        out->tan_major = tmaj.hi;
        out->tan_major_decided = 1;
    }
    if (rounds_to_hi(tmin, rel * dd_abs_up(tmin))) {
        out->tan_minor = tmin.hi;
        out->tan_minor_decided = 1;
    }
    /* CR-9: major's eigenvector from the formula, the circle's, or the axis of
     * a deflated pole that is lambda1 (mid[big] one of exact[]) */
    if (directions) {
        int major_axis = l1 == l2 ? 3 : big < n_exact ? exact_axis[big] : -1;
        /* CR-4c: lambda1 near a pole, its distances to the poles in the
         * shifted variable, mapped from s's poles to the coordinates' (the
         * ones of zero coordinates are not used: major's v_i is 0 there) */
        dd_ball dist[3], major_dist[3];
        int shifted = major_axis < 0 && shifted_root_distances(&s, big - n_exact, lambda1, lambda_rel[0], dist,
                                                               &root[0], &lambda_rel[0]);
        for (int i = 0, m = 0; shifted && i < 3; ++i) {
            major_dist[i] = i < 2 && zero[i] ? ball_of(dd_from(1.0), 0.0) : dist[m];
            m += i == 2 || !zero[i];
        }
        cr_directions(coord, pole, root, lambda_rel, major_axis, shifted ? major_dist : NULL, fr.e1, fr.e2, out);
    }
    if (!solid_angle)
        return;
    small_cone_solid_angle(tmaj, tmin, rel, out);
    if (!out->solid_angle_decided)
        agm_solid_angle(tmaj, tmin, rel, out);
}

#ifdef FFEI_CR_STAGE_FMA_BUILD
void ffei_cr_tangents_dd_fma(const double center[3], const double axis_x[3], const double axis_y[3],
                             double len_x, double len_y, double tan_major, double tan_minor, int solid_angle,
                             int directions, ffei_cr_values *out)
{
    cr_stage(center, axis_x, axis_y, len_x, len_y, tan_major, tan_minor, solid_angle, directions, out);
}
#else
void ffei_cr_tangents_dd_portable(const double center[3], const double axis_x[3], const double axis_y[3],
                                  double len_x, double len_y, double tan_major, double tan_minor,
                                  int solid_angle, int directions, ffei_cr_values *out)
{
    cr_stage(center, axis_x, axis_y, len_x, len_y, tan_major, tan_minor, solid_angle, directions, out);
}

int ffei_cr_fma_available(void)
{
#ifdef FFEI_CR_HAVE_FMA_BUILD
    return __builtin_cpu_supports("fma") != 0;
#else
    return 0;
#endif
}

void ffei_cr_tangents_dd(const double center[3], const double axis_x[3], const double axis_y[3],
                         double len_x, double len_y, double tan_major, double tan_minor, int solid_angle,
                         int directions, ffei_cr_values *out)
{
#ifdef FFEI_CR_HAVE_FMA_BUILD
    if (ffei_cr_fma_available()) {
        ffei_cr_tangents_dd_fma(center, axis_x, axis_y, len_x, len_y, tan_major, tan_minor, solid_angle,
                                directions, out);
        return;
    }
#endif
    ffei_cr_tangents_dd_portable(center, axis_x, axis_y, len_x, len_y, tan_major, tan_minor, solid_angle,
                                 directions, out);
}
#endif
