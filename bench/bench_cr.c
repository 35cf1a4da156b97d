/* SPDX-License-Identifier: MIT */
/*
 * The correctly rounded path in stages (issue 20): on each scene of
 * make bench (bench/scenes.h), the fraction of inputs decided at each stage
 * per output, and the time of ffe_front_facing_correctly_rounded_want against
 * the robust single call, in the same run.
 *
 *   bench_cr OUTDIR [N] [ROUNDS] [N_FULL]
 *
 * N inputs per scene (default 20000) for the tangents (want = TANGENTS) and
 * for the tangents with the solid angle (want = TANGENTS | SOLID_ANGLE);
 * N_FULL (default 2000) for the full result (want = ALL: the directions by
 * stage (b), CR-9, or where it does not decide them by the exact stage, about
 * a millisecond each).
 * After the scenes of make bench, the scene near_rim of the last
 * target: the observer within 1e-9 of the rim and of the plane.
 * Each round times the robust call and the correctly rounded call on the
 * same inputs back to back; the table gives the median, min and max over the
 * rounds of the per-call time and of the same-round ratio. Writes
 * OUTDIR/cr_stages.tsv and OUTDIR/cr_timing.tsv and prints both.
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "ffe.h"
#include "ffe_exact.h"
#include "scenes.h"

enum { MAX_ROUNDS = 31 };

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void summarize(double *t, int k, double out[3])
{
    qsort(t, (size_t)k, sizeof *t, cmp);
    out[0] = t[k / 2];
    out[1] = t[0];
    out[2] = t[k - 1];
}

static double sink;

static double time_robust(const input *in, size_t n)
{
    ffe_cone c;
    double s = 0.0, t0 = now();
    for (size_t i = 0; i < n; ++i)
        if (ffe_front_facing(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly, &c) == FFE_OK)
            s += c.tan_major + c.tan_minor + c.solid_angle + c.dir[0];
    double t = now() - t0;
    sink += s;
    return t / (double)n * 1e9;
}

static double time_cr(const input *in, size_t n, unsigned want)
{
    ffe_cone c;
    memset(&c, 0, sizeof c);
    double s = 0.0, t0 = now();
    for (size_t i = 0; i < n; ++i)
        if (ffe_front_facing_correctly_rounded_want(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly,
                                                    want, &c, NULL) == FFE_OK)
            s += c.tan_major + c.tan_minor + c.solid_angle + c.dir[0];
    double t = now() - t0;
    sink += s;
    return t / (double)n * 1e9;
}

/* counts[output][stage]: outputs kind, tan_major, tan_minor, solid_angle, dir */
static void count_stages(const input *in, size_t n, unsigned want, size_t counts[5][4], size_t *errors)
{
    for (size_t i = 0; i < n; ++i) {
        ffe_cone c;
        ffe_cr_info info;
        if (ffe_front_facing_correctly_rounded_want(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly,
                                                    want, &c, &info) != FFE_OK) {
            ++*errors;
            continue;
        }
        int v[5] = {info.kind, info.tan_major, info.tan_minor, info.solid_angle, info.dir};
        for (int k = 0; k < 5; ++k)
            ++counts[k][v[k] >= 0 && v[k] <= 3 ? v[k] : 0];
    }
}

