/* SPDX-License-Identifier: MIT */
/*
 * Stress driver: millions of random inputs drawn across exponents,
 * orientations and near-degenerate constructions, through the robust path.
 *
 *   build/stress N SEED CANDIDATES.txt
 *
 * Every result must be consistent (finite where the kind says so, unit
 * orthonormal right-handed directions, ordered tangents, solid angle in
 * [0, 2 pi]); the first inconsistency aborts with the input in hex.
 *
 * Error probe without a reference: for inputs whose half-lengths are powers
 * of two, the conjugate semi-diameters a = lx Vx, b = ly Vy are exact, so
 * ffe_front_facing and ffe_front_facing_conjugate solve the same ellipse by
 * different numerics (given principal frame against the Gram reduction of
 * S-9); their relative disagreement bounds the sum of their errors. The
 * inputs with the largest disagreement, plus every 1/SAMPLE_EVERY-th input,
 * are written (hex floats, one per line, with the family and the score) for
 * tests/stress/select_worst.py, which measures them against the oracle.
 *
 * The certificate and the exact path (issue 3): every input also goes
 * through ffe_front_facing_bounded (its values must be the robust path's bit
 * for bit, a certificate only for the generic kind), and every
 * 1/EXACT_EVERY-th input plus the largest disagreements through
 * ffe_front_facing_certified and the exact path (libffe_exact): the certified
 * kind must be the exact classification, and each certified value within its
 * bound of the correctly rounded exact value (plus that value's own half ulp).
 */
#define _POSIX_C_SOURCE 200112L /* isatty */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "ffe.h"
#include "ffe_exact.h"
#include "random_frame.h"
#include "same_cone.h"

enum { TOP = 200, SAMPLE_EVERY = 20000, EXACT_EVERY = 20000 };

static unsigned long long state;
static double uniform(void)
{
    state ^= state << 13; state ^= state >> 7; state ^= state << 17;
    return (double)(state >> 11) * 0x1p-53;
}

typedef struct { double c[3], vx[3], vy[3], lx, ly; int family; double score; } input;

static const char *const family_names[] = {"generic", "far", "near_edge_on", "circle", "thin",
                                           "frontal", "huge_close", "exact_frame_edge"};
enum { NFAMILIES = 8 };

static void draw(input *in)
{
    int f = (int)(uniform() * NFAMILIES);
    in->family = f;
    double local[3];
    for (int k = 0; k < 3; ++k) local[k] = 6.0 * (uniform() - 0.5);
    /* half the inputs: power-of-two half-lengths (exact conjugate diameters) */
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
        local[2] = 0.0; /* exactly in the plane: edge-on, inside or (rarely) on the rim */
    if (uniform() < 0.02)
        ly = uniform() < 0.5 ? 0.0 : ly; /* segments (and, with lx = 0 below, points) */
    if (uniform() < 0.005)
        lx = ly = 0.0;
    if (f == 7) { /* axis-aligned frame: the height is exact */
        memset(in->vx, 0, sizeof in->vx); memset(in->vy, 0, sizeof in->vy);
        in->vx[0] = 1.0; in->vy[1] = 1.0;
    } else {
        random_frame(uniform, in->vx, in->vy);
    }
    double n[3] = {in->vx[1] * in->vy[2] - in->vx[2] * in->vy[1],
                   in->vx[2] * in->vy[0] - in->vx[0] * in->vy[2],
                   in->vx[0] * in->vy[1] - in->vx[1] * in->vy[0]};
    /* a random power-of-two scale of the whole scene, 2^-300 .. 2^300 */
    double scale = ldexp(1.0, (int)(600 * uniform()) - 300);
    for (int k = 0; k < 3; ++k)
        in->c[k] = scale * (local[0] * in->vx[k] + local[1] * in->vy[k] + local[2] * n[k]);
    in->lx = scale * lx;
    in->ly = scale * ly;
    in->score = pow2 ? 1.0 : -1.0; /* -1: no probe */
}

static double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void fail(const char *what, const input *in)
{
    printf("INCONSISTENT (%s): %a %a %a %a %a %a %a %a %a %a %a\n", what, in->c[0], in->c[1], in->c[2],
           in->vx[0], in->vx[1], in->vx[2], in->vy[0], in->vy[1], in->vy[2], in->lx, in->ly);
    exit(1);
}

