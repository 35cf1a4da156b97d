/* SPDX-License-Identifier: MIT */
/*
 * Solid angle of an elliptic cone with half-angle tangents A >= B >= 0:
 *
 *     Omega = (4/3) A B R_J(0, 1 + A^2, 1 + B^2, 1)          (proofs/solid_angle.md, W-3)
 *
 * obtained from the textbook form 2 pi - 4B/(A sqrt(1+A^2)) PI(n|m) with the
 * complementary-parameter identity of the complete integral of the third kind
 * (W-2). Every term is positive: no cancellation for tiny cones (Omega ~ pi A B)
 * nor near 2 pi, and A = +inf gives the wedge 4 atan(B) (W-4).
 *
 * R_J is evaluated by Carlson's duplication algorithm (B. C. Carlson, "Numerical
 * computation of real or complex elliptic integrals", Numer. Algorithms 10, 1995),
 * written here from the published description.
 */
#include <math.h>
#include "internal.h"
#include "vec3.h"

/*
 * Duplication stops when 4^-m max|A0 - v| <= 2^-10 |A_m|, i.e. every
 * normalized deviation X, Y, Z, P is below 2^-10; the fifth-order series then
 * leaves a truncation error below 2^-58.4 relative by Carlson's bound, 2^-62 as
 * measured (proofs/solid_angle.md, W-5).
 */
static const double rj_deviation_bound = FFE_RJ_DEVIATION_BOUND;

double ffei_carlson_rj(double x, double y, double z, double p, double delta, int *steps)
{
    double a0 = (x + y + z + 2.0 * p) / 5.0;
    double a = a0;
    /* the arguments are finite: the plain maximum (libm's fmax is a call) */
    double dev = vec3_max2(vec3_max2(fabs(a0 - x), fabs(a0 - y)), vec3_max2(fabs(a0 - z), fabs(a0 - p)));
    double x0 = x, y0 = y, z0 = z;
    double sum = 0.0, scale = 1.0; /* scale = 4^-m */
    int m = 0;
    for (; m < FFE_CARLSON_MAX_STEPS; ++m) {
        if (scale * dev <= rj_deviation_bound * fabs(a))
            break;
        double sx = sqrt(x), sy = sqrt(y), sz = sqrt(z), sp = sqrt(p);
        double lambda = sx * sy + sx * sz + sy * sz;
        double d = (sp + sx) * (sp + sy) * (sp + sz);
        double e = (scale * scale * scale) * delta / (d * d);
        sum += scale * ffei_carlson_rc1(e) / d;
        a = 0.25 * (a + lambda);
        x = 0.25 * (x + lambda);
        y = 0.25 * (y + lambda);
        z = 0.25 * (z + lambda);
        p = 0.25 * (p + lambda);
        scale *= 0.25;
    }
    if (steps)
        *steps = m;
    double inv = scale / a;
    double X = (a0 - x0) * inv, Y = (a0 - y0) * inv, Z = (a0 - z0) * inv;
    double series;
    FFEI_CARLSON_RJ_SERIES(double, X, Y, Z, series);
    return scale * series / (a * sqrt(a)) + 6.0 * sum;
}

/*
 * Beyond this tangent the wedge limit is within rounding (proofs/solid_angle.md,
 * W-4; checked by mpmath at the threshold in proofs/check.py):
 * 0 <= 4 atan(B) - Omega(A, B) <= (4 + 2 ln 2A) / (pi A) * Omega(A, B) < 2^-58 Omega
 * for A > 2^64 (and A^2, B^2, A^2 B^2 below cannot overflow).
 */
static const double wedge_threshold = FFE_WEDGE_THRESHOLD;

/*
 * Below this tangent the series Omega = pi A B (1 - 3 (A^2 + B^2)/8) is exact
 * to within 2^-100 relative (proofs/solid_angle.md, W-6, checked by mpmath in
 * proofs/check.py: the next terms are O(A^4) with coefficients
 * below 1), so tiny cones (far away) skip the duplication.
 */
static const double small_cone_threshold = FFE_SMALL_CONE_THRESHOLD;

/*
 * Moderate cones, (1 + A^2)(1 + B^2) <= 9: the complete integral by the
 * arithmetic-geometric mean (proofs/solid_angle.md, W-7, after DLMF 19.8.6-8), with the sequences
 * scaled by sqrt(1 + A^2) (eps_n is invariant, M scales with them): a0 =
 * sqrt(1 + A^2), g0 = sqrt(1 + B^2), p0 = 1, Q0 = 1,
 *   eps_n = (p_n^2 - a_n g_n)/(p_n^2 + a_n g_n), p_{n+1} = (p_n^2 + a_n g_n)/(2 p_n),
 *   Q_{n+1} = Q_n eps_n / 2, and Omega = pi A B sum_n Q_n / M, M = lim a_n = lim g_n.
 * Under the condition eps_0 >= -1/2, so the sum is at least 1/2 (at most one
 * bit of cancellation), and everything converges quadratically.
 */
static const double agm_region = FFE_AGM_REGION;

/*
 * The stopping rule (proofs/solid_angle.md, W-7; the tail bound is checked by
 * mpmath in proofs/check.py): after step n, |Q_{n+1}| <= 2^-20 sum, and the tail
 * sum_{k > n+1} Q_k, which is at most |Q_{n+1} eps_{n+1}| because every
 * |eps_k| < 1, is below 2^-57 sum as estimated from eps_{n+1} = (p^2 - a g) /
 * (p^2 + a g) of the values just formed; and a - g <= 2^-27 a, after which
 * one more arithmetic mean is M to within (a - g)^2 / (8a) <= 2^-57 a. The
 * three tests are combined without short-circuit branches (measured faster:
 * the loop exit is the only branch).
 */
