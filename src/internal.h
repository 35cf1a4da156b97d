/* SPDX-License-Identifier: MIT */
/*
 * Internal declarations shared by the translation units of libffe (not
 * installed). Naming: every function and type declared here is ffei_* and
 * every macro FFEI_* ("ffe internal"), hidden from the shared library
 * (FFEI_HIDDEN, -fvisibility=hidden); the public API is ffe_* / FFE_* in
 * include/. A function used by one file only is static there, not declared
 * here. The proved constants are FFE_* in src/ffe_constants.h (their one home).
 * Each declaration says which file defines it.
 */
#ifndef FFE_INTERNAL_H
#define FFE_INTERNAL_H
#include "ffe.h"

#if defined(__GNUC__)
#define FFEI_HIDDEN __attribute__((visibility("hidden")))
#else
#define FFEI_HIDDEN
#endif

/* The proved constants (FFE_PI, FFE_NEGLIGIBLE_SQUARE, the filters, bounds and
 * caps), each with its lemma: src/ffe_constants.h. */
#include "ffe_constants.h"
#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

/*
 * The reading of the ellipse: how the inputs become the local problem
 * (proofs/secular.md, S-1). The principal frame is (E1, E2, E3) = (Vx, Vy,
 * Vx x Vy) with (l1, l2) = (lx, ly), or (Vy, Vx, -(Vx x Vy)) with (ly, lx)
 * when ly > lx, so that l1 >= l2 and the frame stays right-handed; the center's
 * local coordinates are x = C.E1, y = C.E2, z = det[C, E1, E2] (= -det[C, Vx, Vy]
 * when swapped). The one definition, used by the robust path (ffei_robust_local,
 * src/ffe.c, on the scaled half-lengths: scaling by 2^e keeps their order
 * unless both round to one subnormal, and the cone does not depend on the
 * order, only the frame's labels do) and by the exact path (src/exact/exact.cpp,
 * which evaluates the coordinates in exact rationals from e1, e2). Python
 * reads it only through the library; python/ffe/reference.py, the independent
 * oracle, needs no order (it sorts the eigenvalues of P) and keeps its own
 * x = C.Vx, y = C.Vy, z = det[C, Vx, Vy] on purpose (tests/python/test_reading.py
 * checks the two readings agree on the swap and the sign of z).
 *
 * The canonical major of a circular cone (README): e1, or e2 when nothing is
 * left of e1 orthogonal to dir (|m_perp|^2 < FFE_MAJOR_RESIDUAL_SQ |m|^2), one
 * rule with one safe range (FFE_NORM2_SAFE_MIN/MAX): to_world (src/ffe.c)
 * applies it in world coordinates, secular.c's canonical_major pre-applies it
 * in the local frame for points and segments.
 */
typedef struct ffei_principal_frame {
    const double *e1, *e2; /* the axes in principal order (pointers to the inputs) */
    double l1, l2;         /* their half-lengths, l1 >= l2 */
    int swapped;           /* 1 if (E1, E2) = (Vy, Vx): E3 = -(Vx x Vy) */
} ffei_principal_frame;

static inline ffei_principal_frame ffei_principal_frame_of(const double axis_x[3], const double axis_y[3],
                                                           double len_x, double len_y)
{
    ffei_principal_frame f;
    f.swapped = len_y > len_x;
    f.e1 = f.swapped ? axis_y : axis_x;
    f.e2 = f.swapped ? axis_x : axis_y;
    f.l1 = f.swapped ? len_y : len_x;
    f.l2 = f.swapped ? len_x : len_y;
    return f;
}

