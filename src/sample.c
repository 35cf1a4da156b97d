/* SPDX-License-Identifier: MIT */
/*
 * Uniform sampling in the solid angle of an elliptic cone, and its inverse
 * (proofs/sampling.md). In the cone frame (major, minor, dir) a direction is
 * (X, y, 1)/norm with X^2/a^2 + y^2/b^2 <= 1 (a = tan_major, b = tan_minor).
 *
 * The strip map (generic kind). The half-planes through the minor axis at
 * slab angle xi (X = tan xi) cut the cone into slabs; the slab [xi, xi + dxi]
 * has measure 2 sin(gamma_Y) dxi, where gamma_Y is the angle of the cone's
 * edge in it (SA-2), and inside a slab the measure is uniform in sin(gamma),
 * gamma the angle toward minor (SA-4): u2 -> sin(gamma) = (2 u2 - 1) sin(gamma_Y)
 * in closed form. The measure beyond a slab, seen from the nearer edge, is
 * the shifted complete integral (SA-3)
 *
 *     Tail(X) = (2/3) a b R_J(omega, alpha + omega, beta + omega, 1 + omega),
 *     omega = alpha sigma^2/((1 - sigma)(1 + sigma)), sigma = X/a,
 *
 * alpha = 1 + a^2, beta = 1 + b^2: every term positive, so the far and thin
 * cones lose nothing to cancellation, and Tail(0) is half of the solid
 * angle's form of W-3. u1 -> X = tan(xi) solves Tail/Tail(0) = 2 min(u1, 1 - u1)
 * by a safeguarded Halley iteration in X (SA-5; algebraic in X: no
 * trigonometry per sample) on a proved bracket, stopping on a step of one
 * ulp or on the local model; the bracket is updated only when the residual
 * exceeds the evaluation's noise bound (SA-6), so it always holds the root.
 * The start comes from a per-cone cosine series of the slab measure (SA-10,
 * set up once), accurate enough that one tail evaluation usually suffices.
 *
 * The strip construction follows the area-preserving parameterizations of
 * Guillen et al. 2017 ("Area-Preserving Parameterizations for Spherical
 * Ellipses", CGF 36(4), arXiv 1805.09048; disks only); it is written here
 * from the derivation in proofs/sampling.md.
 */
#include <float.h>
#include <math.h>
#include "internal.h"
#include "vec3.h"

enum { MAP_STRIP = FFEI_SAMPLE_MAP_STRIP, MAP_POLAR = 1, MAP_HEMISPHERE = 2, MAP_LUNE = 3 };

/* The largest double below 1, 1 - u: inverse coordinates are clamped to [0, 1)
 * (proofs/sampling.md SA-7: directions in the slack map to the boundary). */
static const double below_one = 1.0 - FFE_UNIT_ROUNDOFF;

static int unit_vector_ok(const double v[3])
{
    if (!(isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2])))
        return 0;
    return fabs(vec3_dot(v, v) - 1.0) <= FFE_AXIS_TOLERANCE;
}

static int frame_ok(const ffe_cone *c)
{
    return unit_vector_ok(c->dir) && unit_vector_ok(c->major) && unit_vector_ok(c->minor)
           && fabs(vec3_dot(c->dir, c->major)) <= FFE_AXIS_TOLERANCE
           && fabs(vec3_dot(c->dir, c->minor)) <= FFE_AXIS_TOLERANCE
           && fabs(vec3_dot(c->major, c->minor)) <= FFE_AXIS_TOLERANCE;
}

/* carlson_error(m) of src/solid_angle.c (proofs/solid_angle.md W-8) */
static double rj_error(int steps)
{
    return (FFE_CARLSON_ERROR_PER_STEP * (double)steps + FFE_CARLSON_ERROR_BASE) * FFE_UNIT_ROUNDOFF
           + FFE_CARLSON_ERROR_TAIL;
}

/* The slab measure's density in chi (SA-10), up to the factor 3/R_J(0, alpha, beta, 1):
 * f = cos^2 chi / (e sqrt(g)), e = 1 + a^2 sin^2 chi, g = e + b^2 cos^2 chi, from
 * sin^2 chi and cos^2 chi; e and g in *e_out, *g_out (for f'/f). */