static void check(const ffe_cone *c, const input *in)
{
    const double tol = 1e-12;
    if (fabs(dot(c->dir, c->dir) - 1) > tol || fabs(dot(c->major, c->major) - 1) > tol
        || fabs(dot(c->dir, c->major)) > tol || fabs(dot(c->minor, c->dir)) > tol)
        fail("frame", in);
    if (!(c->tan_minor >= 0) || c->tan_minor > c->tan_major || !(c->solid_angle >= 0)
        || c->solid_angle > 6.2831853071795865)
        fail("values", in);
    if ((c->kind == FFE_KIND_GENERIC || c->kind == FFE_KIND_CIRCULAR_CONE) && !isfinite(c->tan_major))
        fail("infinite tangent", in);
}

/* FNV-1a digest of every output field of the robust and conjugate entries:
 * printed at the end, so that a change claimed bit-identical can be checked
 * by running the same N and SEED before and after it. */
static unsigned long long digest = 1469598103934665603ULL;
static void digest_bytes(const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; ++i) {
        digest ^= b[i];
        digest *= 1099511628211ULL;
    }
}
static void digest_cone(const ffe_cone *c)
{
    int kind = (int)c->kind;
    digest_bytes(&kind, sizeof kind);
    digest_bytes(c->dir, sizeof c->dir);
    digest_bytes(c->major, sizeof c->major);
    digest_bytes(c->minor, sizeof c->minor);
    digest_bytes(&c->tan_major, sizeof c->tan_major);
    digest_bytes(&c->tan_minor, sizeof c->tan_minor);
    digest_bytes(&c->solid_angle, sizeof c->solid_angle);
}

static double rel(double a, double b)
{
    if (a == b) return 0.0;
    return fabs(a - b) / fmax(fabs(a), fabs(b));
}

/* bounded entry: the robust values, a certificate only for the generic kind */
static long bounded_certified;
static void check_bounded(const ffe_cone *c, const input *in)
{
    ffe_cone b;
    ffe_error_bound bnd;
    if (ffe_front_facing_bounded(in->c, in->vx, in->vy, in->lx, in->ly, &b, &bnd) != FFE_OK)
        fail("bounded status", in);
    if (!same_selected(&b, c, FFE_WANT_ALL))
        fail("bounded values differ from the robust path", in);
    if (bnd.certified) {
        ++bounded_certified;
        if (c->kind != FFE_KIND_GENERIC || !(bnd.tan_major < 0x1p-10 && bnd.solid_angle < 0x1p-8))
            fail("bounded certificate", in);
    }
}

/* certified path against the exact path */
static long exact_checked, exact_fallbacks;
static double worst_ratio; /* largest |certified - exact| / (bound exact + u exact) */
static void within(double got, double bound, double exact, const input *in, const char *what)
{
    if (got == exact)
        return;
    double allowed = (bound + 0x1p-53) * fabs(exact);
    double ratio = fabs(got - exact) / allowed;
    if (ratio > worst_ratio)
        worst_ratio = ratio;
    if (!(ratio <= 1.0))
        fail(what, in);
}

static void check_exact(const input *in)
{
    ffe_cone c;
    ffe_certified_info info;
    ffe_exact_classification k;
    ffe_exact_cone e;
    ffe_status st = ffe_front_facing_certified(in->c, in->vx, in->vy, in->lx, in->ly, 0.0, &c, &info);
    if (st == FFE_ERR_EXACT_LIMIT)
        return; /* documented; not reached by these families so far */
    if (st != FFE_OK || ffe_exact_classify(in->c, in->vx, in->vy, in->lx, in->ly, &k) != FFE_OK
        || ffe_exact_front_facing(in->c, in->vx, in->vy, in->lx, in->ly, FFE_EXACT_DEFAULT_MAX_BITS, &e) != FFE_OK)
        fail("certified or exact status", in);
    ++exact_checked;
    exact_fallbacks += info.fallback;
    if (c.kind != k.kind || e.kind != k.kind)
        fail("certified kind is not the exact kind", in);
    within(c.tan_major, info.bound.tan_major, e.tan_major, in, "certified tan_major beyond its bound");
    within(c.tan_minor, info.bound.tan_minor, e.tan_minor, in, "certified tan_minor beyond its bound");
    within(c.solid_angle, info.bound.solid_angle, e.solid_angle, in, "certified solid angle beyond its bound");
}

