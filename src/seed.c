/* SPDX-License-Identifier: MIT */
/*
 * The published method (Heitz 2017, hal-01561624), kept as published, as the
 * baseline of the benchmark and of the contrast tests. It is NOT the robust
 * path: it forms the cone quadric Q explicitly in the ellipse frame,
 *
 *   Q = [ z^2/lx^2   0          -z x/lx^2             ]
 *       [ 0          z^2/ly^2   -z y/ly^2             ]
 *       [ -z x/lx^2  -z y/ly^2  x^2/lx^2 + y^2/ly^2 - 1 ]
 *
 * (the report prints the (3,2) entry with a typo; Q is symmetric), whose last
 * entry loses the -1 far away, and diagonalizes it with an analytic
 * (trigonometric) cubic eigensolver, accurate only to eps * ||Q||.
 */
#include <math.h>
#include <stddef.h>
#include "internal.h"
#include "vec3.h"

#define SEED_PI FFE_PI

static int unit(double v[3])
{
    double n = sqrt(vec3_dot(v, v));
    if (!(n > 0.0) || !isfinite(n))
        return 0;
    v[0] /= n; v[1] /= n; v[2] /= n;
    return 1;
}

/* Eigenvalues of the symmetric 3x3 q by the trigonometric solution of the
 * characteristic cubic, in decreasing order. */
static void eigenvalues_sym3(double q[3][3], double ev[3])
{
    double p1 = q[0][1] * q[0][1] + q[0][2] * q[0][2] + q[1][2] * q[1][2];
    double tr = q[0][0] + q[1][1] + q[2][2];
    double mean = tr / 3.0;
    double d0 = q[0][0] - mean, d1 = q[1][1] - mean, d2 = q[2][2] - mean;
    double p2 = d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * p1;
    double p = sqrt(p2 / 6.0);
    if (p == 0.0) {
        ev[0] = ev[1] = ev[2] = mean;
        return;
    }
    double b[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            b[i][j] = (q[i][j] - (i == j ? mean : 0.0)) / p;
    double detb = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1])
                - b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0])
                + b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
    double r = 0.5 * detb;
    double phi = r <= -1.0 ? SEED_PI / 3.0 : (r >= 1.0 ? 0.0 : acos(r) / 3.0);
    ev[0] = mean + 2.0 * p * cos(phi);
    ev[2] = mean + 2.0 * p * cos(phi + 2.0 * SEED_PI / 3.0);
    ev[1] = tr - ev[0] - ev[2];
    if (ev[1] > ev[0]) { /* rounding of the middle root */
        double t = ev[0]; ev[0] = ev[1]; ev[1] = t;
    }
    if (ev[2] > ev[1]) {
        double t = ev[1]; ev[1] = ev[2]; ev[2] = t;
    }
}

/* Eigenvector of q for eigenvalue lambda: the largest cross product of two
 * rows of q - lambda I. */
