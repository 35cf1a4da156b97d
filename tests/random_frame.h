/* SPDX-License-Identifier: MIT */
/* A random orthonormal frame (vx, vy) from a uniform [0, 1) source, via a
 * random quaternion: shared by the C tests and the timing harness. */
#ifndef FFE_TESTS_RANDOM_FRAME_H
#define FFE_TESTS_RANDOM_FRAME_H
#include <math.h>

static void random_frame(double (*uniform)(void), double vx[3], double vy[3])
{
    double q[4], n = 0;
    for (int i = 0; i < 4; ++i) { q[i] = uniform() - 0.5; n += q[i] * q[i]; }
    n = sqrt(n);
    double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
    vx[0] = 1 - 2 * (y * y + z * z); vx[1] = 2 * (x * y + w * z); vx[2] = 2 * (x * z - w * y);
    vy[0] = 2 * (x * y - w * z); vy[1] = 1 - 2 * (x * x + z * z); vy[2] = 2 * (y * z + w * x);
}
#endif