static int by_score(const void *a, const void *b)
{
    double x = ((const input *)a)->score, y = ((const input *)b)->score;
    return (x < y) - (x > y);
}

static void write_input(FILE *f, const input *in, const char *why)
{
    fprintf(f, "%a %a %a %a %a %a %a %a %a %a %a # %s %s %.3g\n", in->c[0], in->c[1], in->c[2],
            in->vx[0], in->vx[1], in->vx[2], in->vy[0], in->vy[1], in->vy[2], in->lx, in->ly,
            family_names[in->family], why, in->score);
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: %s N SEED CANDIDATES.txt\n", argv[0]);
        return 2;
    }
    long n = atol(argv[1]);
    state = strtoull(argv[2], NULL, 10) * 2654435761ULL + 88172645463325252ULL;
    FILE *out = fopen(argv[3], "w");
    if (!out) { perror(argv[3]); return 1; }
    static input top[TOP];
    int ntop = 0;
    long probed = 0, kinds[8] = {0};
    int tty = isatty(2); /* progress on a terminal only (logs stay clean) */
    time_t t0 = time(NULL);
    for (long i = 0; i < n; ++i) {
        if (tty && (i & 0x3ffff) == 0 && i > 0) {
            double el = difftime(time(NULL), t0);
            fprintf(stderr, "\rstress: %ld of %ld inputs (%.0f%%), %.0f s elapsed, about %.0f s left   ",
                    i, n, 100.0 * i / n, el, el / i * (n - i));
        }
        input in;
        draw(&in);
        ffe_cone c, d;
        if (ffe_front_facing(in.c, in.vx, in.vy, in.lx, in.ly, &c) != FFE_OK)
            fail("status", &in);
        check(&c, &in);
        digest_cone(&c);
        check_bounded(&c, &in);
        if (i % EXACT_EVERY == 0)
            check_exact(&in);
        ++kinds[c.kind];
        if (in.score > 0) {
            double a[3], b[3];
            for (int k = 0; k < 3; ++k) { a[k] = in.lx * in.vx[k]; b[k] = in.ly * in.vy[k]; }
            if (ffe_front_facing_conjugate(in.c, a, b, &d) != FFE_OK)
                fail("conjugate status", &in);
            check(&d, &in);
            digest_cone(&d);
            ++probed;
            /* generic against circular_cone is a rounding-level decision (README,
             * Kinds); any other kind disagreement scores 1 */
            int finite_pair = (c.kind == FFE_KIND_GENERIC || c.kind == FFE_KIND_CIRCULAR_CONE)
                              && (d.kind == FFE_KIND_GENERIC || d.kind == FFE_KIND_CIRCULAR_CONE);
            in.score = (c.kind != d.kind && !finite_pair) ? 1.0
                       : fmax(rel(c.tan_major, d.tan_major), fmax(rel(c.tan_minor, d.tan_minor),
                                                                  rel(c.solid_angle, d.solid_angle)));
            if (ntop < TOP) {
                top[ntop++] = in;
            } else {
                int m = 0;
                for (int k = 1; k < TOP; ++k) if (top[k].score < top[m].score) m = k;
                if (in.score > top[m].score) top[m] = in;
            }
        }
        if (i % SAMPLE_EVERY == 0)
            write_input(out, &in, "sample");
    }
    if (tty)
        fprintf(stderr, "\rstress: %ld inputs, %.0f s; the exact comparisons of the worst cases ...\n", n,
                difftime(time(NULL), t0));
    qsort(top, (size_t)ntop, sizeof top[0], by_score);
    for (int k = 0; k < ntop; ++k) {
        write_input(out, &top[k], "disagreement");
        check_exact(&top[k]);
    }
    fclose(out);
    printf("stress: %ld inputs consistent; %ld probed against the conjugate entry; largest "
           "disagreement %.3g (relative); kinds:", n, probed, ntop ? top[0].score : 0.0);
    for (int k = 0; k < 7; ++k) printf(" %s %ld", ffe_kind_name((ffe_kind)k), kinds[k]);
    printf("\nstress: bounded entry certified %ld of %ld; certified path against the exact path on "
           "%ld inputs: kinds exact, values within their bounds (largest error / allowed %.3g), "
           "%ld exact fallbacks\n", bounded_certified, n, exact_checked, worst_ratio, exact_fallbacks);
    printf("stress: digest of every robust and conjugate output %016llx\n", digest);
    return 0;
}
