/* SPDX-License-Identifier: MIT */
/*
 * The lane kernels of the batch entry and their dispatch (src/batch.c calls
 * ffei_batch_range). The kernel source is src/batch_lanes.h, compiled here
 * once per ISA with GNU C vector extensions: AVX-512 F+DQ (8 lanes), AVX2 + FMA
 * (4 lanes) and portable code (4 lanes, the compiler's baseline ISA); the
 * ISA is chosen at run time (__builtin_cpu_supports). Every one of them
 * gives results identical bit for bit to ffe_front_facing_want (see
 * src/batch_lanes.h; tested by tests/test_batch_simd.c on each ISA this
 * machine has). Without GNU C the portable ISA is the scalar loop.
 */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include "internal.h"

/* Culling and bad bounds (as ffe_front_facing_batch documents): 1 if the
 * element's status is set here and it is not to be solved. */
static int batch_culled(const ffei_batch_job *job, size_t i)
{
    if (!(job->min_solid_angle > 0.0))
        return 0;
    double lower, upper;
    ffe_status st = ffe_solid_angle_bounds(job->centers + 3 * i, job->axes_x + 3 * i,
                                           job->axes_y + 3 * i, job->len_x[i], job->len_y[i],
                                           &lower, &upper);
    if (st != FFE_OK) {
        job->item_status[i] = st;
        return 1;
    }
    if (upper < job->min_solid_angle) {
        job->item_status[i] = FFE_CULLED;
        return 1;
    }
    return 0;
}

/* The path an element will probably take in the kernel, from a few
 * operations on its inputs: 0 the secular iteration, 1 a circle (merged
 * poles), 2 the far field (its larger half-length below about 2^-30 of the
 * scene's scale, as in ffei_solve_local). Only used to group lanes; a wrong
 * guess costs time, never a bit of the result. */
#if defined(__GNUC__)
enum { BATCH_PATHS = 3 };
static int batch_path_hint(const ffei_batch_job *job, size_t i)
{
    const double *c = job->centers + 3 * i;
    double lx = job->len_x[i], ly = job->len_y[i];
    double l1 = lx > ly ? lx : ly;
    double m = fabs(c[0]) > fabs(c[1]) ? fabs(c[0]) : fabs(c[1]);
    m = m > fabs(c[2]) ? m : fabs(c[2]);
    if (l1 <= 0x1p-31 * m)
        return 2;
    return lx == ly ? 1 : 0;
}
#endif

/* The reference: one single call per element. */
static void range_scalar(const ffei_batch_job *job, size_t begin, size_t end)
{
    for (size_t i = begin; i < end; ++i) {
        if (batch_culled(job, i))
            continue;
        job->item_status[i] = ffe_front_facing_want(job->centers + 3 * i, job->axes_x + 3 * i,
                                                    job->axes_y + 3 * i, job->len_x[i],
                                                    job->len_y[i], job->want, &job->out[i]);
    }
}

#if defined(__GNUC__)
#define FFE_BATCH_LANES_AVAILABLE 1

/* portable: the baseline ISA, libm's sqrt and fma (correctly rounded) per
 * lane. 4 lanes, which the compiler splits into what the baseline has (with 2,
 * GCC 12 stops with an internal error in gimple_expand_vec_cond_expr for
 * SSE2). Every helper is inlined: GCC's note on the ABI of 32-byte vector
 * arguments without AVX (-Wpsabi; a note, printed once) does not apply. */
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wpsabi"
#else
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
#define LANES 4
#define KSUFFIX _portable
#define KTARGET
#include "batch_lanes.h"
#undef LANES
#undef KSUFFIX
#undef KTARGET

#if defined(__x86_64__) || defined(__i386__)
#define FFE_BATCH_X86 1
#include <immintrin.h>

/* Hardware vectors per lane vector. 2 would give the out-of-order core two
 * independent chains, but GCC 12 lowers the 128-byte generic vectors through
 * memory: 2.9x slower than 1 (bench/bench_batch.c). The kernel is bound by
 * the throughput of division and square root (about 70 and 22 per element on
 * the generic scene), which wider vectors do not change. */
#ifndef KPARTS_X86
#define KPARTS_X86 1
#endif

/* AVX2 + FMA: ymm registers, 4 lanes each */
#define KHW __m256d
#define KHW_LANES 4
#define LANES (4 * KPARTS_X86)
#define KSUFFIX _avx2
#define KTARGET __attribute__((target("avx2,fma")))
#define KHW_SQRT(h) _mm256_sqrt_pd(h)
#define KHW_FMA(a, b, c) _mm256_fmadd_pd(a, b, c)
#define KHW_SEL(m, a, b) _mm256_blendv_pd(b, a, m)
#define KHW_ANY(m) (_mm256_movemask_pd(m) != 0)
#include "batch_lanes.h"
#undef KHW
#undef KHW_LANES
#undef LANES
#undef KSUFFIX
#undef KTARGET
#undef KHW_SQRT
#undef KHW_FMA
#undef KHW_SEL
#undef KHW_ANY

/* AVX-512 F + DQ: zmm registers, 8 lanes each */
#define KHW __m512d
#define KHW_LANES 8
#define LANES (8 * KPARTS_X86)
#define KSUFFIX _avx512
#define KTARGET __attribute__((target("avx512f,avx512dq,avx2,fma")))
#define KHW_SQRT(h) _mm512_sqrt_pd(h)
#define KHW_FMA(a, b, c) _mm512_fmadd_pd(a, b, c)
#define KHW_SEL(m, a, b) _mm512_mask_blend_pd(_mm512_movepi64_mask((__m512i)(m)), b, a)
#define KHW_ANY(m) (_mm512_movepi64_mask((__m512i)(m)) != 0)
#include "batch_lanes.h"
#undef KHW
#undef KHW_LANES
#undef LANES
#undef KSUFFIX
#undef KTARGET
#undef KHW_SQRT
#undef KHW_FMA
#undef KHW_SEL
#undef KHW_ANY
#endif
#endif