static double slab_density(double a2, double b2, double sin2, double cos2, double *e_out, double *g_out)
{
    double e = 1.0 + a2 * sin2, g = e + b2 * cos2;
    *e_out = e;
    *g_out = g;
    return cos2 / (e * sqrt(g));
}

typedef char series_size_matches[sizeof(((ffe_sampler *)0)->series) == (FFE_SAMPLE_SERIES_MAX_TERMS + 1) * sizeof(double) ? 1 : -1];

/* The start's series (SA-10): f as a cosine series in theta = 2 chi,
 * f = sum_{k=0..n} A_k cos(k theta), from its values at theta_j = j pi/n
 * (the discrete cosine transform of the first kind: interpolation at the
 * n + 1 points), so that T(chi) = (A_0 (pi - 2 chi) - sum A_k/k sin(2 k chi))
 * / (A_0 pi). Only a start: its error enters no bound. No series (n = 0)
 * when a is so large that more than FFE_SAMPLE_SERIES_MAX_TERMS terms are
 * needed. */
static void series_init(ffe_sampler *t)
{
    double a = t->tan_major, b = t->tan_minor;
    /* acosh(inf) = inf for a tiny: the fewest terms */
    double rho = acosh(1.0 + 2.0 / (a * a));
    double terms = ceil(FFE_SAMPLE_SERIES_NATS / rho);
    /* a truncated series is still the better start while its first omitted
     * coefficients are below about e^-14 (SA-10; tuning, measured) */
    if (!(terms <= FFE_SAMPLE_SERIES_MAX_TERMS) && rho * FFE_SAMPLE_SERIES_MAX_TERMS >= FFE_SAMPLE_SERIES_MIN_NATS)
        terms = FFE_SAMPLE_SERIES_MAX_TERMS;
    if (!(terms <= FFE_SAMPLE_SERIES_MAX_TERMS)) {
        t->series[0] = atan(b); /* no series: the wide cone's start (SA-10) */
        return;
    }
    int n = terms < 2.0 ? 2 : (int)terms;
    double a2 = a * a, b2 = b * b;
    /* cos(j pi / n) for 0 <= j <= n by Chebyshev's recurrence (about j^2 u: a start) */
    double cosines[FFE_SAMPLE_SERIES_MAX_TERMS + 1];
    double c1 = cos(FFE_PI / n);
    cosines[0] = 1.0;
    cosines[1] = c1;
    for (int j = 2; j < n; ++j)
        cosines[j] = 2.0 * c1 * cosines[j - 1] - cosines[j - 2];
    cosines[n] = -1.0;
    /* the interpolant's coefficients sum_j f_j cos(k j pi / n) = sum_j f_j T_k(cos(j pi / n)),
     * T_k by its recurrence for each node (no table of cos(k j pi / n)) */
    double sums[FFE_SAMPLE_SERIES_MAX_TERMS + 1];
    for (int k = 0; k <= n; ++k)
        sums[k] = 0.0;
    for (int j = 0; j <= n; ++j) {
        double ct = cosines[j]; /* cos(theta_j), theta = 2 chi */
        double e, g;
        double fj = slab_density(a2, b2, 0.5 * (1.0 - ct), 0.5 * (1.0 + ct), &e, &g);
        if (j == 0 || j == n)
            fj *= 0.5;
        double t_prev = 1.0, t_k = ct;
        sums[0] += fj;
        sums[1] += fj * ct;
        for (int k = 2; k <= n; ++k) {
            double t_next = 2.0 * ct * t_k - t_prev;
            t_prev = t_k;
            t_k = t_next;
            sums[k] += fj * t_k;
        }
    }
    for (int k = 0; k <= n; ++k) {
        double sum = sums[k] * (2.0 / n);
        if (k == 0 || k == n)
            sum *= 0.5;
        t->series[k] = k ? sum / k : sum;
    }
    t->series_scale = 1.0 / (t->series[0] * FFE_PI);
    t->series_terms = n;
}