static void timing_rows(FILE *out, const char *scene, const char *what, const input *in, size_t n,
                        unsigned want, int rounds)
{
    double tr[MAX_ROUNDS], tc[MAX_ROUNDS], ratio[MAX_ROUNDS], s_r[3], s_c[3], s_q[3];
    (void)time_robust(in, n);
    (void)time_cr(in, n, want);
    for (int r = 0; r < rounds; ++r) {
        tr[r] = time_robust(in, n);
        tc[r] = time_cr(in, n, want);
        ratio[r] = tc[r] / tr[r];
    }
    summarize(tr, rounds, s_r);
    summarize(tc, rounds, s_c);
    summarize(ratio, rounds, s_q);
    const char *fmt = "%s\t%s\t%zu\t%d\t%.1f\t%.1f\t%.1f\t%.1f\t%.1f\t%.1f\t%.3f\t%.3f\t%.3f\n";
    fprintf(out, fmt, scene, what, n, rounds, s_r[0], s_r[1], s_r[2], s_c[0], s_c[1], s_c[2], s_q[0],
            s_q[1], s_q[2]);
    printf(fmt, scene, what, n, rounds, s_r[0], s_r[1], s_r[2], s_c[0], s_c[1], s_c[2], s_q[0], s_q[1],
           s_q[2]);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUTDIR [N] [ROUNDS] [N_FULL]\n", argv[0]);
        return 2;
    }
    const char *dir = argv[1];
    size_t n = argc > 2 ? (size_t)atol(argv[2]) : 20000;
    int rounds = argc > 3 ? atoi(argv[3]) : 7;
    size_t n_full = argc > 4 ? (size_t)atol(argv[4]) : 2000;
    if (n < 1) n = 1;
    if (n_full > n) n_full = n;
    if (rounds < 1) rounds = 1;
    if (rounds > MAX_ROUNDS) rounds = MAX_ROUNDS;
    input *in = malloc(n * sizeof *in);
    char path[4096];
    snprintf(path, sizeof path, "%s/cr_stages.tsv", dir);
    FILE *sf = fopen(path, "w");
    snprintf(path, sizeof path, "%s/cr_timing.tsv", dir);
    FILE *tf = fopen(path, "w");
    if (!in || !sf || !tf) {
        fprintf(stderr, "bench_cr: cannot allocate or open %s\n", path);
        return 1;
    }
    const char *hs = "# scene\twant\tn\toutput\tfloat\tdouble_double\texact\tnone\terrors\n";
    const char *ht = "# scene\twant\tn\trounds\trobust_median_ns\trobust_min\trobust_max\tcr_median_ns"
                     "\tcr_min\tcr_max\tratio_median\tratio_min\tratio_max\n";
    fputs(hs, sf);
    fputs(ht, tf);
    static const char *const outputs[5] = {"kind", "tan_major", "tan_minor", "solid_angle", "dir"};
    for (int s = 0; s <= NSCENES; ++s) {
        const char *scene = cr_scene_name(s);
        restart_generator(); /* each scene from the start: independent of N (bench/scenes.h) */
        for (size_t i = 0; i < n; ++i)
            make_cr_input(s, &in[i]);
        static const unsigned wants[3] = {FFE_WANT_TANGENTS, FFE_WANT_TANGENTS | FFE_WANT_SOLID_ANGLE,
                                          FFE_WANT_ALL};
        static const char *const want_names[3] = {"tangents", "tangents+solid_angle", "all"};
        for (int w = 0; w < 3; ++w) {
            size_t m = w < 2 ? n : n_full, counts[5][4] = {{0}}, errors = 0;
            count_stages(in, m, wants[w], counts, &errors);
            for (int k = 0; k < 5; ++k) {
                if ((w == 0 && k >= 3) || (w == 1 && k >= 4))
                    continue;
                fprintf(sf, "%s\t%s\t%zu\t%s\t%zu\t%zu\t%zu\t%zu\t%zu\n", scene, want_names[w], m,
                        outputs[k], counts[k][1], counts[k][2], counts[k][3], counts[k][0], errors);
            }
        }
        fflush(sf);
        timing_rows(tf, scene, want_names[0], in, n, wants[0], rounds);
        timing_rows(tf, scene, want_names[1], in, n, wants[1], rounds);
        timing_rows(tf, scene, want_names[2], in, n_full, wants[2], rounds < 3 ? rounds : 3);
        fflush(tf);
    }
    fclose(sf);
    fclose(tf);
    snprintf(path, sizeof path, "%s/cr_stages.tsv", dir);
    FILE *r = fopen(path, "r");
    int ch;
    while (r && (ch = fgetc(r)) != EOF)
        putchar(ch);
    if (r)
        fclose(r);
    fprintf(stderr, "bench_cr: checksum %g\n", sink);
    free(in);
    return 0;
}
