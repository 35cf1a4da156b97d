/*
 * The lane kernels of the batch entry and their dispatch (src/batch.c calls
 * ffe_batch_range). The kernel source is src/batch_lanes.h, compiled here
 * once per ISA with GNU C vector extensions: AVX-512 F+DQ (8 lanes), AVX2 + FMA
 * (4 lanes) and portable code (4 lanes, the compiler's baseline ISA); the
 * ISA is chosen at run time (__builtin_cpu_supports). Every one of them
 * gives results identical bit for bit to ffe_front_facing_want (see
 * src/batch_lanes.h; tested by tests/test_batch_simd.c on each ISA this
 * machine has). Without GNU C the portable ISA is the scalar loop.
 */
#include <math.h>
#include <stddef.h>
#include "internal.h"

/* Culling and bad bounds (as ffe_front_facing_batch documents): 1 if the
 * element's status is set here and it is not to be solved. */
static int batch_culled(const ffe_batch_job *job, size_t i)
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
 * scene's scale, as in ffe_solve_local). Only used to group lanes; a wrong
 * guess costs time, never a bit of the result. */
enum { BATCH_PATHS = 3 };
static int batch_path_hint(const ffe_batch_job *job, size_t i)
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

/* The reference: one single call per element. */
static void range_scalar(const ffe_batch_job *job, size_t begin, size_t end)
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

/* portable: the baseline ISA, libm's sqrt and fma (correctly rounded). 4
 * lanes: the compiler splits them into what the baseline has (GCC 12 fails
 * with an internal error on 2-lane 64-bit masks for SSE2). The functions
 * are static and inlined: the ABI note on vector arguments does not apply. */
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wpsabi"
#else
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
static inline double lane_sqrt(double x) { return sqrt(x); }
static inline double lane_fma(double a, double b, double c) { return fma(a, b, c); }
#define LANES 4
#define KSUFFIX _portable
#define KTARGET
#define KSQRT(v) KCAT(vsqrt_, KSUFFIX)(v)
#define KFMA(a, b, c) KCAT(vfma_, KSUFFIX)(a, b, c)
typedef double vd_lanes_portable __attribute__((vector_size(8 * LANES)));
static inline vd_lanes_portable vsqrt__portable(vd_lanes_portable v)
{
    for (int l = 0; l < LANES; ++l)
        v[l] = lane_sqrt(v[l]);
    return v;
}
static inline vd_lanes_portable vfma__portable(vd_lanes_portable a, vd_lanes_portable b,
                                               vd_lanes_portable c)
{
    for (int l = 0; l < LANES; ++l)
        a[l] = lane_fma(a[l], b[l], c[l]);
    return a;
}
#include "batch_lanes.h"
#undef LANES
#undef KSUFFIX
#undef KTARGET
#undef KSQRT
#undef KFMA

#if defined(__x86_64__) || defined(__i386__)
#define FFE_BATCH_X86 1
#include <immintrin.h>

/* AVX2 + FMA: 4 lanes in ymm registers */
#define LANES 4
#define KSUFFIX _avx2
#define KTARGET __attribute__((target("avx2,fma")))
#define KSQRT(v) ((vd)_mm256_sqrt_pd((__m256d)(v)))
#define KFMA(a, b, c) ((vd)_mm256_fmadd_pd((__m256d)(a), (__m256d)(b), (__m256d)(c)))
#define KSEL(m, a, b) ((vd)_mm256_blendv_pd((__m256d)(b), (__m256d)(a), (__m256d)(m)))
#define KANY(m) (_mm256_movemask_pd((__m256d)(m)) != 0)
#include "batch_lanes.h"
#undef KSEL
#undef KANY
#undef LANES
#undef KSUFFIX
#undef KTARGET
#undef KSQRT
#undef KFMA

/* AVX-512F + DQ: 8 lanes in zmm registers */
#define LANES 8
#define KSUFFIX _avx512
#define KTARGET __attribute__((target("avx512f,avx512dq,avx2,fma")))
#define KSQRT(v) ((vd)_mm512_sqrt_pd((__m512d)(v)))
#define KFMA(a, b, c) ((vd)_mm512_fmadd_pd((__m512d)(a), (__m512d)(b), (__m512d)(c)))
#define KSEL(m, a, b) \
    ((vd)_mm512_mask_blend_pd(_mm512_movepi64_mask((__m512i)(m)), (__m512d)(b), (__m512d)(a)))
#define KANY(m) (_mm512_movepi64_mask((__m512i)(m)) != 0)
#include "batch_lanes.h"
#undef KSEL
#undef KANY
#undef LANES
#undef KSUFFIX
#undef KTARGET
#undef KSQRT
#undef KFMA
#endif
#endif

int ffe_batch_isa_available(ffe_batch_isa isa)
{
    switch (isa) {
    case FFE_BATCH_ISA_SCALAR:
    case FFE_BATCH_ISA_PORTABLE:
        return 1;
    case FFE_BATCH_ISA_AVX2:
#ifdef FFE_BATCH_X86
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
        return 0;
#endif
    case FFE_BATCH_ISA_AVX512:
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

ffe_batch_isa ffe_batch_best_isa(void)
{
    if (ffe_batch_isa_available(FFE_BATCH_ISA_AVX512))
        return FFE_BATCH_ISA_AVX512;
    if (ffe_batch_isa_available(FFE_BATCH_ISA_AVX2))
        return FFE_BATCH_ISA_AVX2;
    return FFE_BATCH_ISA_PORTABLE;
}

void ffe_batch_range(ffe_batch_isa isa, const ffe_batch_job *job, size_t begin, size_t end,
                     size_t *lanes_left, size_t *lanes_total)
{
    switch (isa) {
#ifdef FFE_BATCH_X86
    case FFE_BATCH_ISA_AVX512:
        range__avx512(job, begin, end, lanes_left, lanes_total);
        return;
    case FFE_BATCH_ISA_AVX2:
        range__avx2(job, begin, end, lanes_left, lanes_total);
        return;
#endif
#ifdef FFE_BATCH_LANES_AVAILABLE
    case FFE_BATCH_ISA_PORTABLE:
        range__portable(job, begin, end, lanes_left, lanes_total);
        return;
#endif
    default:
        range_scalar(job, begin, end);
        return;
    }
}
