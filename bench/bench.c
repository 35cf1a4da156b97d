/* SPDX-License-Identifier: MIT */
/*
 * Benchmark harness: run time of every method on the same inputs, in the same
 * run, and each method's outputs on an error sample (the errors against the
 * reference are computed by bench/report.py, which also writes the tables and
 * the plot).
 *
 *   build/bench/bench_ffe OUTDIR [N] [REPS]     (make bench: N = 100000, REPS = 7)
 *
 * Writes OUTDIR/timing.tsv (method, scene, median, min, max ns per ellipse)
 * and OUTDIR/sample-SCENE.tsv (the first SAMPLE inputs of each scene and each
 * method's status and outputs, as hex floats).
 *
 * Timing guards: inputs are generated first (random order, no sorting by
 * regime), one untimed warm-up pass per method, then REPS rounds in which
 * every method is timed once on all inputs, round-robin in segments of
 * SEGMENT inputs (each method on a segment in turn, so drift of a shared
 * machine hits all methods alike); each result is folded into a checksum that is printed,
 * so no call can be optimized away. The median of the rounds is reported with
 * min and max; OUTDIR/rounds.tsv keeps every round, so that ratios can be
 * taken round by round (methods timed back to back see the same machine),
 * with the fastest segment of the round next to it (on a machine shared with
 * other jobs a segment of a millisecond or two either escapes preemption or
 * is hit by a whole time slice: the fastest segment is the round's figure
 * least disturbed).
 * The disks / generic target compares two scenes, which the scene loop times
 * minutes apart: OUTDIR/pairs.tsv times the robust path on the generic and
 * the disks and the near-edge-on inputs alternately, PAIR_CHUNK of each at a
 * time, REPS rounds.
 *
 * Threads: next to the batch on 1 and 2 threads, every round also times a
 * control loop (control_1_thread, control_2_threads): a fixed amount of
 * independent scalar floating-point work per element (a chain of divisions
 * and square roots, about half the robust path's cost), split in chunks claimed
 * dynamically, thread creation included as in the batch. Its 1 / 2 thread
 * ratio is the parallelism the machine gave in that round.
 */
#define _POSIX_C_SOURCE 200112L
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "baselines.h"
#include "ffe.h"
#include "ffe_exact.h"
#include "random_frame.h"

/* SEGMENT: the grain of the round-robin within a round; the batch and
 * control rows run on BATCH_SEGMENTS segments at a time (thread start-up is
 * part of their time, and a call of SEGMENT elements would overweight it) */
enum { SAMPLE = 1000, MAX_REPS = 31, PAIR_CHUNK = 5000, SEGMENT = 5000, BATCH_SEGMENTS = 4 };


#include "scenes.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

typedef ffe_status (*method_fn)(const double *, const double *, const double *, double, double,
                                ffe_cone *);

static ffe_status robust_tangents(const double *c, const double *x, const double *y, double a,
                                  double b, ffe_cone *o)
{
    return ffe_front_facing_want(c, x, y, a, b, FFE_WANT_TANGENTS, o);
}
static ffe_status robust_tangents_sa(const double *c, const double *x, const double *y, double a,
                                     double b, ffe_cone *o)
{
    return ffe_front_facing_want(c, x, y, a, b, FFE_WANT_TANGENTS | FFE_WANT_SOLID_ANGLE, o);
}
static ffe_status robust_tangents_dir(const double *c, const double *x, const double *y, double a,
                                      double b, ffe_cone *o)
{
    return ffe_front_facing_want(c, x, y, a, b, FFE_WANT_TANGENTS | FFE_WANT_DIR, o);
}
static ffe_status robust_tangents_sa_dir(const double *c, const double *x, const double *y,
                                         double a, double b, ffe_cone *o)
{
    return ffe_front_facing_want(c, x, y, a, b,
                                 FFE_WANT_TANGENTS | FFE_WANT_SOLID_ANGLE | FFE_WANT_DIR, o);
}
/* The exact path (libffe_exact): its values into the cone's fields. */
static ffe_status exact_path(const double *c, const double *x, const double *y, double a, double b,
                             ffe_cone *o)
{
    ffe_exact_cone e;
    ffe_status st = ffe_exact_front_facing(c, x, y, a, b, FFE_EXACT_DEFAULT_MAX_BITS, &e);
    if (st != FFE_OK)
        return st;
    memset(o, 0, sizeof *o);
    o->kind = e.kind;
    o->tan_major = e.tan_major;
    o->tan_minor = e.tan_minor;
    o->solid_angle = e.solid_angle;
    return FFE_OK;
}

