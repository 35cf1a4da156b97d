/* SPDX-License-Identifier: MIT */
/*
 * The scenes of the benchmark (bench/bench.c, bench_batch.c, bench_cr.c): one
 * generator, so that all three time the same inputs. Static functions
 * and a static generator state: each program that includes it has its own.
 */
#ifndef FFE_BENCH_SCENES_H
#define FFE_BENCH_SCENES_H
#include <math.h>
#include <string.h>
#include "random_frame.h"

typedef struct { double c[3], vx[3], vy[3], lx, ly; } input;

#define BENCH_SEED 88172645463325252ULL
static unsigned long long state = BENCH_SEED;

/* The generator back at its start: bench/bench_cr.c draws each scene from
 * here, so that its inputs do not depend on N or on the scenes before it, and
 * are the first N of bench/cr_count.c's (one scene per process). */
static inline void restart_generator(void) { state = BENCH_SEED; }

static double uniform(void)
{
    state ^= state << 13; state ^= state >> 7; state ^= state << 17;
    return (double)(state >> 11) * 0x1p-53;
}

static double log_uniform(double lo_exp, double hi_exp)
{
    return pow(10.0, lo_exp + (hi_exp - lo_exp) * uniform());
}

/* An axis-aligned frame: a random signed permutation (exact), so that a
 * height drawn in the frame is the height of the rounded input. */
static void signed_permutation_frame(double vx[3], double vy[3])
{
    int i = (int)(3 * uniform()), j = (i + 1 + (int)(2 * uniform())) % 3;
    memset(vx, 0, 3 * sizeof *vx);
    memset(vy, 0, 3 * sizeof *vy);
    vx[i] = uniform() < 0.5 ? 1.0 : -1.0;
    vy[j] = uniform() < 0.5 ? 1.0 : -1.0;
}

static const char *const scenes[] = {"generic", "far", "near_edge_on", "disks", "near_circles", "thin"};
enum { NSCENES = sizeof scenes / sizeof scenes[0] };

/* The observer at `local` in the ellipse's frame (in->vx, in->vy, their
 * cross product) mapped to world coordinates, with the half-lengths. */
static void place(input *in, const double local[3], double lx, double ly)
{
    double n[3] = {in->vx[1] * in->vy[2] - in->vx[2] * in->vy[1],
                   in->vx[2] * in->vy[0] - in->vx[0] * in->vy[2],
                   in->vx[0] * in->vy[1] - in->vx[1] * in->vy[0]};
    for (int k = 0; k < 3; ++k)
        in->c[k] = local[0] * in->vx[k] + local[1] * in->vy[k] + local[2] * n[k];
    in->lx = lx;
    in->ly = ly;
}

/* One input of a scene: the ellipse frame, half-lengths, and the observer's
 * position in that frame, mapped to world coordinates. */
static void make_input(int scene, input *in)
{
    double lx = 0.2 + uniform(), ly = lx * (0.1 + 0.8 * uniform());
    double local[3];
    for (int k = 0; k < 3; ++k)
        local[k] = 6.0 * (uniform() - 0.5);
    int exact_frame = 0;
    switch (scene) {
    case 1: { /* far: distance / size 1e3 .. 1e15 */
        double r = sqrt(local[0] * local[0] + local[1] * local[1] + local[2] * local[2]);
        double d = log_uniform(3, 15) * lx / r;
        for (int k = 0; k < 3; ++k) local[k] *= d;
        break;
    }
    case 2: { /* near edge-on: height / distance 1e-3 .. 1e-18, outside the ellipse */
        double phi = 2 * 3.141592653589793 * uniform(), rho = lx * (1.5 + 3 * uniform());
        local[0] = rho * cos(phi);
        local[1] = rho * sin(phi);
        local[2] = (uniform() < 0.5 ? -1 : 1) * rho * log_uniform(-18, -3);
        exact_frame = uniform() < 0.5;
        break;
    }
    case 3: ly = lx; break;                                  /* disks */
    case 4: ly = lx * (1 - log_uniform(-15, -1)); break;     /* near-circles */
    case 5: ly = lx * log_uniform(-12, -2); break;           /* thin */
    default: break;
    }
    if (exact_frame)
        signed_permutation_frame(in->vx, in->vy);
    else
        random_frame(uniform, in->vx, in->vy);
    place(in, local, lx, ly);
}

/* near_rim: a point of the rim pushed along the rim's outward normal and off
 * the plane, each by a signed distance of 1e-15 .. 1e-9 times the major
 * half-length (log-uniform), in a random frame: the inputs where the
 * robust path is forward-wrong by its condition number (kappa_dir 1e7 ..
 * 1e14) and the certified path goes to the exact path. Not one of scenes[]:
 * bench/bench_cr.c and bench/cr_count.c run it after them (static inline,
 * so that the programs that do not use it compile without a warning). */
static inline void make_near_rim_input(input *in)
{
    double lx = 0.2 + uniform(), ly = lx * (0.1 + 0.8 * uniform()), local[3];
    near_rim_point(uniform, lx, ly, -15, -9, local);
    random_frame(uniform, in->vx, in->vy);
    place(in, local, lx, ly);
}

/* The correctly rounded path's scenes (bench/bench_cr.c, bench/cr_count.c):
 * scenes[] and, at index NSCENES, near_rim. */
static inline const char *cr_scene_name(int scene) { return scene < NSCENES ? scenes[scene] : "near_rim"; }

static inline void make_cr_input(int scene, input *in)
{
    if (scene < NSCENES)
        make_input(scene, in);
    else
        make_near_rim_input(in);
}

#endif /* FFE_BENCH_SCENES_H */