ffe_status ffe_sampler_init(const ffe_cone *cone, ffe_sampler *sampler)
{
    if (!cone || !sampler)
        return FFE_ERR_NULL_POINTER;
    ffe_sampler t;
    switch (cone->kind) {
    case FFE_KIND_EDGE_ON:
    case FFE_KIND_SEGMENT:
    case FFE_KIND_POINT:
        return FFE_ERR_ZERO_SOLID_ANGLE;
    case FFE_KIND_GENERIC:
        t.map = MAP_STRIP;
        break;
    case FFE_KIND_CIRCULAR_CONE:
        t.map = MAP_POLAR;
        break;
    case FFE_KIND_OBSERVER_INSIDE:
        t.map = MAP_HEMISPHERE;
        break;
    case FFE_KIND_OBSERVER_ON_RIM:
        t.map = MAP_LUNE;
        break;
    default:
        return FFE_ERR_BAD_CONE;
    }
    if (!frame_ok(cone))
        return FFE_ERR_BAD_CONE;
    double a = cone->tan_major, b = cone->tan_minor;
    t.kind = cone->kind;
    for (int i = 0; i < 3; ++i) {
        t.dir[i] = cone->dir[i];
        t.major[i] = cone->major[i];
        t.minor[i] = cone->minor[i];
    }
    t.tan_major = a;
    t.tan_minor = b;
    t.alpha = t.beta = t.rj_center = t.rj_center_error = t.cap_height = 0.0;
    t.series_terms = 0;
    t.series_scale = 0.0;
    for (int k = 0; k <= FFE_SAMPLE_SERIES_MAX_TERMS; ++k)
        t.series[k] = 0.0;
    if (t.map == MAP_STRIP || t.map == MAP_POLAR) {
        if (!(b > 0.0 && b <= a && a <= FFE_SAMPLE_MAX_TANGENT && a >= FFE_SAMPLE_MIN_TANGENT))
            return FFE_ERR_BAD_CONE;
        if (t.map == MAP_POLAR && a != b)
            return FFE_ERR_BAD_CONE;
        double omega_error;
        /* ffei_cone_omega's value, with the kernel's written bound (W-8) */
        t.solid_angle = ffei_kind_solid_angle(FFE_KIND_GENERIC, a, b, &omega_error);
        if (t.map == MAP_POLAR) {
            /* 1 - 1/s = a^2/(s (1 + s)), s = sqrt(1 + a^2): no cancellation (SA-8) */
            double s = sqrt(1.0 + a * a);
            t.cap_height = (a * a) / (s * (1.0 + s));
        } else {
            t.alpha = 1.0 + a * a;
            t.beta = 1.0 + b * b;
            /* SA-6: R_J(0, alpha, beta, 1) = 3 Omega / (4 a b) (W-3) from the solid
             * angle just computed, within its bound plus FFE_SAMPLE_CENTER_ROUNDINGS u,
             * where a b is normal; else its own duplication */
            double ab = a * b;
            if (ab >= 0x1p-1000 && omega_error <= 0x1p-40) { /* proofs/sampling.md SA-6 */
                t.rj_center = (3.0 * t.solid_angle) / (4.0 * ab);
                t.rj_center_error = omega_error + FFE_SAMPLE_CENTER_ROUNDINGS * FFE_UNIT_ROUNDOFF;
            } else {
                int steps;
                t.rj_center = ffei_carlson_rj(0.0, t.alpha, t.beta, 1.0, (a * a) * (b * b), &steps);
                t.rj_center_error = rj_error(steps);
            }
            series_init(&t);
        }
    } else {
        t.solid_angle = t.map == MAP_HEMISPHERE ? FFE_TWO_PI : FFE_PI;
    }
    *sampler = t;
    return FFE_OK;
}

/* ---- the strip map ---- */

/* The normalized tail T(X) = Tail(X)/Tail(0) for 0 <= X (SA-3); 0 at and
 * beyond the edge X >= a. *steps: R_J's duplication steps. */
static double strip_tail(const ffe_sampler *s, double X, int *steps)
{
    double a = s->tan_major, b = s->tan_minor;
    *steps = 0;
    double sigma = X / a;
    if (!(sigma < 1.0))
        return 0.0;
    double omega = s->alpha * ((sigma * sigma) / ((1.0 - sigma) * (1.0 + sigma)));
    if (!(omega <= FFE_NORM2_SAFE_MAX))
        return 0.0; /* T < omega^(-3/2) 3/(2 R_J(0, alpha, beta, 1)) is below 2^-1497 (SA-3) */
    double rj = ffei_carlson_rj(omega, s->alpha + omega, s->beta + omega, 1.0 + omega, (a * a) * (b * b),
                                steps);
    return rj / s->rj_center;
}

