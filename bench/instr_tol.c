/* SPDX-License-Identifier: MIT */
/*
 * Instruction counts of the tolerance entry against the default call
 * (issue 19): run under callgrind, counting only run_all.
 *
 *   build/bench/instr_tol MODE SCENE N
 *
 * MODE 0: ffe_front_facing (the default robust call, full result); -1:
 * ffe_front_facing_bounded; k > 0: ffe_front_facing_tol at tol = 2^-k, full
 * result. SCENE: the index of bench/scenes.h's scenes (0 generic ... 5 thin).
 * `make instr-tol` prints the instructions per call of every mode and scene
 * (Ir of run_all / N).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "ffe.h"
#include "scenes.h"

double run_all(int mode, const input *in, int n, int *certified);

__attribute__((noinline)) double run_all(int mode, const input *in, int n, int *certified)
{
    double s = 0.0;
    *certified = 0;
    for (int i = 0; i < n; ++i) {
        ffe_cone c;
        ffe_error_bound b;
        if (mode == 0) {
            ffe_front_facing(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly, &c);
        } else if (mode < 0) {
            ffe_front_facing_bounded(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly, &c, &b);
            *certified += b.certified;
        } else {
            ffe_front_facing_tol(in[i].c, in[i].vx, in[i].vy, in[i].lx, in[i].ly, FFE_WANT_ALL,
                                 ldexp(1.0, -mode), &c, &b);
            *certified += b.certified;
        }
        s += c.tan_major + c.solid_angle + c.dir[0] + c.major[0];
    }
    return s;
}

int main(int argc, char **argv)
{
    if (argc != 4)
        return 2;
    int mode = atoi(argv[1]), scene = atoi(argv[2]), n = atoi(argv[3]);
    if (scene < 0 || scene >= NSCENES || n <= 0)
        return 2;
    input *in = malloc(sizeof *in * (size_t)n);
    if (!in)
        return 1;
    for (int i = 0; i < n; ++i)
        make_input(scene, &in[i]);
    int certified;
    double s = run_all(mode, in, n, &certified);
    printf("mode %d scene %s: checksum %.17g, certified %d of %d\n", mode, scenes[scene], s,
           certified, n);
    free(in);
    return 0;
}
