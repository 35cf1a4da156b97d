/* SPDX-License-Identifier: MIT */
/*
 * ffe_front_facing_bounded: the robust result with a rigorous a-posteriori
 * error bound (proofs/certify.md, C-1..C-6).
 *
 * The exact eigenvalues lambda1 > lambda2 > 0 of the dual cone
 * P = D - c c^T (proofs/secular.md, S-1) are enclosed by counting: for a test
 * point mu, the sign of the secular function f(mu) = 1 - sum w_i/(d_i - mu),
 * evaluated in interval arithmetic over enclosures of the exact data, gives the
 * exact number of eigenvalues below mu (C-1). Test points just below and above
 * the eigenvalues implied by the computed tangents then enclose each exact
 * eigenvalue (C-2), the tangents follow from S-3 in interval arithmetic (C-4),
 * and the solid angle from the tangents' bound and the kernel's written
 * rounding bound (C-5). Nothing here depends on which branch of the robust
 * solver produced the result: the certificate checks the answer, not the method.
 */
#include <math.h>
#include "internal.h"

/* Outward rounding without changing the rounding mode (C-3, Gappa in
 * proofs/certify.g): for x = fl(r), round to nearest, down(x) <= r <= up(x). */
static double down(double x) { return x - (fabs(x) * FFE_OUTWARD_REL + FFE_OUTWARD_ABS); }
static double up(double x) { return x + (fabs(x) * FFE_OUTWARD_REL + FFE_OUTWARD_ABS); }

typedef struct interval { double lo, hi; } interval;

/* Enclosure of the exact local coordinates from the computed ones: EFT-5 and
 * EFT-4 give |computed - exact| <= 1.2 u |computed| barring underflow, and
 * underflow adds at most 2^-1060 (proofs/certify.md, C-3; proofs/eft.md); 2 u
 * and 2^-1000 are used. */
static const double coordinate_rel_error = FFE_COORDINATE_REL_ERROR;
static const double coordinate_abs_error = FFE_COORDINATE_ABS_ERROR;

static interval coordinate(double v)
{
    double r = up(coordinate_rel_error * fabs(v) + coordinate_abs_error);
    interval out = {down(v - r), up(v + r)};
    return out;
}

/* The enclosure of an exact coordinate of p from its computed value: C-3's
 * relative radius for the accurate coordinates, or the plain coordinates'
 * absolute radius (C-10). */
static double coordinate_radius(const ffei_local_problem *p, double v)
{
    if (p->coord_radius > 0.0)
        return p->coord_radius;
    return up(coordinate_rel_error * fabs(v) + coordinate_abs_error);
}

static interval coordinate_of(const ffei_local_problem *p, double v)
{
    if (!(p->coord_radius > 0.0))
        return coordinate(v);
    interval out = {down(v - p->coord_radius), up(v + p->coord_radius)};
    return out;
}

/* The scaled half-lengths are exact unless subnormal (error below 2^-1075):
 * one outward step covers it. */
static interval length(double l)
{
    interval out = {down(l), up(l)};
    return out;
}

/* Products, quotients and square roots of intervals of positive numbers. */
static interval mul_pos(interval a, interval b)
{
    interval out = {down(a.lo * b.lo), up(a.hi * b.hi)};
    return out;
}

static interval div_pos(interval a, interval b)
{
    interval out = {down(a.lo / b.hi), up(a.hi / b.lo)};
    return out;
}

static interval sqrt_pos(interval a)
{
    interval out = {down(sqrt(a.lo)), up(sqrt(a.hi))};
    return out;
}

/* The data of the secular function in midpoint-radius form (C-3):
 * ffei_secular_data, internal.h. */
typedef ffei_secular_data secular_data;

/* Inflation of a radius for the roundings in its own evaluation (a few
 * operations, each within u; proofs/certify.md, C-3). */
static const double radius_inflation = FFE_RADIUS_INFLATION;

/* The radius of f(mu) = 1 - sum t_i from the terms' radius rad: plus the two
 * roundings of t_i (2.01 u |t_i|), the summation and the final subtraction
 * (3 u (1 + sum |t_i|)), inflated (proofs/certify.md, C-3). */
static double evaluation_radius(double rad, double abs_sum)
{
    return (rad + FFE_UNIT_ROUNDOFF * (FFE_CERTIFY_TERM_ROUNDINGS * abs_sum + FFE_CERTIFY_SUM_ROUNDINGS))
           * radius_inflation;
}