/* cos^2 chi = (1 - sigma)(1 + sigma) at X = a sigma, sigma clamped to at most 1
 * (SA-2: no cancellation near the edge); sigma in *sigma. */
static double strip_cos2_chi(const ffe_sampler *s, double X, double *sigma)
{
    double r = X / s->tan_major;
    r = r < 1.0 ? r : 1.0;
    *sigma = r;
    return (1.0 - r) * (1.0 + r);
}

/* The slab geometry at X = tan(xi) >= 0, cos(xi) = cx: q = Y cos(xi) with Y =
 * b cos(chi), cos(chi) = sqrt(1 - (X/a)^2), so that sin(gamma_Y) = q/sqrt(1 + q^2)
 * (SA-2); *cos_chi is cos(chi). */
static double strip_q(const ffe_sampler *s, double X, double cx, double *cos_chi)
{
    double sigma;
    *cos_chi = sqrt(strip_cos2_chi(s, X, &sigma));
    return s->tan_minor * *cos_chi * cx;
}

/* |dT/dX| = 3 cos(chi) / (a R_J(0, alpha, beta, 1) (1 + X^2) sqrt(1 + X^2 + b^2 cos^2 chi))
 * (SA-2, SA-3, SA-5), and in *curvature the logarithmic derivative
 * d ln|dT/dX| / dX = -X/(a^2 cos^2 chi) - 2X/(1 + X^2) - X (1 - b^2/a^2)/(1 + X^2 + b^2 cos^2 chi)
 * (SA-5, sympy in proofs/check.py). */
static double strip_slope(const ffe_sampler *s, double X, double *curvature)
{
    double a = s->tan_major, b = s->tan_minor, sigma;
    double cos2_chi = strip_cos2_chi(s, X, &sigma);
    double e = 1.0 + X * X, g = e + (b * b) * cos2_chi, r = b / a;
    *curvature = -(sigma / a) / cos2_chi - 2.0 * X / e - X * ((1.0 - r) * (1.0 + r)) / g; /* X/a^2 as sigma/a: no underflow */
    return 3.0 * sqrt(cos2_chi) / (a * s->rj_center * e * sqrt(g));
}

/* sin x and cos x for 0 <= x <= pi/2, for the start only (SA-10: it enters no
 * bound): the Taylor polynomials of sin and cos through degrees 15 and 16 on
 * |y| <= pi/4, y = x or pi/2 - x, whose remainders are below (pi/4)^17/17! <
 * 2^-53 and (pi/4)^18/18! (relative to y^15, y^16 for small y); about a third
 * of libm's sincos, and the start calls it once per Halley step. */
static void start_sincos(double x, double *sin_x, double *cos_x)
{
    int upper = x > 0.25 * FFE_PI;
    double y = upper ? 0.5 * FFE_PI - x : x, y2 = y * y;
    const double *sc = ffei_start_sin_coef, *cc = ffei_start_cos_coef; /* Horner, written out (a loop is not unrolled) */
    /* the indices of the coefficients of proofs/sampling.md SA-10 */
    double sy = y * (sc[0] + y2 * (sc[1] + y2 * (sc[2] + y2 * (sc[3] + y2 * (sc[4] + y2 * (sc[5] + y2 * (sc[6] + y2 * sc[7])))))));
    double cy = cc[0] + y2 * (cc[1] + y2 * (cc[2] + y2 * (cc[3] + y2 * (cc[4] + y2 * (cc[5] + y2 * (cc[6] + y2 * (cc[7] + y2 * cc[8])))))));
    *sin_x = upper ? cy : sy;
    *cos_x = upper ? sy : cy;
}

/* The start X for T = w from the series of SA-10: Halley's iteration (Newton's
 * where Halley's denominator is below 1/2) on the series' tail in chi, from
 * below the root (T is convex and decreasing in chi), from the tangent at
 * the center (w > 0.3) or the edge's cubic T = 2 eps^3/(3 A_0 pi alpha^(3/2)),
 * eps = pi/2 - chi (w <= 0.3); X = a sin chi. Without a series (a large), the
 * slab law of the limit a -> inf (SA-10). Only a start: the
 * bracket makes any value safe. */
