/* SPDX-License-Identifier: MIT */
/*
 * Timing of the batch entry against the single call (issue 15), per scene of
 * bench/bench.c (the same input generator, bench/scenes.h), for
 * want = ALL and want = TANGENTS | DIR, for each ISA of the lane kernel, and
 * 2 threads against 1 with a control loop of pure independent work timed in
 * the same rounds (the parallelism the machine actually gave).
 *
 *   build/bench/bench_batch [N] [ROUNDS]     (make bench-batch)
 *
 * Each round runs every method once, in an order rotated from round to round;
 * the figures are the medians of the per-round ratios with their min and max
 * (a shared, noisy machine: only same-round ratios are compared). Also
 * printed: the fraction of lanes that leave the common path per scene (and
 * every ISA's results are checked bit for bit against the single call), and
 * the 2-thread / 1-thread ratio for small n (the break-even of
 * BATCH_MIN_PER_THREAD in src/batch.c).
 */
#define _POSIX_C_SOURCE 200112L
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "ffe.h"
#include "internal.h"
#include "scenes.h" /* the scenes of `make bench` (bench/bench.c) */

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static const char *const isa_names[] = {"scalar", "portable", "avx2", "avx512"};

typedef struct {
    size_t n;
    const input *in;
    double *c, *vx, *vy, *lx, *ly;
    ffe_cone *out;
    ffe_status *st;
} arrays;

static double sink;
static void fold(const arrays *a)
{
    double s = 0;
    for (size_t i = 0; i < a->n; ++i)
        s += a->out[i].tan_major + a->out[i].dir[0];
    sink += s;
}

static double time_single(const arrays *a, unsigned want)
{
    double t0 = now();
    for (size_t i = 0; i < a->n; ++i)
        a->st[i] = ffe_front_facing_want(a->in[i].c, a->in[i].vx, a->in[i].vy, a->in[i].lx,
                                         a->in[i].ly, want, &a->out[i]);
    double t = now() - t0;
    fold(a);
    return 1e9 * t / (double)a->n;
}

static double time_batch(const arrays *a, unsigned want, int isa, int threads, size_t min_per_thread)
{
    ffe_batch_options opt = {want, 0.0, threads};
    double t0 = now();
    ffei_batch_with_isa((ffei_batch_isa)isa, min_per_thread, a->n, a->c, a->vx, a->vy, a->lx, a->ly,
                       &opt, a->out, a->st);
    double t = now() - t0;
    fold(a);
    return 1e9 * t / (double)a->n;
}

/* the control: a fixed amount of independent dependent-chain work per thread */
static void *control_work(void *arg)
{
    double x = 1.0 + 1e-9 * (double)(size_t)arg;
    for (int i = 0; i < 20000000; ++i)
        x = x * 0.999999 + 1e-7;
    sink += x * 0.0;
    return NULL;
}
static double time_control(int threads)
{
    pthread_t id;
    double t0 = now();
    if (threads > 1)
        pthread_create(&id, NULL, control_work, (void *)1);
    control_work((void *)0);
    if (threads > 1)
        pthread_join(id, NULL);
    return now() - t0;
}

static void *nothing(void *arg)
{
    return arg;
}

static int cmp(const void *x, const void *y)
{
    double a = *(const double *)x, b = *(const double *)y;
    return (a > b) - (a < b);
}
/* median, min, max of v[0..n-1] */
static void stats(double *v, int n, double out[3])
{
    qsort(v, (size_t)n, sizeof *v, cmp);
    out[0] = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    out[1] = v[0];
    out[2] = v[n - 1];
}

enum { MAXR = 64 };

/* For callgrind: one method once on one scene (the counted function). */
__attribute__((noinline)) static void run_method(const arrays *a, const char *method, unsigned want)
{
    if (strcmp(method, "single") == 0) {
        time_single(a, want);
        return;
    }
    for (int i = 0; i < FFEI_BATCH_NUM_ISAS; ++i)
        if (strcmp(method, isa_names[i]) == 0)
            time_batch(a, want, i, 1, 1);
}

static void fill_scene(arrays *a, input *in, int s)
{
    for (size_t i = 0; i < a->n; ++i) {
        make_input(s, &in[i]);
        memcpy(a->c + 3 * i, in[i].c, sizeof in[i].c);
        memcpy(a->vx + 3 * i, in[i].vx, sizeof in[i].vx);
        memcpy(a->vy + 3 * i, in[i].vy, sizeof in[i].vy);
        a->lx[i] = in[i].lx;
        a->ly[i] = in[i].ly;
    }
}

