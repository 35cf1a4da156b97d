/* SPDX-License-Identifier: MIT */
/*
 * Error-free transformations (internal). Round to nearest, binary64, no
 * extended precision (the Makefile passes -ffp-contract=off so that only the
 * explicit fma() calls fuse). Proofs: proofs/eft.md (lemmas EFT-1..EFT-4);
 * the exactness of EFT-1 and EFT-2 is machine-checked in Coq/Flocq, proofs/eft.v.
 */
#ifndef FFE_EFT_H
#define FFE_EFT_H
#include <math.h>
#include "ffe_constants.h"

/* EFT-1 (Knuth TwoSum): s + e == a + b exactly, s = fl(a + b). No precondition. */
static inline double eft_two_sum(double a, double b, double *e)
{
    double s = a + b;
    double bb = s - a;
    *e = (a - (s - bb)) + (b - bb);
    return s;
}

/* EFT-2 (TwoProduct by fma): p + e == a * b exactly, unless a*b underflows
 * (the callers scale their inputs to [2^-1, 1] magnitudes first, see ffe.c). */
static inline double eft_two_prod(double a, double b, double *e)
{
    double p = a * b;
    *e = fma(a, b, -p);
    return p;
}

/* EFT-3: a*d - b*c as an unevaluated sum of four doubles, exactly. */
static inline void eft_det2(double a, double d, double b, double c, double t[4])
{
    t[0] = eft_two_prod(a, d, &t[1]);
    t[2] = eft_two_prod(b, c, &t[3]);
    t[2] = -t[2];
    t[3] = -t[3];
}

/*
 * EFT-4: the sum of n doubles t[0..n-1], correctly rounded up to a relative
 * error of at most 2^-52 (1 ulp); t is overwritten. Repeated error-free
 * distillation (VecSum, Ogita-Rump-Oishi 2005): each pass leaves the exact sum
 * unchanged and moves it into t[n-1]; we stop when the rest is provably below
 * 2^-54 |t[n-1]| (then the final rounded sum is within 1 ulp of the exact sum:
 * proofs/eft.md, EFT-4). The loop is bounded by 40 passes (2000 bits of
 * cancellation, more than the binary64 exponent range can produce).
 */
static inline double eft_accurate_sum(double *t, int n)
{
    for (int pass = 0; pass < FFE_SUM_MAX_PASSES; ++pass) {
        double rest = 0.0;
        int changed = 0;
        for (int i = 1; i < n; ++i) {
            double e, a = t[i - 1], b = t[i];
            double s = eft_two_sum(a, b, &e);
            changed |= (s != b) | (e != a);
            t[i] = s;
            t[i - 1] = e;
        }
        for (int i = 0; i < n - 1; ++i)
            rest += fabs(t[i]);
        /* |sum(t[0..n-2]) - fl-sum| <= (n-1) u rest; rest itself is a bound on
         * the exact remainder. Stop when rest < 2^-54 |t[n-1]| / 2 (EFT-4). */
        if (rest <= FFE_SUM_REST_RATIO * fabs(t[n - 1]))
            break;
        /* A pass that changed no value (up to the sign of a zero, which no
         * later pass or the final sum can turn into a nonzero difference)
         * is a fixed point: every further pass would repeat it, so the cap
         * would return the same sum (EFT-4a). Typical once the tail is an
         * ulp-sized term that the stop test above can never pass. */
        if (!changed)
            break;
    }
    double s = 0.0;
    for (int i = 0; i < n - 1; ++i)
        s += t[i];
    return t[n - 1] + s;
}

#endif /* FFE_EFT_H */
