/* SPDX-License-Identifier: MIT */
/*
 * The robust solver in the principal frame of the ellipse.
 *
 * The dual cone P = diag(alpha1, alpha2, 0) - c c^T (c = (x, y, z)) has the
 * eigenvalues mu1 in (alpha2, alpha1), mu2 in (0, alpha2), mu3 < 0 when x, y, z
 * are nonzero and alpha1 > alpha2 > 0 (proofs/secular.md, S-2: interlacing;
 * machine-checked in Coq, proofs/secular.v).
 * They are the roots of the secular equation
 *     f(mu) = 1 - x^2/(alpha1 - mu) - y^2/(alpha2 - mu) + z^2/mu.
 * mu1 and mu2 are computed in shifted variables mu = pole + tau with the origin
 * at the nearer pole (so that d_i - mu is obtained without cancellation);
 * mu3 follows from det P = mu1 mu2 mu3 = -alpha1 alpha2 z^2 (S-3), and the
 * tangents from t_i^2 = mu_i / (-mu3) (S-1), which gives
 *     tan_major = mu1 sqrt(mu2) / (l1 l2 |z|),  tan_minor = mu2 sqrt(mu1) / (l1 l2 |z|).
 * Eigenvectors: v(mu) ~ (x/(alpha1-mu), y/(alpha2-mu), -z/mu) (S-4).
 * Deflation (x = 0, y = 0), merged poles (alpha1 = alpha2) and the in-plane
 * cases reduce to the two-pole problem solved in closed form by two_pole_roots.
 */
#include <float.h>
#include <math.h>
#include "internal.h"
#include "vec3.h"

/* 1 if a nonzero coordinate or the half-length l2 has a square below
 * FFE_NEGLIGIBLE_SQUARE: the only inputs on which the solvers of S-13 and
 * after may replace the deflations and expansions of S-10 and S-12 (every
 * other input keeps its result bit for bit). */
static int negligible_but_nonzero(const ffei_local_problem *p)
{
    double v[] = {p->x, p->y, p->z, p->l2};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; ++i)
        if (v[i] != 0.0 && v[i] * v[i] < FFE_NEGLIGIBLE_SQUARE)
            return 1;
    return 0;
}

/*
 * Stopping rule of the secular iteration: the computed residual fl(f(tau))
 * differs from the exact f(tau) by at most 5u (1 + sum |w_i/(p_i - tau)|)
 * (proofs/secular.md, S-6: three roundings per term, two in the sum). Once
 * the residual is below that bound, tau is an exact root of a secular
 * equation whose weights are perturbed by at most 10u relatively, and no
 * further step can be trusted to improve it.
 */
static const double secular_residual_bound = FFE_SECULAR_RESIDUAL_BOUND; /* 5u; the per-term
                                                           rounding bound is proved by Gappa
                                                           in proofs/secular.g */

/* Iteration cap: the rational model converges cubically (S-5a; quadratically
 * where far_expansion declines, S-5) from the start; the cap is only reached
 * through bisection steps (each halves the bracket, 64 of them exhaust
 * binary64). */
enum { SECULAR_MAX_ITERATIONS = FFE_SECULAR_MAX_ITERATIONS };

/* major := component of m orthogonal to the unit vector dir, normalized.
 * Returns 0 if nothing is left. */
static int orthogonal_part(double m[3], const double dir[3])
{
    double before = vec3_dot(m, m);
    if (!(before >= FFE_NORM2_SAFE_MIN && before <= FFE_NORM2_SAFE_MAX)) { /* scale first (rare) */
        if (!vec3_normalize(m))
            return 0;
        before = vec3_dot(m, m);
    }
    double d = vec3_dot(m, dir);
    m[0] -= d * dir[0];
    m[1] -= d * dir[1];
    m[2] -= d * dir[2];
    if (vec3_dot(m, m) < FFE_MAJOR_RESIDUAL_SQ * before) /* |m_perp| < 2^-26 |m| */
        return 0;
    return vec3_normalize(m);
}

/* The documented canonical major axis of a circular cone: the first principal
 * axis of the ellipse, e1, projected on the plane orthogonal to dir; e2 if e1
 * is (nearly) along dir. */
static void canonical_major(const double dir[3], double major[3])
{
    major[0] = 1.0; major[1] = 0.0; major[2] = 0.0;
    if (orthogonal_part(major, dir))
        return;
    major[0] = 0.0; major[1] = 1.0; major[2] = 0.0;
    (void)orthogonal_part(major, dir);
}

/* Below this largest datum the two-pole problem is rescaled (proofs/secular.md,
 * S-7b; the homogeneity is checked by sympy in proofs/check.py): beta^2
 * and 4 alpha w_0 are formed from data at most 2^-450 (relative to the
 * scene's scale), whose products could underflow below 2^-900 (subnormal
 * below 2^-1022). Any value under 2^-511 / 2 would do; 2^-450 leaves margin. */
static const double two_pole_rescale_below = FFE_TWO_POLE_RESCALE_BELOW;

/*
 * Roots of the two-pole problem 1 - w_a/(alpha - mu) + w_0/mu = 0, i.e. of
 * mu^2 - (alpha - w_a - w_0) mu - alpha w_0 = 0 (proofs/secular.md, S-7), for
 * alpha > 0, w_a >= 0, w_0 > 0: mu_pos in (0, alpha], mu_neg < 0. The root
 * formed without cancellation beyond the one in beta = alpha - w_a - w_0 is
 * *root: mu_pos if beta >= 0 (returns 1), else -mu_neg (returns 0); *other
 * (if not NULL) is the other one's magnitude, alpha w_0 / *root.
 */
static int two_pole_scaled_roots(double alpha, double w_a, double w_0, double *root,
                                 double *other, double *back)
{
    /* The roots are homogeneous of degree 1 in (alpha, w_a, w_0) (S-7): a
     * problem whose largest datum is below two_pole_rescale_below (a
     * deflated thin ellipse, whose pole and weights live at the scale of
     * l2^2) is solved scaled by a power of two, exactly, so that beta^2 and
     * alpha w_0 do not underflow; *back is the factor that undoes it (1 in
     * the common case, where the arithmetic is unchanged). */
    double big = vec3_max2(alpha, vec3_max2(w_a, w_0));
    *back = 1.0;
    if (big < two_pole_rescale_below) {
        int e = scale_exponent(big);
        alpha = scale1(alpha, e);
        w_a = scale1(w_a, e);
        w_0 = scale1(w_0, e);
        *back = scale1(1.0, -e);
    }
    double beta = (alpha - w_a) - w_0;
    double sq = sqrt(beta * beta + 4.0 * alpha * w_0);
    int positive = beta >= 0.0;
    *root = positive ? 0.5 * (beta + sq) : 0.5 * (sq - beta);
    /* the other root from the product mu_pos mu_neg = -alpha w_0 */
    if (other)
        *other = (alpha * w_0) / *root;
    return positive;
}

/* The root formed without cancellation beyond the one in beta = alpha - w_a
 * - w_0: returns 1 with *root = mu_pos if beta >= 0, else 0 with *root = -mu_neg. */
static int two_pole_stable_root(double alpha, double w_a, double w_0, double *root)
{
    double back;
    int positive = two_pole_scaled_roots(alpha, w_a, w_0, root, NULL, &back);
    *root *= back;
    return positive;
}

/* Both roots: the stable one, and the other from the product mu_pos mu_neg =
 * -alpha w_0. */
static void two_pole_roots(double alpha, double w_a, double w_0, double *mu_pos, double *mu_neg)
{
    double root, other, back;
    if (two_pole_scaled_roots(alpha, w_a, w_0, &root, &other, &back)) {
        *mu_pos = back * root;
        *mu_neg = -(back * other);
    } else {
        *mu_neg = -(back * root);
        *mu_pos = back * other;
    }
    if (*mu_pos > alpha)
        *mu_pos = alpha;
}

/* A model root kept inside the open bracket (0, gap): unreachable for weights
 * >= FFE_NEGLIGIBLE_SQUARE, any point inside the bracket (proofs/secular.md, S-5). */
static double inside_bracket(double s, double gap)
{
    if (!(s > 0.0))
        s = 0x1p-1000 * gap; /* a point inside (proofs/secular.md, S-5) */
    if (!(s < gap))
        s = gap * (1.0 - 0x1p-53); /* the bracket is open (proofs/secular.md, S-5) */
    return s;
}

/*
 * The root s in (0, gap) of c + w_near/s - w_other/(gap - s) = 0, for
 * w_near, w_other > 0 and gap > 0 (the left side decreases from +inf to -inf).
 * Multiplying by s (gap - s) > 0 gives -c s^2 + b s + w_near gap = 0 with
 * b = c gap - w_near - w_other; the root is taken in the form that adds
 * quantities of equal sign (proofs/secular.md, S-5).
 */
static double two_pole_model_root(double c, double w_near, double w_other, double gap)
{
    /* s is homogeneous of degree 1 in (w_near, w_other, gap) for fixed c
     * (S-7b): data that small (the root mu2 of a thin ellipse, in a bracket
     * of width alpha2 < 2^-450) are scaled up by a power of two, exactly, so
     * that b^2 and c w_near gap cannot underflow; the root is scaled back. */
    double big = vec3_max2(gap, vec3_max2(w_near, w_other));
    if (big < two_pole_rescale_below) {
        int e = scale_exponent(big);
        return scale1(two_pole_model_root(c, scale1(w_near, e), scale1(w_other, e),
                                          scale1(gap, e)), -e);
    }
    double b = c * gap - w_near - w_other;
    double disc = b * b + 4.0 * c * w_near * gap;
    double sq = disc > 0.0 ? sqrt(disc) : 0.0;
    double s;
    if (b > 0.0)
        s = (b + sq) / (2.0 * c); /* b > 0 implies c > 0 here (S-5) */
    else
        s = (2.0 * w_near * gap) / (sq - b);
    return inside_bracket(s, gap);
}

/*
 * The same model root as a correction of the iterate (S-5b): for the model
 * g(s) = c + w_near/s - w_other/(gap - s) at the iterate s = near_dist
 * (other_dist = gap - s, both > 0) with g(s) = value, the step delta with
 * g(s + delta) = 0 and s + delta in (0, gap). Multiplied by (s + delta)
 * (other_dist - delta) > 0 the equation is -c delta^2 + beta delta + F = 0,
 * beta = c (other_dist - near_dist) - w_near - w_other, F = near_dist
 * other_dist value: the root of two_pole_model_root shifted by s, taken in
 * the form that adds quantities of equal sign. A small step is formed to a
 * few ulp of itself, so that the new iterate is within about half an ulp of
 * the model's root (two_pole_model_root forms the root itself, to a few ulp
 * of it). Returns the new iterate s + delta, kept inside (0, gap) as
 * two_pole_model_root keeps its root; or, for a step that removes more than
 * half of s, two_pole_model_root's root.
 */
