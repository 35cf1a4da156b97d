/* SPDX-License-Identifier: MIT */
/*
 * Double-double ("double-word") arithmetic (internal; used by src/cr_stage.c).
 * A dd is an unevaluated sum hi + lo with hi = fl(hi + lo) (normalized: every
 * operation below ends with a Fast2Sum). Round to nearest, binary64, no
 * extended precision; products by fma() (EFT-2).
 *
 * Error bounds (proofs/cr.md, CR-2): for normalized operands and results in
 * the normal range [2^-900, 2^900] (the callers check), each of dd_add,
 * dd_add_d, dd_mul, dd_div and dd_sqrt returns a normalized dd within
 * FFE_DD_OP_ERROR = 32 u^2 = 2^-101 of the exact result, relatively. The
 * published bounds of these algorithms are lower (Joldes, Muller, Popescu,
 * "Tight and rigorous error bounds for basic building blocks of double-word
 * arithmetic", ACM TOMS 44(2), 2017: 3u^2/(1-4u) for the accurate sum, 2u^2
 * for the sum with a double, 5u^2 for the product, 15u^2 + 56u^3 for the
 * quotient; Lefevre, Louvet, Muller, Picot, Rideau, ACM TOMS 2023: 25/8 u^2
 * for the square root); 32u^2 leaves a factor two over the largest, and
 * proofs/check.py (cr_dd_checks) measures each operation, as written here, in
 * exact rationals on random and cancelling operands below 16 u^2.
 */
#ifndef FFE_DD_H
#define FFE_DD_H
#include <math.h>
#include "eft.h"

typedef struct dd { double hi, lo; } dd;

/* Fast2Sum (Dekker): exact when |a| >= |b| or a == 0 (EFT-1's precondition
 * form; every caller passes a result of a rounding first). */
static inline dd dd_fast_two_sum(double a, double b)
{
    dd r;
    r.hi = a + b;
    r.lo = b - (r.hi - a);
    return r;
}

static inline dd dd_from(double a)
{
    dd r = {a, 0.0};
    return r;
}

static inline dd dd_neg(dd a)
{
    dd r = {-a.hi, -a.lo};
    return r;
}

/* x + y, x a dd and y a double (JMP17 DWPlusFP, 2u^2). */
static inline dd dd_add_d(dd x, double y)
{
    double e;
    double s = eft_two_sum(x.hi, y, &e);
    return dd_fast_two_sum(s, x.lo + e);
}

/* x + y (JMP17 AccurateDWPlusDW, 3u^2 / (1 - 4u)). */
static inline dd dd_add(dd x, dd y)
{
    double e, f;
    double s = eft_two_sum(x.hi, y.hi, &e);
    double t = eft_two_sum(x.lo, y.lo, &f);
    dd v = dd_fast_two_sum(s, e + t);
    return dd_fast_two_sum(v.hi, f + v.lo);
}

static inline dd dd_sub(dd x, dd y) { return dd_add(x, dd_neg(y)); }

/* x * y (JMP17 DWTimesDW with fma, 5u^2). */
static inline dd dd_mul(dd x, dd y)
{
    double e;
    double p = eft_two_prod(x.hi, y.hi, &e);
    double t = x.hi * y.lo;
    t = fma(x.lo, y.hi, t);
    return dd_fast_two_sum(p, e + t);
}

/* x * y, y a double: dd_mul with y.lo = 0 (the same bound). */
static inline dd dd_mul_d(dd x, double y) { return dd_mul(x, dd_from(y)); }

/* x / y (JMP17 DWDivDW, 15u^2 + 56u^3): q = xh / yh, the remainder x - q y
 * in dd, its correction divided by yh. */
static inline dd dd_div(dd x, dd y)
{
    double q = x.hi / y.hi;
    dd r = dd_mul_d(y, q);
    double dh = x.hi - r.hi, dl = x.lo - r.lo;
    double d = dh + dl;
    return dd_fast_two_sum(q, d / y.hi);
}

/* sqrt(x), x > 0 (the SQRTDWtoDW scheme of Lefevre et al., 25/8 u^2): s =
 * sqrt(xh), the residual x - s^2 from an exact product, halved over s. */
static inline dd dd_sqrt(dd x)
{
    double s = sqrt(x.hi);
    double e;
    double p = eft_two_prod(s, s, &e);
    double r = (x.hi - p) - e + x.lo;
    return dd_fast_two_sum(s, r / (2.0 * s));
}

#endif /* FFE_DD_H */
