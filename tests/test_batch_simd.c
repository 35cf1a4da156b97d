/* SPDX-License-Identifier: MIT */
/*
 * The batch entry against the single call, bit for bit (issue 15): every ISA
 * of the lane kernel available on this machine (src/batch_simd.c: scalar
 * reference loop, portable lanes, AVX2, AVX-512), every want combination,
 * 1, 2, 3 and 7 threads, with and without culling, on the stress driver's
 * input families (tests/stress/stress.c: generic, far, near edge-on,
 * circles, thin, frontal, huge and close, axis-aligned in-plane; segments and
 * points; a power-of-two scale of the scene over 2^-1000 .. 2^1000) with bad
 * elements mixed in. Every output struct is compared whole (memcmp, after the
 * same sentinel fill: the selected fields, kind, and the fields not selected
 * left untouched), and every status.
 *
 *   build/test_batch_simd [N] [SEED]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ffe.h"
#include "internal.h"
#include "random_frame.h"

static unsigned long long state;
static double uniform(void)
{
    state ^= state << 13; state ^= state >> 7; state ^= state << 17;
    return (double)(state >> 11) * 0x1p-53;
}

typedef struct { double c[3], vx[3], vy[3], lx, ly; } input;

/* The families of tests/stress/stress.c (draw), with a wider scale range. */
static void draw(input *in)
{
    int f = (int)(uniform() * 8);
    double local[3];
    for (int k = 0; k < 3; ++k) local[k] = 6.0 * (uniform() - 0.5);
    int pow2 = uniform() < 0.5;
    double lx = pow2 ? ldexp(1.0, (int)(4 * uniform()) - 2) : 0.2 + 2 * uniform();
    double ly = pow2 ? lx * ldexp(1.0, -(int)(6 * uniform())) : lx * (0.05 + 0.95 * uniform());
    switch (f) {
    case 1: { double s = pow(10.0, 3 + 12 * uniform()); for (int k = 0; k < 3; ++k) local[k] *= s; break; }
    case 2: case 7: local[2] *= pow(10.0, -3 - 15 * uniform()); break;
    case 3: ly = pow2 ? lx : lx * (1 - pow(10.0, -1 - 14 * uniform())); break;
    case 4: ly = pow2 ? lx * ldexp(1.0, -(int)(40 * uniform())) : lx * pow(10.0, -2 - 10 * uniform()); break;
    case 5: local[0] *= pow(10.0, -3 - 12 * uniform()); local[1] *= pow(10.0, -3 - 12 * uniform()); break;
    case 6: local[0] *= 0.3 * lx; local[1] *= 0.3 * ly; local[2] = lx * pow(10.0, -1 - 11 * uniform()); break;
    default: break;
    }
    if (f == 7 && uniform() < 0.25)
        local[2] = 0.0;
    if (uniform() < 0.02)
        ly = uniform() < 0.5 ? 0.0 : ly;
    if (uniform() < 0.005)
        lx = ly = 0.0;
    if (uniform() < 0.01)
        local[(int)(3 * uniform())] = 0.0; /* a principal plane: deflation */
    if (uniform() < 0.03) {
        /* extreme ratios: thin ellipses down to ly/lx = 2^-1000 (the closed
         * form of S-12a, the rescaled model roots of S-7b) and coordinates
         * far below the scene's scale, each with its own exponent */
        ly = lx * ldexp(1.0, -(int)(1000 * uniform()));
        for (int k = 0; k < 3; ++k)
            if (uniform() < 0.4)
                local[k] *= ldexp(1.0, -(int)(700 * uniform()));
    }
    if (f == 7) {
        memset(in->vx, 0, sizeof in->vx); memset(in->vy, 0, sizeof in->vy);
        in->vx[0] = 1.0; in->vy[1] = 1.0;
    } else {
        random_frame(uniform, in->vx, in->vy);
    }
    double n[3] = {in->vx[1] * in->vy[2] - in->vx[2] * in->vy[1],
                   in->vx[2] * in->vy[0] - in->vx[0] * in->vy[2],
                   in->vx[0] * in->vy[1] - in->vx[1] * in->vy[0]};
    /* mostly 2^-300 .. 2^300 as the stress driver; 1 in 10 up to 2^+-1000
     * (scaling outside the fast range, subnormal and overflowing products) */
    int range = uniform() < 0.1 ? 2000 : 600;
    double scale = ldexp(1.0, (int)(range * uniform()) - range / 2);
    for (int k = 0; k < 3; ++k)
        in->c[k] = scale * (local[0] * in->vx[k] + local[1] * in->vy[k] + local[2] * n[k]);
    in->lx = scale * lx;
    in->ly = scale * ly;
    /* bad elements and the check's slow path */
    double u = uniform();
    if (u < 0.004) in->c[(int)(3 * uniform())] = NAN;
    else if (u < 0.008) in->vy[(int)(3 * uniform())] = INFINITY;
    else if (u < 0.012) in->lx = -in->lx - 1e-300;
    else if (u < 0.016) { in->vx[0] *= 1.01; }
    else if (u < 0.020) { memset(in->vy, 0, sizeof in->vy); }
    else if (u < 0.024) { in->c[0] = 0x1.fffffffffffffp+1023; in->c[1] = 0x1.fffffffffffffp+1023; }
}