static double two_pole_model_step(double c, double w_near, double w_other, double near_dist,
                                  double other_dist, double value, double gap)
{
    /* homogeneous of degree 1 in (w_near, w_other, near_dist, other_dist,
     * gap) for fixed c and value (S-7b): rescaled below the same threshold */
    double big = vec3_max2(gap, vec3_max2(w_near, w_other));
    if (big < two_pole_rescale_below) {
        int e = scale_exponent(big);
        return scale1(two_pole_model_step(c, scale1(w_near, e), scale1(w_other, e),
                                          scale1(near_dist, e), scale1(other_dist, e), value,
                                          scale1(gap, e)), -e);
    }
    double beta = c * (other_dist - near_dist) - w_near - w_other;
    double big_f = (near_dist * other_dist) * value;
    double disc = beta * beta + 4.0 * c * big_f;
    double sq = disc > 0.0 ? sqrt(disc) : 0.0;
    double delta = beta > 0.0 ? (beta + sq) / (2.0 * c) : (2.0 * big_f) / (sq - beta);
    /* a step that takes away more than half the distance to the origin pole
     * would cancel in near_dist + delta (the model's root 1e-100 from the
     * pole seen from 1e-4: all of it lost); there the root itself is formed,
     * by two_pole_model_root (S-5b) */
    if (delta < -0.5 * near_dist)
        return two_pole_model_root(c, w_near, w_other, gap);
    return inside_bracket(near_dist + delta, gap);
}

/* Pole differences d_i - d_j for the poles d = (alpha1, alpha2, 0), each
 * known to a few ulp (gap = alpha1 - alpha2 is computed by the caller). */
typedef struct pole_table {
    double diff[3][3];
} pole_table;

static void pole_table_init(const ffei_local_problem *p, pole_table *t)
{
    t->diff[0][0] = 0.0;       t->diff[0][1] = p->gap;     t->diff[0][2] = p->alpha1;
    t->diff[1][0] = -p->gap;   t->diff[1][1] = 0.0;        t->diff[1][2] = p->alpha2;
    t->diff[2][0] = -p->alpha1; t->diff[2][1] = -p->alpha2; t->diff[2][2] = 0.0;
}

/* The state of one root's iteration (S-5), so that the two roots of the
 * generic case can be iterated in lockstep: their dependency chains are
 * independent and overlap in the processor. */
typedef struct secular_iteration {
    const double *w;
    int lo, hi, far, origin, done, steps;
    double gap, pole[3], tau, lower, upper;
    double k_lo, k_hi; /* the pole ratios of the far term's expansion (S-5a) */
    double unrefined; /* s = |tau| of the start before its refinement (S-5a) */
} secular_iteration;

/*
 * The far term t_far = w_far/u_far (u_i = d_i - mu at the iterate) expanded on
 * the two bracketing poles to second order (proofs/secular.md, S-5a): the
 * weights beta_lo = w_far q_lo^3 k_lo and beta_hi = w_far q_hi^3 k_hi, q_i =
 * u_i / u_far, k_lo = (d_hi - d_far)/gap, k_hi = (d_far - d_lo)/gap, both > 0
 * in the bracket, so that c + (w_lo + beta_lo)/u_lo + (w_hi + beta_hi)/u_hi
 * matches the far term's value, slope and curvature: the model's root
 * converges cubically. m_i = k_i q_i^2 is the ratio of the term beta_i/u_i to
 * t_far. Returns 0 (nothing written) unless |m_lo| + |m_hi| <=
 * FFE_SECULAR_EXPANSION_MAX and the weights are finite: where the far pole is
 * much nearer the iterate than the opposite bracketing pole (a thin
 * ellipse's mu1 just above alpha2), the expansion's terms would be many
 * times the far term and the model's constant would cancel them away; the
 * caller then takes the first-order model of S-5.
 */
static int far_expansion(const secular_iteration *it, double w_far, double u_lo, double u_hi,
                         double r_far, double *beta_lo, double *beta_hi, double *m_lo,
                         double *m_hi)
{
    double q_lo = u_lo * r_far, q_hi = u_hi * r_far;
    double ml = it->k_lo * (q_lo * q_lo), mh = it->k_hi * (q_hi * q_hi);
    double b_lo = (w_far * q_lo) * ml, b_hi = (w_far * q_hi) * mh;
    if (!(fabs(ml) + fabs(mh) <= FFE_SECULAR_EXPANSION_MAX && b_lo + b_hi <= DBL_MAX))
        return 0;
    *beta_lo = b_lo;
    *beta_hi = b_hi;
    *m_lo = ml;
    *m_hi = mh;
    return 1;
}

/*
 * The root of f between the poles with indices lo and hi (d_lo < d_hi); far is
 * the third pole. Weights w are x^2, y^2, z^2, all > 0.
 */
static void secular_start(const pole_table *pt, const double w[3], int lo, int hi, int far,
                          secular_iteration *it)
{
    double gap = pt->diff[hi][lo];
    double half = 0.5 * gap;
    /* Which pole is nearer: the sign of f at the midpoint (f decreases).
     * Near the midpoint either pole is a good origin (both are gap/2 away),
     * so the rounding of this sign test does not matter. */
    double far_term = w[far] / (pt->diff[far][lo] - half);
    double f_mid = 1.0 + (w[lo] - w[hi]) * (1.0 / half) - far_term;
    int origin = f_mid >= 0.0 ? hi : lo;
    double sgn = origin == lo ? 1.0 : -1.0; /* tau = sgn * s, s in (0, gap) */
    for (int i = 0; i < 3; ++i)
        it->pole[i] = pt->diff[i][origin];
    /* Start (S-5): the far term frozen at the midpoint (the same term as
     * above: pole[far] - sgn half = diff[far][lo] - half for either origin),
     * the two bracketing terms exact. */
    double c0 = 1.0 - far_term;
    double s = origin == lo ? two_pole_model_root(c0, w[lo], w[hi], gap)
                            : two_pole_model_root(-c0, w[hi], w[lo], gap);
    it->w = w;
    it->lo = lo; it->hi = hi; it->far = far; it->origin = origin;
    it->gap = gap;
    it->k_lo = pt->diff[hi][far] / gap;
    it->k_hi = pt->diff[far][lo] / gap;
    /* Refinement (S-5a): the far term evaluated once at that start (one
     * division) and expanded to second order on the bracketing poles; the
     * model's constant needs no residual, c = 1 - t_far (1 - k_lo q_lo^2 -
     * k_hi q_hi^2), since the bracketing terms are exact in the model. No
     * stopping test here: the start is not a root to the stopping rule's
     * precision (the first test comes after the first step). */
    double tau0 = sgn * s;
    double u_lo = it->pole[lo] - tau0, u_hi = it->pole[hi] - tau0;
    double r_far = 1.0 / (it->pole[far] - tau0);
    double beta_lo, beta_hi, m_lo, m_hi;
    it->unrefined = s;
    if (far_expansion(it, w[far], u_lo, u_hi, r_far, &beta_lo, &beta_hi, &m_lo, &m_hi)) {
        double c1 = 1.0 - (w[far] * r_far) * ((1.0 - m_lo) - m_hi);
        s = origin == lo ? two_pole_model_root(c1, w[lo] + beta_lo, w[hi] + beta_hi, gap)
                         : two_pole_model_root(-c1, w[hi] + beta_hi, w[lo] + beta_lo, gap);
    }
    it->tau = sgn * s;
    it->lower = origin == lo ? 0.0 : -gap; /* open bracket (lower, upper) */
    it->upper = origin == lo ? gap : 0.0;
    it->done = 0;
    it->steps = 0;
}

/* One evaluation and, unless converged, one model step. */
static void secular_step(secular_iteration *it)
{
    const double *w = it->w;
    int lo = it->lo, hi = it->hi, far = it->far;
    double tau = it->tau, u[3], r[3], t[3];
    for (int i = 0; i < 3; ++i) {
        u[i] = it->pole[i] - tau;
        r[i] = 1.0 / u[i]; /* three independent divisions */
        t[i] = w[i] * r[i];
    }
    double abs_sum = fabs(t[0]) + fabs(t[1]) + fabs(t[2]);
    double f = 1.0 - (t[0] + t[1] + t[2]);
    if (fabs(f) <= secular_residual_bound * (1.0 + abs_sum)
        || ++it->steps >= SECULAR_MAX_ITERATIONS) {
        it->done = 1;
        return;
    }
    if (f > 0.0)
        it->lower = tau;
    else
        it->upper = tau;
    /* Rational model matching f, f' and f'' at tau (S-5a): the bracketing
     * terms exact, the far term expanded on their poles to second order;
     * where far_expansion declines, the model of S-5 (f and f' matched: the
     * far term lumped into the pole on its side, of equal derivative). */
    double b_lo, b_hi, beta_lo, beta_hi, m_lo, m_hi;
    if (far_expansion(it, w[far], u[lo], u[hi], r[far], &beta_lo, &beta_hi, &m_lo, &m_hi)) {
        b_lo = -(w[lo] + beta_lo);
        b_hi = -(w[hi] + beta_hi);
    } else if (far == 2) {
        b_hi = -w[hi];
        b_lo = -(w[lo] + t[far] * (u[lo] * u[lo]) * r[far]);
    } else {
        b_lo = -w[lo];
        b_hi = -(w[hi] + t[far] * (u[hi] * u[hi]) * r[far]);
    }
    double cm = f - b_lo * r[lo] - b_hi * r[hi];
    /* the model's root as a correction of tau (S-5b); the distances to the
     * bracketing poles are |u_lo| and |u_hi| */
    double next = it->origin == lo
                      ? two_pole_model_step(cm, -b_lo, -b_hi, -u[lo], u[hi], f, it->gap)
                      : -two_pole_model_step(-cm, -b_hi, -b_lo, u[hi], -u[lo], -f, it->gap);
    if (!(next > it->lower && next < it->upper))
        next = 0.5 * (it->lower + it->upper);
    if (next == tau)
        it->done = 1;
    it->tau = next;
}

static void set3(double v[3], double a, double b, double c)
{
    v[0] = a; v[1] = b; v[2] = c;
}

