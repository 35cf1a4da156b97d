/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * ffe_exact: the exact path of ffe (C++17 on CGAL, GMP and MPFR behind a C
 * API; link with -lffe_exact). The float64 inputs are taken as exact
 * rationals, with the same reading as the robust path (ffe.h): local
 * coordinates x = C.Vx, y = C.Vy, z = det[C, Vx, Vy], the axes used as given.
 *
 * Reentrant and thread-safe (no global state); it allocates (GMP/MPFR
 * numbers) and is about a thousand times slower than the float path: it is
 * the reference and the decision procedure, not the renderer's path.
 */
#ifndef FFE_EXACT_H
#define FFE_EXACT_H
#include "ffe.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The stage that decided a classification: interval arithmetic
 * (CGAL::Interval_nt on the float inputs) or exact rationals (CGAL::Gmpq). */
typedef enum ffe_exact_stage {
    FFE_STAGE_INTERVAL = 1,
    FFE_STAGE_EXACT = 2
} ffe_exact_stage;

typedef struct ffe_exact_classification {
    ffe_kind kind;     /* the exact kind (circular_cone: a repeated positive eigenvalue) */
    int exact_circle;  /* 1 if len_x == len_y > 0 */
    int stage;         /* the last stage needed by any of the decisions (ffe_exact_stage) */
    int stage_height;  /* the stage that decided the sign of z */
    int stage_rim;     /* for z == 0: the stage that decided inside / rim / outside; 0 if not needed */
    int stage_circular;/* for z != 0: the stage that decided circular or not; 0 if not needed */
} ffe_exact_classification;

/* Certified classification of every input (same inputs and checks as
 * ffe_front_facing). */
FFE_API ffe_status ffe_exact_classify(const double center[3], const double axis_x[3],
                              const double axis_y[3], double len_x, double len_y,
                              ffe_exact_classification *out);

/* Correctly rounded tangents and solid angle with enclosures.
 * tan_major, tan_minor: the exact values rounded to nearest (roots of the
 * characteristic polynomial isolated by CGAL's univariate algebraic kernel and
 * refined until the rounding is decided: Ziv's strategy from 120 bits up to
 * max_bits); [lo, hi] enclose the exact values. solid_angle: Carlson's R_J in
 * MPFR with the truncation and rounding bound of proofs/exact.md: the
 * enclosure is rigorous under that bound, the value its rounding to nearest.
 * For the kinds without a finite cone the documented values are returned
 * (tangents +inf or 0, solid angle 2 pi, pi or 0) with point enclosures.
 * FFE_ERR_EXACT_LIMIT if the roundings are not decided at max_bits (ties of
 * hostile inputs) or the numbers exceed the size limits (proofs/exact.md).
 * max_bits must lie in [120, 2^20] (the first refinement is at 120 bits, and
 * each doubles the precision): FFE_ERR_BAD_OPTION otherwise, nothing written.
 * The same input checks and statuses as ffe_front_facing otherwise. */
typedef struct ffe_exact_cone {
    ffe_kind kind;
    double tan_major, tan_minor, solid_angle;
    double tan_major_lo, tan_major_hi;
    double tan_minor_lo, tan_minor_hi;
    double solid_angle_lo, solid_angle_hi;
    int bits;          /* the working precision at which all roundings were decided */
    int stage;         /* the classification's deciding stage */
    /* Directions (proofs/exact.md, X-5), each component correctly rounded: the
     * robust path's construction in exact arithmetic (local eigenvectors mapped
     * through the axes as given, major orthogonalized against dir, minor =
     * dir x major, all normalized). directions: 2 for dir, major, minor (the
     * generic kind), 1 for dir only (a circular cone: major, minor NaN), 0 for
     * none (the other kinds, or a rounding undecided at max_bits: NaN). */
    int directions;
    double dir[3], major[3], minor[3];
    double dir_lo[3], dir_hi[3];      /* enclosures of each exact component */
    double major_lo[3], major_hi[3];
    double minor_lo[3], minor_hi[3];
} ffe_exact_cone;

#define FFE_EXACT_DEFAULT_MAX_BITS 4096

#define FFE_EXACT_MIN_BITS 120 /* proofs/exact.md X-2: the first working precision of Ziv's strategy (doubled up to max_bits), and the least max_bits accepted. */
#define FFE_EXACT_MAX_BITS_LIMIT 1048576 /* proofs/exact.md X-4: the largest max_bits accepted (2^20), a bound on the work of a call. */

FFE_API ffe_status ffe_exact_front_facing(const double center[3], const double axis_x[3],
                                  const double axis_y[3], double len_x, double len_y,
                                  int max_bits, ffe_exact_cone *out);