/*
 * Is N(mu), the number of exact eigenvalues of P below mu, <= bound (at_most
 * = 1) or >= bound (at_most = 0)? Returns 1 if proved, 0 if not (C-1: N(mu) is
 * n_D(mu) = #{d_i < mu} if f(mu) > 0 and n_D(mu) + 1 if f(mu) < 0). The
 * secular function is evaluated only when the pole count does not decide,
 * with one division per term and the radius of C-3.
 */
static int count_test(const secular_data *s, double mu, int bound, int at_most)
{
    double den[3], den_rad[3];
    int poles = 0;
    for (int i = 0; i < 2; ++i) {
        den[i] = s->d[i] - mu;
        den_rad[i] = (s->d_rad[i] + FFE_UNIT_ROUNDOFF * fabs(den[i])) * radius_inflation;
        if (!(den_rad[i] < fabs(den[i])))
            return 0; /* a pole may coincide with mu */
        poles += den[i] < 0.0;
    }
    den[2] = -mu;
    den_rad[2] = 0.0;
    if (mu == 0.0)
        return 0;
    poles += mu > 0.0;
    int decided = ffei_pole_count_decides(poles, bound, at_most);
    if (decided >= 0)
        return decided;
    /* f = 1 - sum t_i, t_i = w_i / den_i, each within rad_i of the exact term */
    double sum = 0.0, abs_sum = 0.0, rad = 0.0;
    for (int i = 0; i < 3; ++i) {
        double inv = 1.0 / den[i];
        double t = s->w[i] * inv;
        double ainv = fabs(inv);
        double rel_den = den_rad[i] * ainv * (1.0 + 0x1p-52); /* (1 + 2u): proofs/certify.md, C-3 */
        if (!(rel_den < 0.5))
            return 0;
        /* the exact term minus w/den is at most (w_rad + w rel_den) / (|den| (1 - rel_den)),
         * with (1 + 2u) for the roundings of the bound (proofs/certify.md, C-3) */
        rad += (s->w_rad[i] + s->w[i] * rel_den) * ainv * (1.0 + 0x1p-52) / (1.0 - rel_den);
        sum += t;
        abs_sum += fabs(t);
    }
    double f = 1.0 - sum;
    rad = evaluation_radius(rad, abs_sum);
    if (!(rad < INFINITY) || !(f == f))
        return 0;
    if (at_most)
        return f > rad && poles <= bound;
    return f < -rad && poles + 1 >= bound;
}

/*
 * Relative half-widths of the test brackets around the eigenvalues implied by
 * the computed tangents, tried in turn (proofs/certify.md, C-2; any width is
 * sound, the widths only trade tightness for success): the first is about 128 ulp, wide
 * enough for the interval evaluation's own radius at moderate conditioning;
 * each next one gives ill-conditioned inputs a coarser but still rigorous bound.
 */
static const double bracket_widths[] = {0x1p-46, 0x1p-43, 0x1p-40, 0x1p-34, 0x1p-26};

/* Enclosures of lambda1 and lambda2 at relative width delta around the
 * candidates; 1 if all four count tests are proved. lambda3 is not needed:
 * S-3 gives the tangents from lambda1, lambda2 and z alone (C-4). */

/* The tolerance mode's count test for a test point mu strictly inside the
 * pole interval of root which (0: (alpha2, alpha1), 1: (0, alpha2)), where
 * C-1's pole count is k - 1 and the count is decided by the sign of f alone:
 * 1 if f(mu) > 0 is proved (positive = 1) or f(mu) < 0 (positive = 0), 0 if
 * not, -1 if mu may lie outside that interval (the caller then runs
 * count_test). The radius is count_test's (C-3) with 1/(1 - r) bounded by
 * 1 + 2r, r < 1/2 (C-12): no division beyond the three reciprocals. */
static int inside_sign(const secular_data *s, double mu, int which, int positive)
{
    double den[3] = {s->d[0] - mu, s->d[1] - mu, -mu};
    if (!(den[0] > 0.0 && (which == 0 ? den[1] < 0.0 : den[1] > 0.0) && mu > 0.0))
        return -1;
    double sum = 0.0, abs_sum = 0.0, rad = 0.0;
    for (int i = 0; i < 3; ++i) {
        double den_rad = i < 2 ? (s->d_rad[i] + FFE_UNIT_ROUNDOFF * fabs(den[i])) * radius_inflation
                               : 0.0;
        double inv = 1.0 / den[i];
        double ainv = fabs(inv);
        double rel_den = den_rad * ainv * (1.0 + 0x1p-52); /* (1 + 2u): proofs/certify.md, C-3 */
        if (!(rel_den < 0.5))
            return -1; /* a pole's sign is not proved */
        double t = s->w[i] * inv;
        /* C-12: (w_rad + w rel_den) / (|den| (1 - rel_den)) <= (...) (1 + 2 rel_den) / |den|,
         * with (1 + 2u) for the roundings of the bound (proofs/certify.md, C-3, C-12) */
        rad += (s->w_rad[i] + s->w[i] * rel_den) * ainv * (1.0 + 0x1p-52) * (1.0 + 2.0 * rel_den);
        sum += t;
        abs_sum += fabs(t);
    }
    /* the pole signs are now proved (rel_den < 1/2 < 1): mu is between the root's poles */
    double f = 1.0 - sum;
    rad = evaluation_radius(rad, abs_sum);
    if (!(rad < INFINITY) || !(f == f))
        return 0;
    return positive ? f > rad : f < -rad;
}