/* The certified path at its default tolerance (the exact path where the
 * certificate does not prove it): its fallbacks are counted in fallback.tsv. */
static ffe_status certified_path(const double *c, const double *x, const double *y, double a,
                                 double b, ffe_cone *o)
{
    return ffe_front_facing_certified(c, x, y, a, b, 0.0, o, NULL);
}

static ffe_status bounded_path(const double *c, const double *x, const double *y, double a,
                               double b, ffe_cone *o)
{
    ffe_error_bound bound;
    ffe_status st = ffe_front_facing_bounded(c, x, y, a, b, o, &bound);
    o->solid_angle += bound.solid_angle; /* consumed */
    return st;
}

static ffe_status bounds_only(const double *c, const double *x, const double *y, double a,
                              double b, ffe_cone *o)
{
    return ffe_solid_angle_bounds(c, x, y, a, b, &o->tan_minor, &o->solid_angle);
}

/* The tolerance entry (issue 19), full result, at tol = 2^-k: the points of
 * the time-against-tolerance curve (bench/report.py). */
#define TOL_METHOD(k)                                                                        \
    static ffe_status tol_##k(const double *c, const double *x, const double *y, double a,  \
                              double b, ffe_cone *o)                                         \
    {                                                                                        \
        ffe_error_bound bound;                                                               \
        ffe_status st = ffe_front_facing_tol(c, x, y, a, b, FFE_WANT_ALL, 0x1p-##k, o, &bound); \
        o->solid_angle += 0.0 * bound.solid_angle; /* consumed */                            \
        return st;                                                                           \
    }
TOL_METHOD(3)
TOL_METHOD(10)
TOL_METHOD(20)
TOL_METHOD(30)
TOL_METHOD(40)
TOL_METHOD(52)

/* Methods timed per call; the batch rows are timed separately. "sample"
 * marks those whose outputs go to the error sample. */
static const struct {
    const char *name;
    method_fn fn;
    int sample;
} methods[] = {
    {"robust", ffe_front_facing, 1},
    {"robust_tangents", robust_tangents, 0},
    {"robust_tangents_solid_angle", robust_tangents_sa, 0},
    {"robust_tangents_dir", robust_tangents_dir, 1},
    {"robust_tangents_solid_angle_dir", robust_tangents_sa_dir, 0},
    {"bounds_only", bounds_only, 0},
    {"bounded", bounded_path, 0},
    {"certified", certified_path, 1},
    {"seed_analytic", ffe_front_facing_seed, 1},
    {"seed_jacobi", bench_seed_jacobi, 1},
    {"seed_dsyevr", bench_seed_dsyevr, 1},
    {"ltc_blinn_guarded", bench_ltc_blinn, 1},
    {"tight_published_tangents_dir", bench_tight_published_tangents_dir, 1},
    {"tight_published_full", bench_tight_published_full, 1},
    {"tight_ltc_tangents_dir", bench_tight_ltc_tangents_dir, 1},
    {"tight_ltc_full", bench_tight_ltc_full, 1},
    {"exact", exact_path, 1},
    {"tol_3", tol_3, 1},
    {"tol_10", tol_10, 1},
    {"tol_20", tol_20, 1},
    {"tol_30", tol_30, 1},
    {"tol_40", tol_40, 1},
    {"tol_52", tol_52, 1},
};
/* the exact path is timed on the first EXACT_TIMED inputs only (about a
 * millisecond each), the certified path (which falls back to it) on the
 * first CERTIFIED_TIMED */
enum { EXACT_TIMED = 300, CERTIFIED_TIMED = 10000 };
enum { NMETHODS = sizeof methods / sizeof methods[0] };

static size_t timed_count(method_fn fn, size_t n)
{
    size_t k = fn == exact_path ? EXACT_TIMED : fn == certified_path ? CERTIFIED_TIMED : n;
    return k < n ? k : n;
}

static double fold(const ffe_cone *c)
{
    return c->tan_major + c->tan_minor + c->solid_angle + c->dir[0] + (double)c->kind;
}

static double time_method(method_fn fn, const input *in, size_t n, double *sink)
{
    ffe_cone c;
    memset(&c, 0, sizeof c);
    double s = 0.0, t0 = now();
    for (size_t i = 0; i < n; ++i)
        if (fn(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly, &c) == FFE_OK) {
            double f = fold(&c);
            s += isfinite(f) ? f : 1.0; /* the tight baselines' NaN or inf would poison the checksum */
        }
    double t = now() - t0;
    *sink += s;
    return t / (double)n * 1e9;
}

typedef struct {
    double *c, *vx, *vy, *lx, *ly;
    ffe_cone *out;
    ffe_status *st;
} soa;

static double time_batch(const soa *a, size_t n, int threads, double *sink)
{
    ffe_batch_options opt = {FFE_WANT_ALL, 0.0, threads};
    double t0 = now();
    ffe_front_facing_batch(n, a->c, a->vx, a->vy, a->lx, a->ly, &opt, a->out, a->st);
    double t = now() - t0;
    double s = 0.0;
    for (size_t i = 0; i < n; i += 97)
        if (a->st[i] == FFE_OK)
            s += fold(&a->out[i]);
    *sink += s;
    return t / (double)n * 1e9;
}

/* The control loop: CONTROL_STEPS dependent (division, square root) steps
 * per element, elements independent; chunks of CONTROL_CHUNK claimed under a
 * mutex by the calling thread and the started ones. */
enum { CONTROL_STEPS = 24, CONTROL_CHUNK = 256 };

typedef struct {
    const double *in;
    double *out;
    size_t n, next;
    pthread_mutex_t lock;
} control_job;

static void *control_worker(void *arg)
{
    control_job *job = arg;
    for (;;) {
        pthread_mutex_lock(&job->lock);
        size_t begin = job->next;
        job->next = begin + CONTROL_CHUNK;
        pthread_mutex_unlock(&job->lock);
        if (begin >= job->n)
            return NULL;
        size_t end = begin + CONTROL_CHUNK < job->n ? begin + CONTROL_CHUNK : job->n;
        for (size_t i = begin; i < end; ++i) {
            double x = job->in[i], y = x;
            for (int k = 0; k < CONTROL_STEPS; ++k)
                y = sqrt(y + 1.0 / (y + x));
            job->out[i] = y;
        }
    }
}

static double time_control(const double *in, double *out, size_t n, int threads, double *sink)
{
    control_job job;
    job.in = in;
    job.out = out;
    job.n = n;
    job.next = 0;
    pthread_mutex_init(&job.lock, NULL);
    double t0 = now();
    pthread_t id;
    int started = threads > 1 && pthread_create(&id, NULL, control_worker, &job) == 0;
    control_worker(&job);
    if (started)
        pthread_join(id, NULL);
    double t = now() - t0;
    pthread_mutex_destroy(&job.lock);
    double s = 0.0;
    for (size_t i = 0; i < n; i += 97)
        s += out[i];
    *sink += s;
    return t / (double)n * 1e9;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void summarize(double *t, int reps, double out[3])
{
    qsort(t, (size_t)reps, sizeof t[0], cmp);
    out[0] = reps % 2 ? t[reps / 2] : 0.5 * (t[reps / 2 - 1] + t[reps / 2]);
    out[1] = t[0];
    out[2] = t[reps - 1];
}

static void write_sample(const char *dir, int scene, const input *in, size_t n)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/sample-%s.tsv", dir, scenes[scene]);
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        exit(1);
    }
    fprintf(f, "# cx cy cz vxx vxy vxz vyx vyy vyz lx ly, then per method: name status kind "
               "tan_major tan_minor solid_angle dir0 dir1 dir2 major0 major1 major2\n");
    for (size_t i = 0; i < n; ++i) {
        const input *p = &in[i];
        fprintf(f, "%a %a %a %a %a %a %a %a %a %a %a", p->c[0], p->c[1], p->c[2], p->vx[0], p->vx[1],
                p->vx[2], p->vy[0], p->vy[1], p->vy[2], p->lx, p->ly);
        for (int m = 0; m < NMETHODS; ++m) {
            if (!methods[m].sample)
                continue;
            ffe_cone c;
            memset(&c, 0, sizeof c);
            ffe_status st = methods[m].fn(p->c, p->vx, p->vy, p->lx, p->ly, &c);
            fprintf(f, "\t%s %d %d %a %a %a %a %a %a %a %a %a", methods[m].name, (int)st, (int)c.kind,
                    c.tan_major, c.tan_minor, c.solid_angle, c.dir[0], c.dir[1], c.dir[2], c.major[0],
                    c.major[1], c.major[2]);
        }
        fprintf(f, "\n");
    }
    fclose(f);
}