/* x m/(alpha + m) = x/(1 + alpha/m): the scaled eigenvector component of the
 * negative eigenvalue -m (S-4); defined for m in [0, inf] without NaN. */
static double neg_component(double coord, double alpha, double m)
{
    return coord / (1.0 + alpha / m);
}

/* Cone with observer off the plane: finish from dir, major and the tangents.
 * Far outside the documented range (size/distance below ~1e-60) products of
 * the scaled quantities can underflow; dir then falls back to the direction
 * of the center, which is what it tends to. */
static void finish_cone(ffei_local_cone *out, const ffei_local_problem *p, double tan_major,
                        double tan_minor)
{
    if (tan_minor > tan_major)
        tan_minor = tan_major;
    out->tan_major = tan_major;
    out->tan_minor = tan_minor;
    /* equal computed tangents make a circular cone, unless both rounded to 0
     * (a cone below the underflow threshold: generic, S-12b) */
    out->kind = tan_major == tan_minor && tan_major > 0.0 ? FFE_KIND_CIRCULAR_CONE
                                                          : FFE_KIND_GENERIC;
    if (!(p->want & FFEI_WANT_VECTORS))
        return;
    /* dir and major are left unnormalized: to_world (ffe.c) normalizes and
     * orthogonalizes once, in world coordinates, and falls back to the
     * canonical major when nothing of major is left. Only a squared norm
     * outside the safe range, or a non-finite dir, is handled here. */
    if (vec3_norm2_in_range(out->dir) == 0.0) { /* zero or not finite: toward the center */
        set3(out->dir, p->x, p->y, p->z);
        vec3_normalize(out->dir);
    }
    if (tan_major == tan_minor)
        set3(out->major, 1.0, 0.0, 0.0); /* the canonical major: e1, projected by to_world */
}

/* The side of the plane the in-plane limits are taken from, in the local
 * frame: the documented limit z -> 0+ of the world normal axis_x x axis_y
 * (README, Kinds), which is -e3 in a frame whose principal order swapped the
 * axes (ffe.c); the observer's own side for a nonzero height. */
static double in_plane_side(const ffei_local_problem *p)
{
    if (p->z != 0.0)
        return p->z < 0.0 ? -1.0 : 1.0;
    return p->normal_side;
}

/*
 * num[0] ... num[nn-1] / (den[0] ... den[nd-1]) for positive finite factors,
 * with the exponent carried apart (frexp) and applied once at the end
 * (proofs/secular.md, S-13e): one rounding per factor and the final one, no
 * intermediate underflow or overflow. For the near-plane tangents of S-10,
 * whose plain products underflow where the height and the ellipse are far
 * below the scene's scale.
 */
static double exponent_apart(const double *num, int nn, const double *den, int nd)
{
    double m = 1.0;
    int e = 0, k;
    for (int i = 0; i < nn; ++i) {
        m *= frexp(num[i], &k);
        e += k;
    }
    for (int i = 0; i < nd; ++i) {
        m /= frexp(den[i], &k);
        e -= k;
    }
    return ldexp(m, e);
}

/* A positive number as m 2^e, m in [1/2, 1) (0 as 0 with e = 0): products
 * and sums of such numbers without underflow (S-13f). */
typedef struct xexp {
    double m;
    int e;
} xexp;

static xexp xexp_of(double v)
{
    xexp r;
    r.m = frexp(fabs(v), &r.e);
    return r;
}

static xexp xexp_mul(xexp a, xexp b)
{
    xexp r;
    r.m = frexp(a.m * b.m, &r.e);
    r.e += a.e + b.e;
    return r;
}

/* hypot(a, b) */
static xexp xexp_hypot(xexp a, xexp b)
{
    if (a.m == 0.0)
        return b;
    if (b.m == 0.0)
        return a;
    int top = a.e > b.e ? a.e : b.e;
    double h = hypot(ldexp(a.m, a.e - top), ldexp(b.m, b.e - top));
    xexp r;
    r.m = frexp(h, &r.e);
    r.e += top;
    return r;
}

/* log2 of a positive number, -inf for 0 */
static double xexp_log2(xexp a)
{
    return a.m == 0.0 ? -INFINITY : log2(a.m) + a.e;
}

/*
 * Near the rim, off the plane (proofs/secular.md, S-13f): a height below the
 * underflow of z^2 (S-10) that is not small against the distance to the rim,
 * i.e. (|z| Q / |rim|)^2 > 2^-110 with Q = hypot(x alpha2, y alpha1) (the
 * half-gradient of the rim measure). The two small roots are those of
 * Q^2 mu^2 - rim alpha1 alpha2 mu - z^2 (alpha1 alpha2)^2 = 0, mu1 is B's
 * positive eigenvalue, and the tangents follow from S-1 with the exponents
 * carried apart. Returns 0, doing nothing, where S-10's expansion holds.
 */
static int solve_near_rim(const ffei_local_problem *p, ffei_local_cone *out)
{
    double x = p->x, y = p->y, az = fabs(p->z);
    xexp a1 = xexp_mul(xexp_of(p->l1), xexp_of(p->l1)), a2 = xexp_mul(xexp_of(p->l2), xexp_of(p->l2));
    xexp qx = xexp_mul(xexp_of(x), a2), qy = xexp_mul(xexp_of(y), a1);
    xexp q = xexp_hypot(qx, qy), qz = xexp_mul(q, xexp_of(az));
    xexp r = xexp_mul(xexp_of(p->rim_root), xexp_of(p->rim_root)); /* |rim| */
    if (q.m == 0.0 || 2.0 * (xexp_log2(qz) - xexp_log2(r)) <= -FFE_NEAR_RIM_LOG2)
        return 0; /* S-10 holds: (|z| Q/|rim|)^2 <= 2^-110 */
    /* A = (rim + D)/2, B = (D - rim)/2, D = hypot(rim, 2 Q |z|), on the common scale 2^top */
    int top = r.m == 0.0 || qz.e > r.e ? qz.e : r.e;
    double rs = p->rim < 0.0 ? -ldexp(r.m, r.e - top) : ldexp(r.m, r.e - top);
    double qs = ldexp(qz.m, qz.e - top);
    double d = hypot(rs, 2.0 * qs);
    double big = rs >= 0.0 ? 0.5 * (rs + d) : 0.5 * (d - rs); /* A or B without cancellation */
    double small = (qs * qs) / big;                             /* A B = (Q |z|)^2 */
    double root_a = rs >= 0.0 ? big : small, root_b = rs >= 0.0 ? small : big;
    /* mu1: B's positive eigenvalue; its trace without cancellation at the rim */
    double ax = fabs(x), ay = fabs(y);
    double tr = (p->l1 - ax) * (p->l1 + ax) + (p->l2 - ay) * (p->l2 + ay);
    double mu1 = 0.5 * (tr + sqrt(tr * tr - 4.0 * p->rim));
    /* tan_minor = sqrt(A/B); tan_major = Q sqrt(mu1) / (l1 l2 sqrt(B 2^top)) */
    double tan_minor = sqrt(root_a / root_b);
    int odd = top & 1;
    double b_even = odd ? 2.0 * root_b : root_b;
    int half = (top - odd) / 2;
    double num[] = {ldexp(q.m, 0), sqrt(mu1)}, den[] = {p->l1, p->l2, sqrt(b_even)};
    double t = exponent_apart(num, 2, den, 3);
    int te;
    double tm = frexp(t, &te);
    double tan_major = ldexp(tm, te + q.e - half);
    if (!(tan_major > 0.0) || !isfinite(tan_major) || !(tan_minor > 0.0))
        return 0;
    if (tan_minor > tan_major)
        tan_minor = tan_major;
    /* dir ~ (x alpha2, y alpha1, sign(z) Q (Q |z| / B)) / Q (S-4 at mu3) */
    xexp qinv = q;
    qinv.e = -q.e;
    qinv.m = 1.0 / q.m;
    double dx = x < 0.0 ? -1.0 : 1.0, dy = y < 0.0 ? -1.0 : 1.0;
    xexp rx = xexp_mul(qx, qinv), ry = xexp_mul(qy, qinv);
    set3(out->dir, x == 0.0 ? 0.0 : dx * ldexp(rx.m, rx.e), y == 0.0 ? 0.0 : dy * ldexp(ry.m, ry.e),
         (p->z < 0.0 ? -1.0 : 1.0) * (qs / root_b));
    set3(out->major, -out->dir[1], out->dir[0], 0.0);
    if (!vec3_normalize(out->major))
        set3(out->major, 1.0, 0.0, 0.0);
    finish_cone(out, p, tan_major, tan_minor);
    return 1;
}