static double strip_start(const ffe_sampler *s, double w)
{
    double a = s->tan_major;
    int n = s->series_terms;
    if (n == 0) {
        /* proofs/sampling.md SA-10: the slab law of the limit a -> inf (b fixed),
         * T = 1 - atan(u)/atan(b) with u = b X/sqrt(1 + b^2 + X^2), inverted:
         * X = tau sqrt((1 + b^2)/(b^2 - tau^2)), tau = tan((1 - w) atan b) */
        double b = s->tan_minor, tau = tan((1.0 - w) * s->series[0]);
        if (!(tau < b))
            return a;
        double X = tau * sqrt((1.0 + b * b) / ((b - tau) * (b + tau)));
        return X < a ? X : a;
    }
    const double *coef = s->series;
    double scale = s->series_scale, half_pi = 0.5 * FFE_PI;
    double a2 = a * a, b2 = s->tan_minor * s->tan_minor;
    /* proofs/sampling.md SA-10: T'(0) = -2 scale/sqrt(beta); the edge's cubic; 1.5 = 3/2 */
    double chi = w > 0.3 ? (1.0 - w) * sqrt(s->beta) / (2.0 * scale)
                         : half_pi - cbrt(1.5 * w * s->alpha * sqrt(s->alpha) / scale);
    chi = chi > 0.0 ? (chi < half_pi ? chi : half_pi) : 0.0; /* NaN-free: w in (0, 1) */
    for (int it = 0; it < FFE_SAMPLE_SERIES_MAX_STEPS; ++it) {
        double sn, cs;
        start_sincos(chi, &sn, &cs);
        double c2t = (cs - sn) * (cs + sn), s2t = 2.0 * sn * cs;
        double b1 = 0.0, b2k = 0.0; /* Clenshaw: sum_k coef[k] sin(k theta) = b1 sin(theta) */
        for (int k = n; k >= 1; --k) {
            double bk = coef[k] + 2.0 * c2t * b1 - b2k;
            b2k = b1;
            b1 = bk;
        }
        double T = (coef[0] * (FFE_PI - 2.0 * chi) - b1 * s2t) * scale;
        double cs2 = cs * cs, e, g;
        double f = slab_density(a2, b2, sn * sn, cs2, &e, &g);
        if (!(f > 0.0))
            return a * sn;
        /* Halley's step: f'/f = -sin chi (2/cos chi + cos chi (2 a^2/e + (a^2 - b^2)/g)) (SA-10) */
        double newton = (T - w) / (2.0 * f * scale);
        double log_slope_cs = -sn * (2.0 + cs2 * (2.0 * a2 / e + (a2 - b2) / g)); /* (f'/f) cos chi */
        double denominator = 1.0 + 0.5 * newton * log_slope_cs / cs;
        double next = chi + (denominator > 0.5 ? newton / denominator : newton);
        next = next < 0.0 ? 0.0 : next > half_pi ? half_pi : next;
        double moved = next - chi;
        double room = next < half_pi - next ? next : half_pi - next;
        if (fabs(moved) <= FFE_SAMPLE_SERIES_STEP * room)
            return a * (sn + cs * moved); /* sin(chi + moved), to within moved^2 */
        chi = next;
    }
    double sn, cs;
    start_sincos(chi, &sn, &cs);
    return a * sn;
}

/* SA-5b: an upper bound of the residual |T(X + step) - w| left by a Newton
 * or Halley step (before the rounding of X + step), beyond the noise of r:
 * 2 |r| (|den - 1| + slope_rel) for the step's linear part (den >= 1/2 the
 * step's denominator, 1 for Newton; slope_rel bounds the computed slope's
 * relative error) and sup |T''| step^2/2 <= slope (1 + slope_rel) L step^2
 * over the step, with L >= sup |d ln|T'| / dX| from the ends x1 < x2 of the
 * step, where L step < 1/2 (then sup |T'| <= |T'(X)|/(1 - L step) <= 2 |T'(X)|).
 * INFINITY where the bound is not used: L step >= 1/2, x2 >= a, or a relative
 * error of the slope above 2^-20 (X within about 2^-33 a of a). */
