/* SPDX-License-Identifier: MIT */
/*
 * ffe: the front-facing ellipse that subtends the same solid angle as an
 * arbitrarily oriented ellipse (Heitz 2017), computed to high relative accuracy.
 *
 * Conventions. The observer is at the origin. An ellipse is given either by its
 * center C, two orthonormal axis directions Vx, Vy and half-lengths lx, ly >= 0
 * (ffe_front_facing), or by its center and any two conjugate semi-diameters a, b
 * (ffe_front_facing_conjugate): the ellipse is {C + u a + v b : u^2 + v^2 <= 1}.
 * The rays from the origin through the ellipse form an elliptic cone; the result
 * describes it as a front-facing ellipse: unit axis `dir` (toward the ellipse),
 * unit principal directions `major`, `minor` (a right-handed orthonormal frame
 * (major, minor, dir)), half-angle tangents tan_major >= tan_minor >= 0 and the
 * solid angle in steradians. The front-facing ellipse at distance d has center
 * d*dir and semi-axes d*tan_major*major, d*tan_minor*minor.
 *
 * Every function is reentrant and thread-safe: no global state, no allocation.
 * Every function returns FFE_OK or an error status; on error the output is not
 * written. ffe_strerror() names the status. No function returns NaN with FFE_OK.
 *
 * The accuracy contract, the degenerate kinds and the error table are in
 * README.md; the derivations are in proofs/ (files named after the sources).
 */
#ifndef FFE_H
#define FFE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__) && !defined(FFE_STATIC_ONLY)
#define FFE_API __attribute__((visibility("default")))
#else
#define FFE_API
#endif

#define FFE_VERSION_MAJOR 0
#define FFE_VERSION_MINOR 1
#define FFE_VERSION_PATCH 0
/* The version as one number, MAJOR * 10000 + MINOR * 100 + PATCH (the header
 * compiled against; ffe_version_number() is the library linked). These three
 * macros are the version's one source: the Makefile and the Python package
 * read it from here. */
#define FFE_VERSION_NUMBER (FFE_VERSION_MAJOR * 10000 + FFE_VERSION_MINOR * 100 + FFE_VERSION_PATCH)

/* Largest accepted deviation of the axes from orthonormality in
 * ffe_front_facing: | |Vx|^2 - 1 |, | |Vy|^2 - 1 | and |Vx.Vy| must not exceed it. */
#define FFE_AXIS_TOLERANCE 1e-6

typedef enum ffe_status {
    FFE_OK = 0,
    FFE_ERR_NULL_POINTER = 1,      /* an input or output pointer is NULL */
    FFE_ERR_NONFINITE = 2,         /* an input is NaN or infinite */
    FFE_ERR_NEGATIVE_LENGTH = 3,   /* len_x or len_y < 0 */
    FFE_ERR_ZERO_AXIS = 4,         /* an axis direction is the zero vector */
    FFE_ERR_AXIS_NOT_UNIT = 5,     /* an axis direction is not of unit length */
    FFE_ERR_AXES_NOT_ORTHOGONAL = 6, /* axis_x . axis_y beyond FFE_AXIS_TOLERANCE */
    FFE_ERR_PARALLEL_DIAMETERS = 7,  /* conjugate semi-diameters a, b are parallel (and not both zero) */
    FFE_ERR_BAD_TANGENT = 8,       /* ffe_cone_solid_angle: a tangent is NaN or < 0, or tan_minor > tan_major */
    FFE_ERR_SEED_BREAKDOWN = 9,    /* ffe_front_facing_seed only: the published method produced non-finite
                                      values or the wrong eigenvalue signs (it is not robust; see README) */
    FFE_ERR_BAD_OPTION = 10,       /* want has bits outside FFE_WANT_ALL, or a batch option is out of range */
    FFE_CULLED = 11,               /* not an error, batch item status only: skipped because its solid angle
                                      is provably below options.min_solid_angle; the item is not written */
    FFE_ERR_EXACT_LIMIT = 12,      /* exact path only (ffe_exact.h): the roundings were not decided within
                                      the precision limit, or the exact numbers exceed the size limit */
    FFE_ERR_SAMPLE_RANGE = 13,     /* sampling: a coordinate u is NaN or outside [0, 1) */
    FFE_ERR_ZERO_SOLID_ANGLE = 14, /* sampling: the cone's kind has solid angle 0 (edge_on, segment, point) */
    FFE_ERR_BAD_CONE = 15,         /* sampling: the ffe_cone's fields are invalid (unknown kind, vectors not
                                      finite / unit / orthogonal, tangents not 0 < tan_minor <= tan_major
                                      <= 2^250, circular with unequal tangents) */
    FFE_ERR_OUTSIDE_CONE = 16      /* sampling (inverse): the direction is zero, not finite, or not in the cone */
} ffe_status;

