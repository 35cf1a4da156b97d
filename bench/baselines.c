/*
 * Baselines of the benchmark (not part of the library), written from their
 * published descriptions:
 *
 *  - the published method (explicit Q in the ellipse frame, src/seed.c) with
 *    two other symmetric 3x3 eigensolvers users reach for: cyclic Jacobi, and
 *    LAPACK dsyevr through LAPACKE. Q, the sign checks and the frame are
 *    shared with the library's seed (ffe_seed_with_eigensolver), so only the
 *    eigensolver differs;
 *  - the approach of the LTC disk-light shaders (Heitz and Hill 2017, as used
 *    in ltc_code, EEVEE and playcanvas): the quadric normalized to the plane
 *    z = 1, Blinn's cubic on its characteristic polynomial (J. F. Blinn, "How
 *    to solve a cubic equation, part 5: back to numerics", IEEE CG&A 27(3),
 *    2007), and the axis eigenvector in closed form.
 *
 * Every baseline returns FFE_ERR_SEED_BREAKDOWN where it produces non-finite
 * values or the wrong eigenvalue signs, and uses the library's solid-angle
 * routine (so that only the cone computation is compared).
 */
#include <lapacke.h>
#include <math.h>
#include <string.h>
#include "baselines.h"
#include "internal.h"
#include "vec3.h"

/* Cyclic Jacobi (Golub and Van Loan, Matrix Computations, 8.5.2, with the
 * rotation of Rutishauser's stable formulas): sweeps until the off-diagonal
 * part is below 1e-300 or negligible against the diagonal. */
static void jacobi_sym3(double a[3][3], double ev[3], double v[3][3])
{
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            v[i][j] = i == j;
    for (int sweep = 0; sweep < 50; ++sweep) {
        double off = fabs(a[0][1]) + fabs(a[0][2]) + fabs(a[1][2]);
        double diag = fabs(a[0][0]) + fabs(a[1][1]) + fabs(a[2][2]);
        if (off <= 0x1p-60 * diag || off < 1e-300)
            break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                double apq = a[p][q];
                if (apq == 0.0)
                    continue;
                double theta = (a[q][q] - a[p][p]) / (2.0 * apq);
                double t = (theta >= 0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
                if (!isfinite(theta * theta))
                    t = 0.5 / theta;
                double c = 1.0 / sqrt(t * t + 1.0), s = t * c, tau = s / (1.0 + c);
                a[p][p] -= t * apq;
                a[q][q] += t * apq;
                a[p][q] = a[q][p] = 0.0;
                for (int r = 0; r < 3; ++r) {
                    if (r != p && r != q) {
                        double arp = a[r][p], arq = a[r][q];
                        a[r][p] = a[p][r] = arp - s * (arq + tau * arp);
                        a[r][q] = a[q][r] = arq + s * (arp - tau * arq);
                    }
                    double vrp = v[r][p], vrq = v[r][q];
                    v[r][p] = vrp - s * (vrq + tau * vrp);
                    v[r][q] = vrq + s * (vrp - tau * vrq);
                }
            }
    }
    for (int i = 0; i < 3; ++i)
        ev[i] = a[i][i];
}

/* ev in decreasing order with the eigenvectors (columns of v) of ev[1], ev[2] */
static int sorted_pair(const double w[3], double v[3][3], double ev[3], double v_mid[3],
                       double v_neg[3])
{
    int idx[3] = {0, 1, 2};
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (w[idx[j]] > w[idx[i]]) { int t = idx[i]; idx[i] = idx[j]; idx[j] = t; }
    for (int i = 0; i < 3; ++i) {
        ev[i] = w[idx[i]];
        v_mid[i] = v[i][idx[1]];
        v_neg[i] = v[i][idx[2]];
    }
    return isfinite(ev[0]) && isfinite(ev[1]) && isfinite(ev[2]);
}