/*
 * The problem in the principal frame of the ellipse (proofs/secular.md, S-1):
 * alpha1 = l1^2 >= alpha2 = l2^2 >= 0, gap = alpha1 - alpha2 computed to a
 * few ulp, l1l2 = l1 * l2, and (x, y, z) the center in that frame. Inputs are
 * scaled so that max(|x|, |y|, |z|, l1) is in [1/2, 1]. For z^2 < FFE_NEGLIGIBLE_SQUARE, rim is the
 * accurately computed sign-exact value of (l1 l2)^2 - (x l2)^2 - (y l1)^2
 * (positive: observer inside; -2^-1074 when it is negative but below the
 * underflow threshold, S-8a) and rim_root = sqrt(|rim|); both are ignored
 * otherwise.
 */
typedef struct ffei_local_problem {
    double alpha1, alpha2, gap, l1, l2, x, y, z, rim;
    double rim_root;    /* sqrt(|rim|), also where rim's square terms underflowed (S-8a) */
    int minor_positive; /* the smaller half-length is > 0 as given (l2 may still have
                           underflowed in the scaling): never a segment (S-12b) */
    int major_positive; /* the larger one is > 0 as given: never a point (S-12b) */
    double normal_side; /* +1, or -1 if e3 is minus the given normal (the axes were swapped) */
    unsigned want; /* FFE_WANT_*: dir and major are computed only for DIR or AXES */
    double tol_delta; /* 0: the default evaluation. > 0 (ffe_front_facing_tol only,
                         src/tolerance.c): the relative half-width of the proved
                         eigenvalue enclosures the solver may stop at, and the far
                         field is tried earlier (proofs/certify.md, C-7, C-9) */
    double coord_radius; /* 0: x, y, z are the accurate coordinates (EFT-5, EFT-4: within
                            2u relative, C-3). > 0 (tol_delta > 0 only): they are the plain
                            double dot products and each is within coord_radius of the
                            exact one (proofs/certify.md, C-10) */
} ffei_local_problem;

/* The want bits for which the solver forms dir and major. */
#define FFEI_WANT_VECTORS (FFE_WANT_DIR | FFE_WANT_AXES)

/* The result in the same frame: unit vectors (not yet mapped to world;
 * not set unless the problem's want has FFEI_WANT_VECTORS). */
typedef struct ffei_local_cone {
    ffe_kind kind;
    double dir[3], major[3];
    double tan_major, tan_minor;
    double mu1, mu2; /* the secular roots when the generic iteration ran, else 0 */
    /* tol_delta > 0 only: enclosed[k] = 1 if the solver proved lambda_lo[k] <=
     * lambda_k* < lambda_hi[k] (k = 0: the larger eigenvalue mu1, 1: mu2; C-7);
     * work counts the evaluations of the secular function (iteration steps and
     * count tests), a deterministic measure of cost; enclosed[k] = -1 or -2
     * after one or two failed tests of that root (at most two). Set to 0
     * otherwise. */
    int enclosed[2];
    double lambda_lo[2], lambda_hi[2];
    unsigned work;
    int shortcut; /* tol_delta > 0: the values are not the default evaluation's (a root
                     stopped at its enclosure before the default rule, or the far field) */
    int from_roots; /* 1 if tan_major, tan_minor are solve_generic's S-3 formulas at mu1,
                       mu2 as written there (not thin, not clipped): C-11 applies */
} ffei_local_cone;

/* The robust solver in the principal frame (proofs/secular.md). Defined in src/secular.c. */
FFEI_HIDDEN void ffei_solve_local(const ffei_local_problem *p, ffei_local_cone *out);

/* The rim measure (l1 l2)^2 - (x l2)^2 - (y l1)^2, sign-exact (S-8, S-8a),
 * with *root = sqrt(|rim|); also used by secular.c's thin in-plane decision
 * (S-12b). Defined in src/ffe.c. */
FFEI_HIDDEN double ffei_rim_measure(double l1, double l2, double x, double y, double *root);

/* Solid angle of the cone with tangents a >= b >= 0 (a may be +inf), clamped
 * to fl(2 pi). Defined in src/solid_angle.c (used by ffe_cone_solid_angle). */
FFEI_HIDDEN double ffei_cone_omega(double tan_major, double tan_minor);