static void solve_in_plane(const ffei_local_problem *p, ffei_local_cone *out)
{
    if (p->z != 0.0 && solve_near_rim(p, out))
        return; /* S-13f */
    double a1 = p->alpha1, a2 = p->alpha2, x = p->x, y = p->y;
    if (p->rim < 0.0) {
        /* edge_on (S-8): the block B = diag(a1, a2) - (x, y)(x, y)^T has
         * det B = rim < 0; mu_pos mu_neg = rim. */
        double g = p->rim;
        double tr = (a1 + a2) - (x * x + y * y);
        double sq = sqrt(tr * tr - 4.0 * g);
        double mu_pos, mu_neg;
        if (tr >= 0.0) {
            mu_pos = 0.5 * (tr + sq);
            mu_neg = g / mu_pos;
        } else {
            mu_neg = 0.5 * (tr - sq);
            mu_pos = g / mu_neg;
        }
        double m = -mu_neg;
        set3(out->dir, neg_component(x, a1, m), neg_component(y, a2, m), 0.0);
        if (!vec3_normalize(out->dir)) { /* underflow far outside the range: toward the center */
            set3(out->dir, x, y, 0.0);
            vec3_normalize(out->dir);
        }
        set3(out->major, -out->dir[1], out->dir[0], 0.0);
        out->kind = FFE_KIND_EDGE_ON;
        out->tan_major = mu_pos / p->rim_root; /* sqrt(-rim), S-8a */
        out->tan_minor = 0.0;
        if (p->z != 0.0) {
            /* a height below the underflow threshold of z^2 (S-10): the edge-on
             * cone to relative O(z^2), with tan_minor to first order,
             * |z| l1 l2 sqrt(mu_pos) / (-rim) */
            double t2 = (fabs(p->z) * p->l1) * (p->l2 * (sqrt(mu_pos) / -g));
            if (!(t2 >= FFE_NORMAL_MIN) && isfinite(out->tan_major) && negligible_but_nonzero(p)) {
                /* the product underflowed (S-13e): with the exponent apart, and
                 * -rim = rim_root^2 (also for S-8a's sentinel); a cone off the
                 * plane is generic even where tan_minor rounds to 0 */
                double num[] = {fabs(p->z), p->l1, p->l2, sqrt(mu_pos)};
                double den[] = {p->rim_root, p->rim_root};
                t2 = exponent_apart(num, (int)(sizeof num / sizeof num[0]), den, 2);
                out->kind = FFE_KIND_GENERIC;
            }
            if (t2 > 0.0 && isfinite(out->tan_major)) { /* (an infinite wedge stays edge_on) */
                /* equal after the clamp: circular, never generic (the kind table) */
                out->kind = t2 < out->tan_major ? FFE_KIND_GENERIC : FFE_KIND_CIRCULAR_CONE;
                out->tan_minor = t2 < out->tan_major ? t2 : out->tan_major;
            }
        }
    } else if (p->rim > 0.0) {
        /* observer_inside: the limit z -> 0+ (S-8): dir = e3, the principal
         * directions are the eigenvectors of B. */
        double b11 = a1 - x * x, b22 = a2 - y * y, b12 = -x * y;
        double h = 0.5 * (b11 - b22), hyp = hypot(h, b12);
        double v0, v1;
        sym2_top_eigenvector(h, b12, hyp, &v0, &v1);
        set3(out->dir, 0.0, 0.0, in_plane_side(p));
        set3(out->major, v0, v1, 0.0);
        vec3_normalize(out->major);
        out->kind = FFE_KIND_OBSERVER_INSIDE;
        out->tan_major = INFINITY;
        out->tan_minor = INFINITY;
        if (p->z != 0.0) {
            /* a height below the underflow threshold of z^2 (S-10): to relative
             * O(z^2), tan_i = sqrt(mu_i^B rim) / (l1 l2 |z|) with mu_1^B >= mu_2^B
             * the eigenvalues of B (mu_1^B mu_2^B = rim) */
            double mu1b = 0.5 * (b11 + b22) + hyp, mu2b = p->rim / mu1b;
            double den_lz = (p->l1 * p->l2) * fabs(p->z);
            double s = p->rim_root / den_lz;
            double t1 = sqrt(mu1b) * s, t2 = sqrt(mu2b) * s;
            if (!(den_lz >= FFE_NORMAL_MIN) && negligible_but_nonzero(p)) {
                /* l1 l2 |z| underflowed (S-13e): the exponent apart */
                double num1[] = {sqrt(mu1b), p->rim_root}, num2[] = {sqrt(mu2b), p->rim_root};
                double den[] = {p->l1, p->l2, fabs(p->z)};
                t1 = exponent_apart(num1, 2, den, 3);
                t2 = exponent_apart(num2, 2, den, 3);
            }
            if (isfinite(t1) && t2 > 0.0) {
                out->kind = t2 < t1 ? FFE_KIND_GENERIC : FFE_KIND_CIRCULAR_CONE; /* t2 >= t1: clamped */
                out->tan_major = t1;
                out->tan_minor = t2 < t1 ? t2 : t1;
            }
        }
    } else {
        /* observer_on_rim (S-8): the limit cone is the quarter-space lune of
         * dihedral angle pi/2 bisected by (n_in + e3)/sqrt 2, tangents (inf, 1). */
        double n[3] = {-x * a2, -y * a1, 0.0};
        if (!vec3_normalize(n))
            set3(n, 1.0, 0.0, 0.0);
        set3(out->dir, n[0], n[1], in_plane_side(p));
        vec3_normalize(out->dir);
        set3(out->major, -n[1], n[0], 0.0);
        out->kind = FFE_KIND_OBSERVER_ON_RIM;
        out->tan_major = INFINITY;
        out->tan_minor = 1.0;
    }
}

/* proofs/secular.md, S-12a: below this ratio r = alpha2 (1 + x^2/gap) /
 * (y^2 + z^2) the thin-ellipse form of mu2 is within r / (1 - r) < 2^-109.9
 * relative of the root. */
static const double thin_ratio_bound = FFE_THIN_RATIO_BOUND;

/*
 * Below this half-length (after scaling, so the distance is at least 1/2) the
 * ellipse is solved in closed form as the projection onto the plane orthogonal
 * to the center (proofs/secular.md, S-11): the model error is below 1.51 eta,
 * eta = l1^2 / (d^2 - l1^2) < 2^-57.9, under 0.04 ulp of the tangents.
 */
static const double far_field_threshold = FFE_FAR_FIELD_THRESHOLD;

/*
 * The far field on its own scale (proofs/secular.md, S-13b), for the inputs
 * where a square was negligible at the scene's scale (a height or a
 * coordinate far below the distance): with sigma = hypot(y, z) (not
 * squared), (y^, z^) = (y, z)/sigma and t = max(rho, sigma), N/t^2 has
 * entries (rho/t)^2 z^2 d^2, (rho/t)^2 x d y^ z^ and (sigma/t)^2 + (rho/t)^2
 * x^2 y^2, at most about 1, so lambda_1(N) = t^2 lambda_1(N/t^2) is formed
 * without underflow; every tangent is then a product whose partial products
 * stay within a factor 4 of the result.
 */
static void solve_far_field_own_scale(const ffei_local_problem *p, ffei_local_cone *out)
{
    double x = p->x, y = p->y, z = p->z, az = fabs(z);
    double rho = p->l2 / p->l1, sigma = hypot(y, z);
    double yn = y / sigma, zn = z / sigma, t = vec3_max2(rho, sigma);
    double rt = rho / t, st = sigma / t, r2 = rt * rt;
    double d = sqrt(x * x + sigma * sigma); /* in [1/2, 2] in the far field */
    double n11 = r2 * (zn * zn) * (d * d);
    double n12 = r2 * (x * yn) * (zn * d);
    double n22 = st * st + r2 * (x * yn) * (x * yn);
    double h = 0.5 * (n11 - n22), hyp = hypot(h, n12);
    double root = sqrt(0.5 * (n11 + n22) + hyp); /* sqrt(lambda_1(N)) / t */
    double tan_major = (p->l1 / (d * d)) * t * root;
    double tan_minor = ((p->l2 / t) / root) * (az / d);
    if (p->want & FFEI_WANT_VECTORS) {
        set3(out->dir, x, y, z);
        double v0, v1;
        sym2_top_eigenvector(h, n12, hyp, &v0, &v1);
        /* S-11's major times sigma: p = (0, z^, -y^), q = (-sigma, x y^, x z^)/d */
        set3(out->major, -sigma * (v1 / d), zn * v0 + x * yn * (v1 / d),
             -yn * v0 + x * zn * (v1 / d));
    }
    finish_cone(out, p, tan_major, tan_minor);
}

/*
 * The far field in the plane (proofs/secular.md, S-13d): z = 0, l1 <= 2^-30
 * after scaling (so the distance d >= 1/2), for the inputs where a square
 * was negligible at the scene's scale. The observer is outside, exactly
 * (rim = l2^2 (l1^2 - x^2) - (y l1)^2 < 0 whenever d > l1), so the kind is
 * edge_on, and tan_major = hypot(x l2, y l1) / d^2 to within a relative
 * 2^-57, formed as (l1/d^2) hypot(x (l2/l1), y) (or (|x|/d^2) l2 for
 * y = 0) without the squares of l1 and l2, which underflow here.
 */
static void solve_far_in_plane(const ffei_local_problem *p, ffei_local_cone *out)
{
    double x = p->x, y = p->y, d2 = x * x + y * y;
    out->kind = FFE_KIND_EDGE_ON;
    out->tan_minor = 0.0;
    out->tan_major = y == 0.0 ? (fabs(x) / d2) * p->l2
                              : (p->l1 / d2) * hypot(x * (p->l2 / p->l1), y);
    set3(out->dir, x, y, 0.0);
    vec3_normalize(out->dir);
    set3(out->major, -out->dir[1], out->dir[0], 0.0);
}

/* The far field (S-11): tangents from the 2x2 matrix N of the projected axes
 * in the basis p = (0, z, -y)/sqrt(s), q = w x p; dir = c/|c|; major from the
 * eigenvector of N. No l1^2 is formed: accurate for any size/distance. */
static void solve_far_field(const ffei_local_problem *p, ffei_local_cone *out)
{
    if (negligible_but_nonzero(p)) {
        solve_far_field_own_scale(p, out);
        return;
    }
    double x = p->x, y = p->y, z = p->z, az = fabs(z);
    double rho = p->l2 / p->l1, r2 = rho * rho;
    double s = y * y + z * z;                 /* > 0: z^2 >= FFE_NEGLIGIBLE_SQUARE */
    double d2 = x * x + s, d = sqrt(d2);      /* d >= 1/2 in the far field */
    double n11 = r2 * (z * z) * (d2 / s);
    double n12 = r2 * (x * y) * (z * d / s);
    double n22 = s + r2 * (x * y) * (x * y / s);
    double h = 0.5 * (n11 - n22), hyp = hypot(h, n12);
    double lambda1 = 0.5 * (n11 + n22) + hyp;
    double root = sqrt(lambda1);
    double tan_major = p->l1 * root / d2;
    double tan_minor = (p->l2 * (az / d)) / root;
    if (p->want & FFEI_WANT_VECTORS) {
        set3(out->dir, x, y, z);
        /* eigenvector (v0, v1) of N for lambda1, in the stable form */
        double v0, v1;
        sym2_top_eigenvector(h, n12, hyp, &v0, &v1);
        double rs = sqrt(s), pa = v0 / rs, qa = v1 / (d * rs);
        set3(out->major, -s * qa, z * pa + x * y * qa, -y * pa + x * z * qa);
    }
    finish_cone(out, p, tan_major, tan_minor);
}

/*
 * The segment's values on its own scale (proofs/secular.md, S-13a), for the
 * inputs where a square was negligible at the scene's scale: the segment's
 * cone depends on (y, z) only through rho = hypot(y, z), formed without
 * squaring, and its two-pole problem (alpha1, x^2, rho^2) is homogeneous, so
 * (l1, x, rho) are scaled by the power of two that brings their largest into
 * [1/2, 1). tan_major = mu_pos/(l1 rho) is formed from the stable root alone
 * (= l1 rho/m when the stable root is m = -mu_neg), so that rho^2 and alpha1
 * rho^2 are not needed where they underflow.
 */