static double local_residual_bound(const ffe_sampler *s, double X, double next, double r, double slope,
                                   double den)
{
    double a = s->tan_major, b = s->tan_minor;
    double x1 = next < X ? next : X, x2 = next < X ? X : next, step = x2 - x1;
    /* proofs/sampling.md SA-5b: the computed slope (at X <= x2) within slope_rel: the
     * center's R_J, the roundings, and cos^2 chi's sensitivity sigma/(1 - sigma) to the
     * rounding of sigma, at most x2/(a - x2) */
    double edge = x2 / (a - x2);
    double slope_rel = (s->rj_center_error + (edge + FFE_SAMPLE_SLOPE_ROUNDINGS) * FFE_UNIT_ROUNDOFF) * (1.0 + 0x1p-19);
    /* L's terms: X/(a^2 cos^2 chi) = X/((a - X)(a + X)), increasing in X; and
     * 2X/(1 + X^2) + X (1 - b^2/a^2)/(1 + X^2 + b^2 cos^2 chi) <= x2 (2 + k) or 1 + k/2 */
    double rr = b / a, k = (1.0 - rr) * (1.0 + rr);
    double rest = x2 < 0.5 ? x2 * (2.0 + k) : 1.0 + 0.5 * k; /* proofs/sampling.md SA-5b */
    double curv = (x2 / ((a - x2) * (a + x2)) + rest) * (1.0 + 0x1p-40); /* proofs/sampling.md SA-5b */
    if (!(x2 < a) || !(slope_rel <= 0x1p-20) || !(curv * step < 0.5)) /* proofs/sampling.md SA-5b */
        return INFINITY;
    double linear = 2.0 * fabs(r) * (fabs(den - 1.0) + slope_rel);
    double quadratic = slope * (1.0 + slope_rel) * curv * step * step;
    return (linear + quadratic) * (1.0 + 0x1p-40); /* proofs/sampling.md SA-5b: the bound's own roundings */
}

/* X = tan(xi) in [0, a] with T(X) = w, 0 <= w <= 1 (SA-5). */
static double strip_solve(const ffe_sampler *s, double w)
{
    double a = s->tan_major;
    if (w <= 0.0)
        return a;
    if (w >= 1.0)
        return 0.0;
    double lo = 0.0, hi = a; /* T(lo) = 1 > w > 0 = T(hi) */
    double center_error = s->rj_center_error;
    double X = strip_start(s, w);
    if (!(X > lo && X < hi))
        X = 0.5 * (lo + hi);
    double best = X, best_r = INFINITY, last_step = INFINITY;
    for (int it = 0; it < FFE_SAMPLE_MAX_STEPS; ++it) {
        int steps;
        double T = strip_tail(s, X, &steps);
        double r = T - w;
        if (fabs(r) < best_r) {
            best = X;
            best_r = fabs(r);
        }
        if (r == 0.0)
            break;
        double noise = (rj_error(steps) + center_error + FFE_SAMPLE_TAIL_ROUNDINGS * FFE_UNIT_ROUNDOFF) * T
                       + FFE_UNIT_ROUNDOFF * w;
        /* T decreases: T > w means the root is beyond X; only a certain sign moves the bracket */
        if (r > noise)
            lo = X;
        else if (r < -noise)
            hi = X;
        /* Halley's step (T' = -slope, T'' = -slope curvature), Newton's if
           its denominator is not safely positive, bisection outside the bracket */
        double curvature;
        double slope = strip_slope(s, X, &curvature);
        double newton = r / slope;
        double denominator = 1.0 + 0.5 * newton * curvature;
        int halley = denominator > 0.5;
        double next = X + (halley ? newton / denominator : newton);
        int bisected = !(next > lo && next < hi);
        if (bisected)
            next = 0.5 * (lo + hi);
        double step = fabs(next - X);
        /* stop on a step of one ulp, or once the residual is within the noise
           bound and the steps no longer halve (the noise floor), or when the
           step just taken provably lands within the resolution: SA-5b's bound
           of the residual at X + step, beyond r's noise, at most u w / 4, for
           a Newton or Halley step below 2^-16 of X */
        if (step <= FFE_SAMPLE_STEP_RATIO * X || (fabs(r) <= noise && step > 0.5 * last_step))
            break;
        if (!bisected && step <= FFE_SAMPLE_LOCAL_STEP * X
            && local_residual_bound(s, X, next, r, slope, halley ? denominator : 1.0)
                   <= FFE_SAMPLE_LOCAL_RESIDUAL * w) {
            best = next;
            best_r = 0.0;
            X = next;
            break;
        }
        last_step = step;
        X = next;
    }
    return best;
}