/* The Taylor series of R_C(1, 1 + t) below (W-5), one text for double and
 * for the lane type of src/sample_lanes.h, so that the lanes give its bits. */
#define FFEI_CARLSON_RC1_SERIES(t) \
    (1.0 + (t) * (-1.0 / 3 + (t) * (1.0 / 5 + (t) * (-1.0 / 7 + (t) * (1.0 / 9))))) /* proofs/solid_angle.md W-5 */

/* Carlson's fifth-order series of R_J (proofs/solid_angle.md W-5) at the
 * normalized deviations X, Y, Z (plain names: each is read several times;
 * P = -(X + Y + Z)/2), stored in out. One text for T = double
 * (ffei_carlson_rj) and for the lane type (src/sample_lanes.h), whose
 * results must be the scalar bits (tests/test_batch_simd.c checks them). */
#define FFEI_CARLSON_RJ_SERIES(T, X, Y, Z, out)                                              \
    do {                                                                                     \
        /* proofs/solid_angle.md W-5: the symmetric functions E2 ... E5 of X, Y, Z, P, P */  \
        T rj_p_ = -0.5 * (X + Y + Z);                                                        \
        T rj_e2_ = X * Y + X * Z + Y * Z - 3.0 * rj_p_ * rj_p_;                              \
        /* proofs/solid_angle.md W-5 */                                                      \
        T rj_e3_ = X * Y * Z + 2.0 * rj_e2_ * rj_p_ + 4.0 * rj_p_ * rj_p_ * rj_p_;           \
        T rj_e4_ = (2.0 * X * Y * Z + rj_e2_ * rj_p_ + 3.0 * rj_p_ * rj_p_ * rj_p_) * rj_p_; \
        T rj_e5_ = X * Y * Z * rj_p_ * rj_p_;                                                \
        /* proofs/solid_angle.md W-5: the series' coefficients */                            \
        (out) = 1.0 - 3.0 * rj_e2_ / 14.0 + rj_e3_ / 6.0 + 9.0 * rj_e2_ * rj_e2_ / 88.0      \
                - 3.0 * rj_e4_ / 22.0 - 9.0 * rj_e2_ * rj_e3_ / 52.0 + 3.0 * rj_e5_ / 26.0;   \
    } while (0)

/* R_C(1, 1 + t) for t > -1: atan(sqrt t)/sqrt t, artanh(sqrt -t)/sqrt -t;
 * the Taylor series 1 - t/3 + t^2/5 - ... for |t| < 2^-10 (truncation after
 * t^4/9: |t|^5/11 < 2^-53, proofs/solid_angle.md, W-5). Shared by R_J
 * (src/solid_angle.c) and its lanes (src/sample_lanes.h), which call it for
 * the lanes outside the series. */
static inline double ffei_carlson_rc1(double t)
{
    if (fabs(t) < FFE_RC_SERIES_THRESHOLD)
        return FFEI_CARLSON_RC1_SERIES(t);
    if (t > 0.0) {
        double s = sqrt(t);
        return atan(s) / s;
    }
    double s = sqrt(-t);
    return atanh(s) / s;
}

/* Carlson's R_J(x, y, z, p) by duplication (x, y, z >= 0, at most one zero,
 * p > 0), with delta = (p - x)(p - y)(p - z) supplied by the caller, formed
 * without cancellation; *steps (may be NULL) is the number of duplication
 * steps. The solid angle calls it with x = 0 (W-3); the sampler with the
 * shifted arguments of proofs/sampling.md SA-3. Defined in src/solid_angle.c. */
FFEI_HIDDEN double ffei_carlson_rj(double x, double y, double z, double p, double delta, int *steps);

/* The solid angle the robust path reports for a result of the given kind:
 * ffei_cone_omega's value for the finite cones, with the written rounding
 * bound of its branch (W-8) in *rel_error (rel_error may be NULL; it is set
 * only for them), 2 pi inside, pi on the rim, 0 for the flat kinds.
 * Defined in src/solid_angle.c. */
