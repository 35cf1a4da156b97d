/* SPDX-License-Identifier: MIT */
/* Small 3-vector helpers shared by the translation units of libffe (internal). */
#ifndef FFE_VEC3_H
#define FFE_VEC3_H
#include <math.h>
#include "ffe_constants.h"

static inline double vec3_max2(double a, double b)
{
    return a > b ? a : b;
}

static inline double vec3_max_abs(const double v[3])
{
    return vec3_max2(fabs(v[0]), vec3_max2(fabs(v[1]), fabs(v[2])));
}

static inline double vec3_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* out may alias neither a nor b */
static inline void vec3_cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* Normalize v in place, safely for any finite nonzero v (subnormal included);
 * returns 0 and leaves v unchanged if v is zero or not finite. */
static inline int vec3_normalize(double v[3])
{
    /* common case: the squared norm is a normal number, no scaling needed */
    double s = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (s >= FFE_NORM2_SAFE_MIN && s <= FFE_NORM2_SAFE_MAX) {
        double in = 1.0 / sqrt(s);
        v[0] *= in;
        v[1] *= in;
        v[2] *= in;
        return 1;
    }
    /* (vec3_max_abs can drop a NaN, in v[0] or v[1]: test every component) */
    if (!(isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2])))
        return 0;
    double m = vec3_max_abs(v);
    if (!(m > 0.0))
        return 0;
    /* 1/m overflows for m below 2^-1024: scale v up by 2^1000 (exactly) first
     * (the safe range of FFE_NORM2_SAFE_MIN; proofs/secular.md, S-4) */
    double up = m >= 0x1p-1000 ? 1.0 : 0x1p+1000;
    double im = 1.0 / (m * up);
    double a = (v[0] * up) * im, b = (v[1] * up) * im, c = (v[2] * up) * im;
    double in = 1.0 / sqrt(a * a + b * b + c * c);
    v[0] = a * in;
    v[1] = b * in;
    v[2] = c * in;
    return 1;
}

/* |v|^2 with |v|^2 in vec3_normalize's fast range [2^-1000, 2^1000]: v is
 * normalized first if its squared norm is outside it; 0 if v is zero or not
 * finite. For callers that normalize later by 1/sqrt of the result. */
static inline double vec3_norm2_in_range(double v[3])
{
    double s = vec3_dot(v, v);
    if (s >= FFE_NORM2_SAFE_MIN && s <= FFE_NORM2_SAFE_MAX)
        return s;
    if (!vec3_normalize(v))
        return 0.0;
    return vec3_dot(v, v);
}

/* The eigenvector (v0, v1), not normalized, of the larger eigenvalue of the
 * symmetric 2x2 matrix [[m + h, off], [off, m - h]], given hyp = hypot(h, off):
 * formed from the side that adds terms of one sign (no cancellation); (1, 0)
 * for a multiple of the identity. */
static inline void sym2_top_eigenvector(double h, double off, double hyp, double *v0, double *v1)
{
    if (h >= 0.0) { *v0 = h + hyp; *v1 = off; }
    else          { *v0 = off; *v1 = hyp - h; }
    if (*v0 == 0.0 && *v1 == 0.0) *v0 = 1.0;
}

/* 2^e for -1022 <= e <= 1023, from its bits (exact; cheaper than ldexp). */
static inline double vec3_pow2(int e)
{
    union { unsigned long long u; double d; } b;
    b.u = (unsigned long long)(e + 1023) << 52;
    return b.d;
}

/* v * 2^e, exactly unless the result is subnormal (as ldexp). */
static inline double scale1(double v, int e)
{
    if (e > -1000 && e < 1000)
        return v * vec3_pow2(e);
    return ldexp(v, e);
}

static inline void scale3(const double v[3], int e, double out[3])
{
    if (e > -1000 && e < 1000) {
        double f = vec3_pow2(e);
        for (int i = 0; i < 3; ++i)
            out[i] = v[i] * f;
        return;
    }
    for (int i = 0; i < 3; ++i)
        out[i] = ldexp(v[i], e);
}

/* Exponent e such that 2^e * m is in [1/2, 1), for finite m > 0: from the
 * bits for normal m, by frexp for subnormal m. */
static inline int scale_exponent(double m)
{
    union { double d; unsigned long long u; } b;
    b.d = m;
    int biased = (int)((b.u >> 52) & 0x7ff);
    if (biased != 0)
        return 1022 - biased;
    int e;
    (void)frexp(m, &e);
    return -e;
}
#endif