/* N(mu) <= bound (at_most) or >= bound: inside_sign where it applies, else count_test. */
static int count_inside(const secular_data *s, double mu, int which, int bound, int at_most)
{
    int r = inside_sign(s, mu, which, at_most);
    return r >= 0 ? r : count_test(s, mu, bound, at_most);
}

/* C-2's enclosure of the eigenvalue which (0: lambda1, 1: lambda2) in
 * [candidate (1 - delta), candidate (1 + delta)): in ascending order lambda3 <=
 * lambda2 <= lambda1, lambda_k in [a, b) iff N(a) <= k - 1 and N(b) >= k (k = 2
 * for lambda2, 3 for lambda1), each count by count_test or, inside (C-12), by
 * count_inside (at a point in the root's pole interval, count k - 1, iff
 * f(a) > 0 and f(b) < 0). */
static int enclose(const secular_data *s, double candidate, int which, double delta, int inside,
                   double *lo, double *hi, unsigned *work)
{
    double a = candidate * (1.0 - delta), b = candidate * (1.0 + delta);
    int k = which == 0 ? 3 : 2;
    int ok = inside ? count_inside(s, a, which, k - 1, 1) : count_test(s, a, k - 1, 1);
    if (work)
        *work += ok ? 2u : 1u;
    if (!ok || !(inside ? count_inside(s, b, which, k, 0) : count_test(s, b, k, 0)))
        return 0;
    *lo = a;
    *hi = b;
    return 1;
}

int ffei_enclose_eigenvalue(const secular_data *s, double candidate, int which, double delta,
                            double *lo, double *hi, unsigned *work)
{
    return enclose(s, candidate, which, delta, 0, lo, hi, work);
}

int ffei_enclose_eigenvalue_inside(const secular_data *s, double candidate, int which,
                                   double delta, double *lo, double *hi, unsigned *work)
{
    return enclose(s, candidate, which, delta, 1, lo, hi, work);
}

static int enclose_eigenvalues(const secular_data *s, const double candidate[2], double delta,
                               interval lambda[2])
{
    return ffei_enclose_eigenvalue(s, candidate[1], 1, delta, &lambda[1].lo, &lambda[1].hi, NULL)
           && ffei_enclose_eigenvalue(s, candidate[0], 0, delta, &lambda[0].lo, &lambda[0].hi,
                                      NULL);
}

/* max(|t - lo|, |hi - t|) / lo, rounded up: the relative error of t against
 * any value in [lo, hi] (lo > 0). */
static double relative_bound(double t, interval v)
{
    double e = fmax(up(t - v.lo), up(v.hi - t));
    return up(e / v.lo);
}

static void uncertified(ffe_error_bound *bound)
{
    bound->certified = 0;
    bound->tan_major = INFINITY;
    bound->tan_minor = INFINITY;
    bound->solid_angle = INFINITY;
}

void ffei_secular_data_init(const ffei_local_problem *p, secular_data *s)
{
    const double coord[3] = {p->x, p->y, p->z};
    for (int i = 0; i < 3; ++i) {
        /* |x* - x| <= e; |x*^2 - fl(x^2)| <= e (2|x| + e) + u x^2 + 2^-1074 (proofs/certify.md, C-3) */
        double ax = fabs(coord[i]);
        double e = p->coord_radius > 0.0
                       ? p->coord_radius /* C-10: a proved constant */
                       : (coordinate_rel_error * ax + coordinate_abs_error) * radius_inflation;
        s->w[i] = coord[i] * coord[i];
        /* |x* - x| <= e: |x*^2 - fl(x^2)| <= e (2|x| + e) + u x^2 + 2^-1074 (proofs/certify.md, C-3) */
        s->w_rad[i] = (e * (2.0 * ax + e) + FFE_UNIT_ROUNDOFF * s->w[i] + 0x1p-1074) * radius_inflation;
    }
    /* l1, l2 exact unless subnormal (error < 2^-1075): |l*^2 - fl(l^2)| <= u l^2 + 2^-1070
     * (proofs/certify.md, C-3) */
    s->d[0] = p->alpha1;
    s->d[1] = p->alpha2;
    for (int i = 0; i < 2; ++i)
        s->d_rad[i] = (FFE_UNIT_ROUNDOFF * s->d[i] + 0x1p-1070) * radius_inflation;
}

