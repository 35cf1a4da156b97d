/* SPDX-License-Identifier: MIT */
/* Random geometry from a uniform [0, 1) source, shared by the C tests and the
 * timing harness: an orthonormal frame (vx, vy), via a random quaternion, and
 * an observer near an ellipse's rim and plane. */
#ifndef FFE_TESTS_RANDOM_FRAME_H
#define FFE_TESTS_RANDOM_FRAME_H
#include <math.h>

static inline void random_frame(double (*uniform)(void), double vx[3], double vy[3])
{
    double q[4], n = 0;
    for (int i = 0; i < 4; ++i) { q[i] = uniform() - 0.5; n += q[i] * q[i]; }
    n = sqrt(n);
    double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
    vx[0] = 1 - 2 * (y * y + z * z); vx[1] = 2 * (x * y + w * z); vx[2] = 2 * (x * z - w * y);
    vy[0] = 2 * (x * y - w * z); vy[1] = 1 - 2 * (x * x + z * z); vy[2] = 2 * (y * z + w * x);
}

/* An observer near the rim of the ellipse with semi-axes l1 >= l2 (in its
 * frame) and near its plane (proofs/cr.md CR-8's family): a uniform angle phi
 * on the rim, moved along the rim's normal (l2 cos phi, l1 sin phi) by
 * +-l1 10^e and off the plane by +-l1 10^e', e and e' uniform in
 * [lo_exp, hi_exp], the signs random. */
static inline void near_rim_point(double (*uniform)(void), double l1, double l2, double lo_exp, double hi_exp,
                           double p[3])
{
    double phi = 6.283185307179586 * uniform();
    double gx = l2 * cos(phi), gy = l1 * sin(phi), gn = sqrt(gx * gx + gy * gy);
    double out = (uniform() < 0.5 ? -1.0 : 1.0) * l1 * pow(10.0, lo_exp + (hi_exp - lo_exp) * uniform());
    p[0] = l1 * cos(phi) + out * gx / gn;
    p[1] = l2 * sin(phi) + out * gy / gn;
    p[2] = (uniform() < 0.5 ? -1.0 : 1.0) * l1 * pow(10.0, lo_exp + (hi_exp - lo_exp) * uniform());
}
#endif