static int jacobi_eigensolver(double q[3][3], double ev[3], double v_mid[3], double v_neg[3])
{
    double w[3], v[3][3];
    jacobi_sym3(q, w, v);
    return sorted_pair(w, v, ev, v_mid, v_neg);
}

static int dsyevr_eigensolver(double q[3][3], double ev[3], double v_mid[3], double v_neg[3])
{
    double a[9], w[3], z[9], v[3][3];
    lapack_int m = 0, isuppz[6];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            a[3 * i + j] = q[i][j];
    for (int i = 0; i < 9; ++i)
        if (!isfinite(a[i]))
            return 0;
    if (LAPACKE_dsyevr(LAPACK_ROW_MAJOR, 'V', 'A', 'U', 3, a, 3, 0.0, 0.0, 0, 0, 0.0, &m, w, z,
                       3, isuppz) != 0 || m != 3)
        return 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            v[i][j] = z[3 * i + j];
    return sorted_pair(w, v, ev, v_mid, v_neg);
}

ffe_status bench_seed_jacobi(const double c[3], const double vx[3], const double vy[3],
                             double lx, double ly, ffe_cone *out)
{
    return ffe_seed_with_eigensolver(c, vx, vy, lx, ly, jacobi_eigensolver, out);
}

ffe_status bench_seed_dsyevr(const double c[3], const double vx[3], const double vy[3],
                             double lx, double ly, ffe_cone *out)
{
    return ffe_seed_with_eigensolver(c, vx, vy, lx, ly, dsyevr_eigensolver, out);
}

/*
 * Blinn's method for the three real roots of A x^3 + 3B x^2 + 3C x + D. With
 * the Hessian coefficients d1 = AC - B^2, d2 = AD - BC, d3 = BD - C^2 and
 * Delta = 4 d1 d3 - d2^2 >= 0 (three real roots), the root of largest
 * magnitude comes from the depressed cubic in A x + B ("algorithm A"), the one
 * of smallest magnitude from the reversed cubic ("algorithm D"), each by the
 * trigonometric form with the branch chosen against cancellation, and the
 * middle root from the quadratic factor they leave. Roots are kept as
 * homogeneous pairs (numerator, denominator) until the end.
 */
static void blinn_cubic(double A, double B, double C, double D, double roots[3])
{
    double d1 = A * C - B * B, d2 = A * D - B * C, d3 = B * D - C * C;
    double disc = 4.0 * d1 * d3 - d2 * d2;
    double sq = sqrt(disc > 0.0 ? disc : 0.0);
    const double third = 2.0943951023931957; /* 2 pi / 3 */
    /* algorithm A: x~ = A x + B solves x~^3 + 3 d1 x~ + (A d2 - 2 B d1) = 0 */
    double da = A * d2 - 2.0 * B * d1;
    double ta = atan2(A * sq, -da) / 3.0;
    double ra = 2.0 * sqrt(d1 < 0.0 ? -d1 : 0.0);
    double x1 = ra * cos(ta), x3 = ra * cos(ta + third);
    double xl = (x1 + x3 > 2.0 * B) ? x1 : x3;
    double ln = xl - B, ld = A;
    /* algorithm D: the same for the reversed cubic D y^3 + 3C y^2 + 3B y + A */
    double dd = -D * d2 + 2.0 * C * d3;
    double td = atan2(D * sq, -dd) / 3.0;
    double rd = 2.0 * sqrt(d3 < 0.0 ? -d3 : 0.0);
    double y1 = rd * cos(td), y3 = rd * cos(td + third);
    double xs = (y1 + y3 < 2.0 * C) ? y1 : y3;
    double sn = -D, sd = xs + C;
    /* the remaining quadratic factor E x^2 + F x + G and the middle root */
    double E = ld * sd, F = -ln * sd - ld * sn, G = ln * sn;
    double mn = C * F - B * G, md = C * E - B * F;
    roots[0] = ln / ld;
    roots[1] = mn / md;
    roots[2] = sn / sd;
}