FFEI_HIDDEN double ffei_kind_solid_angle(ffe_kind kind, double tan_major, double tan_minor,
                                         double *rel_error);

/* The robust path after validation (ffe_front_facing_want): solves and writes
 * out; returns 1 with the scaled local problem in *p (and, if roots is not
 * NULL, the secular roots mu1, mu2 of the generic iteration, or 0, 0), or 0 if
 * the observer is at a point-sized ellipse's center (no local problem).
 * Defined in src/ffe.c (used by src/certify.c and tests/test_ffe.c). */
FFEI_HIDDEN int ffei_robust_local(const double center[3], const double axis_x[3],
                                  const double axis_y[3], double len_x, double len_y,
                                  unsigned want, ffe_cone *out, ffei_local_problem *p,
                                  double roots[2]);

/* The published method with a pluggable symmetric 3x3 eigensolver (the
 * benchmark compares the analytic cubic with Jacobi and LAPACK on the same
 * explicit Q): fills ev in decreasing order and unit eigenvectors of ev[1]
 * and ev[2]; returns 0 if it fails. q may be overwritten. Defined in
 * src/seed.c (used by bench/baselines.c). */
typedef int (*ffei_sym3_eigensolver)(double q[3][3], double ev[3], double v_mid[3], double v_neg[3]);
FFEI_HIDDEN ffe_status ffei_seed_with_eigensolver(const double center[3], const double axis_x[3],
                                                  const double axis_y[3], double len_x, double len_y,
                                                  ffei_sym3_eigensolver eigensolver, ffe_cone *out);

/* The certificate of ffe_front_facing_bounded (proofs/certify.md): given the
 * scaled local problem and the computed tangents t1 >= t2 of a result of the
 * generic kind (and the solver's roots, or NULL: only test points), writes
 * the proved relative bounds (certified = 1), or
 * certified = 0 when they cannot be proved; omega_error is the solid-angle
 * kernel's own rounding bound (W-8). Defined in src/certify.c (its mutation
 * test calls it: tests/test_ffe.c). */
FFEI_HIDDEN void ffei_certify_tangents(const ffei_local_problem *p, double t1, double t2,
                                       const double roots[2], double omega_error,
                                       ffe_error_bound *bound);

/* The data of the secular function in midpoint-radius form (proofs/certify.md,
 * C-3): computed weights w_i = fl(c_i^2) and poles d_1 = fl(alpha1), d_2 =
 * fl(alpha2) (d_3 = 0 exact) with absolute radii containing the exact values.
 * Defined in src/certify.c. */
typedef struct ffei_secular_data {
    double w[3], w_rad[3], d[2], d_rad[2];
} ffei_secular_data;

/* Fills s from the scaled local problem (C-3). Defined in src/certify.c. */
FFEI_HIDDEN void ffei_secular_data_init(const ffei_local_problem *p, ffei_secular_data *s);

/* C-2 for one eigenvalue: which = 0 for lambda1 (the largest), 1 for lambda2;
 * tests N(candidate (1 - delta)) and N(candidate (1 + delta)); 1 with the
 * enclosure lo <= lambda* < hi if both counts are proved, else 0. *work (if
 * not NULL) is incremented by the secular evaluations made. Defined in
 * src/certify.c. */
FFEI_HIDDEN int ffei_enclose_eigenvalue(const ffei_secular_data *s, double candidate, int which,
                                        double delta, double *lo, double *hi, unsigned *work);

/* ffei_enclose_eigenvalue for test points strictly inside the root's pole
 * interval (C-12: the sign of f alone, with count_test's radius and no
 * division beyond the reciprocals); 0 also when a test point may lie outside
 * it. The tolerance mode's iteration uses it (src/secular.c). Defined in
 * src/certify.c. */
FFEI_HIDDEN int ffei_enclose_eigenvalue_inside(const ffei_secular_data *s, double candidate,
                                               int which, double delta, double *lo, double *hi,
                                               unsigned *work);