/* Output selection (ffe_front_facing_want, ffe_front_facing_batch): any
 * combination; kind is always written, fields not selected are left
 * untouched, and work they alone need is not done (README, "Output flags"). */
#define FFE_WANT_TANGENTS    1u  /* tan_major, tan_minor */
#define FFE_WANT_SOLID_ANGLE 2u  /* solid_angle */
#define FFE_WANT_DIR         4u  /* dir */
#define FFE_WANT_AXES        8u  /* major, minor */
#define FFE_WANT_ALL         15u

typedef enum ffe_kind {
    FFE_KIND_GENERIC = 0,          /* observer off the plane; a finite elliptic cone */
    FFE_KIND_CIRCULAR_CONE = 1,    /* tan_major == tan_minor: axes chosen canonically (README) */
    FFE_KIND_EDGE_ON = 2,          /* observer in the plane, outside: a flat wedge, tan_minor = 0, solid angle 0 */
    FFE_KIND_OBSERVER_INSIDE = 3,  /* observer in the plane, inside: tangents +inf, solid angle 2 pi */
    FFE_KIND_OBSERVER_ON_RIM = 4,  /* observer on the rim: tan_major = +inf, tan_minor = 1, solid angle pi */
    FFE_KIND_SEGMENT = 5,          /* one half-length is zero: a flat wedge, tan_minor = 0, solid angle 0 */
    FFE_KIND_POINT = 6             /* both half-lengths are zero: tangents 0, solid angle 0 */
} ffe_kind;

typedef struct ffe_cone {
    ffe_kind kind;
    double dir[3];      /* unit cone axis, toward the ellipse */
    double major[3];    /* unit principal direction of tan_major */
    double minor[3];    /* unit principal direction of tan_minor; minor = dir x major */
    double tan_major;   /* half-angle tangent along major, >= tan_minor */
    double tan_minor;   /* half-angle tangent along minor, >= 0 */
    double solid_angle; /* steradians, in [0, 2 pi] */
} ffe_cone;

/* The robust path. center, axis_x, axis_y: 3-vectors; axis_x, axis_y orthonormal
 * within FFE_AXIS_TOLERANCE (they are used as given: a deviation delta enters the
 * result as a perturbation of order delta; use ffe_front_facing_conjugate for
 * axes that are not orthonormal). len_x, len_y >= 0. Inputs may alias each
 * other, and out may overlap any input: every entry reads all of its inputs
 * before it writes an output (the batch entry is the exception: see there). */
FFE_API ffe_status ffe_front_facing(const double center[3], const double axis_x[3],
                            const double axis_y[3], double len_x, double len_y,
                            ffe_cone *out);

/* The same for an ellipse given by two conjugate semi-diameters a, b (any two
 * non-parallel vectors: the image of the unit disk under [a b]). a = b = 0 is a
 * point; exactly one of them zero is a segment. */
FFE_API ffe_status ffe_front_facing_conjugate(const double center[3], const double a[3],
                                      const double b[3], ffe_cone *out);

/* ffe_front_facing computing and writing only the fields selected by want
 * (FFE_WANT_*; kind always). Values written are identical, bit for bit, to
 * those of ffe_front_facing. FFE_ERR_BAD_OPTION for bits outside FFE_WANT_ALL. */
FFE_API ffe_status ffe_front_facing_want(const double center[3], const double axis_x[3],
                                 const double axis_y[3], double len_x, double len_y,
                                 unsigned want, ffe_cone *out);

/* Conservative bounds lower <= Omega <= upper on the solid angle of the
 * ellipse (same inputs and checks as ffe_front_facing), in about 40 flops and
 * no iteration: from the projected area over the nearest and farthest
 * distances and from the bounding sphere's cap (proofs/bounds.md, B-1..B-3).
 * Rounding is accounted for: the bounds hold for the exact solid angle. */
FFE_API ffe_status ffe_solid_angle_bounds(const double center[3], const double axis_x[3],
                                  const double axis_y[3], double len_x, double len_y,
                                  double *lower, double *upper);

