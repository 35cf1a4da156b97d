/* SPDX-License-Identifier: MIT */
/*
 * The two builds of stage (b) of the correctly rounded path (src/cr_stage.c
 * with libm's fma, src/cr_stage_fma.c with the FMA instruction; proofs/cr.md
 * CR-2) return identical results, bit for bit, flags included, and the
 * dispatcher ffei_cr_tangents_dd returns the same as both: on the families of
 * make bench (generic, far, near edge-on, disks, near circles, thin) and on
 * inputs at the edges of stage (b)'s ranges (scaled by 2^-1000 .. 2^1000,
 * subnormal and zero coordinates, tiny heights, frontal observers) and near
 * the rim seen from the plane (CR-8's rim form, ellipses and disks). Without
 * the FMA instruction (or without GNU C on x86) only the dispatcher is
 * compared with the portable build. Half the calls ask for the solid angle
 * (CR-6, CR-7). Exit status 1 on a difference.
 *
 *   test_cr_variants [N]   N inputs per family (default 20000)
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ffe.h"
#include "internal.h"
#include "random_frame.h"

static unsigned long long rng = 0x9e3779b97f4a7c15ULL;
static double uniform(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) * 0x1p-53;
}

static int same_values(const ffei_cr_values *a, const ffei_cr_values *b)
{
    return a->kind_generic == b->kind_generic && a->tan_major_decided == b->tan_major_decided &&
           a->tan_minor_decided == b->tan_minor_decided && a->solid_angle_decided == b->solid_angle_decided &&
           memcmp(&a->tan_major, &b->tan_major, sizeof a->tan_major) == 0 &&
           memcmp(&a->tan_minor, &b->tan_minor, sizeof a->tan_minor) == 0 &&
           memcmp(&a->solid_angle, &b->solid_angle, sizeof a->solid_angle) == 0 &&
           a->directions_decided == b->directions_decided &&
           (!a->directions_decided || (memcmp(a->dir, b->dir, sizeof a->dir) == 0 &&
                                       memcmp(a->major, b->major, sizeof a->major) == 0 &&
                                       memcmp(a->minor, b->minor, sizeof a->minor) == 0));
}

enum { FAMILIES = 12 };
static const char *const family_names[FAMILIES] = {"generic", "far", "near_edge_on", "disks", "near_circles",
                                                   "thin", "scaled", "tiny_coordinate", "tiny_height",
                                                   "axis_frames", "near_rim", "near_rim_disks"};

/* one input of a family: the observer in the ellipse's frame, mapped to world */
static void make_input(int family, double c[3], double vx[3], double vy[3], double *lx, double *ly)
{
    double l1 = 0.2 + uniform(), l2 = l1 * (0.1 + 0.8 * uniform()), p[3];
    for (int k = 0; k < 3; ++k)
        p[k] = 6.0 * (uniform() - 0.5);
    random_frame(uniform, vx, vy);
    switch (family) {
    case 1: { /* far: distance / size up to 1e15 */
        double s = pow(10.0, 3.0 + 12.0 * uniform());
        for (int k = 0; k < 3; ++k)
            p[k] *= s;
        break;
    }
    case 2: { /* near edge-on, outside the ellipse */
        double phi = 6.283185307179586 * uniform(), rho = l1 * (1.5 + 3.0 * uniform());
        p[0] = rho * cos(phi);
        p[1] = rho * sin(phi);
        p[2] = rho * pow(10.0, -3.0 - 15.0 * uniform()) * (uniform() < 0.5 ? 1.0 : -1.0);
        break;
    }
    case 3: /* disks */
        l2 = l1;
        break;
    case 4: /* near circles */
        l2 = l1 * (1.0 - pow(10.0, -1.0 - 14.0 * uniform()));
        break;
    case 5: /* thin */
        l2 = l1 * pow(10.0, -2.0 - 10.0 * uniform());
        break;
    case 6: { /* the whole exponent range, by powers of two (exact) */
        int e = (int)(2000.0 * uniform()) - 1000;
        for (int k = 0; k < 3; ++k)
            p[k] = ldexp(p[k], e);
        l1 = ldexp(l1, e);
        l2 = ldexp(l2, e);
        break;
    }
    case 7: /* a coordinate far below the others (the weights' tiny branch, CR-3) */
        p[(int)(2.0 * uniform())] *= pow(2.0, -300.0 - 800.0 * uniform());
        vx[0] = 1.0, vx[1] = vx[2] = 0.0;
        vy[1] = 1.0, vy[0] = vy[2] = 0.0;
        break;
    case 8: /* a tiny height (the range checks of CR-3 and CR-5) */
        p[2] *= pow(2.0, -200.0 - 900.0 * uniform());
        break;
    case 9: /* axis-aligned frames with zero, frontal and in-plane-principal coordinates */
        vx[0] = 1.0, vx[1] = vx[2] = 0.0;
        vy[1] = 1.0, vy[0] = vy[2] = 0.0;
        if (uniform() < 0.5)
            p[0] = 0.0;
        if (uniform() < 0.5)
            p[1] = 0.0;
        break;
    case 10: /* near the rim and the plane (CR-8's rim form): 1e-15 .. 1e-6 of l1 off both */
    case 11: { /* the same for disks (CR-4's merged pole) */
        if (family == 11)
            l2 = l1;
        near_rim_point(uniform, l1, l2, -15.0, -6.0, p);
        break;
    }
    default:
        break;
    }
    for (int k = 0; k < 3; ++k)
        c[k] = p[0] * vx[k] + p[1] * vy[k];
    double n[3] = {vx[1] * vy[2] - vx[2] * vy[1], vx[2] * vy[0] - vx[0] * vy[2], vx[0] * vy[1] - vx[1] * vy[0]};
    for (int k = 0; k < 3; ++k)
        c[k] += p[2] * n[k];
    *lx = l1;
    *ly = l2;
}