static void solve_segment_own_scale(const ffei_local_problem *p, ffei_local_cone *out)
{
    double rho = hypot(p->y, p->z);
    int e = scale_exponent(vec3_max2(p->l1, vec3_max2(fabs(p->x), rho)));
    double l1 = scale1(p->l1, e), x = scale1(p->x, e), r = scale1(rho, e);
    double y = scale1(p->y, e), z = scale1(p->z, e), a1 = l1 * l1;
    double root, back, ratio, sqrt_mu_pos;
    if (r == 0.0) {
        /* rho underflowed in the scaling (e < 0): on the segment's line to
         * within the underflow, as solve_segment_values' line case */
        int beyond = fabs(x) > l1;
        set3(out->dir, beyond ? (x > 0.0 ? 1.0 : -1.0) : 0.0, beyond ? 0.0 : 1.0, 0.0);
        set3(out->major, beyond ? 0.0 : 1.0, beyond ? 1.0 : 0.0, 0.0);
        out->tan_major = beyond ? 0.0 : INFINITY;
        return;
    }
    if (two_pole_scaled_roots(a1, x * x, r * r, &root, NULL, &back)) {
        double mu_pos = root < a1 ? root : a1;
        out->tan_major = (mu_pos / l1) / r;
        ratio = (mu_pos / r) / r; /* alpha1 / m = mu_pos / rho^2 (S-7) */
        sqrt_mu_pos = sqrt(mu_pos);
    } else {
        out->tan_major = (l1 / root) * r;
        ratio = a1 / root;
        sqrt_mu_pos = l1 * (r / sqrt(root)); /* mu_pos = alpha1 rho^2 / m */
    }
    set3(out->dir, x / (1.0 + ratio), y, z);
    if (!vec3_normalize(out->dir)) {
        /* the scaled components underflowed (a scale 2^e < 1 on subnormal
         * coordinates): toward the center, from the unscaled ones */
        set3(out->dir, p->x, p->y, p->z);
        if (!vec3_normalize(out->dir))
            set3(out->dir, 0.0, 1.0, 0.0);
    }
    set3(out->major, 1.0, 0.0, 0.0);
    if (!orthogonal_part(out->major, out->dir))
        canonical_major(out->dir, out->major);
    if (p->l2 > 0.0 && z != 0.0) {
        /* S-12's first-order tan_minor, (l2 / l1) (|z| / rho^2) sqrt(mu_pos),
         * of degree 0 in the scaled quantities */
        double t2 = (p->l2 / p->l1) * ((fabs(z) / r) / r) * sqrt_mu_pos;
        if (t2 > 0.0) {
            out->kind = t2 < out->tan_major ? FFE_KIND_GENERIC : FFE_KIND_CIRCULAR_CONE;
            out->tan_minor = t2 < out->tan_major ? t2 : out->tan_major;
        }
    }
}

static void solve_segment_values(const ffei_local_problem *p, ffei_local_cone *out)
{
    double a1 = p->alpha1, x = p->x, y = p->y, z = p->z;
    double rho2 = y * y + z * z;
    out->kind = FFE_KIND_SEGMENT;
    out->tan_minor = 0.0;
    if (y == 0.0 && z == 0.0) {
        /* Observer on the segment's line (rho2 = 0 from underflow is not:
         * solve_segment_own_scale, S-13a). */
        if (fabs(x) > p->l1) {
            set3(out->dir, x > 0.0 ? 1.0 : -1.0, 0.0, 0.0);
            set3(out->major, 0.0, 1.0, 0.0);
            out->tan_major = 0.0;
        } else {
            set3(out->dir, 0.0, 1.0, 0.0);
            set3(out->major, 1.0, 0.0, 0.0);
            out->tan_major = INFINITY;
        }
        return;
    }
    if (negligible_but_nonzero(p)) {
        solve_segment_own_scale(p, out);
        return;
    }
    double mu_pos, mu_neg;
    two_pole_roots(a1, x * x, rho2, &mu_pos, &mu_neg);
    double m = -mu_neg;
    set3(out->dir, neg_component(x, a1, m), y, z);
    if (!vec3_normalize(out->dir)) {
        set3(out->dir, x, y, z);
        vec3_normalize(out->dir);
    }
    set3(out->major, 1.0, 0.0, 0.0);
    if (!orthogonal_part(out->major, out->dir))
        canonical_major(out->dir, out->major);
    out->tan_major = (mu_pos / p->l1) / sqrt(rho2);
    if (p->l2 > 0.0 && z != 0.0) {
        /* a thin ellipse whose alpha2 = l2^2 underflowed (S-12): to first
         * order in alpha2, mu2 = alpha2 z^2 / (y^2 + z^2), so
         * tan_minor = (l2 / l1) (|z| / (y^2 + z^2)) sqrt(mu_pos) */
        double t2 = (p->l2 / p->l1) * (fabs(z) / rho2) * sqrt(mu_pos);
        if (t2 > 0.0) {
            /* equal after the clamp: circular, never generic (the kind table) */
            out->kind = t2 < out->tan_major ? FFE_KIND_GENERIC : FFE_KIND_CIRCULAR_CONE;
            out->tan_minor = t2 < out->tan_major ? t2 : out->tan_major;
        }
    }
}

/*
 * The edge-on tangent of a thin ellipse in its plane whose alpha2 underflowed
 * (proofs/secular.md, S-13g): tan_major = mu+ / sqrt(-rim) (S-8), with the
 * rim measure on the scale of (l2, y) (S-12b: rim' = 2^(2k) rim, sign-exact)
 * and B's trace tr = (alpha1 - x^2) + (alpha2 - y^2), whose second term is
 * below the underflow here: tan_major = 2^k (tr + sqrt(tr^2 - 4 rim))/(2
 * sqrt(-rim')) for tr >= 0, and 2^-k sqrt(-rim')/|mu-| otherwise (mu+ mu- =
 * rim). The segment's value, which ignores l2, stays where tr is 0.
 */
static void thin_edge_on_tangent(const ffei_local_problem *p, ffei_local_cone *out)
{
    double x = p->x, l1 = p->l1, ax = fabs(x);
    int k = scale_exponent(vec3_max2(p->l2, fabs(p->y)));
    double l2s = scale1(p->l2, k), ys = scale1(p->y, k), ays = fabs(ys), root;
    double rim_s = ffei_rim_measure(l1, l2s, x, ys, &root);
    double tr = (l1 - ax) * (l1 + ax) + scale1((l2s - ays) * (l2s + ays), -2 * k);
    if (tr == 0.0 || !(rim_s < 0.0) || !(root > 0.0))
        return;
    double sq = sqrt(tr * tr - 4.0 * scale1(rim_s, -2 * k));
    out->tan_major = tr > 0.0 ? scale1((0.5 * (tr + sq)) / root, k)
                              : scale1(root / (0.5 * (sq - tr)), -k);
}

/*
 * A segment, or an ellipse whose alpha2 = l2^2 (or l2 itself) underflowed in
 * the scaling (S-12, S-12b). The values are the segment's (with S-12's
 * first-order tan_minor); the kind follows the input as given: a positive
 * half-length is never a segment. Off the plane it is generic (tan_minor
 * may round to 0); in the plane the side of the rim is decided exactly on
 * the scale of (l2, y), the pair that underflowed: (l1 l2')^2 - (x l2')^2 -
 * (y' l1)^2 with (l2', y') = 2^k (l2, y) has the sign of the rim measure
 * (homogeneous of degree 2 in (l2, y)); y = 0 gives the sign of l1 - |x|, and
 * l2 = 0 with y != 0 is outside (|y| > l2 sqrt(1 - x^2/l1^2)).
 */
static void solve_segment(const ffei_local_problem *p, ffei_local_cone *out)
{
    solve_segment_values(p, out);
    if (!p->minor_positive)
        return;
    if (p->z != 0.0 && isfinite(out->tan_major)) {
        /* generic, or circular where the first-order tan_minor was clamped
         * to tan_major (the kind table: never generic with equal tangents) */
        if (out->kind != FFE_KIND_CIRCULAR_CONE)
            out->kind = FFE_KIND_GENERIC;
        return;
    }
    /* in the plane, or a height whose square underflows next to y = 0 on the
     * long axis (an infinite wedge): the in-plane limit kind, as for any
     * height whose exact tangents round to +inf (README, Kinds) */
    double x = p->x, y = p->y, l1 = p->l1;
    int side; /* 1 inside, 0 on the rim, -1 outside */
    if (y == 0.0) {
        side = fabs(x) < l1 ? 1 : (fabs(x) == l1 ? 0 : -1);
    } else if (p->l2 == 0.0) {
        side = -1;
    } else {
        int e = scale_exponent(vec3_max2(p->l2, fabs(y)));
        double root, r = ffei_rim_measure(l1, scale1(p->l2, e), x, scale1(y, e), &root);
        side = r > 0.0 ? 1 : (r == 0.0 ? 0 : -1);
    }
    if (side < 0) {
        out->kind = FFE_KIND_EDGE_ON;
        out->tan_minor = 0.0; /* a first-order tan_minor of +inf (S-13a) is not kept: edge_on is flat */
        if (p->z == 0.0 && y != 0.0 && p->l2 > 0.0 && negligible_but_nonzero(p))
            thin_edge_on_tangent(p, out); /* S-13g */
        else if (p->z == 0.0 && y == 0.0 && p->l2 > 0.0 && fabs(x) > l1)
            /* on the long axis's line beyond its end (S-13g): B = diag(alpha1 - x^2, alpha2), tan_major = l2 / sqrt(x^2 - alpha1) */
            out->tan_major = p->l2 / sqrt((fabs(x) - l1) * (fabs(x) + l1));
        return;
    }
    ffei_local_problem q = *p;
    q.rim = side > 0 ? 1.0 : 0.0; /* only its sign is read in the plane (S-8) */
    q.rim_root = q.rim;
    if (side == 0 && y == 0.0) {
        /* the end of the long axis: the inward normal is -sign(x) e1 */
        q.x = x;
        q.alpha2 = 1.0;
    }
    solve_in_plane(&q, out);
}

/*
 * Exact deflation (x = 0 or y = 0 exactly, z != 0, alpha1 > alpha2 > 0) on
 * the deflated problem's own scale (proofs/secular.md, S-7b): the two-pole
 * problem of the other coordinate and the height involves only (l, coord,
 * z), so it is scaled by the power of two that brings max(l, |coord|, |z|)
 * into [1/2, 1) before anything is squared. Every quantity of the deflation
 * formulas is then homogeneous (the roots of degree 2, the tangents of
 * degree 0, the axis direction of degree 1 before normalization), so where
 * the scene's scale already did not underflow the result is bit-identical
 * to solving at the scene's scale; where it did (a thin ellipse seen from
 * its principal plane, a height far below the scene's scale: issue 16),
 * nothing underflows any more. Returns 0, doing nothing, if on the own
 * scale the product alpha z^2 of the two-pole problem (the product of its
 * roots) is below deflation_product_floor, where a root could be formed in
 * the subnormal range (left to the near-plane expansion, S-10).
 */