/* Options of ffe_front_facing_batch. */
typedef struct ffe_batch_options {
    unsigned want;          /* FFE_WANT_* (as ffe_front_facing_want) */
    double min_solid_angle; /* >= 0; items whose upper bound (ffe_solid_angle_bounds) is below it
                               are skipped with status FFE_CULLED; 0 culls nothing */
    int threads;            /* >= 0; 0 or 1: the calling thread only; k > 1: up to k threads
                               (POSIX threads; results identical bit for bit to 1 thread) */
} ffe_batch_options;

/* n ellipses in arrays: centers, axes_x, axes_y hold 3n doubles (element i at
 * 3i), len_x, len_y n doubles. Each element is solved as by
 * ffe_front_facing_want (bit-identical results) into out[i], with its status in
 * item_status[i] (FFE_OK, FFE_CULLED or the element's error; out[i] is written
 * only for FFE_OK). One bad element never affects the others. options may be
 * NULL (FFE_WANT_ALL, no culling, one thread). Returns FFE_OK, or
 * FFE_ERR_NULL_POINTER / FFE_ERR_BAD_OPTION for the call itself (nothing
 * written). No allocation beyond the threads' own stacks. */
FFE_API ffe_status ffe_front_facing_batch(size_t n, const double *centers,
                                  const double *axes_x, const double *axes_y,
                                  const double *len_x, const double *len_y,
                                  const ffe_batch_options *options, ffe_cone *out,
                                  ffe_status *item_status);

/* Rigorous relative error bounds of a result (ffe_front_facing_bounded). */
typedef struct ffe_error_bound {
    int certified;      /* 1: the kind is proved to be the exact kind and the three bounds hold;
                           0: nothing is proved (the bounds are +inf) */
    double tan_major;   /* |computed - exact| <= tan_major * exact */
    double tan_minor;
    double solid_angle;
} ffe_error_bound;

/* The robust result with an a-posteriori error bound computed alongside it
 * (proofs/certify.md): the exact eigenvalues of the dual cone are enclosed by
 * interval sign tests of the secular function around the eigenvalues implied
 * by the computed tangents, which bounds the tangents, the solid angle and
 * the kind rigorously (the inputs read as exact rationals, as by the exact
 * path, ffe_exact.h). Only the generic kind can be certified: circular cones,
 * the observer in the plane, segments and points are left to the exact path
 * (certified = 0). Values identical, bit for bit, to ffe_front_facing's (every
 * branch of the solid angle has a written rounding bound, W-8). Same inputs and
 * checks. */
FFE_API ffe_status ffe_front_facing_bounded(const double center[3], const double axis_x[3],
                                    const double axis_y[3], double len_x, double len_y,
                                    ffe_cone *out, ffe_error_bound *bound);

/* Accuracy on demand (README, "Tolerance"; proofs/certify.md, C-7..C-12): the
 * range of tol. */
#define FFE_TOL_MIN 0x1p-52
#define FFE_TOL_MAX 0x1p-3

/* ffe_front_facing_want at a relative tolerance tol in [FFE_TOL_MIN,
 * FFE_TOL_MAX] (else FFE_ERR_BAD_OPTION, as for want bits outside
 * FFE_WANT_ALL): the cheapest evaluation the library can prove within tol for
 * the tangents and (if selected) the solid angle: the secular iteration
 * stopped at the first proved eigenvalue enclosure of relative half-width
 * tol/4 (from local coordinates in plain double with a proved radius where
 * tol leaves room for it), the far-field closed form as soon as its model
 * error allows, and otherwise the default evaluation (ffe_front_facing_want's
 * values, bit for bit). *bound is what was proved for the values written: |computed - exact|
 * <= bound * exact for tan_major, tan_minor and, if selected, solid_angle
 * (+inf if not selected); certified = 1 iff every selected bound is proved and
 * <= tol. Proved: the finite cones (generic, circular_cone) with both
 * half-lengths > 0, and the point; the other kinds get certified = 0 and +inf
 * (their values are the default ones). The kind is decided as by
 * ffe_front_facing (between generic and circular_cone, by the computed
 * tangents, as there); dir and the axes are not bounded. Below tol = 2^-44
 * the result is always the default one and its proved bound (about 2^-45 at
 * best) exceeds tol: certified = 0. Same inputs and checks as
 * ffe_front_facing_want; bound must not be NULL. */
FFE_API ffe_status ffe_front_facing_tol(const double center[3], const double axis_x[3],
                                const double axis_y[3], double len_x, double len_y,
                                unsigned want, double tol, ffe_cone *out,
                                ffe_error_bound *bound);