/* The cone-frame direction of the slab (sx, cx) = (sin xi, cos xi) with
 * edge parameter q (sin gamma_Y = q / sqrt(1 + q^2)) at u2 (SA-4). */
static void slab_direction(double sx, double cx, double q, double u2, double d[3])
{
    double q2 = q * q;
    double sg = (2.0 * u2 - 1.0) * (q / sqrt(1.0 + q2));
    double cg = sqrt((4.0 * u2 * (1.0 - u2) * q2 + 1.0) / (1.0 + q2));
    d[0] = sx * cg;
    d[1] = sg;
    d[2] = cx * cg;
}

/* u2 of a normalized cone-frame minor coordinate dy in the slab of edge q */
static double slab_u2(double dy, double q)
{
    double sin_edge = q / sqrt(1.0 + q * q);
    if (!(sin_edge > 0.0))
        return 0.5;
    return 0.5 * (1.0 + dy / sin_edge);
}

static void sample_local(const ffe_sampler *s, double u1, double u2, double d[3])
{
    switch (s->map) {
    case MAP_STRIP: {
        double w = u1 < 0.5 ? 2.0 * u1 : 2.0 * (1.0 - u1);
        double X = strip_solve(s, w);
        /* cos(xi) and sin(xi) of X = tan(xi), algebraically (no trigonometry per sample) */
        double cx = 1.0 / sqrt(1.0 + X * X), sx = X * cx, cos_chi;
        /* the edge slab (w = 0) is the cone's tip: q = 0 exactly */
        double q = w > 0.0 ? strip_q(s, X, cx, &cos_chi) : 0.0;
        slab_direction(u1 < 0.5 ? -sx : sx, cx, q, u2, d);
        break;
    }
    case MAP_POLAR: {
        double phi = FFE_TWO_PI * u1;
        double h = u2 * s->cap_height; /* 1 - cos(theta) */
        double st = sqrt(h * (2.0 - h));
        d[0] = st * cos(phi);
        d[1] = st * sin(phi);
        d[2] = 1.0 - h;
        break;
    }
    case MAP_HEMISPHERE: {
        double xi = FFE_PI * (u1 - 0.5);
        double cl = 2.0 * sqrt(u2 * (1.0 - u2));
        d[0] = cl * sin(xi);
        d[1] = 2.0 * u2 - 1.0;
        d[2] = cl * cos(xi);
        break;
    }
    default: { /* MAP_LUNE */
        /* proofs/sampling.md SA-9: sin xi = sqrt 2 sin((u1 - 1/2) pi/2); 0x1.6a09e667f3bcdp+0 = fl(sqrt 2) */
        double sx = fmax(-1.0, 0x1.6a09e667f3bcdp+0 * sin((u1 - 0.5) * (0.5 * FFE_PI)));
        double cx = sqrt((1.0 - sx) * (1.0 + sx));
        slab_direction(sx, cx, cx, u2, d);
        break;
    }
    }
}

static void to_world(const ffe_sampler *s, const double d[3], double out[3])
{
    for (int i = 0; i < 3; ++i)
        out[i] = d[0] * s->major[i] + d[1] * s->minor[i] + d[2] * s->dir[i];
}

static int in_range(double u)
{
    return u >= 0.0 && u < 1.0;
}

void ffei_sample_direction(const ffe_sampler *sampler, double u1, double u2, double dir[3])
{
    double d[3];
    sample_local(sampler, u1, u2, d);
    to_world(sampler, d, dir);
}

ffe_status ffe_sample(const ffe_sampler *sampler, double u1, double u2, double dir[3])
{
    if (!sampler || !dir)
        return FFE_ERR_NULL_POINTER;
    if (!in_range(u1) || !in_range(u2))
        return FFE_ERR_SAMPLE_RANGE;
    ffei_sample_direction(sampler, u1, u2, dir);
    return FFE_OK;
}