/* DIR/NAME opened for writing with its header line, or NULL (reported). */
static FILE *open_table(const char *dir, const char *name, const char *header)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        return NULL;
    }
    fputs(header, f);
    return f;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUTDIR [N] [REPS]\n", argv[0]);
        return 2;
    }
    const char *dir = argv[1];
    size_t n = argc > 2 ? (size_t)atol(argv[2]) : 100000;
    int reps = argc > 3 ? atoi(argv[3]) : 7;
    if (n < SAMPLE) n = SAMPLE;
    if (reps < 1) reps = 1;
    if (reps > MAX_REPS) reps = MAX_REPS;
    input *in = malloc(n * sizeof *in);
    soa a = {malloc(3 * n * sizeof(double)), malloc(3 * n * sizeof(double)),
             malloc(3 * n * sizeof(double)), malloc(n * sizeof(double)), malloc(n * sizeof(double)),
             malloc(n * sizeof(ffe_cone)), malloc(n * sizeof(ffe_status))};
    if (!in || !a.c || !a.vx || !a.vy || !a.lx || !a.ly || !a.out || !a.st) {
        fprintf(stderr, "out of memory\n");
        return 1;
    }
    FILE *tf = open_table(dir, "timing.tsv", "# method\tscene\tmedian_ns\tmin_ns\tmax_ns\treps\tn\n");
    FILE *ff = open_table(dir, "fallback.tsv",
                          "# scene\tn\tfallbacks\tnot_generic\tnot_proved\tabove_tolerance\n");
    FILE *rf = open_table(dir, "rounds.tsv", "# method\tscene\tround\tns\tmin_segment_ns\n");
    FILE *pf = open_table(dir, "pairs.tsv", "# round\tgeneric_ns\tdisks_ns\tnear_edge_on_ns\tn\n");
    input *kept_generic = malloc(n * sizeof *kept_generic), *kept_disks = malloc(n * sizeof *kept_disks);
    input *kept_edge = malloc(n * sizeof *kept_edge);
    double *control_out = malloc(n * sizeof *control_out);
    if (!tf || !ff || !rf || !pf || !kept_generic || !kept_disks || !kept_edge || !control_out)
        return 1;
    double sink = 0.0;
    for (int s = 0; s < NSCENES; ++s) {
        for (size_t i = 0; i < n; ++i)
            make_input(s, &in[i]);
        for (size_t i = 0; i < n; ++i) {
            memcpy(a.c + 3 * i, in[i].c, sizeof in[i].c);
            memcpy(a.vx + 3 * i, in[i].vx, sizeof in[i].vx);
            memcpy(a.vy + 3 * i, in[i].vy, sizeof in[i].vy);
            a.lx[i] = in[i].lx;
            a.ly[i] = in[i].ly;
        }
        write_sample(dir, s, in, SAMPLE);
        if (strcmp(scenes[s], "generic") == 0)
            memcpy(kept_generic, in, n * sizeof *in);
        if (strcmp(scenes[s], "disks") == 0)
            memcpy(kept_disks, in, n * sizeof *in);
        if (strcmp(scenes[s], "near_edge_on") == 0)
            memcpy(kept_edge, in, n * sizeof *in);
        /* the certified path's exact fallbacks over all n inputs: the kind is
         * not certifiable, the certificate fails, or its bound misses the tolerance */
        size_t not_generic = 0, not_proved = 0, above = 0;
        for (size_t i = 0; i < n; ++i) {
            ffe_cone c;
            ffe_error_bound bnd;
            ffe_front_facing_bounded(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly, &c, &bnd);
            if (c.kind != FFE_KIND_GENERIC)
                ++not_generic;
            else if (!bnd.certified)
                ++not_proved;
            else if (fmax(bnd.tan_major, fmax(bnd.tan_minor, bnd.solid_angle)) >
                     FFE_CERTIFIED_DEFAULT_TOLERANCE)
                ++above;
        }
        fprintf(ff, "%s\t%zu\t%zu\t%zu\t%zu\t%zu\n", scenes[s], n, not_generic + not_proved + above,
                not_generic, not_proved, above);
        fflush(ff);
        enum { NROWS = NMETHODS + 4 };
        static const char *const extra_rows[] = {"batch_1_thread", "batch_2_threads",
                                                 "control_1_thread", "control_2_threads"};
        double t[NROWS][MAX_REPS], tseg[NROWS][MAX_REPS];
        for (int m = 0; m < NMETHODS; ++m) /* warm-up */
            (void)time_method(methods[m].fn, in, timed_count(methods[m].fn, n), &sink);
        (void)time_batch(&a, n, 1, &sink);
        (void)time_batch(&a, n, 2, &sink);
        (void)time_control(a.lx, control_out, n, 1, &sink);
        (void)time_control(a.lx, control_out, n, 2, &sink);
        /* a round: the inputs in segments of SEGMENT, every row timed on
         * each segment in turn (the starting row rotating from segment to
         * segment), so that all rows of a round sample the same stretch of
         * a shared machine's time at a grain of a few milliseconds */
        for (int r = 0; r < reps; ++r) {
            if (isatty(2)) /* progress on a terminal only (logs stay clean) */
                fprintf(stderr, "\rbench: scene %s (%d of %d), round %d of %d   ", scenes[s], s + 1,
                        NSCENES, r + 1, reps);
            double total[NROWS] = {0}, segmin[NROWS];
            size_t count[NROWS] = {0};
            for (int m = 0; m < NROWS; ++m)
                segmin[m] = INFINITY;
            size_t seg = 0;
            for (size_t i = 0; i < n; i += SEGMENT, ++seg) {
                size_t k = n - i < SEGMENT ? n - i : SEGMENT;
                for (int j = 0; j < NROWS; ++j) {
                    int m = (int)((j + seg) % NROWS);
                    size_t kk = k;
                    double ns;
                    if (m < NMETHODS) {
                        size_t lim = timed_count(methods[m].fn, n);
                        if (i >= lim)
                            continue;
                        kk = lim - i < k ? lim - i : k;
                        ns = time_method(methods[m].fn, in + i, kk, &sink);
                    } else {
                        if (seg % BATCH_SEGMENTS != 0)
                            continue;
                        kk = n - i < BATCH_SEGMENTS * SEGMENT ? n - i : BATCH_SEGMENTS * SEGMENT;
                        if (m < NMETHODS + 2) {
                            soa v = {a.c + 3 * i, a.vx + 3 * i, a.vy + 3 * i, a.lx + i, a.ly + i,
                                     a.out + i, a.st + i};
                            ns = time_batch(&v, kk, m == NMETHODS ? 1 : 2, &sink);
                        } else {
                            ns = time_control(a.lx + i, control_out + i, kk,
                                              m == NMETHODS + 2 ? 1 : 2, &sink);
                        }
                    }
                    total[m] += ns * (double)kk;
                    count[m] += kk;
                    segmin[m] = ns < segmin[m] ? ns : segmin[m];
                }
            }
            for (int m = 0; m < NROWS; ++m) {
                t[m][r] = total[m] / (double)count[m];
                tseg[m][r] = segmin[m];
            }
        }
        for (int m = 0; m < NROWS; ++m) {
            double st[3];
            const char *name = m < NMETHODS ? methods[m].name : extra_rows[m - NMETHODS];
            for (int r = 0; r < reps; ++r)
                fprintf(rf, "%s\t%s\t%d\t%.2f\t%.2f\n", name, scenes[s], r, t[m][r], tseg[m][r]);
            summarize(t[m], reps, st);
            fprintf(tf, "%s\t%s\t%.2f\t%.2f\t%.2f\t%d\t%zu\n", name, scenes[s], st[0], st[1], st[2],
                    reps, m < NMETHODS ? timed_count(methods[m].fn, n) : n);
        }
        fflush(tf);
        fprintf(stderr, "%sbench: scene %s done\n", isatty(2) ? "\r" : "", scenes[s]);
    }
    /* the paired run (after a warm-up): in each round, the robust path on
     * generic and disks alternately, PAIR_CHUNK inputs of each at a time (a
     * few milliseconds, so that both scenes see the same state of a shared
     * machine), the times of the chunks summed per scene */
    (void)time_method(ffe_front_facing, kept_generic, n, &sink);
    (void)time_method(ffe_front_facing, kept_disks, n, &sink);
    (void)time_method(ffe_front_facing, kept_edge, n, &sink);
    for (int r = 0; r < reps; ++r) {
        double tg = 0.0, td = 0.0, te = 0.0;
        for (size_t i = 0; i < n; i += PAIR_CHUNK) {
            size_t k = n - i < PAIR_CHUNK ? n - i : PAIR_CHUNK;
            tg += time_method(ffe_front_facing, kept_generic + i, k, &sink) * (double)k;
            td += time_method(ffe_front_facing, kept_disks + i, k, &sink) * (double)k;
            te += time_method(ffe_front_facing, kept_edge + i, k, &sink) * (double)k;
        }
        fprintf(pf, "%d\t%.2f\t%.2f\t%.2f\t%zu\n", r, tg / (double)n, td / (double)n,
                te / (double)n, n);
    }
    fprintf(stderr, "bench: paired generic / disks / near-edge-on run done\n");
    fclose(tf);
    fclose(ff);
    fclose(rf);
    fclose(pf);
    free(kept_generic);
    free(kept_disks);
    free(kept_edge);
    free(control_out);
    printf("checksum %.17g\n", sink);
    free(in);
    free(a.c); free(a.vx); free(a.vy); free(a.lx); free(a.ly); free(a.out); free(a.st);
    return 0;
}