static int eigenvector_sym3(double q[3][3], double lambda, double v[3])
{
    double r[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            r[i][j] = q[i][j] - (i == j ? lambda : 0.0);
    double c[3][3];
    vec3_cross(r[0], r[1], c[0]);
    vec3_cross(r[0], r[2], c[1]);
    vec3_cross(r[1], r[2], c[2]);
    int best = 0;
    double bn = vec3_dot(c[0], c[0]);
    for (int k = 1; k < 3; ++k) {
        double n = vec3_dot(c[k], c[k]);
        if (n > bn) { bn = n; best = k; }
    }
    v[0] = c[best][0]; v[1] = c[best][1]; v[2] = c[best][2];
    return unit(v);
}

static int finite3(const double v[3])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

/* The published eigensolver: trigonometric cubic, then eigenvectors of the
 * middle and the negative eigenvalue from cross products of rows. */
static int analytic_eigensolver(double q[3][3], double ev[3], double v_mid[3], double v_neg[3])
{
    eigenvalues_sym3(q, ev);
    if (!(ev[1] > 0.0 && ev[2] < 0.0) || !isfinite(ev[0]))
        return 0;
    return eigenvector_sym3(q, ev[2], v_neg) && eigenvector_sym3(q, ev[1], v_mid);
}

ffe_status ffe_front_facing_seed(const double center[3], const double axis_x[3],
                                 const double axis_y[3], double len_x, double len_y,
                                 ffe_cone *out)
{
    return ffei_seed_with_eigensolver(center, axis_x, axis_y, len_x, len_y, analytic_eigensolver, out);
}

ffe_status ffei_seed_with_eigensolver(const double center[3], const double axis_x[3],
                                      const double axis_y[3], double len_x, double len_y,
                                      ffei_sym3_eigensolver eigensolver, ffe_cone *out)
{
    ffe_status st = ffe_check_ellipse(center, axis_x, axis_y, len_x, len_y, NULL);
    if (st != FFE_OK)
        return st;
    if (!out)
        return FFE_ERR_NULL_POINTER;
    double vz[3];
    vec3_cross(axis_x, axis_y, vz);
    double xc = vec3_dot(center, axis_x), yc = vec3_dot(center, axis_y), zc = vec3_dot(center, vz);
    ffe_cone res;
    /* The published method has no answer off its domain (a zero half-length,
     * the observer in the plane): it reports a breakdown there. */
    if (len_x == 0.0 || len_y == 0.0 || zc == 0.0)
        return FFE_ERR_SEED_BREAKDOWN;
    double ix = 1.0 / (len_x * len_x), iy = 1.0 / (len_y * len_y);
    double q[3][3] = {
        {zc * zc * ix, 0.0, -zc * xc * ix},
        {0.0, zc * zc * iy, -zc * yc * iy},
        {-zc * xc * ix, -zc * yc * iy, xc * xc * ix + yc * yc * iy - 1.0},
    };
    double ev[3], vneg[3], v1[3], v2[3];
    if (!eigensolver(q, ev, v1, vneg))
        return FFE_ERR_SEED_BREAKDOWN;
    /* sign structure (+, +, -): ev[0] >= ev[1] > 0 > ev[2] */
    if (!(ev[1] > 0.0 && ev[2] < 0.0) || !isfinite(ev[0]))
        return FFE_ERR_SEED_BREAKDOWN;
    /* local -> world; the center direction decides the sign of dir */
    double d[3], m[3];
    for (int i = 0; i < 3; ++i) {
        d[i] = axis_x[i] * vneg[0] + axis_y[i] * vneg[1] + vz[i] * vneg[2];
        m[i] = axis_x[i] * v1[0] + axis_y[i] * v1[1] + vz[i] * v1[2];
    }
    if (vec3_dot(d, center) < 0.0) {
        d[0] = -d[0]; d[1] = -d[1]; d[2] = -d[2];
    }
    /* the smallest positive eigenvalue gives the largest tangent */
    res.tan_major = sqrt(-ev[2] / ev[1]);
    res.tan_minor = sqrt(-ev[2] / ev[0]);
    /* the eigenvectors of a cubic solver are not orthogonal to working
     * accuracy; return a consistent right-handed frame (not part of the
     * published method, which only needs the tangents and dir) */
    if (!unit(d))
        return FFE_ERR_SEED_BREAKDOWN;
    if (!unit(m))
        return FFE_ERR_SEED_BREAKDOWN;
    for (int pass = 0; pass < 2; ++pass) { /* Gram-Schmidt, twice is enough */
        double k = vec3_dot(m, d);
        for (int i = 0; i < 3; ++i)
            m[i] -= k * d[i];
        if (sqrt(vec3_dot(m, m)) < 0x1p-26) /* the two eigenvectors are nearly parallel */
            return FFE_ERR_SEED_BREAKDOWN;
        if (!unit(m))
            return FFE_ERR_SEED_BREAKDOWN;
    }
    vec3_cross(d, m, v2);
    if (!unit(v2))
        return FFE_ERR_SEED_BREAKDOWN;
    res.kind = res.tan_major == res.tan_minor ? FFE_KIND_CIRCULAR_CONE : FFE_KIND_GENERIC;
    for (int i = 0; i < 3; ++i) {
        res.dir[i] = d[i];
        res.major[i] = m[i];
        res.minor[i] = v2[i];
    }
    if (!finite3(res.dir) || !finite3(res.major) || !finite3(res.minor)
        || !isfinite(res.tan_major) || !isfinite(res.tan_minor))
        return FFE_ERR_SEED_BREAKDOWN;
    res.solid_angle = ffei_cone_omega(res.tan_major, res.tan_minor);
    *out = res;
    return FFE_OK;
}
