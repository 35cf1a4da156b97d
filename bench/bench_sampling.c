/* SPDX-License-Identifier: MIT */
/*
 * The sampling benchmark (issue 21): ns per sample of ffe_sample_batch (its
 * lanes) and of one ffe_sample call per sample (set-up and per-sample apart) against uniform-area sampling of the ellipse with the pdf
 * converted to solid angle and against uniform sampling of the bounding
 * spherical cap (rays that miss count 0), in the same run; and the mean
 * squared error of the Lambertian irradiance estimate of an ellipse light
 * (radiance 1) at a receiver whose normal points at the light's center, at
 * 16, 64 and 256 stratified samples, over distances and tilts of the light
 * up to grazing (tilt = angle between the light's normal and the line of
 * sight), at equal sample count and at equal time.
 *
 * The reference irradiance is the boundary integral E = 1/2 |closed integral
 * of n . (p x dp) / |p|^2| (Lambert's formula for a polygon, in the limit of
 * a smooth boundary) by the trapezoid rule on 8192 points (periodic analytic
 * integrand: exponential convergence), independent of the three samplers.
 *
 * usage: bench_sampling OUT.tsv [REPLICATES]   (bench/sampling.py makes the table and plot)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "ffe.h"

static const double PI = 3.14159265358979323846;

typedef struct {
    double c[3], vx[3], vy[3], n[3]; /* light center, axes, normal; receiver at 0 */
    double lx, ly;
    double recv[3];                  /* receiver normal */
} scene;

static double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross(const double a[3], const double b[3], double o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

/* a light of half-lengths 1, 0.5 at distance dist along z, tilted by `tilt` about its major axis */
static scene make_scene(double dist, double tilt)
{
    scene s;
    double c[3] = {0, 0, dist}, vx[3] = {1, 0, 0}, vy[3] = {0, cos(tilt), sin(tilt)};
    memcpy(s.c, c, sizeof c);
    memcpy(s.vx, vx, sizeof vx);
    memcpy(s.vy, vy, sizeof vy);
    cross(vx, vy, s.n);
    s.lx = 1.0;
    s.ly = 0.5;
    s.recv[0] = 0;
    s.recv[1] = 0;
    s.recv[2] = 1;
    return s;
}

static double reference(const scene *s)
{
    const int m = 8192;
    double sum = 0.0;
    for (int k = 0; k < m; ++k) {
        double t = 2 * PI * k / m;
        double p[3], dp[3], x[3];
        for (int i = 0; i < 3; ++i) {
            p[i] = s->c[i] + s->lx * cos(t) * s->vx[i] + s->ly * sin(t) * s->vy[i];
            dp[i] = -s->lx * sin(t) * s->vx[i] + s->ly * cos(t) * s->vy[i];
        }
        cross(p, dp, x);
        sum += dot(x, s->recv) / dot(p, p);
    }
    return 0.5 * fabs(sum * 2 * PI / m);
}

/* xorshift for the jitter */
static unsigned long long rng_state = 88172645463325252ull;
static double uniform01(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (double)(rng_state >> 11) * 0x1p-53;
}

/* k x k jittered strata */
static void strata(int k, double *u)
{
    for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
            u[2 * (i * k + j)] = (i + uniform01()) / k;
            u[2 * (i * k + j) + 1] = (j + uniform01()) / k;
            if (u[2 * (i * k + j)] >= 1.0) u[2 * (i * k + j)] = 0x1.fffffffffffffp-1;
            if (u[2 * (i * k + j) + 1] >= 1.0) u[2 * (i * k + j) + 1] = 0x1.fffffffffffffp-1;
        }
}

/* the irradiance estimate from n directions sampled in solid angle */
static double solid_angle_estimate(const scene *s, const ffe_sampler *sm, int n, const double *dirs)
{
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
        sum += fmax(0.0, dot(dirs + 3 * i, s->recv));
    return sm->solid_angle * sum / n;
}

static double est_solid_angle(const scene *s, const ffe_sampler *sm, int n, const double *u, double *dirs)
{
    ffe_sample_batch(sm, (size_t)n, u, dirs);
    return solid_angle_estimate(s, sm, n, dirs);
}

/* the same estimate with one ffe_sample call per sample (no lanes) */
static double est_solid_angle_single(const scene *s, const ffe_sampler *sm, int n, const double *u, double *dirs)
{
    for (int i = 0; i < n; ++i)
        ffe_sample(sm, u[2 * i], u[2 * i + 1], dirs + 3 * i);
    return solid_angle_estimate(s, sm, n, dirs);
}

