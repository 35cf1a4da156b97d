/* SPDX-License-Identifier: MIT */
/*
 * Conservative bounds on the solid angle, for culling (proofs/bounds.md).
 *
 * For the planar region E = {C + u lx Vx + v ly Vy : u^2 + v^2 <= 1} and the
 * observer at the origin, Omega = int_E h / r^3 dA (B-1), with h the height of
 * the origin above the plane and r the distance to the point of E. With
 * A h = pi lx ly |det[C, Vx, Vy]| (B-1, exact for any axes), and the distance
 * r in [r_min, r_max], r_min >= max(h, d - R), r_max <= d + R (d = |C|, R the
 * radius of E around C, B-2):
 *     pi lx ly |det| / r_max^3  <=  Omega  <=  pi lx ly |det| / r_min^3,
 * and Omega is at most the cap of the bounding sphere, 2 pi s^2 / (1 + sqrt(1 - s^2))
 * with s = R / d < 1 (B-3), and at most 2 pi.
 *
 * Every computed quantity is widened by a relative margin that covers its
 * rounding errors and by an absolute margin that covers underflow (B-4), so
 * the bounds hold for the exact solid angle of the input as given.
 */
#include <math.h>
#include "internal.h"
#include "vec3.h"

/* Relative widening of a chain of at most 16 correctly rounded operations on
 * positive operands: (1 + u)^16 - 1 < 2^-48 < 2^-40 (B-4; the chains of the area
 * and cap bounds are proved below 2^-48 by Gappa in proofs/bounds.g). */
static const double rel_margin = FFE_BOUNDS_REL_MARGIN;

/* Absolute widening covering underflow in the products below (each operand is
 * at most 4 after scaling, so the absolute error of a chain of at most 8
 * products is below 2^-1060 < 2^-1000) (proofs/bounds.md, B-4). */
static const double abs_margin = FFE_BOUNDS_ABS_MARGIN;

/* The a-priori error factor of the plain 3x3 determinant: gamma_5 = 5u/(1 - 5u)
 * < 2^-50 (1 - u)^5, the computed magnitude being at least (1 - u)^5 times the
 * exact one (B-4; the count of five roundings per term is machine-checked in
 * proofs/check.py, rounding_count_checks). */
static const double det_error_factor = FFE_DET_ERROR_FACTOR;

/* R <= max(lx, ly) sqrt(1 + 2 delta) <= max(lx, ly) (1 + delta) for axes within
 * delta = FFE_AXIS_TOLERANCE of orthonormal; 2^-19 > 1.9e-6 covers it with the
 * rounding of the product (proofs/bounds.md, B-2; the rim maximum is
 * checked by sympy in proofs/check.py). */
static const double radius_widening = FFE_RADIUS_WIDENING;

/* Distances below this are not cubed (the cube could be subnormal,
 * proofs/bounds.md, B-4): the area bound is then not used; proofs/bounds.g
 * proves the area chain on distances from this threshold up. */
static const double min_cubed_distance = FFE_MIN_CUBED_DISTANCE;

/* fl(pi) is below pi, its successor above; fl(2 pi) is below 2 pi, its
 * successor above (proofs/bounds.md, B-4; checked in exact arithmetic in
 * proofs/check.py). */
static const double pi_up = FFE_PI_UP;
static const double two_pi_up = FFE_TWO_PI_UP;

ffe_status ffe_solid_angle_bounds(const double center[3], const double axis_x[3],
                                  const double axis_y[3], double len_x, double len_y,
                                  double *lower, double *upper)
{
    ffe_status st = ffe_check_ellipse(center, axis_x, axis_y, len_x, len_y, NULL);
    if (st != FFE_OK)
        return st;
    if (!lower || !upper)
        return FFE_ERR_NULL_POINTER;
    if (len_x == 0.0 || len_y == 0.0) {
        /* a segment or a point: zero area, Omega = 0 (B-1) */
        *lower = 0.0;
        *upper = 0.0;
        return FFE_OK;
    }
    /* Omega is invariant under scaling by 2^e (exact unless subnormal: B-4) */
    double m = vec3_max2(vec3_max_abs(center), vec3_max2(len_x, len_y));
    int e = scale_exponent(m);
    double c[3];
    scale3(center, e, c);
    double lx = scale1(len_x, e), ly = scale1(len_y, e);

    /* det[c, Vx, Vy] in plain arithmetic with its a-priori error bound (B-4):
     * |fl(det) - det| <= gamma_5 sum_i |c_i| (|u_j v_k| + |u_k v_j|) <= 2^-50 mag */
    double det = 0.0, mag = 0.0;
    for (int i = 0; i < 3; ++i) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        double p = axis_x[j] * axis_y[k], q = axis_x[k] * axis_y[j];
        det += c[i] * (p - q);
        mag += fabs(c[i]) * (fabs(p) + fabs(q));
    }
    det = fabs(det);
    double det_err = det_error_factor * mag;
    double det_hi = (det + det_err) * (1.0 + rel_margin) + abs_margin;
    double det_lo = (det - det_err) * (1.0 - rel_margin) - abs_margin;
    if (det_lo < 0.0)
        det_lo = 0.0;
    double area_h_hi = (pi_up * lx) * ly * det_hi * (1.0 + rel_margin) + abs_margin;
    double area_h_lo = (FFE_PI * lx) * ly * det_lo * (1.0 - rel_margin) - abs_margin;
    double h_lo = det_lo * (1.0 - radius_widening); /* h = |det| / |Vx x Vy| (B-1) */

    double d2 = vec3_dot(c, c);
    double d_hi = sqrt(d2 * (1.0 + rel_margin) + abs_margin) * (1.0 + rel_margin);
    double d_lo_sq = d2 * (1.0 - rel_margin) - abs_margin;
    double d_lo = d_lo_sq > 0.0 ? sqrt(d_lo_sq) * (1.0 - rel_margin) : 0.0;
    double radius_hi = vec3_max2(lx, ly) * (1.0 + radius_widening);

    double up = two_pi_up;
    if (d_lo > radius_hi) {
        /* the cap of the bounding sphere (B-3); s^2 and 1 - s^2 are rounded
         * in the safe direction by the margins */
        double s = (radius_hi / d_lo) * (1.0 + rel_margin);
        double s2 = s * s * (1.0 + rel_margin);
        if (s2 < 1.0) {
            double cap = two_pi_up * s2 / (1.0 + sqrt((1.0 - s2) * (1.0 - rel_margin)))
                         * (1.0 + rel_margin);
            up = vec3_max2(0.0, cap < up ? cap : up);
        }
    }
    double gap = (d_lo - radius_hi) * (1.0 - rel_margin); /* fl(a - b) >= (a - b)(1 - u) */
    double r_min = vec3_max2(h_lo, gap);
    if (r_min >= min_cubed_distance) {
        double area = area_h_hi / (r_min * r_min * r_min * (1.0 - rel_margin)) * (1.0 + rel_margin);
        if (area < up)
            up = area;
    }
    double lo = 0.0;
    double r_max = (d_hi + radius_hi) * (1.0 + rel_margin);
    if (area_h_lo > 0.0)
        lo = area_h_lo / (r_max * r_max * r_max * (1.0 + rel_margin)) * (1.0 - rel_margin);
    *lower = lo;
    *upper = up;
    return FFE_OK;
}