static const double agm_term_bound = FFE_AGM_TERM_BOUND;
static const double agm_tail_bound = FFE_AGM_TAIL_BOUND;
static const double agm_gap_bound = FFE_AGM_GAP_BOUND;

/* *steps: the number of AGM steps taken, or -1 if the stopping test was not
 * met within the loop's bound (not observed: at most 4 steps on the grid of
 * the W-7 check in proofs/check.py; W-8 (d)). */
static double omega_agm(double A, double B, int *steps)
{
    double a = sqrt(1.0 + A * A), g = sqrt(1.0 + B * B), pp = 1.0, p = 1.0;
    double q = 1.0, sum = 1.0, ag = a * g; /* a g of the current a, g, carried over */
    *steps = -1;
    for (int n = 0; n < FFE_AGM_MAX_STEPS; ++n) {
        double eps = (pp - ag) / (pp + ag);
        p = (pp + ag) / (2.0 * p);
        pp = p * p;
        q *= 0.5 * eps;
        sum += q;
        double an = 0.5 * (a + g);
        g = sqrt(ag);
        a = an;
        ag = a * g; /* the next step's, and the tail estimate's eps_{n+1} */
        int term_small = fabs(q) <= agm_term_bound * sum;
        int tail_small = fabs(q) * fabs(pp - ag) <= agm_tail_bound * sum * (pp + ag);
        int gap_small = a - g <= agm_gap_bound * a;
        if (term_small & tail_small & gap_small) {
            *steps = n + 1;
            break;
        }
    }
    double m = 0.5 * (a + g);
    return FFE_PI * A * B * sum / m;
}

/* The rounded evaluations above can exceed fl(2 pi) by an ulp when Omega is
 * within rounding of 2 pi; as the true Omega < 2 pi < fl(2 pi) + ulp/2, fl(2 pi)
 * is never farther from it than the unclamped value. */
static double clamp_two_pi(double omega)
{
    return omega > FFE_TWO_PI ? FFE_TWO_PI : omega;
}

/*
 * Written rounding bounds of the branches (proofs/solid_angle.md, W-8):
 * closed forms 2^-50 (the small-cone chain by Gappa, proofs/solid_angle.g);
 * Carlson's duplication (40 m + 130) u + 2^-58 for m steps; the AGM
 * (6 n^2 + 50 n + 60) u + 2^-56 for n steps. Both are covered by the
 * machine-checked error propagation of proofs/check.py (carlson_rounding_checks
 * for m <= 200, agm_rounding_checks for n <= 12: the loops' bounds) with
 * factors 2.2 and 3.8 to spare.
 */
static const double closed_form_error = FFE_CLOSED_FORM_ERROR;

static double carlson_error(int steps)
{
    return (FFE_CARLSON_ERROR_PER_STEP * (double)steps + FFE_CARLSON_ERROR_BASE) * FFE_UNIT_ROUNDOFF
           + FFE_CARLSON_ERROR_TAIL;
}

static double agm_error(int steps)
{
    return (FFE_AGM_ERROR_QUADRATIC * (double)steps * steps + FFE_AGM_ERROR_LINEAR * (double)steps
            + FFE_AGM_ERROR_BASE) * FFE_UNIT_ROUNDOFF + FFE_AGM_ERROR_TAIL;
}

/* rel_error (may be NULL): the branch's bound on |returned - Omega| / Omega */
static double cone_omega_unclamped(double A, double B, double *rel_error);

double ffei_cone_omega(double A, double B)
{
    return clamp_two_pi(cone_omega_unclamped(A, B, NULL));
}

double ffei_kind_solid_angle(ffe_kind kind, double tan_major, double tan_minor, double *rel_error)
{
    switch (kind) {
    case FFE_KIND_GENERIC:
    case FFE_KIND_CIRCULAR_CONE:
        return clamp_two_pi(cone_omega_unclamped(tan_major, tan_minor, rel_error));
    case FFE_KIND_OBSERVER_INSIDE:
        return FFE_TWO_PI;
    case FFE_KIND_OBSERVER_ON_RIM:
        return FFE_PI;
    default:
        return 0.0;
    }
}

static double cone_omega_unclamped(double A, double B, double *rel_error)
{
    double ignored;
    if (!rel_error)
        rel_error = &ignored;
    *rel_error = closed_form_error;
    if (B == 0.0) {
        *rel_error = 0.0;
        return 0.0;
    }
    if (A > wedge_threshold)
        return isinf(B) ? FFE_TWO_PI : 4.0 * atan(B);
    if (A < small_cone_threshold)
        return FFE_PI * A * B * (1.0 - 0.375 * (A * A + B * B));
    int steps = 0;
    if ((1.0 + A * A) * (1.0 + B * B) <= agm_region) {
        double omega = omega_agm(A, B, &steps);
        if (steps > 0) {
            *rel_error = agm_error(steps);
            return omega;
        }
        /* not converged within the loop's bound: no written bound, use Carlson */
    }
    /* delta = (p - y)(p - z) with p = 1: (-B^2)(-A^2), formed without cancellation. */
    double rj = ffei_carlson_rj(0.0, 1.0 + B * B, 1.0 + A * A, 1.0, (A * A) * (B * B), &steps);
    *rel_error = carlson_error(steps);
    return (4.0 / 3.0) * A * B * rj;
}