ffe_status bench_ltc_blinn(const double c[3], const double vx[3], const double vy[3],
                           double lx, double ly, ffe_cone *out)
{
    ffe_status st = ffe_check_ellipse(c, vx, vy, lx, ly, NULL);
    if (st != FFE_OK)
        return st;
    double vz[3];
    vec3_cross(vx, vy, vz);
    double x = vec3_dot(c, vx), y = vec3_dot(c, vy), z = vec3_dot(c, vz);
    if (lx == 0.0 || ly == 0.0 || z == 0.0)
        return FFE_ERR_SEED_BREAKDOWN;
    /* the ellipse brought to the plane z = 1: center (x0, y0), semi-axes
     * lx/|z|, ly/|z|; quadric [a 0 -a x0; 0 b -b y0; -a x0 -b y0 a x0^2 + b y0^2 - 1] */
    double x0 = x / z, y0 = y / z;
    double a = (z * z) / (lx * lx), b = (z * z) / (ly * ly);
    double cc = a * x0 * x0 + b * y0 * y0 - 1.0;
    /* characteristic polynomial e^3 - tr e^2 + m2 e + a b (det = -a b) as
     * A e^3 + 3B e^2 + 3C e + D */
    double tr = a + b + cc;
    double m2 = a * b + a * cc - a * a * x0 * x0 + b * cc - b * b * y0 * y0;
    double r[3];
    blinn_cubic(1.0, -tr / 3.0, m2 / 3.0, a * b, r);
    /* sort: e1 >= e2 > 0 > e3 */
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (r[j] > r[i]) { double t = r[i]; r[i] = r[j]; r[j] = t; }
    if (!(r[1] > 0.0 && r[2] < 0.0) || !isfinite(r[0]))
        return FFE_ERR_SEED_BREAKDOWN;
    /* closed-form eigenvectors (a x0/(a - e), b y0/(b - e), 1) for the axis
     * (negative root) and the major direction (smaller positive root) */
    double d[3] = {a * x0 / (a - r[2]), b * y0 / (b - r[2]), 1.0};
    double m[3] = {a * x0 / (a - r[1]), b * y0 / (b - r[1]), 1.0};
    double dw[3], mw[3];
    for (int i = 0; i < 3; ++i) {
        dw[i] = vx[i] * d[0] + vy[i] * d[1] + vz[i] * d[2];
        mw[i] = vx[i] * m[0] + vy[i] * m[1] + vz[i] * m[2];
    }
    if (vec3_dot(dw, c) < 0.0)
        for (int i = 0; i < 3; ++i)
            dw[i] = -dw[i];
    if (!vec3_normalize(dw))
        return FFE_ERR_SEED_BREAKDOWN;
    double k = vec3_dot(mw, dw);
    for (int i = 0; i < 3; ++i)
        mw[i] -= k * dw[i];
    if (!vec3_normalize(mw))
        return FFE_ERR_SEED_BREAKDOWN;
    ffe_cone res;
    res.tan_major = sqrt(-r[2] / r[1]);
    res.tan_minor = sqrt(-r[2] / r[0]);
    if (!isfinite(res.tan_major) || !isfinite(res.tan_minor) || res.tan_minor > res.tan_major)
        return FFE_ERR_SEED_BREAKDOWN;
    vec3_cross(dw, mw, res.minor);
    for (int i = 0; i < 3; ++i) {
        res.dir[i] = dw[i];
        res.major[i] = mw[i];
        if (!isfinite(dw[i]) || !isfinite(mw[i]) || !isfinite(res.minor[i]))
            return FFE_ERR_SEED_BREAKDOWN;
    }
    res.kind = res.tan_major == res.tan_minor ? FFE_KIND_CIRCULAR_CONE : FFE_KIND_GENERIC;
    if (ffe_cone_solid_angle(res.tan_major, res.tan_minor, &res.solid_angle) != FFE_OK)
        return FFE_ERR_SEED_BREAKDOWN;
    *out = res;
    return FFE_OK;
}