/* C-2's test-point centres: the solver's roots if both are > 0 (roots may be
 * NULL), else the eigenvalues implied by the tangents t1 >= t2 > 0 (S-3);
 * 0 if they are not finite and positive. Defined in src/certify.c. */
FFEI_HIDDEN int ffei_certificate_candidates(const ffei_local_problem *p, double t1, double t2,
                                            const double roots[2], double candidate[2]);

/* C-4: the relative bounds of the computed tangents t1 >= t2 from enclosures
 * of lambda1 (lo[0], hi[0]) and lambda2 (lo[1], hi[1]); 1 if proved (the
 * height's and lengths' enclosures exclude 0), else 0. Defined in src/certify.c. */
FFEI_HIDDEN int ffei_tangent_bounds(const ffei_local_problem *p, double t1, double t2,
                                    const double lo[2], const double hi[2], double *e_major,
                                    double *e_minor);

/* C-11: the same bounds as ffei_tangent_bounds for tangents that are
 * solve_generic's S-3 formulas at mu[0], mu[1] (lc->from_roots), from the
 * enclosures' relative half-widths around mu and the height's radius, without
 * interval arithmetic; 0 if its conditions fail (the caller then uses C-4).
 * Defined in src/certify.c. */
FFEI_HIDDEN int ffei_tangent_bounds_at_roots(const ffei_local_problem *p, const double mu[2],
                                             const double lo[2], const double hi[2],
                                             double *e_major, double *e_minor);

/* C-5 (with C-8: any eps < 1): the relative bound of the solid angle computed
 * from tangents within eps by a kernel within omega_error, rounded up; +inf
 * unless 0 <= eps < 1. Defined in src/certify.c. */
FFEI_HIDDEN double ffei_solid_angle_bound(double eps, double omega_error);

/* The robust path with the tolerance mode: ffei_robust_local with
 * tol_delta (0 for the default evaluation, bit for bit) and the local result
 * in *lc (its enclosures and work; lc may be NULL). Defined in src/ffe.c. */
FFEI_HIDDEN int ffei_robust_local_tol(const double center[3], const double axis_x[3],
                                      const double axis_y[3], double len_x, double len_y,
                                      unsigned want, double tol_delta, ffe_cone *out,
                                      ffei_local_problem *p, ffei_local_cone *lc);

/* ffe_front_facing_tol with the work count (the evaluations of the secular
 * function of every pass, C-7) added to *work if work is not NULL: the
 * deterministic cost measure of the tests. Defined in src/tolerance.c. */
FFEI_HIDDEN ffe_status ffei_front_facing_tol_work(const double center[3], const double axis_x[3],
                                                  const double axis_y[3], double len_x,
                                                  double len_y, unsigned want, double tol,
                                                  ffe_cone *out, ffe_error_bound *bound,
                                                  unsigned *work);

/* Stage (b) of the correctly rounded path (proofs/cr.md): the tangents of
 * the exact local problem in double-double with proved radii. From the inputs
 * as given (already checked) and the robust tangents (the start of Newton's
 * method): kind_generic = 1 if the exact kind is proved generic, and
 * tan_*_decided = 1 with tan_* the exact value rounded to nearest where that
 * rounding is proved (CR-1), and the same for the solid angle of small cones
 * (CR-6) and of the others by the AGM up to (1 + A^2)(1 + B^2) = 9 * 4^20 (CR-7)
 * when solid_angle is nonzero;
 * 0 leaves the decision to the exact stage.
 * Defined in src/cr_stage.c (used by src/exact/exact.cpp). */
typedef struct ffei_cr_values {
    int kind_generic;
    int tan_major_decided, tan_minor_decided, solid_angle_decided;
    double tan_major, tan_minor, solid_angle;
    /* with directions asked for: 1 when every component of dir, major and
     * minor is decided (proofs/cr.md CR-9; the generic kind proved) */
    int directions_decided;
    double dir[3], major[3], minor[3];
} ffei_cr_values;
FFEI_HIDDEN void ffei_cr_tangents_dd(const double center[3], const double axis_x[3],
                                     const double axis_y[3], double len_x, double len_y,
                                     double tan_major, double tan_minor, int solid_angle,
                                     int directions, ffei_cr_values *out);