/* C-4 on enclosures of lambda1, lambda2 (any, even overlapping: each is an
 * enclosure of its own eigenvalue, C-2). */
int ffei_tangent_bounds(const ffei_local_problem *p, double t1, double t2, const double lo[2],
                        const double hi[2], double *e_major, double *e_minor)
{
    interval z = coordinate_of(p, p->z);
    if (!(z.lo > 0.0 || z.hi < 0.0))
        return 0; /* the exact height may be zero */
    interval abs_z = z.lo > 0.0 ? z : (interval){-z.hi, -z.lo};
    interval l1 = length(p->l1), l2 = length(p->l2);
    if (!(l2.lo > 0.0) || !(lo[1] > 0.0))
        return 0;
    interval lambda[2] = {{lo[0], hi[0]}, {lo[1], hi[1]}};
    /* C-4: tan_major = lambda1 sqrt(lambda2) / (l1 l2 |z|), tan_minor = lambda2 sqrt(lambda1) / (...) */
    interval denom = mul_pos(mul_pos(l1, l2), abs_z);
    interval tan_major = div_pos(mul_pos(lambda[0], sqrt_pos(lambda[1])), denom);
    interval tan_minor = div_pos(mul_pos(lambda[1], sqrt_pos(lambda[0])), denom);
    if (!(tan_minor.lo > 0.0) || !(tan_major.hi < INFINITY))
        return 0;
    *e_major = relative_bound(t1, tan_major);
    *e_minor = relative_bound(t2, tan_minor);
    return *e_major < INFINITY && *e_minor < INFINITY;
}

/* The relative half-width of the enclosure [lo, hi] around mu (lo <= mu <= hi),
 * rounded up (C-11). */
static double half_width(double lo, double mu, double hi)
{
    double below = up(mu - lo), above = up(hi - mu);
    return up((below > above ? below : above) / mu);
}

int ffei_tangent_bounds_at_roots(const ffei_local_problem *p, const double mu[2],
                                 const double lo[2], const double hi[2], double *e_major,
                                 double *e_minor)
{
    double az = fabs(p->z);
    /* C-11's range: every operation of the S-3 formulas rounds relatively
     * (no underflow; an overflow would have made the tangent infinite, which
     * the caller refuses) */
    if (!(mu[1] >= FFE_TOL_ROOTS_MIN && mu[0] >= mu[1] && p->l2 >= FFE_TOL_ROOTS_MIN
          && az >= FFE_TOL_ROOTS_MIN && mu[0] <= 1.0 && p->l1 <= 1.0 && az <= 2.0))
        return 0;
    if (!(lo[0] > 0.0 && lo[0] <= mu[0] && mu[0] <= hi[0] && lo[1] > 0.0 && lo[1] <= mu[1]
          && mu[1] <= hi[1]))
        return 0;
    /* delta: the larger relative half-width of the two enclosures around mu;
     * rho: the height's relative radius */
    double d1 = half_width(lo[0], mu[0], hi[0]), d2 = half_width(lo[1], mu[1], hi[1]);
    double delta = d1 > d2 ? d1 : d2;
    double rho = up(coordinate_radius(p, p->z) / az);
    if (!(delta < 0.5) || !(rho < 0.5))
        return 0;
    /* each exact tangent is its formula at mu times a factor of at least
     * (1 - delta)^(3/2) / (1 + rho); the computed one is the formula times
     * 1 + theta, |theta| <= gamma_5: relative error <= (1 + gamma_5)(1 + rho)
     * / (1 - delta)^(3/2) - 1 (the other side is smaller, C-11) */
    double one_minus = down(1.0 - delta);
    double low = down(one_minus * down(sqrt(one_minus)));
    double e = up(up(up(up(1.0 + rho) * up(1.0 + FFE_TOL_TANGENT_ROUNDING)) / low) - 1.0);
    if (!(e < INFINITY))
        return 0;
    *e_major = e;
    *e_minor = e;
    return 1;
}

