/* SPDX-License-Identifier: MIT */
/*
 * The room scene at a renderer's tolerance (issue 19): every (observer,
 * light) pair of a room file (bench/room_pairs.py writes them) timed with the
 * default robust path, the tolerance entry at tol = 1e-3 (full result and
 * solid angle only, single call and batch), and the LTC Blinn-cubic
 * baselines (bench/baselines.c), REPS rounds of all methods back to back on
 * the same pairs; prints the median ns per pair (min-max over the rounds),
 * each method's ratio to LTC's tight full result within a round (median,
 * min-max), and how many pairs the tolerance entry proved within 1e-3.
 *
 *   build/bench/bench_room PAIRS [REPS]     (make bench-room)
 */
#define _POSIX_C_SOURCE 200112L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "baselines.h"
#include "ffe.h"

enum { MAX_REPS = 31 };
static const double room_tol = 1e-3;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

typedef ffe_status (*method_fn)(const double *, const double *, const double *, double, double,
                                ffe_cone *);

static ffe_status tol_full(const double *c, const double *x, const double *y, double a, double b,
                           ffe_cone *o)
{
    ffe_error_bound bound;
    return ffe_front_facing_tol(c, x, y, a, b, FFE_WANT_ALL, room_tol, o, &bound);
}
static ffe_status tol_sa(const double *c, const double *x, const double *y, double a, double b,
                         ffe_cone *o)
{
    ffe_error_bound bound;
    return ffe_front_facing_tol(c, x, y, a, b, FFE_WANT_SOLID_ANGLE, room_tol, o, &bound);
}
static ffe_status robust_sa(const double *c, const double *x, const double *y, double a, double b,
                            ffe_cone *o)
{
    return ffe_front_facing_want(c, x, y, a, b, FFE_WANT_SOLID_ANGLE, o);
}

static const struct {
    const char *name;
    method_fn fn;
} methods[] = {
    {"robust (full)", ffe_front_facing},
    {"robust (solid angle only)", robust_sa},
    {"tol 1e-3 (full)", tol_full},
    {"tol 1e-3 (solid angle only)", tol_sa},
    {"LTC Blinn cubic, guarded (full)", bench_ltc_blinn},
    {"LTC Blinn cubic, tight (full)", bench_tight_ltc_full},
};
enum { NMETHODS = sizeof methods / sizeof methods[0], NROWS = NMETHODS + 1 };

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void span(double *v, int n, double out[3])
{
    qsort(v, (size_t)n, sizeof *v, cmp);
    out[0] = v[n / 2];
    out[1] = v[0];
    out[2] = v[n - 1];
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_room PAIRS [REPS]\n");
        return 2;
    }
    int reps = argc > 2 ? atoi(argv[2]) : 7;
    if (reps < 1) reps = 1;
    if (reps > MAX_REPS) reps = MAX_REPS;
    FILE *f = fopen(argv[1], "rb");
    if (!f) {
        perror(argv[1]);
        return 1;
    }
    fseek(f, 0, SEEK_END);
    size_t n = (size_t)ftell(f) / (11 * sizeof(double));
    fseek(f, 0, SEEK_SET);
    double *raw = malloc(n * 11 * sizeof *raw);
    double *c = malloc(3 * n * sizeof *c), *vx = malloc(3 * n * sizeof *vx);
    double *vy = malloc(3 * n * sizeof *vy), *lx = malloc(n * sizeof *lx), *ly = malloc(n * sizeof *ly);
    ffe_cone *out = malloc(n * sizeof *out);
    ffe_error_bound *bounds = malloc(n * sizeof *bounds);
    ffe_status *st = malloc(n * sizeof *st);
    if (!raw || !c || !vx || !vy || !lx || !ly || !out || !bounds || !st
        || fread(raw, 11 * sizeof(double), n, f) != n) {
        fprintf(stderr, "bench_room: cannot read %s\n", argv[1]);
        return 1;
    }
    fclose(f);
    for (size_t i = 0; i < n; ++i) {
        memcpy(c + 3 * i, raw + 11 * i, 3 * sizeof(double));
        memcpy(vx + 3 * i, raw + 11 * i + 3, 3 * sizeof(double));
        memcpy(vy + 3 * i, raw + 11 * i + 6, 3 * sizeof(double));
        lx[i] = raw[11 * i + 9];
        ly[i] = raw[11 * i + 10];
    }
    /* what the tolerance entry proved */
    size_t certified = 0;
    double worst = 0.0;
    for (size_t i = 0; i < n; ++i) {
        ffe_cone o;
        ffe_error_bound b;
        ffe_front_facing_tol(c + 3 * i, vx + 3 * i, vy + 3 * i, lx[i], ly[i], FFE_WANT_ALL, room_tol,
                             &o, &b);
        certified += (size_t)b.certified;
        if (b.certified)
            worst = fmax(worst, fmax(b.solid_angle, fmax(b.tan_major, b.tan_minor)));
    }
    double t[NROWS][MAX_REPS], sink = 0.0;
    ffe_batch_options opt = {FFE_WANT_SOLID_ANGLE, 0.0, 1};
    for (int r = -1; r < reps; ++r) { /* round -1: warm-up */
        for (int m = 0; m < NROWS; ++m) {
            double t0 = now();
            if (m < NMETHODS) {
                ffe_cone o;
                memset(&o, 0, sizeof o);
                for (size_t i = 0; i < n; ++i)
                    if (methods[m].fn(c + 3 * i, vx + 3 * i, vy + 3 * i, lx[i], ly[i], &o) == FFE_OK)
                        sink += isfinite(o.solid_angle) ? o.solid_angle : 1.0;
            } else {
                ffe_front_facing_batch_tol(n, c, vx, vy, lx, ly, &opt, room_tol, out, bounds, st);
                sink += out[n / 2].solid_angle;
            }
            if (r >= 0)
                t[m][r] = (now() - t0) / (double)n * 1e9;
        }
    }
    printf("room: %zu pairs, %d rounds; tol = 1e-3 proved on %zu of %zu pairs (worst proved bound %.3g)\n",
           n, reps, certified, n, worst);
    printf("%-36s %26s %28s\n", "method", "ns per pair (min-max)", "/ LTC tight full (min-max)");
    int ref = NMETHODS - 1;
    for (int m = 0; m < NROWS; ++m) {
        double q[MAX_REPS], tm[MAX_REPS], a[3], b[3];
        for (int r = 0; r < reps; ++r) {
            q[r] = t[m][r] / t[ref][r];
            tm[r] = t[m][r];
        }
        span(tm, reps, a);
        span(q, reps, b);
        printf("%-36s %8.1f (%6.1f-%6.1f) %12.2f (%.2f-%.2f)\n",
               m < NMETHODS ? methods[m].name : "tol 1e-3 batch (solid angle, 1 thread)", a[0], a[1],
               a[2], b[0], b[1], b[2]);
    }
    fprintf(stderr, "checksum %.6g\n", sink);
    return 0;
}