/* ffe_front_facing_batch at tolerance tol: each element as by
 * ffe_front_facing_tol(..., options->want, tol, &out[i], &bounds[i]) (bounds[i]
 * written with out[i], for FFE_OK only); culling and threads as in
 * ffe_front_facing_batch (results identical bit for bit for any thread
 * count). FFE_ERR_BAD_OPTION for a bad option or tol. */
FFE_API ffe_status ffe_front_facing_batch_tol(size_t n, const double *centers,
                                      const double *axes_x, const double *axes_y,
                                      const double *len_x, const double *len_y,
                                      const ffe_batch_options *options, double tol,
                                      ffe_cone *out, ffe_error_bound *bounds,
                                      ffe_status *item_status);

/* Solid angle only (same inputs and checks as ffe_front_facing). */
FFE_API ffe_status ffe_solid_angle(const double center[3], const double axis_x[3],
                           const double axis_y[3], double len_x, double len_y,
                           double *solid_angle);

/* Solid angle of the elliptic cone with half-angle tangents
 * tan_major >= tan_minor >= 0; tan_major may be +inf (a wedge: 4 atan(tan_minor)). */
FFE_API ffe_status ffe_cone_solid_angle(double tan_major, double tan_minor, double *solid_angle);

/* The published method (Heitz 2017) as published: the cone quadric Q formed
 * explicitly in the ellipse frame and a 3x3 symmetric eigensolver (analytic
 * trigonometric cubic). Kept as the baseline for comparison: it is NOT the
 * robust path and loses all digits far away or near edge-on (README). Same
 * inputs and checks as ffe_front_facing; kinds are decided from its own values. */
FFE_API ffe_status ffe_front_facing_seed(const double center[3], const double axis_x[3],
                                 const double axis_y[3], double len_x, double len_y,
                                 ffe_cone *out);

/*
 * Sampling directions uniformly in the cone's solid angle (proofs/sampling.md).
 *
 * ffe_sampler_init sets up, once per cone, an area-preserving map from the
 * unit square [0,1)^2 onto the directions inside the cone: a uniform (u1, u2)
 * gives a direction of density 1/solid_angle (up to rounding), and
 * ffe_sample_inverse maps a direction back to its (u1, u2) (for multiple
 * importance sampling and QMC). Degenerate kinds:
 *   generic:         the strip map (SA-2..SA-5): u1 picks the slab between
 *                    half-planes through the minor axis (major coordinate
 *                    increasing with u1), u2 the position across it (minor
 *                    coordinate increasing with u2); u1 is found by a
 *                    safeguarded Halley/Newton iteration on a shifted R_J
 *                    (one evaluation per sample from the start of SA-10);
 *   circular_cone:   the polar map in closed form (SA-8): azimuth 2 pi u1 from
 *                    major toward minor, 1 - cos(theta) = u2 (1 - cos(half-angle));
 *   observer_inside: the hemisphere around dir (SA-9), the limit of the strip
 *                    map as both tangents grow;
 *   observer_on_rim: the lune |minor coordinate| <= dir coordinate, solid
 *                    angle pi (SA-9), the strip map's limit tan_major -> inf,
 *                    tan_minor = 1; the cone's tangents are not read;
 *   edge_on, segment, point: FFE_ERR_ZERO_SOLID_ANGLE (nothing to sample).
 * The map changes between kinds (a cone within rounding of circular but of
 * kind generic uses the strip map). The sampler holds no pointer; it may be
 * copied and shared between threads (read only after init).
 */
typedef struct ffe_sampler {
    ffe_kind kind;        /* the cone's kind */
    int map;              /* 0 strip (generic), 1 polar (circular), 2 hemisphere, 3 lune */
    double dir[3], major[3], minor[3]; /* the cone's frame, copied */
    double tan_major;     /* a; for the hemisphere and the lune as given (not used) */
    double tan_minor;     /* b */
    double solid_angle;   /* Omega of the map's image: the pdf of a sample is 1/solid_angle */
    double alpha, beta;   /* 1 + a^2, 1 + b^2 (strip map) */
    double rj_center;     /* R_J(0, alpha, beta, 1): half the cone's measure is (2/3) a b rj_center */
    double rj_center_error; /* the written relative rounding bound of rj_center (W-8, SA-6) */
    double cap_height;    /* circular: 1 - 1/sqrt(1 + a^2), written cancellation-free (SA-8) */
    /* strip map, the start of the iteration (SA-10; not part of any bound):
     * the cosine series of the slab measure in 2 chi, its sine coefficients */
    int series_terms;     /* n: 0 (no series: tan_major above about 4.5), else 2..32 */
    double series_scale;  /* 1/(A_0 pi) */
    double series[33];    /* series[0] = A_0, series[k] = A_k / k for 1 <= k <= n; n = 0: series[0] = atan(b) */
} ffe_sampler;