/* proofs/secular.md, S-7b: alpha z^2 >= 2^-1000 keeps both roots and their
 * product normal numbers */
static const double deflation_product_floor = FFE_DEFLATION_PRODUCT_FLOOR;
static int solve_exact_deflation(const ffei_local_problem *p, ffei_local_cone *out)
{
    double x = p->x, y = p->y, z = p->z;
    if (x == 0.0) {
        /* deflation x = 0 (S-7): mu1 = alpha1 with eigenvector e1 */
        int e = scale_exponent(vec3_max2(p->l2, vec3_max2(fabs(y), fabs(z))));
        double l2 = scale1(p->l2, e), ys = scale1(y, e), zs = scale1(z, e), az = fabs(zs);
        double a2 = l2 * l2;
        if (!(a2 * (zs * zs) >= deflation_product_floor))
            return 0;
        double mu_pos, mu_neg;
        two_pole_roots(a2, ys * ys, zs * zs, &mu_pos, &mu_neg);
        double m = -mu_neg;
        double tan_major = (p->l1 / p->l2) * (sqrt(mu_pos) / az);
        if (!isfinite(tan_major))
            return 0; /* rounds to +inf: the in-plane limit kind (README, Kinds) */
        set3(out->dir, 0.0, neg_component(ys, a2, m), zs);
        set3(out->major, 1.0, 0.0, 0.0);
        finish_cone(out, p, tan_major, (mu_pos / l2) / az);
        return 1;
    }
    /* deflation y = 0 (S-7): alpha2 is an eigenvalue with eigenvector e2 */
    int e = scale_exponent(vec3_max2(p->l1, vec3_max2(fabs(x), fabs(z))));
    double l1 = scale1(p->l1, e), xs = scale1(x, e), zs = scale1(z, e), az = fabs(zs);
    double a1 = l1 * l1, l2 = scale1(p->l2, e), a2 = l2 * l2;
    if (!(a1 * (zs * zs) >= deflation_product_floor))
        return 0;
    double mu_pos, mu_neg;
    two_pole_roots(a1, xs * xs, zs * zs, &mu_pos, &mu_neg);
    double m = -mu_neg;
    set3(out->dir, neg_component(xs, a1, m), 0.0, zs);
    vec3_normalize(out->dir);
    double big = (p->l2 / p->l1) * (sqrt(mu_pos) / az); /* tangent of alpha2 */
    double own = (mu_pos / l1) / az;                    /* tangent of mu_pos */
    if (!isfinite(big) || !isfinite(own))
        return 0; /* rounds to +inf: the in-plane limit kind (README, Kinds) */
    if (mu_pos > a2) {
        set3(out->major, out->dir[2], 0.0, -out->dir[0]);
        finish_cone(out, p, own, big);
    } else {
        set3(out->major, 0.0, 1.0, 0.0);
        finish_cone(out, p, big, own);
    }
    return 1;
}

/*
 * The far pole (proofs/secular.md, S-13): a thin ellipse seen from near its
 * center, l2, |y|, |z| <= FFE_FAR_POLE_RATIO l1 and |x| <= l1/2 (so l1 is the
 * scene's scale, in [1/2, 1]). The pole alpha1 is then separated from the
 * other two roots: mu1 = alpha1 c with c = (l1 - |x|)(l1 + |x|)/alpha1 in
 * [3/4, 1], and (mu2, mu3) are the roots of the two-pole problem (alpha2,
 * y^2/c, z^2/c) of S-7, each to within a relative 2^-116. That problem
 * involves only (l2, y, z) and is solved on its own scale, as the exact
 * deflation (S-7b) is, so that nothing underflows where the scene's scale
 * made the squares of l2, y and z negligible (below FFE_NEGLIGIBLE_SQUARE).
 * Returns 0, doing nothing, outside these conditions, where alpha2 z^2 on
 * the own scale is below deflation_product_floor, or where tan_major rounds
 * to +inf (the in-plane limit kind, README, Kinds).
 */
static const double far_pole_ratio = FFE_FAR_POLE_RATIO;
static int solve_far_pole(const ffei_local_problem *p, ffei_local_cone *out)
{
    double x = p->x, y = p->y, z = p->z, l1 = p->l1, l2 = p->l2, ax = fabs(x);
    if (!(l2 > 0.0 && z != 0.0))
        return 0;
    double k = vec3_max2(l2, vec3_max2(fabs(y), fabs(z)));
    if (!(k <= far_pole_ratio * l1 && ax <= 0.5 * l1)) /* 0.5: S-13's |x| <= l1/2 */
        return 0;
    int e = scale_exponent(k);
    double l2s = scale1(l2, e), ys = scale1(y, e), zs = scale1(z, e), az = fabs(zs);
    double a2 = l2s * l2s;
    if (!(a2 * (zs * zs) >= deflation_product_floor))
        return 0;
    double c = ((l1 - ax) * (l1 + ax)) / (l1 * l1); /* mu1 / alpha1 (S-13) */
    double mu_pos, mu_neg;
    two_pole_roots(a2, (ys * ys) / c, (zs * zs) / c, &mu_pos, &mu_neg);
    double m = -mu_neg;
    /* tan_major = c l1 sqrt(mu2) / (l2 |z|), tan_minor = sqrt(c) mu2 / (l2 |z|)
     * (S-13), on the own scale: sqrt(mu2) / (l2 |z|) has degree -1, so
     * tan_major is scaled back by 2^e */
    double tan_major = scale1(c * l1 * ((sqrt(mu_pos) / l2s) / az), e);
    double tan_minor = sqrt(c) * ((mu_pos / l2s) / az);
    if (!isfinite(tan_major))
        return 0;
    /* the axis (S-4 at mu3 = -m), scaled by 2^e: its e1 component
     * x m / (alpha1 + m) is x m / alpha1 to within 2^-120 */
    set3(out->dir, scale1(x * (m / (l1 * l1)), -e), neg_component(ys, a2, m), zs);
    set3(out->major, 1.0, 0.0, 0.0); /* e1 to within 2^-60 rad (S-13) */
    finish_cone(out, p, tan_major, tan_minor);
    return 1;
}

/*
 * y negligible against its own pole (proofs/secular.md, S-13h): 0 < |y| <=
 * 2^-60 l2 with y^2 below FFE_NEGLIGIBLE_SQUARE, z != 0. The y = 0 deflation
 * (alpha2 an eigenvalue, the two-pole problem (alpha1, x^2, z^2) on its own
 * scale, S-7b) is used when second-order perturbation theory bounds the
 * relative shift of every eigenvalue by 2^-100: with the deflated roots
 * mu_pos, mu_neg and c0 = (x, 0, z), y^2 (1 + |c0|^2 / g) / m <= 2^-100 for
 * g = min |alpha2 - mu| over the other roots and m = min(alpha2, mu_pos),
 * evaluated in logarithms (no underflow). Returns 0, doing nothing, otherwise.
 */
static int solve_negligible_y(const ffei_local_problem *p, ffei_local_cone *out)
{
    double y = p->y;
    if (!(y != 0.0 && p->z != 0.0 && p->l2 > 0.0 && fabs(y) <= far_pole_ratio * p->l2
          && p->gap != 0.0 && p->l1 > p->l2))
        return 0;
    ffei_local_problem q = *p;
    q.y = 0.0;
    ffei_local_cone trial;
    trial.mu1 = trial.mu2 = 0.0;
    if (!solve_exact_deflation(&q, &trial))
        return 0;
    /* the deflated roots on the scene's scale, as logarithms: from the
     * tangents, mu_pos / mu_neg and alpha2 / mu_neg are their squares */
    int e = scale_exponent(vec3_max2(p->l1, vec3_max2(fabs(p->x), fabs(p->z))));
    double l1 = scale1(p->l1, e), xs = scale1(p->x, e), zs = scale1(p->z, e);
    double mu_pos, mu_neg;
    two_pole_roots(l1 * l1, xs * xs, zs * zs, &mu_pos, &mu_neg);
    double lg_pos = log2(mu_pos) - 2.0 * e, lg_neg = log2(-mu_neg) - 2.0 * e;
    double lg_a2 = 2.0 * log2(p->l2), lg_y2 = 2.0 * log2(fabs(y)), lg_z2 = 2.0 * log2(fabs(p->z));
    double lg_c2 = log2(p->x * p->x + p->z * p->z); /* |c0|^2 (S-13h); -inf if it underflows */
    /* |alpha2 - mu_pos| >= max(alpha2, mu_pos)/2 if they differ by a factor 2 or more (else not
     * taken); |alpha2 - mu_neg| > |mu_neg| */
    double lo = lg_a2 < lg_pos ? lg_a2 : lg_pos, hi = lg_a2 < lg_pos ? lg_pos : lg_a2;
    if (!(hi - lo >= 1.0))
        return 0;
    /* (c0 . u)^2 <= mu^2 / z^2 for the unit eigenvector u of a deflated root mu (S-13h) */
    double cu_pos = 2.0 * lg_pos - lg_z2, cu_neg = 2.0 * lg_neg - lg_z2;
    if (lg_c2 < cu_neg)
        cu_neg = lg_c2;
    double t_pos = cu_pos - (hi - 1.0), t_neg = cu_neg - lg_neg;
    double t_max = t_pos > t_neg ? t_pos : t_neg;
    double shift_a2 = lg_y2 + (t_max > 0.0 ? t_max : 0.0) + 2.0 - lg_a2;
    double shift_pos = lg_y2 + t_pos - lg_pos, shift_neg = lg_y2 + t_neg - lg_neg;
    double worst = vec3_max2(shift_a2, vec3_max2(shift_pos, shift_neg));
    if (!(worst <= -FFE_NEGLIGIBLE_Y_LOG2))
        return 0;
    *out = trial;
    return 1;
}

/* ---- the cases of ffei_solve_local, each next to its lemma ---- */

/* Both half-lengths zero after the scaling (S-12b: a positive ellipse below
 * the underflow of the scene's scale is generic, or edge_on in the plane). */