/* The certified path: the robust float64 result when its a-posteriori bound
 * (ffe_front_facing_bounded, proofs/certify.md) proves the kind and a relative
 * error of at most `tolerance` for tan_major, tan_minor and solid_angle;
 * otherwise kind, tangents and solid angle from ffe_exact_front_facing
 * (correctly rounded tangents; the solid angle within its X-3 enclosure).
 * Either way the kind is the exact kind and the three values are within
 * tolerance of the exact values, relatively; info->bound holds the bounds
 * achieved. The exception is a value outside the normal range of binary64,
 * where no relative bound holds: one above it is returned as +inf (its
 * rounding to nearest) with bound +inf, one below DBL_MIN as its rounding
 * with bound 2^-1075 / (the enclosure's lower end), +inf when that is 0. Directions: the robust path's when certified (not covered by the
 * bound); on fallback the exact path's correctly rounded ones where it has
 * them, else the robust path's. tolerance: 0 for FFE_CERTIFIED_DEFAULT_TOLERANCE, else in
 * [2^-52, 2^-10] (FFE_ERR_BAD_OPTION otherwise; below about 2^-43 every
 * generic input falls back to the exact path). info may be NULL.
 * FFE_ERR_EXACT_LIMIT as ffe_exact_front_facing (fallback only). */
#define FFE_CERTIFIED_DEFAULT_TOLERANCE 0x1p-40

#define FFE_CERTIFIED_MIN_TOLERANCE 0x1p-52 /* proofs/certify.md C-6: the least tolerance accepted (2u: a correctly rounded result meets it). */
#define FFE_CERTIFIED_MAX_TOLERANCE 0x1p-10 /* proofs/certify.md C-5: the largest tolerance accepted (the certificate's solid-angle bound needs eps < 2^-10). */

typedef struct ffe_certified_info {
    ffe_error_bound bound; /* the relative bounds that hold for the returned values */
    int fallback;          /* 0: the float result was certified; 1: the exact path answered */
} ffe_certified_info;

FFE_API ffe_status ffe_front_facing_certified(const double center[3], const double axis_x[3],
                                      const double axis_y[3], double len_x, double len_y,
                                      double tolerance, ffe_cone *out, ffe_certified_info *info);


/* Correctly rounded results in stages (Ziv; proofs/cr.md): tan_major,
 * tan_minor and solid_angle are the exact values (the inputs read as exact
 * rationals, as above) rounded to nearest, the kind is the exact kind, and
 * dir, major, minor are the exact path's correctly rounded components
 * where it defines them (info->directions: 2 for dir, major, minor; 1 for dir
 * only, a circular cone; 0 for none: then they are the robust path's, not
 * correctly rounded). Every value is bit-identical to ffe_exact_front_facing's
 * at FFE_EXACT_DEFAULT_MAX_BITS; only the stage that decides it differs:
 *   FFE_CR_STAGE_FLOAT  the robust float result and its a-posteriori
 *                       enclosure (ffe_front_facing_bounded), accepted when
 *                       both ends of the enclosure round to the same double;
 *   FFE_CR_STAGE_DD     a double-double evaluation of the local problem with a
 *                       proved bound (proofs/cr.md), accepted likewise;
 *   FFE_CR_STAGE_EXACT  the exact path (ffe_exact_front_facing).
 * info (may be NULL) says which stage decided each output (0: not computed, or
 * for the directions not correctly rounded). FFE_ERR_EXACT_LIMIT as
 * ffe_exact_front_facing (exact stage only). Same inputs, checks and statuses
 * as ffe_front_facing otherwise; out may overlap the inputs. */
typedef enum ffe_cr_stage {
    FFE_CR_STAGE_NONE = 0,
    FFE_CR_STAGE_FLOAT = 1,
    FFE_CR_STAGE_DD = 2,
    FFE_CR_STAGE_EXACT = 3
} ffe_cr_stage;

typedef struct ffe_cr_info {
    int kind;         /* the stage that proved the kind (ffe_cr_stage) */
    int tan_major;    /* the stage that decided the rounding of tan_major */
    int tan_minor;
    int solid_angle;
    int dir;          /* the stage that decided dir, major, minor (0: not correctly rounded) */
    int directions;   /* 2: dir, major, minor correctly rounded; 1: dir only; 0: none */
} ffe_cr_info;

FFE_API ffe_status ffe_front_facing_correctly_rounded(const double center[3], const double axis_x[3],
                                              const double axis_y[3], double len_x, double len_y,
                                              ffe_cone *out, ffe_cr_info *info);

/* The same, computing and writing only the fields selected by want (FFE_WANT_*;
 * kind always): a caller that needs no directions never pays the exact stage
 * for them. The values written are those of ffe_front_facing_correctly_rounded;
 * fields not selected are left untouched. FFE_ERR_BAD_OPTION for bits outside
 * FFE_WANT_ALL. */
FFE_API ffe_status ffe_front_facing_correctly_rounded_want(const double center[3], const double axis_x[3],
                                                   const double axis_y[3], double len_x, double len_y,
                                                   unsigned want, ffe_cone *out, ffe_cr_info *info);

#ifdef __cplusplus
}
#endif
#endif /* FFE_EXACT_H */