static double est_area(const scene *s, int n, const double *u)
{
    double area = PI * s->lx * s->ly, sum = 0.0;
    for (int i = 0; i < n; ++i) {
        double r = sqrt(u[2 * i]), phi = 2 * PI * u[2 * i + 1];
        double p[3];
        for (int k = 0; k < 3; ++k)
            p[k] = s->c[k] + s->lx * r * cos(phi) * s->vx[k] + s->ly * r * sin(phi) * s->vy[k];
        double d2 = dot(p, p), inv = 1.0 / sqrt(d2);
        double cos_light = fabs(dot(p, s->n)) * inv, cos_recv = fmax(0.0, dot(p, s->recv) * inv);
        sum += cos_recv * cos_light / d2;
    }
    return area * sum / n;
}

/* the cap around the center's direction that contains the ellipse's bounding sphere (radius lx) */
typedef struct { double axis[3], e1[3], e2[3], cos_max, omega; } cap;

static cap make_cap(const scene *s)
{
    cap c;
    double d = sqrt(dot(s->c, s->c));
    for (int i = 0; i < 3; ++i) c.axis[i] = s->c[i] / d;
    double r = s->lx;
    c.cos_max = d > r ? sqrt(d * d - r * r) / d : 0.0;
    c.omega = 2 * PI * (1 - c.cos_max);
    double t[3] = {1, 0, 0};
    if (fabs(c.axis[0]) > 0.9) { t[0] = 0; t[1] = 1; }
    cross(c.axis, t, c.e1);
    double l = sqrt(dot(c.e1, c.e1));
    for (int i = 0; i < 3; ++i) c.e1[i] /= l;
    cross(c.axis, c.e1, c.e2);
    return c;
}