/* The two builds of stage (b) (src/cr_stage.c, src/cr_stage_fma.c; identical
 * results, proofs/cr.md CR-2): libm's fma() and, on x86 with GNU C, the FMA
 * instruction. ffei_cr_tangents_dd calls the FMA build when
 * ffei_cr_fma_available() (the processor has FMA), else the portable one. */
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define FFEI_CR_HAVE_FMA_BUILD 1
FFEI_HIDDEN void ffei_cr_tangents_dd_fma(const double center[3], const double axis_x[3],
                                         const double axis_y[3], double len_x, double len_y,
                                         double tan_major, double tan_minor, int solid_angle,
                                         int directions, ffei_cr_values *out);
#endif
FFEI_HIDDEN void ffei_cr_tangents_dd_portable(const double center[3], const double axis_x[3],
                                              const double axis_y[3], double len_x, double len_y,
                                              double tan_major, double tan_minor, int solid_angle,
                                              int directions, ffei_cr_values *out);
FFEI_HIDDEN int ffei_cr_fma_available(void);
/* The batch entry (src/batch.c, src/batch_simd.c). */

/* Instruction sets of the batch kernel: SCALAR is the reference loop (one
 * ffe_front_facing_want per element); PORTABLE the lane kernel in plain C
 * (GNU vector extensions where the compiler has them); AVX2 (4 lanes) and
 * AVX512 (8 lanes) the same kernel compiled for those ISAs. Every ISA gives
 * results identical bit for bit to the single call. */
typedef enum ffei_batch_isa {
    FFEI_BATCH_ISA_SCALAR = 0,
    FFEI_BATCH_ISA_PORTABLE = 1,
    FFEI_BATCH_ISA_AVX2 = 2,
    FFEI_BATCH_ISA_AVX512 = 3
} ffei_batch_isa;
enum { FFEI_BATCH_NUM_ISAS = 4 };

/* The arrays and options of one batch call (shared, read-only, by its threads;
 * out and item_status are written at the indices each thread claims). */
typedef struct ffei_batch_job {
    const double *centers, *axes_x, *axes_y, *len_x, *len_y;
    unsigned want;
    double min_solid_angle;
    ffe_cone *out;
    ffe_status *item_status;
    double tol;              /* 0: the default evaluation; else ffe_front_facing_tol's tol */
    ffe_error_bound *bounds; /* tol > 0: the bound of each element (written with out[i]) */
} ffei_batch_job;

/* The Taylor coefficients of the sampler's start_sincos (src/sample.c) and of
 * its lanes (src/sample_lanes.h): (-1)^k / (2k + 1)! and (-1)^k / (2k)!,
 * k = 0..8 (proofs/sampling.md SA-10). */
static const double ffei_start_sin_coef[8] = {
    1.0, -1.0 / 6, 1.0 / 120, -1.0 / 5040, /* proofs/sampling.md SA-10 */
    1.0 / 362880, -1.0 / 39916800, 1.0 / 6227020800.0, -1.0 / 1307674368000.0}; /* proofs/sampling.md SA-10 */
static const double ffei_start_cos_coef[9] = {
    1.0, -0.5, 1.0 / 24, -1.0 / 720, 1.0 / 40320, /* proofs/sampling.md SA-10 */
    -1.0 / 3628800, 1.0 / 479001600, -1.0 / 87178291200.0, 1.0 / 20922789888000.0}; /* proofs/sampling.md SA-10 */

/* ffe_sampler.map of the strip map (the generic kind, include/ffe.h). */
enum { FFEI_SAMPLE_MAP_STRIP = 0 };