double ffei_solid_angle_bound(double eps, double omega_error)
{
    if (!(eps >= 0.0 && eps < 1.0) || !(omega_error >= 0.0))
        return INFINITY;
    /* C-5, C-8: |Omega_computed - Omega| <= (K + 2 eps + eps^2) / (1 - eps)^2 Omega */
    double one_minus = down(1.0 - eps);
    if (!(one_minus > 0.0))
        return INFINITY;
    return up(up(omega_error + up(2.0 * eps + up(eps * eps))) / down(one_minus * one_minus));
}

int ffei_certificate_candidates(const ffei_local_problem *p, double t1, double t2,
                                const double roots[2], double candidate[2])
{
    if (roots && roots[0] > 0.0 && roots[1] > 0.0) {
        candidate[0] = roots[0];
        candidate[1] = roots[1];
    } else {
        double q = (p->l1 / t1) * (p->l2 / t2) * fabs(p->z);
        double cq = cbrt(q), m = cq * cq;
        candidate[0] = t1 * t1 * m;
        candidate[1] = t2 * t2 * m;
        if (!(m > 0.0))
            return 0;
    }
    return candidate[0] < INFINITY && candidate[1] > 0.0;
}

void ffei_certify_tangents(const ffei_local_problem *p, double t1, double t2,
                           const double roots[2], double omega_error, ffe_error_bound *bound)
{
    uncertified(bound);
    if (!(t2 > 0.0) || !(t1 >= t2) || !(t1 < INFINITY))
        return;
    interval z = coordinate_of(p, p->z);
    if (!(z.lo > 0.0 || z.hi < 0.0))
        return; /* the exact height may be zero */
    interval l2 = length(p->l2);
    if (!(l2.lo > 0.0))
        return;
    secular_data s;
    ffei_secular_data_init(p, &s);

    /* C-2: the test points are centred on the solver's roots when the generic
     * iteration ran (any double is a valid test point), else on the
     * eigenvalues implied by the computed tangents (S-3):
     * -lambda3 = m = (l1 l2 |z| / (t1 t2))^(2/3), lambda_i = t_i^2 m. */
    double candidate[2];
    if (!ffei_certificate_candidates(p, t1, t2, roots, candidate))
        return;
    interval lambda[2];
    int found = 0;
    for (size_t i = 0; i < sizeof bracket_widths / sizeof bracket_widths[0] && !found; ++i)
        found = enclose_eigenvalues(&s, candidate, bracket_widths[i], lambda);
    if (!found || !(lambda[0].lo >= lambda[1].hi))
        return; /* not enclosed, or lambda1 == lambda2 (a circular cone) not excluded */

    double lo[2] = {lambda[0].lo, lambda[1].lo}, hi[2] = {lambda[0].hi, lambda[1].hi};
    double e_major, e_minor;
    if (!ffei_tangent_bounds(p, t1, t2, lo, hi, &e_major, &e_minor))
        return;
    double eps = fmax(e_major, e_minor);
    if (!(eps < FFE_CERTIFY_MAX_EPS))
        return;
    double e_omega = ffei_solid_angle_bound(eps, omega_error);
    bound->certified = 1;
    bound->tan_major = e_major;
    bound->tan_minor = e_minor;
    bound->solid_angle = e_omega;
}

ffe_status ffe_front_facing_bounded(const double center[3], const double axis_x[3],
                                    const double axis_y[3], double len_x, double len_y,
                                    ffe_cone *out, ffe_error_bound *bound)
{
    ffe_status st = ffe_check_ellipse(center, axis_x, axis_y, len_x, len_y, NULL);
    if (st != FFE_OK)
        return st;
    if (!out || !bound)
        return FFE_ERR_NULL_POINTER;
    ffei_local_problem p;
    ffe_cone cone;
    double roots[2] = {0.0, 0.0};
    int has_local = ffei_robust_local(center, axis_x, axis_y, len_x, len_y,
                                      FFE_WANT_TANGENTS | FFEI_WANT_VECTORS, &cone, &p, roots);
    uncertified(bound);
    double omega_error = INFINITY; /* set for the finite cones */
    cone.solid_angle = ffei_kind_solid_angle(cone.kind, cone.tan_major, cone.tan_minor, &omega_error);
    *out = cone;
    /* C-5: only the generic kind is certified here (an exactly circular cone,
     * like the flat kinds, is a decision for the exact path); the half-lengths
     * must be nonzero as given. */
    if (cone.kind == FFE_KIND_GENERIC && has_local && len_x > 0.0 && len_y > 0.0)
        ffei_certify_tangents(&p, cone.tan_major, cone.tan_minor, roots, omega_error, bound);
    return FFE_OK;
}