static int failures;
#define CHECK(cond, ...) do { if (!(cond)) { ++failures; printf("FAIL: "); printf(__VA_ARGS__); printf("\n"); } } while (0)

static const char *const isa_names[] = {"scalar", "portable", "avx2", "avx512"};

int main(int argc, char **argv)
{
    size_t n = argc > 1 ? (size_t)strtoul(argv[1], NULL, 10) : 20000;
    state = argc > 2 ? strtoull(argv[2], NULL, 10) : 1;
    if (state == 0) state = 1;
    printf("test_batch_simd: %zu inputs, seed %llu\n", n, state);
    input *in = malloc(n * sizeof *in);
    double *c = malloc(3 * n * sizeof *c), *vx = malloc(3 * n * sizeof *vx),
           *vy = malloc(3 * n * sizeof *vy), *lx = malloc(n * sizeof *lx), *ly = malloc(n * sizeof *ly);
    ffe_cone *ref = malloc(n * sizeof *ref), *out = malloc(n * sizeof *out);
    ffe_status *ref_st = malloc(n * sizeof *ref_st), *st = malloc(n * sizeof *st);
    if (!in || !c || !vx || !vy || !lx || !ly || !ref || !out || !ref_st || !st)
        return 2;
    for (size_t i = 0; i < n; ++i) {
        draw(&in[i]);
        memcpy(c + 3 * i, in[i].c, sizeof in[i].c);
        memcpy(vx + 3 * i, in[i].vx, sizeof in[i].vx);
        memcpy(vy + 3 * i, in[i].vy, sizeof in[i].vy);
        lx[i] = in[i].lx;
        ly[i] = in[i].ly;
    }
    const int thread_counts[] = {1, 2, 3, 7};
    const double mins[] = {0.0, 1e-3};
    int isas = 0;
    for (int isa = 0; isa < FFEI_BATCH_NUM_ISAS; ++isa) {
        if (!ffei_batch_isa_available((ffei_batch_isa)isa)) {
            printf("  %s: not available on this machine (skipped)\n", isa_names[isa]);
            continue;
        }
        ++isas;
        long configs = 0, bad = 0;
        for (unsigned want = 0; want <= FFE_WANT_ALL; ++want) {
            for (int m = 0; m < 2; ++m) {
                /* the single calls, with culling as the batch documents it */
                memset(ref, 0xA5, n * sizeof *ref);
                for (size_t i = 0; i < n; ++i) {
                    if (mins[m] > 0.0) {
                        double lo, hi;
                        ref_st[i] = ffe_solid_angle_bounds(in[i].c, in[i].vx, in[i].vy, in[i].lx,
                                                           in[i].ly, &lo, &hi);
                        if (ref_st[i] != FFE_OK)
                            continue;
                        if (hi < mins[m]) {
                            ref_st[i] = FFE_CULLED;
                            continue;
                        }
                    }
                    ref_st[i] = ffe_front_facing_want(in[i].c, in[i].vx, in[i].vy, in[i].lx,
                                                      in[i].ly, want, &ref[i]);
                }
                for (int t = 0; t < 4; ++t) {
                    if (m == 1 && t != 0 && t != 2)
                        continue;
                    ffe_batch_options opt = {want, mins[m], thread_counts[t]};
                    memset(out, 0xA5, n * sizeof *out);
                    memset(st, 0xA5, n * sizeof *st);
                    ffe_status r = ffei_batch_with_isa((ffei_batch_isa)isa, 1, n, c, vx, vy, lx, ly,
                                                      &opt, out, st);
                    ++configs;
                    long diff = 0;
                    size_t first = n;
                    for (size_t i = 0; i < n; ++i)
                        if (st[i] != ref_st[i] || memcmp(&out[i], &ref[i], sizeof out[i]) != 0) {
                            if (first == n)
                                first = i;
                            ++diff;
                        }
                    if (r != FFE_OK || diff) {
                        ++bad;
                        if (bad <= 5) {
                            printf("  %s want %u min %g threads %d: status %d, %ld of %zu differ",
                                   isa_names[isa], want, mins[m], thread_counts[t], (int)r, diff, n);
                            if (first < n) {
                                const input *e = &in[first];
                                printf("; first %zu: %a %a %a %a %a %a %a %a %a %a %a\n", first,
                                       e->c[0], e->c[1], e->c[2], e->vx[0], e->vx[1], e->vx[2],
                                       e->vy[0], e->vy[1], e->vy[2], e->lx, e->ly);
                                printf("    tan %a %a / %a %a, kind %d / %d\n", out[first].tan_major,
                                       out[first].tan_minor, ref[first].tan_major,
                                       ref[first].tan_minor, out[first].kind, ref[first].kind);
                            } else {
                                printf("\n");
                            }
                        }
                    }
                }
            }
        }
        CHECK(bad == 0, "%s: %ld of %ld configurations differ from the single calls",
              isa_names[isa], bad, configs);
        /* how many elements the kernel kept (want = ALL, no culling) */
        size_t left = 0, total = 0;
        ffei_batch_job job = {c, vx, vy, lx, ly, FFE_WANT_ALL, 0.0, out, st, 0.0, NULL};
        ffei_batch_range((ffei_batch_isa)isa, &job, 0, n, &left, &total);
        printf("  %s: %ld configurations (16 want x culling x threads 1,2,3,7) identical to the single "
               "calls; %zu of %zu lanes left the common path\n",
               isa_names[isa], configs, left, total);
    }
    CHECK(isas >= 2, "at least the scalar and portable kernels ran");
    /* the public entry (dispatched ISA, measured thread threshold) */
    ffe_batch_options opt = {FFE_WANT_ALL, 0.0, 2};
    memset(out, 0xA5, n * sizeof *out);
    memset(ref, 0xA5, n * sizeof *ref);
    for (size_t i = 0; i < n; ++i)
        ref_st[i] = ffe_front_facing_want(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly,
                                          FFE_WANT_ALL, &ref[i]);
    CHECK(ffe_front_facing_batch(n, c, vx, vy, lx, ly, &opt, out, st) == FFE_OK, "public entry");
    long diff = 0;
    for (size_t i = 0; i < n; ++i)
        diff += st[i] != ref_st[i] || memcmp(&out[i], &ref[i], sizeof out[i]) != 0;
    CHECK(diff == 0, "public entry (%s): %ld of %zu differ", isa_names[ffei_batch_best_isa()], diff, n);
    /* an unavailable ISA is refused */
    for (int isa = 0; isa < FFEI_BATCH_NUM_ISAS; ++isa)
        if (!ffei_batch_isa_available((ffei_batch_isa)isa))
            CHECK(ffei_batch_with_isa((ffei_batch_isa)isa, 1, n, c, vx, vy, lx, ly, &opt, out, st)
                  == FFE_ERR_BAD_OPTION, "unavailable ISA refused");
    /* the sampler's batch (issue 21, src/sample_lanes.h): the cones of these
     * inputs, 37 samples each (the tip u1 = 0, the center slab u1 = 1/2, the
     * largest u below 1, tiny and dyadic u, random u), every ISA against
     * ffe_sample bit for bit, and the public ffe_sample_batch */
    {
        enum { PER_CONE = 37 };
        size_t cones = n < 6000 ? n : 6000, sampled = 0, strip_lanes = 0, left_total = 0;
        long sample_diff = 0, public_diff = 0, inverse_diff = 0;
        size_t inverse_left = 0;
        double u[2 * PER_CONE], d_ref[3 * PER_CONE], d_isa[3 * PER_CONE];
        for (size_t i = 0; i < cones; ++i) {
            ffe_cone cone;
            ffe_sampler sm;
            if (ffe_front_facing(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly, &cone) != FFE_OK
                || ffe_sampler_init(&cone, &sm) != FFE_OK)
                continue;
            static const double fixed[] = {0.0, 0.5, 0x1.fffffffffffffp-1, 0x1p-60, 0.25, 0.75, 0x1.0000000000001p-1};
            for (int k = 0; k < 2 * PER_CONE; ++k)
                u[k] = k < 14 ? fixed[(k / 2 + k % 2 * 3) % 7] : uniform();
            for (int k = 0; k < PER_CONE; ++k)
                ffe_sample(&sm, u[2 * k], u[2 * k + 1], d_ref + 3 * k);
            ++sampled;
            if (sm.map == FFEI_SAMPLE_MAP_STRIP && sm.series_terms > 0)
                strip_lanes += PER_CONE;
            for (int isa = 0; isa < FFEI_BATCH_NUM_ISAS; ++isa) {
                if (!ffei_batch_isa_available((ffei_batch_isa)isa))
                    continue;
                memset(d_isa, 0xA5, sizeof d_isa);
                ffei_sample_batch_isa((ffei_batch_isa)isa, &sm, PER_CONE, u, d_isa, &left_total);
                sample_diff += memcmp(d_isa, d_ref, sizeof d_ref) != 0;
            }
            memset(d_isa, 0xA5, sizeof d_isa);
            public_diff += ffe_sample_batch(&sm, PER_CONE, u, d_isa) != FFE_OK
                           || memcmp(d_isa, d_ref, sizeof d_ref) != 0;
            /* the inverses: of these samples, of directions in the slack and
             * outside (scaled, reflected, perturbed), of the zero vector, NaN
             * and huge ones; values and statuses against ffe_sample_inverse */
            double dinv[3 * PER_CONE], u_ref[2 * PER_CONE], u_isa[2 * PER_CONE];
            ffe_status st_ref[PER_CONE], st_isa[PER_CONE];
            for (int k = 0; k < PER_CONE; ++k)
                for (int q = 0; q < 3; ++q) {
                    double dq = d_ref[3 * k + q];
                    dinv[3 * k + q] = k % 7 == 1 ? dq * 1e200 : k % 7 == 2 ? dq * (1.0 + 1e-3 * (uniform() - 0.5))
                                    : k % 7 == 3 ? (q == 2 ? -dq : dq) : k % 11 == 4 ? 0.0
                                    : k % 13 == 5 ? NAN : k % 7 == 6 ? dq * 0x1p-530 : dq;
                }
            memset(u_ref, 0xA5, sizeof u_ref);
            for (int k = 0; k < PER_CONE; ++k)
                st_ref[k] = ffe_sample_inverse(&sm, dinv + 3 * k, u_ref + 2 * k);
            for (int isa = 0; isa < FFEI_BATCH_NUM_ISAS; ++isa) {
                if (!ffei_batch_isa_available((ffei_batch_isa)isa))
                    continue;
                memset(u_isa, 0xA5, sizeof u_isa);
                ffei_sample_inverse_batch_isa((ffei_batch_isa)isa, &sm, PER_CONE, dinv, u_isa, st_isa,
                                              &inverse_left);
                inverse_diff += memcmp(u_isa, u_ref, sizeof u_ref) != 0
                                || memcmp(st_isa, st_ref, sizeof st_ref) != 0;
            }
        }
        CHECK(sample_diff == 0, "sampler batch: %ld (cone, ISA) pairs differ from ffe_sample", sample_diff);
        CHECK(public_diff == 0, "ffe_sample_batch: %ld cones differ from ffe_sample", public_diff);
        CHECK(strip_lanes > 0, "no cone took the sampler's lanes");
        CHECK(inverse_diff == 0, "sampler inverse batch: %ld (cone, ISA) pairs differ from ffe_sample_inverse",
              inverse_diff);
        printf("  sampler: %zu cones x %d samples on every ISA identical to ffe_sample (%zu samples of "
               "the strip map with a series per ISA; %zu lane samples finished by the scalar code); their "
               "inverses, with directions outside, zero, NaN and huge, identical to ffe_sample_inverse "
               "(%zu lane inverses finished by the scalar code)\n",
               sampled, PER_CONE, strip_lanes, left_total, inverse_left);
    }
    printf("test_batch_simd: %s (best ISA here: %s)\n", failures ? "FAILED" : "passed",
           isa_names[ffei_batch_best_isa()]);
    free(in); free(c); free(vx); free(vy); free(lx); free(ly); free(ref); free(out); free(ref_st); free(st);
    return failures ? 1 : 0;
}