int main(int argc, char **argv)
{
    long n = argc > 1 ? atol(argv[1]) : 20000;
    int fma = ffei_cr_fma_available();
    long failures = 0, compared = 0, decided = 0, omega_decided = 0, directions_decided = 0, generic = 0;
    for (int f = 0; f < FAMILIES; ++f) {
        for (long i = 0; i < n; ++i) {
            double c[3], vx[3], vy[3], lx, ly;
            make_input(f, c, vx, vy, &lx, &ly);
            ffe_cone cone;
            if (ffe_front_facing_want(c, vx, vy, lx, ly, FFE_WANT_TANGENTS, &cone) != FFE_OK ||
                cone.kind != FFE_KIND_GENERIC)
                continue;
            ++generic;
            int omega = (int)(i & 1); /* with and without the solid angle */
            int vectors = (int)((i >> 1) & 1); /* with and without the directions (CR-9) */
            ffei_cr_values portable, chosen;
            ffei_cr_tangents_dd_portable(c, vx, vy, lx, ly, cone.tan_major, cone.tan_minor, omega, vectors,
                                         &portable);
            ffei_cr_tangents_dd(c, vx, vy, lx, ly, cone.tan_major, cone.tan_minor, omega, vectors, &chosen);
            int ok = same_values(&portable, &chosen) && (omega || !portable.solid_angle_decided) &&
                     (vectors || !portable.directions_decided);
#ifdef FFEI_CR_HAVE_FMA_BUILD
            if (fma) {
                ffei_cr_values hw;
                ffei_cr_tangents_dd_fma(c, vx, vy, lx, ly, cone.tan_major, cone.tan_minor, omega, vectors, &hw);
                ok = ok && same_values(&portable, &hw);
            }
#endif
            ++compared;
            decided += portable.tan_major_decided;
            omega_decided += portable.solid_angle_decided;
            directions_decided += portable.directions_decided;
            if (!ok && failures++ < 10)
                fprintf(stderr,
                        "test_cr_variants: FAILED (%s): the builds differ at center %a %a %a, "
                        "axes %a %a %a / %a %a %a, lengths %a %a\n",
                        family_names[f], c[0], c[1], c[2], vx[0], vx[1], vx[2], vy[0], vy[1], vy[2], lx, ly);
        }
    }
    /* the comparison must have exercised stage (b): most generic inputs are decided there */
    if (!(decided > generic / 2)) {
        fprintf(stderr, "test_cr_variants: FAILED: only %ld of %ld generic inputs decided by stage (b)\n",
                decided, generic);
        return 1;
    }
    if (!(directions_decided > generic / 8)) { /* a quarter asks for them */
        fprintf(stderr, "test_cr_variants: FAILED: directions decided by stage (b) for only %ld of %ld\n",
                directions_decided, generic);
        return 1;
    }
    if (failures) {
        fprintf(stderr, "test_cr_variants: %ld of %ld inputs differ\n", failures, compared);
        return 1;
    }
    printf("test_cr_variants: %ld generic inputs of %d families (tan_major decided by stage (b) for %ld, "
           "the solid angle for %ld of the half that asks for it, the directions for %ld of the half that asks "
           "for them): %s identical bit for bit\n",
           compared, FAMILIES, decided, omega_decided, directions_decided,
           fma ? "the portable build, the FMA build and the dispatcher" : "the portable build and the dispatcher "
                                                                           "(no FMA instruction here)");
    return 0;
}