static void solve_point(const ffei_local_problem *p, ffei_local_cone *out)
{
    set3(out->dir, p->x, p->y, p->z);
    if (!vec3_normalize(out->dir))
        set3(out->dir, 0.0, 0.0, 1.0);
    canonical_major(out->dir, out->major);
    out->kind = FFE_KIND_POINT;
    out->tan_major = out->tan_minor = 0.0;
    if (p->major_positive)
        out->kind = p->z != 0.0 ? FFE_KIND_GENERIC : FFE_KIND_EDGE_ON;
}

/* A far segment (S-11 with rho = 0: N = diag(0, y^2 + z^2), so tan_major =
 * l1 sqrt(y^2 + z^2) / d^2, tan_minor = 0), whose alpha1 can underflow where
 * the two-pole problem of solve_segment would be formed; a thin ellipse
 * whose l2 underflowed is generic off the plane and, this far (d >= 1/2 >
 * 2^30 l1), outside it in the plane (S-12b). */
static void solve_far_segment(const ffei_local_problem *p, ffei_local_cone *out)
{
    solve_far_field(p, out);
    out->tan_minor = 0.0;
    out->kind = !p->minor_positive ? FFE_KIND_SEGMENT
                : p->z != 0.0      ? FFE_KIND_GENERIC
                                   : FFE_KIND_EDGE_ON;
}

/* Circle (merged poles, S-7): mu1 = alpha, (mu2, mu3) from two poles; the
 * tangents from the stable root alone (S-7a). */
static void solve_circle(const ffei_local_problem *p, const double w[3], ffei_local_cone *out)
{
    double a1 = p->alpha1, x = p->x, y = p->y, z = p->z, az = fabs(z);
    double wxy = w[0] + w[1];
    if (wxy == 0.0) {
        set3(out->dir, 0.0, 0.0, z > 0.0 ? 1.0 : -1.0);
        set3(out->major, 1.0, 0.0, 0.0);
        finish_cone(out, p, p->l1 / az, p->l1 / az);
        out->kind = FFE_KIND_CIRCULAR_CONE; /* exactly, even if the tangent rounds to 0 */
        return;
    }
    /* with m = -mu_neg, tan_major^2 = mu_pos / z^2 = alpha / m and tan_minor =
     * mu_pos / (l |z|) = l |z| / m, one division each, and the other root is
     * not formed (S-7a) */
    double root, ratio, tan_minor, lz = p->l1 * az;
    if (two_pole_stable_root(a1, wxy, w[2], &root)) {
        double mu_pos = root < a1 ? root : a1;
        ratio = mu_pos / w[2];
        tan_minor = mu_pos / lz;
    } else {
        ratio = a1 / root;
        tan_minor = lz / root;
    }
    /* dir ~ (x / (1 + alpha/m), y / (1 + alpha/m), z) (S-4), scaled by
     * 1 + alpha/m = 1 + tan_major^2 (to_world normalizes) */
    set3(out->dir, x, y, z * (1.0 + ratio));
    set3(out->major, -y, x, 0.0);
    finish_cone(out, p, sqrt(ratio), tan_minor);
}

/* Frontal: the observer on the normal through the center (S-1: the dual is
 * diagonal). */
static void solve_frontal(const ffei_local_problem *p, ffei_local_cone *out)
{
    double az = fabs(p->z);
    set3(out->dir, 0.0, 0.0, p->z > 0.0 ? 1.0 : -1.0);
    set3(out->major, 1.0, 0.0, 0.0);
    finish_cone(out, p, p->l1 / az, p->l2 / az);
}

/* Deflation x = 0 (exact, or x^2 below FFE_NEGLIGIBLE_SQUARE; S-7): mu1 =
 * alpha1 with eigenvector e1. */
static void solve_deflation_x(const ffei_local_problem *p, const double w[3], ffei_local_cone *out)
{
    double a2 = p->alpha2, az = fabs(p->z), mu_pos, mu_neg;
    if (a2 <= thin_ratio_bound * (w[1] + w[2]) && negligible_but_nonzero(p)) {
        /* a thin ellipse (S-13c): S-12a with x deflated, mu1 = alpha1,
         * mu2 = alpha2 z^2/rho^2 and -mu3 = rho^2, without forming alpha2 z^2
         * (which underflows where the scene's scale made alpha2 negligible) */
        double rho = hypot(p->y, p->z);
        set3(out->dir, 0.0, p->y, p->z);
        set3(out->major, 1.0, 0.0, 0.0);
        finish_cone(out, p, p->l1 / rho, (p->l2 / rho) * (az / rho));
        return;
    }
    two_pole_roots(a2, w[1], w[2], &mu_pos, &mu_neg);
    double m = -mu_neg;
    set3(out->dir, 0.0, neg_component(p->y, a2, m), p->z);
    set3(out->major, 1.0, 0.0, 0.0);
    finish_cone(out, p, (p->l1 / p->l2) * (sqrt(mu_pos) / az), (mu_pos / p->l2) / az);
}

/* Deflation y = 0 (S-7): alpha2 is an eigenvalue with eigenvector e2. */
static void solve_deflation_y(const ffei_local_problem *p, const double w[3], ffei_local_cone *out)
{
    double a1 = p->alpha1, a2 = p->alpha2, az = fabs(p->z), mu_pos, mu_neg;
    two_pole_roots(a1, w[0], w[2], &mu_pos, &mu_neg);
    double m = -mu_neg;
    set3(out->dir, neg_component(p->x, a1, m), 0.0, p->z);
    vec3_normalize(out->dir);
    double big = (p->l2 / p->l1) * (sqrt(mu_pos) / az); /* tangent of alpha2 */
    double own = (mu_pos / p->l1) / az;                 /* tangent of mu_pos */
    if (mu_pos > a2) {
        set3(out->major, out->dir[2], 0.0, -out->dir[0]);
        finish_cone(out, p, own, big);
    } else {
        set3(out->major, 0.0, 1.0, 0.0);
        finish_cone(out, p, big, own);
    }
}

/* Whether an iterate mu reached by a correction c of the cubic model (S-5a)
 * is worth an enclosure test at half-width delta: |c|^3 <= FFE_TOL_CHECK_RATIO
 * delta |mu|^3, since the model's error after the correction is about
 * |c|^3 / mu^2 (tuning, C-7: a failed test only costs time). */
static int near_enough(double c, double mu, double delta)
{
    double ac = fabs(c), am = fabs(mu);
    return (ac * ac) * ac <= FFE_TOL_CHECK_RATIO * delta * ((am * am) * am);
}

/* One enclosure test of root which at the iterate mu (C-7): at most two per
 * root (the caller tries the final root at wider widths), so the failures
 * cost at most two evaluations; if proved, the root stops there. */
static void test_enclosure(const ffei_local_problem *p, const ffei_secular_data *s, double mu,
                           int which, secular_iteration *it, ffei_local_cone *out)
{
    out->enclosed[which] -= 1;
    if (ffei_enclose_eigenvalue_inside(s, mu, which, p->tol_delta, &out->lambda_lo[which],
                                       &out->lambda_hi[which], &out->work)) {
        out->enclosed[which] = 1;
        out->shortcut |= !it->done; /* stopped before the default rule would have */
        it->done = 1;
    }
}

/* One root's step in the tolerance mode (proofs/certify.md, C-7): the
 * iteration's own step, then, once its correction is near_enough (such an
 * iterate is normally within delta of the root already) or the default
 * rule stops the root, the proved enclosure of the new iterate at relative
 * half-width delta (C-2). If it holds, the root is done there (enclosed[which]
 * = 1); a root is tested at most twice (enclosed[which] = -1, -2 after one,
 * two failures), then the iteration runs on to the default rule untested. The
 * test points are only tested, so this stopping rule is sound whatever the
 * iterate's accuracy: a poor iterate fails the test. */
static void step_to_enclosure(const ffei_local_problem *p, const ffei_secular_data *s,
                              const double pole_value[3], int which, secular_iteration *it,
                              ffei_local_cone *out)
{
    double before = it->tau;
    secular_step(it);
    ++out->work;
    if (out->enclosed[which] <= -2)
        return;
    double mu = pole_value[it->origin] + it->tau, c = it->tau - before;
    if (it->done || near_enough(c, mu, p->tol_delta))
        test_enclosure(p, s, mu, which, it, out);
}

/* The refined start tested before any step (C-7) where the refinement's move
 * (S-5a: a step of the cubic model from the first start; 0 where far_expansion
 * declined it) is near_enough. */
static void start_to_enclosure(const ffei_local_problem *p, const ffei_secular_data *s,
                               const double pole_value[3], int which, secular_iteration *it,
                               ffei_local_cone *out)
{
    double mu = pole_value[it->origin] + it->tau;
    if (near_enough(fabs(it->tau) - it->unrefined, mu, p->tol_delta))
        test_enclosure(p, s, mu, which, it, out);
}

/* The tolerance mode of solve_generic (C-7): the two iterations in lockstep,
 * each stopped at its first proved enclosure of relative half-width
 * tol_delta; the thin closed form of mu2 (S-12a) is tested once. A root not
 * enclosed by the time the default rule stops it is left to the caller's
 * certificate (src/tolerance.c). */
static void iterate_to_enclosure(const ffei_local_problem *p, const double pole_value[3], int thin,
                                 secular_iteration *i1, secular_iteration *i2,
                                 ffei_local_cone *out)
{
    ffei_secular_data s;
    ffei_secular_data_init(p, &s);
    if (thin) {
        double mu2 = p->alpha2 * ((p->z * p->z) / (p->y * p->y + p->z * p->z));
        out->enclosed[1] = ffei_enclose_eigenvalue(&s, mu2, 1, p->tol_delta, &out->lambda_lo[1],
                                                   &out->lambda_hi[1], &out->work) ? 1 : -2;
    }
    if (!i1->done)
        start_to_enclosure(p, &s, pole_value, 0, i1, out);
    if (!i2->done)
        start_to_enclosure(p, &s, pole_value, 1, i2, out);
    while (!i1->done || !i2->done) {
        if (!i1->done)
            step_to_enclosure(p, &s, pole_value, 0, i1, out);
        if (!i2->done)
            step_to_enclosure(p, &s, pole_value, 1, i2, out);
    }
}

/* Generic: x, y, z nonzero and alpha1 > alpha2 > 0. The two roots of the
 * secular equation (S-5, S-6) iterated in lockstep, or mu2 in closed form
 * for a thin ellipse (S-12a); mu3 from the determinant (S-3); the
 * eigenvectors (S-4). */
