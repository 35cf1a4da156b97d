/* SPDX-License-Identifier: MIT */
/* Thread safety: concurrent calls of every entry on shared read-only inputs
 * (the batch entry itself running 3 threads inside each of 4 callers, with
 * culling) give results identical, bit for bit, to a single-threaded run. Built with
 * ThreadSanitizer by `make tsan` (part of `make test`). */
#define _POSIX_C_SOURCE 200112L
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include "ffe.h"
#include "random_frame.h"

enum { N = 2000, THREADS = 4 };

typedef struct { double c[3], vx[3], vy[3], lx, ly; } input;
static input in[N];
static ffe_cone reference[N], results[THREADS][N];
static double omega_ref[N], omega[THREADS][N];
/* the same inputs as arrays, for the batch entry (itself multi-threaded) */
static double centers[3 * N], axes_x[3 * N], axes_y[3 * N], len_x[N], len_y[N];
static ffe_cone batch_ref[N], batch[THREADS][N];
static ffe_status batch_ref_st[N], batch_st[THREADS][N];
static double bounds_ref[N][2], bounds[THREADS][N][2];

static unsigned long long state = 12345;
static double uniform(void)
{
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(state >> 11) * 0x1p-53;
}

static void solve_all(ffe_cone *out, double *om)
{
    for (int i = 0; i < N; ++i) {
        if (i % 3 == 2) {
            double a[3], b[3];
            for (int k = 0; k < 3; ++k) { a[k] = in[i].lx * in[i].vx[k]; b[k] = in[i].ly * in[i].vy[k]; }
            ffe_front_facing_conjugate(in[i].c, a, b, &out[i]);
        } else if (i % 3 == 1) {
            ffe_front_facing_seed(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly, &out[i]);
        } else {
            ffe_front_facing(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly, &out[i]);
        }
        ffe_solid_angle(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly, &om[i]);
    }
}

static void batch_all(ffe_cone *out, ffe_status *st, double (*bd)[2], int threads)
{
    ffe_batch_options opt = {FFE_WANT_ALL, 0.01, threads};
    ffe_front_facing_batch(N, centers, axes_x, axes_y, len_x, len_y, &opt, out, st);
    for (int i = 0; i < N; ++i)
        ffe_solid_angle_bounds(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly, &bd[i][0], &bd[i][1]);
}

static void *worker(void *arg)
{
    int t = (int)(size_t)arg;
    solve_all(results[t], omega[t]);
    batch_all(batch[t], batch_st[t], bounds[t], 3);
    return NULL;
}

int main(void)
{
    for (int i = 0; i < N; ++i) {
        random_frame(uniform, in[i].vx, in[i].vy);
        double scale = i % 5 == 0 ? 1e9 : 1.0;
        for (int k = 0; k < 3; ++k) in[i].c[k] = scale * 8 * (uniform() - 0.5);
        if (i % 7 == 0) in[i].c[2] = 0.0; /* some in-plane cases */
        in[i].lx = 0.1 + uniform();
        in[i].ly = i % 11 == 0 ? in[i].lx : 0.1 + uniform();
        memcpy(centers + 3 * i, in[i].c, sizeof in[i].c);
        memcpy(axes_x + 3 * i, in[i].vx, sizeof in[i].vx);
        memcpy(axes_y + 3 * i, in[i].vy, sizeof in[i].vy);
        len_x[i] = in[i].lx;
        len_y[i] = in[i].ly;
    }
    memset(reference, 0, sizeof reference);
    memset(results, 0, sizeof results);
    memset(batch_ref, 0, sizeof batch_ref);
    memset(batch, 0, sizeof batch);
    solve_all(reference, omega_ref);
    batch_all(batch_ref, batch_ref_st, bounds_ref, 1);
    pthread_t th[THREADS];
    for (int t = 0; t < THREADS; ++t)
        pthread_create(&th[t], NULL, worker, (void *)(size_t)t);
    for (int t = 0; t < THREADS; ++t)
        pthread_join(th[t], NULL);
    int same = 0;
    for (int t = 0; t < THREADS; ++t)
        for (int i = 0; i < N; ++i)
            same += memcmp(&results[t][i], &reference[i], sizeof reference[i]) == 0
                    && memcmp(&omega[t][i], &omega_ref[i], sizeof omega_ref[i]) == 0
                    && memcmp(&batch[t][i], &batch_ref[i], sizeof batch_ref[i]) == 0
                    && batch_st[t][i] == batch_ref_st[i]
                    && memcmp(bounds[t][i], bounds_ref[i], sizeof bounds_ref[i]) == 0;
    int total = THREADS * N;
    printf("%d passed, %d failed (concurrent results identical to the single-threaded run)\n",
           same, total - same);
    return same != total;
}
