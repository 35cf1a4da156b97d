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
 * angle's form of W-3. u1 -> xi solves Tail/Tail(0) = 2 min(u1, 1 - u1) by a
 * safeguarded Newton iteration (SA-5) on a proved bracket, stopping on a step
 * of one ulp; the bracket is updated only when the residual exceeds the
 * evaluation's noise bound (SA-6), so it always holds the root.
 *
 * The strip construction follows the area-preserving parameterizations of
 * Guillen et al. 2017 ("Area-Preserving Parameterizations for Spherical
 * Ellipses", CGF 36(4), arXiv 1805.09048; disks only); it is written here
 * from the derivation in proofs/sampling.md.
 */
#include <math.h>
#include "internal.h"
#include "vec3.h"

enum { MAP_STRIP = 0, MAP_POLAR = 1, MAP_HEMISPHERE = 2, MAP_LUNE = 3 };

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
    t.alpha = t.beta = t.rj_center = t.rj_center_error = t.edge_angle = t.cap_height = 0.0;
    if (t.map == MAP_STRIP || t.map == MAP_POLAR) {
        if (!(b > 0.0 && b <= a && a <= FFE_SAMPLE_MAX_TANGENT && a >= FFE_SAMPLE_MIN_TANGENT))
            return FFE_ERR_BAD_CONE;
        if (t.map == MAP_POLAR && a != b)
            return FFE_ERR_BAD_CONE;
        t.solid_angle = ffei_cone_omega(a, b);
        if (t.map == MAP_POLAR) {
            /* 1 - 1/s = a^2/(s (1 + s)), s = sqrt(1 + a^2): no cancellation (SA-8) */
            double s = sqrt(1.0 + a * a);
            t.cap_height = (a * a) / (s * (1.0 + s));
        } else {
            t.alpha = 1.0 + a * a;
            t.beta = 1.0 + b * b;
            int steps;
            t.rj_center = ffei_carlson_rj(0.0, t.alpha, t.beta, 1.0, (a * a) * (b * b), &steps);
            t.rj_center_error = rj_error(steps);
            t.edge_angle = atan(a);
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

/* The slab geometry at X = tan(xi) >= 0, cos(xi) = cx: q = Y cos(xi) with Y =
 * b cos(chi), cos(chi) = sqrt(1 - (X/a)^2), so that sin(gamma_Y) = q/sqrt(1 + q^2)
 * (SA-2); *cos_chi is cos(chi). */
static double strip_q(const ffe_sampler *s, double X, double cx, double *cos_chi)
{
    double sigma = fmin(X / s->tan_major, 1.0);
    *cos_chi = sqrt((1.0 - sigma) * (1.0 + sigma));
    return s->tan_minor * *cos_chi * cx;
}

/* |dT/dxi| = 3 cos(chi) cos(xi)/(a R_J(0, alpha, beta, 1) sqrt(1 + q^2)) (SA-2, SA-3),
 * and in *curvature the logarithmic derivative d ln|dT/dxi| / dxi =
 * L/(1 + q^2), L = -X (1 + X^2)/(a^2 cos^2 chi) - X (SA-5). */
static double strip_slope(const ffe_sampler *s, double X, double cx, double *curvature)
{
    double cos_chi;
    double q = strip_q(s, X, cx, &cos_chi);
    double a = s->tan_major, q2 = 1.0 + q * q;
    double ca = a * cos_chi;
    *curvature = (-X * (1.0 + X * X) / (ca * ca) - X) / q2;
    return 3.0 * cos_chi * cx / (a * s->rj_center * sqrt(q2));
}

/* The starting slab angle for T = w (SA-5): the tiny-cone law
 * 1 - w = (2/pi)(chi + sin chi cos chi) with xi = atan(a sin chi) for a <= 1,
 * the lune's law sin xi = sqrt 2 sin((1 - w) pi/4) for a > 1. Only a start:
 * the bracket makes any value safe. */
static double strip_guess(const ffe_sampler *s, double w)
{
    double a = s->tan_major;
    if (a > 1.0) {
        /* proofs/sampling.md SA-9: the lune's slab law; 0x1.6a09e667f3bcdp+0 = fl(sqrt 2) */
        double sx = 0x1.6a09e667f3bcdp+0 * sin((1.0 - w) * (0.25 * FFE_PI));
        return sx < 1.0 ? asin(sx) : s->edge_angle;
    }
    double g = 0.5 * FFE_PI * (1.0 - w);
    /* proofs/sampling.md SA-5: the start of chi + sin chi cos chi = g, g/2 near the
     * center, pi/2 - (3 pi w / 4)^(1/3) near the edge (switch at w = 0.3) */
    double chi = w > 0.3 ? 0.5 * g : 0.5 * FFE_PI - cbrt(0.75 * FFE_PI * w);
    for (int i = 0; i < 2; ++i) {
        double c = cos(chi), h = chi + sin(chi) * c - g, d = 2.0 * c * c;
        if (d > 0.0)
            chi = fmin(fmax(chi - h / d, 0.0), 0.5 * FFE_PI);
    }
    return atan(a * sin(chi));
}

/* The slab angle xi in [0, atan a] with T(tan xi) = w, 0 <= w <= 1 (SA-5). */
static double strip_solve(const ffe_sampler *s, double w)
{
    if (w <= 0.0)
        return s->edge_angle;
    if (w >= 1.0)
        return 0.0;
    double lo = 0.0, hi = s->edge_angle; /* T(lo) = 1 > w > 0 = T(hi) */
    double center_error = s->rj_center_error;
    double xi = strip_guess(s, w);
    if (!(xi > lo && xi < hi))
        xi = 0.5 * (lo + hi);
    double best = xi, best_r = INFINITY, last_step = INFINITY;
    for (int it = 0; it < FFE_SAMPLE_MAX_STEPS; ++it) {
        double X = tan(xi), cx = cos(xi);
        int steps;
        double T = strip_tail(s, X, &steps);
        double r = T - w;
        if (fabs(r) < best_r) {
            best = xi;
            best_r = fabs(r);
        }
        if (r == 0.0)
            break;
        double noise = (rj_error(steps) + center_error + FFE_SAMPLE_TAIL_ROUNDINGS * FFE_UNIT_ROUNDOFF) * T
                       + FFE_UNIT_ROUNDOFF * w;
        /* T decreases: T > w means the root is beyond xi; only a certain sign moves the bracket */
        if (r > noise)
            lo = xi;
        else if (r < -noise)
            hi = xi;
        /* Halley's step (T' = -slope, T'' = -slope curvature), Newton's if
           its denominator is not safely positive, bisection outside the bracket */
        double curvature;
        double slope = strip_slope(s, X, cx, &curvature);
        double newton = r / slope;
        double denominator = 1.0 + 0.5 * newton * curvature;
        double next = xi + (denominator > 0.5 ? newton / denominator : newton);
        int bisected = !(next > lo && next < hi);
        if (bisected)
            next = 0.5 * (lo + hi);
        double step = fabs(next - xi);
        /* stop on a step of one ulp, or once the residual is within the noise
           bound and the steps no longer halve (the noise floor), or when the
           local model says the step just taken lands within the resolution:
           Newton's remainder |T''| step^2 / 2 <= u w / 4 for a step below
           2^-16 of xi (SA-5) */
        if (step <= FFE_SAMPLE_STEP_RATIO * xi || (fabs(r) <= noise && step > 0.5 * last_step))
            break;
        if (!bisected && step <= FFE_SAMPLE_LOCAL_STEP * xi
            && 0.5 * slope * fabs(curvature) * step * step <= FFE_SAMPLE_LOCAL_RESIDUAL * w) {
            best = next;
            best_r = 0.0;
            xi = next;
            break;
        }
        last_step = step;
        xi = next;
    }
    xi = best;
    return xi;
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
        double xi = strip_solve(s, w);
        double sx = sin(xi), cx = cos(xi), cos_chi;
        /* the edge slab (w = 0) is the cone's tip: q = 0 exactly, whatever the rounding of atan */
        double q = w > 0.0 ? strip_q(s, tan(xi), cx, &cos_chi) : 0.0;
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

ffe_status ffe_sample(const ffe_sampler *sampler, double u1, double u2, double dir[3])
{
    if (!sampler || !dir)
        return FFE_ERR_NULL_POINTER;
    if (!in_range(u1) || !in_range(u2))
        return FFE_ERR_SAMPLE_RANGE;
    double d[3];
    sample_local(sampler, u1, u2, d);
    to_world(sampler, d, dir);
    return FFE_OK;
}

ffe_status ffe_sample_batch(const ffe_sampler *sampler, size_t n, const double *u, double *dirs)
{
    if (!sampler || (n && (!u || !dirs)))
        return FFE_ERR_NULL_POINTER;
    for (size_t i = 0; i < 2 * n; ++i)
        if (!in_range(u[i]))
            return FFE_ERR_SAMPLE_RANGE;
    for (size_t i = 0; i < n; ++i) {
        double d[3];
        sample_local(sampler, u[2 * i], u[2 * i + 1], d);
        to_world(sampler, d, dirs + 3 * i);
    }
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
        if (!(dz > 0.0))
            return FFE_ERR_OUTSIDE_CONE;
        double X = fabs(dx) / dz, y = dy / dz;
        double rho = sqrt((X / a) * (X / a) + (y / b) * (y / b));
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
    for (size_t i = 0; i < n; ++i)
        item_status[i] = ffe_sample_inverse(sampler, dirs + 3 * i, u + 2 * i);
    return FFE_OK;
}