/* Validates the cone (FFE_ERR_BAD_CONE, FFE_ERR_ZERO_SOLID_ANGLE,
 * FFE_ERR_NULL_POINTER) and fills the sampler. The frame vectors must be unit
 * and orthogonal within FFE_AXIS_TOLERANCE (as ffe_front_facing returns
 * them). No allocation; the solid angle's kernel (rj_center is derived from
 * it, SA-6), and for the strip map the start's series (SA-10: n + 1
 * closed-form evaluations, n = 2..32). */
FFE_API ffe_status ffe_sampler_init(const ffe_cone *cone, ffe_sampler *sampler);

/* The direction (unit 3-vector, world frame) of (u1, u2) in [0,1)^2;
 * FFE_ERR_SAMPLE_RANGE (nothing written) for u outside. dir may not alias
 * the sampler. */
FFE_API ffe_status ffe_sample(const ffe_sampler *sampler, double u1, double u2, double dir[3]);

/* The inverse map: the (u1, u2) in [0,1)^2 of a direction in the cone (any
 * nonzero finite length: it is normalized). A direction within rounding
 * outside the cone (FFE_SAMPLE_INSIDE_SLACK of proofs/sampling.md SA-7: 2^-50
 * relative to the cone's size plus 2^-50 absolute) is accepted and mapped to
 * the boundary; beyond it, FFE_ERR_OUTSIDE_CONE (nothing written). */
FFE_API ffe_status ffe_sample_inverse(const ffe_sampler *sampler, const double dir[3], double u[2]);

/* n samples of one cone: u holds 2n doubles (u1, u2 of sample i at 2i), dirs
 * receives 3n. Every u is checked first: if one is outside [0,1), returns
 * FFE_ERR_SAMPLE_RANGE and writes nothing. dirs may not overlap u. The strip
 * map (kind generic, tan_major <= about 4.5) runs in SIMD lanes (AVX-512, AVX2 or
 * portable C, chosen at run time), about 3x faster per sample than ffe_sample
 * with AVX2; each direction is identical, bit for bit, to ffe_sample's. No
 * allocation, no threads. */
FFE_API ffe_status ffe_sample_batch(const ffe_sampler *sampler, size_t n, const double *u, double *dirs);

/* n inverses: dirs holds 3n doubles, u receives 2n; item_status[i] is
 * ffe_sample_inverse's status for direction i (u[2i], u[2i+1] are written
 * only for FFE_OK), one bad direction does not affect the others. Returns
 * FFE_OK or FFE_ERR_NULL_POINTER. The strip map's common case runs in SIMD
 * lanes (as ffe_sample_batch); values and statuses are ffe_sample_inverse's,
 * bit for bit. */
FFE_API ffe_status ffe_sample_inverse_batch(const ffe_sampler *sampler, size_t n, const double *dirs,
                                            double *u, ffe_status *item_status);

/* Input checks used by every entry, exposed so callers (and the Python
 * binding) can name the offending argument: on error *bad_argument is its
 * position (0 center, 1 axis_x / a, 2 axis_y / b, 3 len_x, 4 len_y), else -1.
 * bad_argument may be NULL. */
FFE_API ffe_status ffe_check_ellipse(const double center[3], const double axis_x[3],
                             const double axis_y[3], double len_x, double len_y,
                             int *bad_argument);
FFE_API ffe_status ffe_check_conjugate(const double center[3], const double a[3], const double b[3],
                               int *bad_argument);

/* "generic", "circular_cone", "edge_on", "observer_inside", "observer_on_rim",
 * "segment", "point"; "unknown" for any other value. */
FFE_API const char *ffe_kind_name(ffe_kind kind);

/* A static English message for a status; "unknown status" for other values. */
FFE_API const char *ffe_strerror(ffe_status status);

/* The version of the library linked: "MAJOR.MINOR.PATCH" (a static string)
 * and FFE_VERSION_NUMBER's encoding of it; compare with the FFE_VERSION_*
 * macros of the header a program was compiled against. */
FFE_API const char *ffe_version(void);
FFE_API int ffe_version_number(void);

#ifdef __cplusplus
}
#endif
#endif /* FFE_H */