static void solve_generic(const ffei_local_problem *p, const double w[3], ffei_local_cone *out)
{
    double a1 = p->alpha1, a2 = p->alpha2, x = p->x, y = p->y, z = p->z, az = fabs(z);
    pole_table pt;
    pole_table_init(p, &pt);
    secular_iteration i1, i2;
    /* A thin ellipse (S-12a): when alpha2 (alpha1 - alpha2 + x^2) <=
     * thin_ratio_bound (alpha1 - alpha2) (y^2 + z^2), mu2 = alpha2 z^2 /
     * (y^2 + z^2) to within a relative 2^-109.9, and the iteration for mu2
     * (whose bracket of width alpha2 can be far below the underflow of its
     * products) is not run. Tested without a division. */
    double rho2 = w[1] + w[2];
    int thin = a2 * (p->gap + w[0]) <= thin_ratio_bound * (p->gap * rho2);
    secular_start(&pt, w, 1, 0, 2, &i1); /* mu1 in (alpha2, alpha1) */
    if (thin)
        i2.done = 1;
    else
        secular_start(&pt, w, 2, 1, 0, &i2); /* mu2 in (0, alpha2) */
    double pole_value[3] = {a1, a2, 0.0};
    if (p->tol_delta > 0.0) {
        iterate_to_enclosure(p, pole_value, thin, &i1, &i2, out);
    } else {
        while (!i1.done || !i2.done) {
            if (!i1.done)
                secular_step(&i1);
            if (!i2.done)
                secular_step(&i2);
        }
        /* the evaluations made: each root's counted steps and its last one */
        out->work = (unsigned)(i1.steps + 1) + (thin ? 0u : (unsigned)(i2.steps + 1));
    }
    double mu1 = pole_value[i1.origin] + i1.tau;
    double mu2 = thin ? a2 * (w[2] / rho2) : pole_value[i2.origin] + i2.tau;
    out->mu1 = mu1;
    out->mu2 = mu2;
    double tan_major, tan_minor;
    if (thin) {
        /* S-12a: -mu3 = alpha1 rho^2 / mu1, so tan_major = mu1 / (l1 rho) and
         * tan_minor = (l2 / l1) (|z| / rho^2) sqrt(mu1), without forming alpha2 z^2 */
        tan_major = mu1 / (p->l1 * sqrt(rho2));
        tan_minor = (p->l2 / p->l1) * (az / rho2) * sqrt(mu1);
    } else {
        tan_major = ((mu1 / p->l1) * (sqrt(mu2) / p->l2)) / az;
        tan_minor = ((mu2 / p->l2) * (sqrt(mu1) / p->l1)) / az;
        /* the formulas of C-11 (proofs/certify.md), unless finish_cone clips tan_minor */
        out->from_roots = tan_minor <= tan_major;
    }
    if (!(p->want & FFEI_WANT_VECTORS)) {
        finish_cone(out, p, tan_major, tan_minor);
        return;
    }
    /* -mu3 = alpha1 alpha2 z^2 / (mu1 mu2) (S-3), grouped as ratios of
     * comparable quantities so that nothing underflows in range; for a thin
     * ellipse alpha1 rho^2 / mu1 (S-12a) */
    double m3 = thin ? (a1 / mu1) * rho2 : (a1 / mu1) * (a2 / mu2) * w[2];
    double inv_m3 = 1.0 / m3; /* +inf if m3 underflows: the components then tend to 0 */
    set3(out->dir, x / (1.0 + a1 * inv_m3), y / (1.0 + a2 * inv_m3), z); /* to_world normalizes */
    /* major ~ c_i / (d_i - mu1), scaled by the distance to the origin pole */
    double c[3] = {x, y, z};
    double near = -i1.tau; /* d_origin - mu1; the others are pole[i] - tau (S-4) */
    for (int i = 0; i < 3; ++i)
        out->major[i] = i == i1.origin ? c[i] : c[i] * (near / (i1.pole[i] - i1.tau));
    finish_cone(out, p, tan_major, tan_minor);
}

/* The cases of the local problem, in the order they are decided. */
typedef enum local_case {
    LOCAL_POINT,           /* l1 = 0: solve_point (S-12b) */
    LOCAL_FAR_FIELD,       /* l1 <= 2^-30, l2 > 0, z^2 not negligible: solve_far_field (S-11) */
    LOCAL_FAR_SEGMENT,     /* the same with l2 = 0: solve_far_segment (S-11, S-12b) */
    LOCAL_EXACT_DEFLATION, /* x = 0 or y = 0 exactly, z != 0: solve_exact_deflation (S-7b) */
    LOCAL_SEGMENT,         /* alpha2 = 0: solve_segment (S-7, S-12, S-12b) */
    LOCAL_IN_PLANE,        /* z^2 negligible: solve_in_plane (S-8, S-8a, S-10) */
    LOCAL_CIRCLE,          /* alpha1 = alpha2: solve_circle (S-7, S-7a) */
    LOCAL_FRONTAL,         /* x^2, y^2 negligible: solve_frontal */
    LOCAL_DEFLATION_X,     /* x^2 negligible: solve_deflation_x (S-7) */
    LOCAL_DEFLATION_Y,     /* y^2 negligible: solve_deflation_y (S-7) */
    LOCAL_GENERIC          /* solve_generic (S-3..S-6, S-12a) */
} local_case;

/* The case of p, given its squares w with those below FFE_NEGLIGIBLE_SQUARE
 * zeroed; the exact deflation is tried only if with_exact_deflation. */
static local_case classify_local(const ffei_local_problem *p, const double w[3],
                                 int with_exact_deflation)
{
    if (p->l1 == 0.0)
        return LOCAL_POINT;
    /* the far field before the tests on alpha1, alpha2: their squares may underflow there */
    /* (z != 0 is w[2] != 0 except where a nonzero square was negligible:
     * then the far field is solved on its own scale, S-13b) */
    if (p->l2 > 0.0 && p->z != 0.0 && p->l1 <= far_field_threshold)
        return LOCAL_FAR_FIELD;
    if (p->l2 == 0.0 && (p->y != 0.0 || p->z != 0.0) && p->l1 <= far_field_threshold)
        return LOCAL_FAR_SEGMENT;
    if (with_exact_deflation && p->z != 0.0 && (p->x == 0.0 || p->y == 0.0)
        && !(p->x == 0.0 && p->y == 0.0) && p->l2 > 0.0 && p->gap != 0.0)
        return LOCAL_EXACT_DEFLATION;
    /* a segment, or (outside the far field) ly/lx below ~2^-500, whose square
     * underflows: the segment's cone with tan_minor to first order (S-12) */
    if (p->alpha2 == 0.0)
        return LOCAL_SEGMENT;
    if (w[2] == 0.0)
        return LOCAL_IN_PLANE;
    if (p->gap == 0.0)
        return LOCAL_CIRCLE;
    if (w[0] == 0.0 && w[1] == 0.0)
        return LOCAL_FRONTAL;
    if (w[0] == 0.0)
        return LOCAL_DEFLATION_X;
    if (w[1] == 0.0)
        return LOCAL_DEFLATION_Y;
    return LOCAL_GENERIC;
}

/*
 * The robust solver in the principal frame: the squares of the coordinates,
 * the case (classify_local), and the case's solver. Coordinates below
 * 2^-300 of the scale are deflated (x, y) or handled by the expansion around
 * the plane (z, S-10): otherwise the roots near a pole would be formed in the
 * subnormal range; their effect is below 2^-200 relative for ellipses down to
 * size/distance 2^-200 (README, "Range"). ffe.c uses the same threshold for
 * the rim measure. An exact deflation that cannot be solved on its own scale
 * (solve_exact_deflation returns 0) takes the case it would have had without.
 */
void ffei_solve_local(const ffei_local_problem *p, ffei_local_cone *out)
{
    double w[3] = {p->x * p->x, p->y * p->y, p->z * p->z};
    for (int i = 0; i < 3; ++i)
        if (w[i] < FFE_NEGLIGIBLE_SQUARE)
            w[i] = 0.0;
    out->mu1 = out->mu2 = 0.0;
    out->enclosed[0] = out->enclosed[1] = 0;
    out->lambda_lo[0] = out->lambda_lo[1] = out->lambda_hi[0] = out->lambda_hi[1] = 0.0;
    out->work = 0;
    out->shortcut = 0;
    out->from_roots = 0;
    local_case k = classify_local(p, w, 1);
    if (k == LOCAL_EXACT_DEFLATION && !solve_exact_deflation(p, out))
        k = classify_local(p, w, 0);
    /* a square made negligible by the scene's scale but not by its own pole's
     * (S-13): the far pole, where it applies */
    if (k != LOCAL_EXACT_DEFLATION && negligible_but_nonzero(p)) {
        if (solve_far_pole(p, out) || solve_negligible_y(p, out))
            return;
        if (p->z == 0.0 && p->l2 > 0.0 && p->l1 <= far_field_threshold) {
            solve_far_in_plane(p, out); /* S-13d */
            return;
        }
    }
    if (k == LOCAL_GENERIC && p->tol_delta > 0.0) {
        /* the tolerance mode (proofs/certify.md, C-9): the far-field closed form
         * as soon as S-11's eta = alpha1/(d^2 - alpha1) is at most
         * FFE_TOL_FAR_FIELD_SHARE delta; its result is then proved (or
         * redone) by the enclosure of src/tolerance.c */
        double d2 = (p->x * p->x + p->y * p->y) + p->z * p->z;
        if (p->alpha1 <= FFE_TOL_FAR_FIELD_SHARE * p->tol_delta * (d2 - p->alpha1)) {
            k = LOCAL_FAR_FIELD;
            out->work = 1;
            out->shortcut = 1;
        }
    }
    switch (k) {
    case LOCAL_POINT:           solve_point(p, out); break;
    case LOCAL_FAR_FIELD:       solve_far_field(p, out); break;
    case LOCAL_FAR_SEGMENT:     solve_far_segment(p, out); break;
    case LOCAL_EXACT_DEFLATION: break; /* solved above */
    case LOCAL_SEGMENT:         solve_segment(p, out); break;
    case LOCAL_IN_PLANE:        solve_in_plane(p, out); break;
    case LOCAL_CIRCLE:          solve_circle(p, w, out); break;
    case LOCAL_FRONTAL:         solve_frontal(p, out); break;
    case LOCAL_DEFLATION_X:     solve_deflation_x(p, w, out); break;
    case LOCAL_DEFLATION_Y:     solve_deflation_y(p, w, out); break;
    case LOCAL_GENERIC:         solve_generic(p, w, out); break;
    }
}