static double est_cap(const scene *s, const cap *c, int n, const double *u)
{
    double sum = 0.0, cn = dot(s->c, s->n);
    for (int i = 0; i < n; ++i) {
        double ct = 1 - u[2 * i] * (1 - c->cos_max), st = sqrt(fmax(0.0, 1 - ct * ct)), phi = 2 * PI * u[2 * i + 1];
        double d[3];
        for (int k = 0; k < 3; ++k)
            d[k] = ct * c->axis[k] + st * (cos(phi) * c->e1[k] + sin(phi) * c->e2[k]);
        double dn = dot(d, s->n);
        if (dn == 0.0) continue;
        double t = cn / dn;
        if (t <= 0) continue;
        double q[3] = {t * d[0] - s->c[0], t * d[1] - s->c[1], t * d[2] - s->c[2]};
        double x = dot(q, s->vx) / s->lx, y = dot(q, s->vy) / s->ly;
        if (x * x + y * y <= 1.0)
            sum += fmax(0.0, dot(d, s->recv));
    }
    return c->omega * sum / n;
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

#define ROUNDS 7

/* median, min, max ns per sample of a sampler over ROUNDS rounds of n samples */
static void timing(FILE *out, const char *what, const scene *s, int n)
{
    double *u = malloc(sizeof(double) * 2 * n), *dirs = malloc(sizeof(double) * 3 * n), t[ROUNDS];
    for (int i = 0; i < 2 * n; ++i) u[i] = uniform01();
    ffe_cone cone;
    ffe_sampler sm;
    volatile double sink = 0;
    cap c = make_cap(s);
    for (int r = 0; r < ROUNDS; ++r) {
        double t0 = now();
        if (!strcmp(what, "setup")) {
            for (int i = 0; i < n; ++i) {
                ffe_front_facing(s->c, s->vx, s->vy, s->lx, s->ly * (1 + 1e-9 * (i & 7)), &cone);
                ffe_sampler_init(&cone, &sm);
                sink += sm.solid_angle;
            }
        } else if (!strcmp(what, "sampler_init")) {
            ffe_front_facing(s->c, s->vx, s->vy, s->lx, s->ly, &cone);
            for (int i = 0; i < n; ++i) {
                cone.tan_minor *= 1 + 1e-16 * (i & 1);
                ffe_sampler_init(&cone, &sm);
                sink += sm.rj_center;
            }
        } else if (!strcmp(what, "solid_angle")) {
            ffe_front_facing(s->c, s->vx, s->vy, s->lx, s->ly, &cone);
            ffe_sampler_init(&cone, &sm);
            t0 = now();
            sink += est_solid_angle(s, &sm, n, u, dirs);
        } else if (!strcmp(what, "sample_single")) {
            ffe_front_facing(s->c, s->vx, s->vy, s->lx, s->ly, &cone);
            ffe_sampler_init(&cone, &sm);
            t0 = now();
            sink += est_solid_angle_single(s, &sm, n, u, dirs);
        } else if (!strcmp(what, "area")) {
            sink += est_area(s, n, u);
        } else {
            sink += est_cap(s, &c, n, u);
        }
        t[r] = (now() - t0) / n * 1e9;
    }
    qsort(t, ROUNDS, sizeof t[0], cmp);
    fprintf(out, "time\t%s\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\n", what, sqrt(dot(s->c, s->c)), 0.0, t[ROUNDS / 2], t[0],
            t[ROUNDS - 1]);
    (void)sink;
    free(u);
    free(dirs);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUT.tsv [REPLICATES]\n", argv[0]);
        return 2;
    }
    int reps = argc > 2 ? atoi(argv[2]) : 200;
    FILE *out = fopen(argv[1], "w");
    if (!out) return 1;
    fprintf(out, "# kind\tmethod\tdistance\ttilt_deg\tn\tmse\treference\tns_per_estimate\n");
    /* timings: a moderate scene; per-sample work in batches of 100000 */
    scene ts = make_scene(4.0, 60 * PI / 180);
    timing(out, "setup", &ts, 20000);
    timing(out, "sampler_init", &ts, 20000);
    timing(out, "solid_angle", &ts, 100000);
    timing(out, "sample_single", &ts, 100000);
    timing(out, "area", &ts, 100000);
    timing(out, "cap", &ts, 100000);
    static const double dists[] = {1.5, 4.0, 16.0, 100.0};
    static const double tilts[] = {0, 30, 60, 75, 80, 85, 89};
    static const int ks[] = {4, 8, 16};
    double *u = malloc(sizeof(double) * 2 * 4096), *dirs = malloc(sizeof(double) * 3 * 4096);
    for (int di = 0; di < 4; ++di)
        for (int ti = 0; ti < 7; ++ti) {
            scene s = make_scene(dists[di], tilts[ti] * PI / 180);
            double ref = reference(&s);
            ffe_cone cone;
            ffe_sampler sm;
            if (ffe_front_facing(s.c, s.vx, s.vy, s.lx, s.ly, &cone) != FFE_OK || ffe_sampler_init(&cone, &sm) != FFE_OK)
                continue;
            cap c = make_cap(&s);
            for (int ki = 0; ki < 3; ++ki) {
                int k = ks[ki], n = k * k;
                for (int m = 0; m < 3; ++m) {
                    double se = 0.0, t0 = now();
                    for (int r = 0; r < reps; ++r) {
                        strata(k, u);
                        double e = m == 0 ? est_solid_angle(&s, &sm, n, u, dirs) : m == 1 ? est_area(&s, n, u)
                                                                                           : est_cap(&s, &c, n, u);
                        se += (e - ref) * (e - ref);
                    }
                    double ns = (now() - t0) / reps * 1e9;
                    fprintf(out, "mse\t%s\t%g\t%g\t%d\t%.6e\t%.17g\t%.6g\n", m == 0 ? "solid_angle" : m == 1 ? "area" : "cap",
                            dists[di], tilts[ti], n, se / reps, ref, ns);
                }
                /* equal time: area sampling with as many samples as fit in the solid-angle estimate's time */
                {
                    double t_sa = 0, t_area = 0;
                    for (int pass = 0; pass < 2; ++pass) {
                        double t0 = now();
                        for (int r = 0; r < 50; ++r) {
                            strata(k, u);
                            volatile double e = pass == 0 ? est_solid_angle(&s, &sm, n, u, dirs) : est_area(&s, n, u);
                            (void)e;
                        }
                        *(pass == 0 ? &t_sa : &t_area) = now() - t0;
                    }
                    int k2 = (int)floor(k * sqrt(t_sa / t_area));
                    if (k2 < k) k2 = k;
                    if (k2 > 64) k2 = 64;
                    double se = 0.0;
                    for (int r = 0; r < reps; ++r) {
                        strata(k2, u);
                        double e = est_area(&s, k2 * k2, u);
                        se += (e - ref) * (e - ref);
                    }
                    fprintf(out, "mse\tarea_equal_time\t%g\t%g\t%d\t%.6e\t%.17g\t%d\n", dists[di], tilts[ti], n, se / reps,
                            ref, k2 * k2);
                }
            }
        }
    free(u);
    free(dirs);
    fclose(out);
    return 0;
}