/* The sampler's map of (u1, u2) in [0,1)^2 to a world-frame direction, as
 * ffe_sample writes it (no checks: the caller checked u and the sampler).
 * Defined in src/sample.c. */
FFEI_HIDDEN void ffei_sample_direction(const ffe_sampler *sampler, double u1, double u2, double dir[3]);

/* n samples of one sampler with the given ISA (which must be available):
 * ffei_sample_direction of each (u[2i], u[2i+1]) into dirs + 3i, the strip
 * map's common path in lanes (src/sample_lanes.h), bit for bit the same
 * directions. If lanes_left is not NULL, it is incremented by the number of
 * samples that entered the lanes but were finished by the scalar code.
 * Defined in src/batch_simd.c. */
FFEI_HIDDEN void ffei_sample_batch_isa(ffei_batch_isa isa, const ffe_sampler *sampler, size_t n,
                                       const double *u, double *dirs, size_t *lanes_left);

/* n inverses with the given ISA (which must be available): ffe_sample_inverse
 * of each direction dirs + 3i into u + 2i and item_status[i], the strip map's
 * common case in lanes (src/sample_lanes.h), bit for bit the same values and
 * statuses. lanes_left as for ffei_sample_batch_isa. Defined in src/batch_simd.c. */
FFEI_HIDDEN void ffei_sample_inverse_batch_isa(ffei_batch_isa isa, const ffe_sampler *sampler, size_t n,
                                               const double *dirs, double *u, ffe_status *item_status,
                                               size_t *lanes_left);

/* 1 if the ISA can run on this machine. Defined in src/batch_simd.c. */
FFEI_HIDDEN int ffei_batch_isa_available(ffei_batch_isa isa);

/* The fastest available ISA. Defined in src/batch_simd.c. */
FFEI_HIDDEN ffei_batch_isa ffei_batch_best_isa(void);

/* Elements [begin, end) of the job with the given ISA, which must be
 * available: culling, the lane kernel, and the single call
 * for every element that leaves the common path. If lanes_left is not NULL,
 * it is incremented by the number of elements that went through the kernel
 * but were finished by the scalar code, and lanes_total by the number that
 * entered the kernel (for the measurements of bench/bench_batch.c).
 * Defined in src/batch_simd.c. */
FFEI_HIDDEN void ffei_batch_range(ffei_batch_isa isa, const ffei_batch_job *job, size_t begin,
                                size_t end, size_t *lanes_left, size_t *lanes_total);

/* ffe_front_facing_batch with an explicit ISA and thread threshold
 * (defined in src/batch.c): the public entry calls it with ffei_batch_best_isa() and the
 * measured break-even (BATCH_MIN_PER_THREAD); the tests call it with each
 * available ISA and min_per_thread = 1 (so that small inputs run on every
 * requested thread). FFE_ERR_BAD_OPTION if the ISA is not available.
 * Defined in src/batch.c. */
FFEI_HIDDEN ffe_status ffei_batch_with_isa(ffei_batch_isa isa, size_t min_per_thread, size_t n,
                                         const double *centers,
                                         const double *axes_x, const double *axes_y,
                                         const double *len_x, const double *len_y,
                                         const ffe_batch_options *options, ffe_cone *out,
                                         ffe_status *item_status);

#ifdef __cplusplus
}
#endif
/* C-1 by the pole count alone (proofs/certify.md; CR-4 in double-double):
 * N(mu), the number of eigenvalues below mu, is n_D(mu) = poles or poles + 1,
 * so "N <= bound" (at_most = 1) or "N >= bound" (at_most = 0) is proved (1),
 * refuted (0), or left to the sign of the secular function (-1). Shared by
 * certify.c's and cr_stage.c's count tests. */
static inline int ffei_pole_count_decides(int poles, int bound, int at_most)
{
    if (at_most)
        return poles + 1 <= bound ? 1 : poles > bound ? 0 : -1;
    return poles >= bound ? 1 : poles + 1 < bound ? 0 : -1;
}

#endif