int ffei_batch_isa_available(ffei_batch_isa isa)
{
    switch (isa) {
    case FFEI_BATCH_ISA_SCALAR:
    case FFEI_BATCH_ISA_PORTABLE:
        return 1;
    case FFEI_BATCH_ISA_AVX2:
#ifdef FFE_BATCH_X86
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
        return 0;
#endif
    case FFEI_BATCH_ISA_AVX512:
#ifdef FFE_BATCH_X86
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq")
               && __builtin_cpu_supports("avx2")
               && __builtin_cpu_supports("fma");
#else
        return 0;
#endif
    }
    return 0;
}

ffei_batch_isa ffei_batch_best_isa(void)
{
    if (ffei_batch_isa_available(FFEI_BATCH_ISA_AVX512))
        return FFEI_BATCH_ISA_AVX512;
    if (ffei_batch_isa_available(FFEI_BATCH_ISA_AVX2))
        return FFEI_BATCH_ISA_AVX2;
    return FFEI_BATCH_ISA_PORTABLE;
}

/* The tolerance mode: one ffe_front_facing_tol per element (no lanes). */
static void range_tol(const ffei_batch_job *job, size_t begin, size_t end)
{
    for (size_t i = begin; i < end; ++i) {
        if (batch_culled(job, i))
            continue;
        job->item_status[i] = ffe_front_facing_tol(job->centers + 3 * i, job->axes_x + 3 * i,
                                                   job->axes_y + 3 * i, job->len_x[i],
                                                   job->len_y[i], job->want, job->tol,
                                                   &job->out[i], &job->bounds[i]);
    }
}

void ffei_batch_range(ffei_batch_isa isa, const ffei_batch_job *job, size_t begin, size_t end,
                     size_t *lanes_left, size_t *lanes_total)
{
    if (job->tol > 0.0) {
        range_tol(job, begin, end);
        return;
    }
    switch (isa) {
#ifdef FFE_BATCH_X86
    case FFEI_BATCH_ISA_AVX512:
        range__avx512(job, begin, end, lanes_left, lanes_total);
        return;
    case FFEI_BATCH_ISA_AVX2:
        range__avx2(job, begin, end, lanes_left, lanes_total);
        return;
#endif
#ifdef FFE_BATCH_LANES_AVAILABLE
    case FFEI_BATCH_ISA_PORTABLE:
        range__portable(job, begin, end, lanes_left, lanes_total);
        return;
#endif
    default: /* the scalar loop: no lanes to count */
        (void)lanes_left;
        (void)lanes_total;
        range_scalar(job, begin, end);
        return;
    }
}

/* The sampler's lane kernels of one ISA (src/sample_lanes.h); NULL for SCALAR
 * (and an ISA not compiled here). */
typedef struct sample_kernels {
    void (*sample)(const ffe_sampler *, size_t, const double *, double *, size_t *);
    void (*inverse)(const ffe_sampler *, size_t, const double *, double *, ffe_status *, size_t *);
} sample_kernels;

static const sample_kernels *sample_kernels_for(ffei_batch_isa isa)
{
    switch (isa) {
#ifdef FFE_BATCH_X86
    case FFEI_BATCH_ISA_AVX512: {
        static const sample_kernels k = {sample_batch__avx512, inverse_batch__avx512};
        return &k;
    }
    case FFEI_BATCH_ISA_AVX2: {
        static const sample_kernels k = {sample_batch__avx2, inverse_batch__avx2};
        return &k;
    }
#endif
#ifdef FFE_BATCH_LANES_AVAILABLE
    case FFEI_BATCH_ISA_PORTABLE: {
        static const sample_kernels k = {sample_batch__portable, inverse_batch__portable};
        return &k;
    }
#endif
    default:
        return NULL;
    }
}

/* The sampler's batch: the strip map in lanes, the scalar map for the rest;
 * SCALAR is one ffei_sample_direction per sample. */
void ffei_sample_batch_isa(ffei_batch_isa isa, const ffe_sampler *sampler, size_t n,
                           const double *u, double *dirs, size_t *lanes_left)
{
    const sample_kernels *k = sample_kernels_for(isa);
    if (k) {
        k->sample(sampler, n, u, dirs, lanes_left);
        return;
    }
    for (size_t i = 0; i < n; ++i)
        ffei_sample_direction(sampler, u[2 * i], u[2 * i + 1], dirs + 3 * i);
}

/* The sampler's inverse batch: the strip map in lanes, ffe_sample_inverse for
 * the rest; SCALAR is one ffe_sample_inverse per direction. */
void ffei_sample_inverse_batch_isa(ffei_batch_isa isa, const ffe_sampler *sampler, size_t n,
                                   const double *dirs, double *u, ffe_status *item_status,
                                   size_t *lanes_left)
{
    const sample_kernels *k = sample_kernels_for(isa);
    if (k) {
        k->inverse(sampler, n, dirs, u, item_status, lanes_left);
        return;
    }
    for (size_t i = 0; i < n; ++i)
        item_status[i] = ffe_sample_inverse(sampler, dirs + 3 * i, u + 2 * i);
}