int main(int argc, char **argv)
{
    if (argc > 1 && strcmp(argv[1], "count") == 0) {
        /* bench_batch count SCENE METHOD WANT N: valgrind --tool=callgrind
         * --toggle-collect=run_method counts the instructions of one run */
        if (argc < 6)
            return 2;
        int s = 0;
        for (int k = 0; k < NSCENES; ++k)
            if (strcmp(argv[2], scenes[k]) == 0)
                s = k;
        arrays a;
        a.n = (size_t)strtoul(argv[5], NULL, 10);
        input *in = malloc(a.n * sizeof *in);
        a.in = in;
        a.c = malloc(3 * a.n * sizeof(double)); a.vx = malloc(3 * a.n * sizeof(double));
        a.vy = malloc(3 * a.n * sizeof(double)); a.lx = malloc(a.n * sizeof(double));
        a.ly = malloc(a.n * sizeof(double)); a.out = malloc(a.n * sizeof(ffe_cone));
        a.st = malloc(a.n * sizeof(ffe_status));
        fill_scene(&a, in, s);
        run_method(&a, argv[3], (unsigned)atoi(argv[4]));
        printf("(checksum %g)\n", sink);
        return 0;
    }
    size_t n = argc > 1 ? (size_t)strtoul(argv[1], NULL, 10) : 20000;
    int rounds = argc > 2 ? atoi(argv[2]) : 11;
    if (rounds > MAXR) rounds = MAXR;
    if (rounds < 1) rounds = 1;
    arrays a;
    a.n = n;
    input *in = malloc(n * sizeof *in);
    a.in = in;
    a.c = malloc(3 * n * sizeof(double)); a.vx = malloc(3 * n * sizeof(double));
    a.vy = malloc(3 * n * sizeof(double)); a.lx = malloc(n * sizeof(double));
    a.ly = malloc(n * sizeof(double)); a.out = malloc(n * sizeof(ffe_cone));
    a.st = malloc(n * sizeof(ffe_status));
    int isas[FFEI_BATCH_NUM_ISAS], nisa = 0;
    for (int i = 0; i < FFEI_BATCH_NUM_ISAS; ++i)
        if (ffei_batch_isa_available((ffei_batch_isa)i))
            isas[nisa++] = i;
    int best = (int)ffei_batch_best_isa();
    const unsigned wants[2] = {FFE_WANT_ALL, FFE_WANT_TANGENTS | FFE_WANT_DIR};
    const char *want_names[2] = {"ALL", "TANGENTS+DIR"};
    printf("bench_batch: n = %zu per scene, %d rounds; ratios are medians (min-max) of per-round ratios,\n"
           "[ratio of the fastest rounds]; single ns is the median\n", n, rounds);
    printf("| scene | want | single ns | lanes leaving |");
    for (int k = 0; k < nisa; ++k)
        printf(" %s / single |", isa_names[isas[k]]);
    printf(" 2 thr / 1 thr (%s) | control 1/2 thr |\n|---|---|---|---|", isa_names[best]);
    for (int k = 0; k < nisa; ++k)
        printf("---|");
    printf("---|---|\n");
    for (int s = 0; s < NSCENES; ++s) {
        for (size_t i = 0; i < n; ++i) {
            make_input(s, &in[i]);
            memcpy(a.c + 3 * i, in[i].c, sizeof in[i].c);
            memcpy(a.vx + 3 * i, in[i].vx, sizeof in[i].vx);
            memcpy(a.vy + 3 * i, in[i].vy, sizeof in[i].vy);
            a.lx[i] = in[i].lx;
            a.ly[i] = in[i].ly;
        }
        size_t left = 0, total = 0;
        ffei_batch_job job = {a.c, a.vx, a.vy, a.lx, a.ly, FFE_WANT_ALL, 0.0, a.out, a.st, 0.0, NULL};
        ffei_batch_range((ffei_batch_isa)best, &job, 0, n, &left, &total);
        /* every ISA's batch against the single calls, bit for bit (want ALL) */
        for (int k = 0; k < nisa; ++k) {
            ffe_cone *ref = malloc(n * sizeof *ref);
            memset(ref, 0, n * sizeof *ref);
            memset(a.out, 0, n * sizeof *a.out);
            for (size_t i = 0; i < n; ++i)
                ffe_front_facing_want(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly, FFE_WANT_ALL, &ref[i]);
            time_batch(&a, FFE_WANT_ALL, isas[k], 1, 1);
            size_t diff = 0;
            for (size_t i = 0; i < n; ++i)
                diff += memcmp(&ref[i], &a.out[i], sizeof ref[i]) != 0;
            if (diff) {
                printf("%s, %s: %zu of %zu results differ from the single call\n", scenes[s],
                       isa_names[isas[k]], diff, n);
                return 1;
            }
            free(ref);
        }
        for (int w = 0; w < 2; ++w) {
            double single[MAXR], ratio[FFEI_BATCH_NUM_ISAS][MAXR], thr[MAXR], ctl[MAXR];
            double min_single = 1e300, min_batch[FFEI_BATCH_NUM_ISAS];
            for (int k = 0; k < FFEI_BATCH_NUM_ISAS; ++k)
                min_batch[k] = 1e300;
            time_single(&a, wants[w]); /* warm-up */
            for (int r = 0; r < rounds; ++r) {
                double t1 = 0, t2 = 0, ts = 0, tb[FFEI_BATCH_NUM_ISAS] = {0};
                int nm = nisa + 2; /* single, each ISA, 2 threads */
                for (int q = 0; q < nm; ++q) {
                    int m = (q + r) % nm;
                    if (m == 0) ts = time_single(&a, wants[w]);
                    else if (m <= nisa) tb[m - 1] = time_batch(&a, wants[w], isas[m - 1], 1, 1);
                    else { t2 = time_batch(&a, wants[w], best, 2, 1); }
                }
                t1 = tb[nisa - 1]; /* the best ISA is the last available one */
                single[r] = ts;
                for (int k = 0; k < nisa; ++k) {
                    ratio[k][r] = tb[k] / ts;
                    if (tb[k] < min_batch[k])
                        min_batch[k] = tb[k];
                }
                if (ts < min_single)
                    min_single = ts;
                thr[r] = t2 / t1;
                if (w == 0 && s == 0) {
                    double c1 = time_control(1), c2 = time_control(2);
                    ctl[r] = 2.0 * c1 / c2; /* speed-up available: twice the work in c2 */
                }
            }
            double st[3];
            stats(single, rounds, st);
            printf("| %s | %s | %.1f | %.2f%% |", scenes[s], want_names[w], st[0],
                   100.0 * (double)left / (double)(total ? total : 1));
            for (int k = 0; k < nisa; ++k) {
                stats(ratio[k], rounds, st);
                printf(" %.3f (%.3f-%.3f) [%.3f] |", st[0], st[1], st[2], min_batch[k] / min_single);
            }
            stats(thr, rounds, st);
            printf(" %.3f (%.3f-%.3f) |", st[0], st[1], st[2]);
            if (w == 0 && s == 0) {
                stats(ctl, rounds, st);
                printf(" %.2fx (%.2f-%.2f) |\n", st[0], st[1], st[2]);
            } else {
                printf(" |\n");
            }
            fflush(stdout);
        }
    }
    /* the thread break-even: 2 threads (min_per_thread 1) / 1 thread, generic, want ALL */
    for (size_t i = 0; i < n; ++i) {
        state += 0; /* keep the scene 0 stream going */
        make_input(0, &in[i]);
        memcpy(a.c + 3 * i, in[i].c, sizeof in[i].c);
        memcpy(a.vx + 3 * i, in[i].vx, sizeof in[i].vx);
        memcpy(a.vy + 3 * i, in[i].vy, sizeof in[i].vy);
        a.lx[i] = in[i].lx;
        a.ly[i] = in[i].ly;
    }
    printf("\nthread break-even (generic, want ALL, %s): 2 threads / 1 thread, median (min-max)\n",
           isa_names[best]);
    const size_t sizes[] = {256, 512, 1024, 2048, 4096, 8192, 16384};
    for (int z = 0; z < 7 && sizes[z] <= n; ++z) {
        arrays b = a;
        b.n = sizes[z];
        double rr[MAXR], st[3];
        int reps = rounds * 5 > MAXR ? MAXR : rounds * 5;
        for (int r = 0; r < reps; ++r) {
            double t1, t2;
            if (r % 2) { t1 = time_batch(&b, FFE_WANT_ALL, best, 1, 1); t2 = time_batch(&b, FFE_WANT_ALL, best, 2, 1); }
            else { t2 = time_batch(&b, FFE_WANT_ALL, best, 2, 1); t1 = time_batch(&b, FFE_WANT_ALL, best, 1, 1); }
            rr[r] = t2 / t1;
        }
        stats(rr, reps, st);
        printf("  n = %5zu: %.3f (%.3f-%.3f)\n", sizes[z], st[0], st[1], st[2]);
    }
    /* what a thread costs: create + join of a thread that does nothing */
    {
        double tt[MAXR], st[3];
        for (int r = 0; r < MAXR; ++r) {
            pthread_t id;
            double t0 = now();
            pthread_create(&id, NULL, nothing, NULL);
            pthread_join(id, NULL);
            tt[r] = 1e6 * (now() - t0);
        }
        stats(tt, MAXR, st);
        printf("thread create + join: %.1f us median (%.1f-%.1f)\n", st[0], st[1], st[2]);
    }
    printf("(checksum %g)\n", sink);
    return 0;
}
