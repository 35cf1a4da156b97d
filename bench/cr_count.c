/* SPDX-License-Identifier: MIT */
/*
 * Instruction counts of the stages of the correctly rounded path, for
 * valgrind --tool=callgrind (libffe_exact cannot run under valgrind: CGAL's
 * rounding-mode self-test aborts there, so the stages are called here on the
 * core's sources directly, as ffe_front_facing_correctly_rounded_want calls
 * them).
 *
 *   cr_count MODE SCENE N
 *
 * MODE: none (the inputs only), robust (ffe_front_facing), tangents (the
 * robust tangents alone, ffe_front_facing_want TANGENTS, as the correctly
 * rounded entry now starts), bounded (stage (a): ffe_front_facing_bounded),
 * dd (the robust tangents and stage (b), ffei_cr_tangents_dd, the FMA build
 * where the processor has FMA), dd_portable (the same with the portable build,
 * libm's fma), dd_omega (dd with the solid angle too, CR-6, CR-7), dd_all (the
 * robust tangents, as the correctly rounded entry asks for them (the robust
 * directions only where the exact stage defines none), and stage (b) with the
 * solid angle and the directions, CR-9). SCENE: an index
 * into bench/scenes.h (NSCENES: near_rim). Per-call instructions: (Ir(MODE) - Ir(none)) / N, as
 * bench/cr_count.sh computes them. It prints the number of values stage (b)
 * decided and, for the dd modes, to_exact: the inputs the entry sends to the
 * exact stage (a selected value stage (b) left undecided, or a robust kind
 * other than generic); make bench-cr-stages runs it natively on 10^6 inputs
 * per scene.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ffe.h"
#include "internal.h"
#include "scenes.h"

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: %s none|robust|tangents|bounded|dd|dd_portable|dd_omega|dd_all SCENE N\n", argv[0]);
        return 2;
    }
    const char *mode = argv[1];
    int scene = atoi(argv[2]);
    long n = atol(argv[3]);
    if (scene < 0 || scene > NSCENES || n < 1)
        return 2;
    double sum = 0.0;
    long decided = 0, to_exact = 0;
    for (long i = 0; i < n; ++i) {
        input in;
        make_cr_input(scene, &in); /* SCENE = NSCENES: near_rim (bench/scenes.h) */
        ffe_cone c;
        ffe_error_bound b;
        ffei_cr_values v;
        if (!strcmp(mode, "robust")) {
            if (ffe_front_facing(in.c, in.vx, in.vy, in.lx, in.ly, &c) == FFE_OK)
                sum += c.tan_major;
        } else if (!strcmp(mode, "tangents")) {
            if (ffe_front_facing_want(in.c, in.vx, in.vy, in.lx, in.ly, FFE_WANT_TANGENTS, &c) == FFE_OK)
                sum += c.tan_major;
        } else if (!strcmp(mode, "bounded")) {
            if (ffe_front_facing_bounded(in.c, in.vx, in.vy, in.lx, in.ly, &c, &b) == FFE_OK)
                sum += c.tan_major + b.tan_major;
        } else if (!strcmp(mode, "dd") || !strcmp(mode, "dd_omega") || !strcmp(mode, "dd_all")) {
            int omega = mode[2] != '\0', vectors = !strcmp(mode, "dd_all");
            if (ffe_front_facing_want(in.c, in.vx, in.vy, in.lx, in.ly, FFE_WANT_TANGENTS, &c) == FFE_OK &&
                c.kind == FFE_KIND_GENERIC) {
                ffei_cr_tangents_dd(in.c, in.vx, in.vy, in.lx, in.ly, c.tan_major, c.tan_minor, omega, vectors, &v);
                decided += v.tan_major_decided + v.tan_minor_decided + v.solid_angle_decided + v.directions_decided;
                /* an input with any selected value undecided goes to the exact stage */
                to_exact += !v.kind_generic || !v.tan_major_decided || !v.tan_minor_decided ||
                            (omega && !v.solid_angle_decided) || (vectors && !v.directions_decided);
                sum += v.tan_major;
            } else {
                ++to_exact; /* not of generic robust kind: the exact stage decides the kind */
            }
        } else if (!strcmp(mode, "dd_portable")) {
            if (ffe_front_facing_want(in.c, in.vx, in.vy, in.lx, in.ly, FFE_WANT_TANGENTS, &c) == FFE_OK &&
                c.kind == FFE_KIND_GENERIC) {
                ffei_cr_tangents_dd_portable(in.c, in.vx, in.vy, in.lx, in.ly, c.tan_major, c.tan_minor, 0, 0, &v);
                decided += v.tan_major_decided + v.tan_minor_decided + v.solid_angle_decided;
                sum += v.tan_major;
            }
        } else if (strcmp(mode, "none")) {
            return 2;
        }
    }
    printf("%s %s %ld decided %ld to_exact %ld checksum %g\n", mode, cr_scene_name(scene), n, decided, to_exact, sum);
    return 0;
}