ffe_status ffe_sample_batch(const ffe_sampler *sampler, size_t n, const double *u, double *dirs)
{
    if (!sampler || (n && (!u || !dirs)))
        return FFE_ERR_NULL_POINTER;
    for (size_t i = 0; i < 2 * n; ++i)
        if (!in_range(u[i]))
            return FFE_ERR_SAMPLE_RANGE;
    ffei_sample_batch_isa(ffei_batch_best_isa(), sampler, n, u, dirs, NULL);
    return FFE_OK;
}

static double clamp_unit(double u)
{
    return u > 0.0 ? fmin(u, below_one) : 0.0;
}

ffe_status ffe_sample_inverse(const ffe_sampler *s, const double dir[3], double u[2])
{
    if (!s || !dir || !u)
        return FFE_ERR_NULL_POINTER;
    double v[3] = {dir[0], dir[1], dir[2]};
    if (!vec3_normalize(v))
        return FFE_ERR_OUTSIDE_CONE;
    double dx = vec3_dot(v, s->major), dy = vec3_dot(v, s->minor), dz = vec3_dot(v, s->dir);
    double slack = FFE_SAMPLE_INSIDE_SLACK;
    double u1, u2;
    if (s->map == MAP_HEMISPHERE) {
        if (!(dz >= -slack))
            return FFE_ERR_OUTSIDE_CONE;
        u1 = atan2(dx, fmax(dz, 0.0)) / FFE_PI + 0.5;
        u2 = 0.5 * (1.0 + dy);
    } else if (s->map == MAP_LUNE) {
        if (!(fabs(dy) <= dz * (1.0 + slack) + slack))
            return FFE_ERR_OUTSIDE_CONE;
        double hx = sqrt(dx * dx + dz * dz);
        double sx = dx / hx, cx = dz / hx;
        /* proofs/sampling.md SA-9: u1 = 1/2 + (2/pi) asin(sin xi / sqrt 2); 0x1.6a09e667f3bcdp-1 = fl(1/sqrt 2) */
        u1 = 0.5 + (2.0 / FFE_PI) * asin(fmin(fmax(sx * 0x1.6a09e667f3bcdp-1, -1.0), 1.0));
        u2 = slab_u2(dy, cx);
    } else {
        double a = s->tan_major, b = s->tan_minor;
        if (!(dz > 0.0)) {
            /* SA-7: a direction on or below the plane dz = 0 is in the slack only
             * of a cone whose edge is within the slack of that plane (1/a <= slack:
             * a huge cone's sample at its edge, whose tiny dz the unit vector's
             * rounding cannot keep); it maps to the edge, as the smallest
             * positive dz does (X = inf: T = 0, the rim, q = 0) */
            if (!(dz >= -slack && 1.0 <= slack * a))
                return FFE_ERR_OUTSIDE_CONE;
            dz = DBL_MIN;
        }
        double X = fabs(dx) / dz, y = dy / dz;
        double rho = hypot(X / a, y / b); /* (y/b)^2 overflows for a thin cone's rounded y */
        if (!(rho <= 1.0 + slack * (1.0 + (1.0 + X * X + y * y) / b)))
            return FFE_ERR_OUTSIDE_CONE;
        if (s->map == MAP_POLAR) {
            double phi = atan2(dy, dx);
            u1 = phi / FFE_TWO_PI;
            if (u1 < 0.0)
                u1 += 1.0;
            double h = (dx * dx + dy * dy) / (1.0 + dz); /* 1 - cos(theta) */
            u2 = h / s->cap_height;
        } else {
            int steps;
            double T = strip_tail(s, X, &steps);
            u1 = dx < 0.0 ? 0.5 * T : 1.0 - 0.5 * T;
            double cos_chi;
            double q = strip_q(s, X, dz / sqrt(dx * dx + dz * dz), &cos_chi);
            u2 = slab_u2(dy, q);
        }
    }
    u[0] = clamp_unit(u1);
    u[1] = clamp_unit(u2);
    return FFE_OK;
}

ffe_status ffe_sample_inverse_batch(const ffe_sampler *sampler, size_t n, const double *dirs, double *u,
                                    ffe_status *item_status)
{
    if (!sampler || (n && (!dirs || !u || !item_status)))
        return FFE_ERR_NULL_POINTER;
    ffei_sample_inverse_batch_isa(ffei_batch_best_isa(), sampler, n, dirs, u, item_status, NULL);
    return FFE_OK;
}
