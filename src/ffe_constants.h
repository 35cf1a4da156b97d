/* SPDX-License-Identifier: MIT */
/*
 * The proved numbers of libffe: every error bound, filter, threshold,
 * iteration cap and precision of src/ (C and C++), once, each with the
 * proof file and lemma that justify it and a one-line statement of what was
 * proved (not installed; included through internal.h, and by
 * src/exact/exact.cpp).
 *
 * This header is the single source: proofs/check.py reads it
 * (proofs/constants.py parses it), the Gappa inputs (proofs/secular.g and its siblings) are templates
 * whose ${FFE_...} fields check.py fills from it, and
 * tests/python/test_proofs.py checks that every numeric literal of src/ is
 * either one of these names or cites its proof next to it. `grep -rn NAME src
 * proofs` shows the value and lemma (here), the code that uses it and the
 * checks that prove it. `proofs/check.py --self-test` changes some of these
 * values in a copy of this file and shows the checks fail.
 *
 * Format (parsed), one line per constant, so that one grep shows it all:
 * "#define FFE_NAME VALUE" and on the same line a comment "proofs/FILE LEMMA:
 * statement", VALUE a hex float or decimal integer literal. Do not reformat without
 * running the tests (tests/python/test_proofs.py).
 */
#ifndef FFE_CONSTANTS_H
#define FFE_CONSTANTS_H

/* ---- binary64 and pi ---- */

#define FFE_UNIT_ROUNDOFF 0x1p-53 /* proofs/certify.md C-3: u = 2^-53, the unit roundoff of binary64, round to nearest: |fl(x) - x| <= u |x| barring underflow (the unit of the error bounds below). */
#define FFE_PI 0x1.921fb54442d18p+1 /* proofs/bounds.md B-4: fl(pi) < pi < FFE_PI_UP, one ulp apart (exact rational comparison). */
#define FFE_TWO_PI 0x1.921fb54442d18p+2 /* proofs/bounds.md B-4: fl(2 pi) < 2 pi < FFE_TWO_PI_UP, one ulp apart (exact rational comparison). */
#define FFE_PI_UP 0x1.921fb54442d19p+1 /* proofs/bounds.md B-4: the successor of fl(pi) is above pi. */
#define FFE_TWO_PI_UP 0x1.921fb54442d19p+2 /* proofs/bounds.md B-4: the successor of fl(2 pi) is above 2 pi. */

/* ---- the local problem (src/ffe.c, src/secular.c) ---- */

#define FFE_NEGLIGIBLE_SQUARE 0x1p-600 /* proofs/secular.md S-10: squares of scaled coordinates below 2^-600 are deflated or expanded around the plane; the Gappa bounds of S-6 (proofs/secular.g) assume weights >= this. */
#define FFE_DOT_FILTER 0x1p-98 /* proofs/eft.md EFT-5: Dot2's absolute error before the final rounding is at most 7.01 u^2 A <= 2^-98 (1 - u)^3 A (rounding model, sympy) and 16 u^2 A (Gappa, proofs/ffe.g); gamma_3^2 < 2^-98 (proofs/eft.g). */
#define FFE_DET_FILTER 0x1p-97 /* proofs/eft.md EFT-5: the compensated det stage's error is at most 22.01 u^2 A <= 2^-97 (1 - u)^5 A (rounding model, sympy; Gappa: 2^-98 A, proofs/ffe.g). */
#define FFE_ACCEPT_RATIO 0x1p-56 /* proofs/eft.md EFT-5: accepting filter * A <= 2^-56 |r| leaves a relative error (u + 2^-56)/(1 - u) < 1.2 u <= 2^-52 (proofs/eft.g). */
#define FFE_SUM_REST_RATIO 0x1p-55 /* proofs/eft.md EFT-4: distillation stops when the rest R <= 2^-55 |t[n-1]|; then, for n <= 24, the sum is within u (1 + 2^-50) relative (proofs/eft.g). */
#define FFE_SUM_MAX_PASSES 40 /* proofs/eft.md EFT-4: passes of the distillation: 40 passes of at least 53 bits each exceed the 2098 bits of the binary64 exponent range. */
#define FFE_SECULAR_RESIDUAL_BOUND 0x1.4p-51 /* proofs/secular.md S-6: the computed residual differs from f(tau) by at most 5u (1 + sum |w_i/(p_i - tau)|): three roundings per term (gamma_3, proofs/secular.g) and two in the sum. */
#define FFE_SECULAR_EXPANSION_MAX 0x1p4 /* proofs/secular.md S-5a: the second-order model is used while |k_lo| q_lo^2 + |k_hi| q_hi^2 <= 16 (its terms at most 16 times the far term, so that the model's constant does not cancel them away); tuning: the bracket and the stopping rule make any value sound. */
#define FFE_SECULAR_MAX_ITERATIONS 80 /* proofs/secular.md S-5: the iteration cap; reached only through bisection steps, of which 64 exhaust a binary64 bracket. */
#define FFE_FAR_FIELD_THRESHOLD 0x1p-30 /* proofs/secular.md S-11: below this scaled half-length (distance >= 1/2) the far-field closed form is within 1.51 eta, eta = l1^2/(d^2 - l1^2) < 2^-57.9, of the exact tangents. */
#define FFE_TWO_POLE_RESCALE_BELOW 0x1p-450 /* proofs/secular.md S-7b: two-pole data whose largest element is below 2^-450 are scaled up by a power of two (the roots are homogeneous of degree 1, checked by sympy), so that beta^2 and alpha w_0 cannot underflow. */
#define FFE_DEFLATION_PRODUCT_FLOOR 0x1p-1000 /* proofs/secular.md S-7b: an exact deflation is solved on its own scale only when alpha z^2 >= 2^-1000 there, so that both roots and their product are normal numbers. */
#define FFE_THIN_RATIO_BOUND 0x1p-110 /* proofs/secular.md S-12a: for r = alpha2 (1 + x^2/gap)/(y^2 + z^2) <= 2^-110, mu2 = alpha2 z^2/(y^2 + z^2) within r/(1 - r) < 2^-109.9 relatively (mpmath, thin_checks). */
#define FFE_FAR_POLE_RATIO 0x1p-60 /* proofs/secular.md S-13: when l2, |y|, |z| <= 2^-60 l1 and |x| <= l1/2 the pole alpha1 is separated from the other two roots: mu1 = alpha1 - x^2 and (mu2, mu3) the two-pole roots of (alpha2, y^2/c, z^2/c), c = 1 - x^2/alpha1, each within a relative 2^-116 of a root of the exact problem (mpmath, far_pole_checks). */
#define FFE_NORMAL_MIN 0x1p-1022 /* proofs/secular.md S-13e: the smallest normal binary64 number: a near-plane product below it may have lost bits to underflow, and is formed again with the exponent apart. */
#define FFE_NEAR_RIM_LOG2 110 /* proofs/secular.md S-13f: S-10's near-plane expansion is used only where (|z| Q/|rim|)^2 <= 2^-110 (its relative error is of that order); above it, the near-rim quadratic of the two small roots. */
#define FFE_NEGLIGIBLE_Y_LOG2 100 /* proofs/secular.md S-13h: y (0 < |y| <= 2^-60 l2) is deflated only where the second-order bound of the eigenvalue shift, y^2 (1 + |c0|^2/g)/m, is at most 2^-100 relatively. */
#define FFE_RIM_UNDERFLOW_SIGN 0x1p-1074 /* proofs/secular.md S-8a: a rim measure that is negative but whose square terms underflowed is returned as -2^-1074, its sign, with its square root formed without squaring. */
#define FFE_MAJOR_RESIDUAL_SQ 0x1p-52 /* proofs/secular.md S-4: the canonical-major rule's "nothing left": a vector m with |m_perp|^2 < 2^-52 |m|^2 (|m_perp| < 2^-26 |m|) after projection orthogonal to dir is replaced by the next canonical axis (e1, then e2). A convention, not a bound; one value for secular.c and ffe.c. */
#define FFE_NORM2_SAFE_MIN 0x1p-1000 /* proofs/secular.md S-4: the safe range of a squared norm: in [2^-1000, 2^1000] its square root and reciprocal are normal and exact to within rounding; outside it a vector is rescaled first (vec3_normalize, and the canonical-major rule of secular.c and ffe.c). */
#define FFE_NORM2_SAFE_MAX 0x1p+1000 /* proofs/secular.md S-4: the upper end of the safe range of a squared norm (see FFE_NORM2_SAFE_MIN). */

/* ---- the solid angle (src/solid_angle.c) ---- */

#define FFE_RC_SERIES_THRESHOLD 0x1p-10 /* proofs/solid_angle.md W-5: for |t| < 2^-10 the R_C series truncated after t^4/9 has remainder |t|^5/11 < 2^-53. */
#define FFE_RJ_DEVIATION_BOUND 0x1p-10 /* proofs/solid_angle.md W-5: duplication stops when every normalized deviation is <= 2^-10; the fifth-order series then leaves Carlson's 3 r^6/(1 - r)^(3/2) < 2^-58 (mpmath). */
#define FFE_CARLSON_MAX_STEPS 200 /* proofs/solid_angle.md W-8: the duplication loop's bound; carlson_rounding_checks propagates the rounding bound for every m up to it. */
#define FFE_WEDGE_THRESHOLD 0x1p+64 /* proofs/solid_angle.md W-4: for A > 2^64, 0 <= 4 atan(B)/Omega - 1 <= (4 + 2 ln 2A)/(pi A) < 2^-58 (mpmath at the threshold). */
#define FFE_SMALL_CONE_THRESHOLD 0x1p-26 /* proofs/solid_angle.md W-6: for A <= 2^-26, |pi A B (1 - 3 (A^2 + B^2)/8)/Omega - 1| < 2^-100 (mpmath); Gappa's rounding bound of the series on A, B <= 2^-26 (proofs/solid_angle.g). */
#define FFE_AGM_REGION 0x1.2p+3 /* proofs/solid_angle.md W-7: the AGM region (1 + A^2)(1 + B^2) <= 9, on which eps_0 >= -1/2 and sum Q >= 1/2 (mpmath). */
#define FFE_AGM_TERM_BOUND 0x1p-20 /* proofs/solid_angle.md W-7: the AGM stops only once |Q_{n+1}| <= 2^-20 sum (one of three tests; the tail after it is < 2^-56 sum, mpmath). */
#define FFE_AGM_TAIL_BOUND 0x1p-57 /* proofs/solid_angle.md W-7: the AGM's tail estimate |Q_{n+1} eps_{n+1}| <= 2^-57 sum (the second test). */
#define FFE_AGM_GAP_BOUND 0x1p-27 /* proofs/solid_angle.md W-7: a - g <= 2^-27 a (the third test): one more mean is M to within 2^-57 a. */
#define FFE_AGM_MAX_STEPS 12 /* proofs/solid_angle.md W-8: the AGM loop's bound; agm_rounding_checks propagates the rounding bound for every n from 1 up to it. */
#define FFE_CLOSED_FORM_ERROR 0x1p-50 /* proofs/solid_angle.md W-8: the closed forms' relative bound: the small-cone series within 3.89e-16 (proofs/solid_angle.g), fl(pi) within u/8, truncation 2^-100: below 2^-50. */
#define FFE_CARLSON_ERROR_PER_STEP 40 /* proofs/solid_angle.md W-8: carlson_error(m) = (40 m + 130) u + 2^-58 is above the propagated rounding bound of m duplication steps, m <= FFE_CARLSON_MAX_STEPS (exact rationals; also for the sampler's shifted arguments, proofs/sampling.md SA-6): its coefficient of m u. */
#define FFE_CARLSON_ERROR_BASE 130 /* proofs/solid_angle.md W-8: carlson_error's constant term, in units of u. */
#define FFE_CARLSON_ERROR_TAIL 0x1p-58 /* proofs/solid_angle.md W-8: carlson_error's truncation term (Carlson's bound at r = 2^-10, below 2^-58). */
#define FFE_AGM_ERROR_QUADRATIC 6 /* proofs/solid_angle.md W-8: agm_error(n) = (6 n^2 + 50 n + 60) u + 2^-56 is above the propagated rounding bound of n AGM steps, 1 <= n <= FFE_AGM_MAX_STEPS (exact rationals): its coefficient of n^2 u. */
#define FFE_AGM_ERROR_LINEAR 50 /* proofs/solid_angle.md W-8: agm_error's coefficient of n u. */
#define FFE_AGM_ERROR_BASE 60 /* proofs/solid_angle.md W-8: agm_error's constant term, in units of u. */
#define FFE_AGM_ERROR_TAIL 0x1p-56 /* proofs/solid_angle.md W-8: agm_error's tail term (the stopping rule's 2^-56 of W-7). */

/* ---- the culling bounds (src/bounds.c) ---- */

#define FFE_BOUNDS_REL_MARGIN 0x1p-40 /* proofs/bounds.md B-4: the relative widening of a chain of <= 16 roundings: (1 + u)^16 - 1 < 2^-48 < 2^-40 (Gappa: the area and cap chains below 2^-48, proofs/bounds.g). */
#define FFE_BOUNDS_ABS_MARGIN 0x1p-1000 /* proofs/bounds.md B-4: the absolute widening covering underflow (below 2^-1060 for chains of <= 8 products of operands <= 4). */
#define FFE_DET_ERROR_FACTOR 0x1p-50 /* proofs/bounds.md B-4: the plain determinant's error factor: gamma_5 <= 2^-50 (1 - u)^5 (five roundings per term, counted by sympy). */
#define FFE_RADIUS_WIDENING 0x1p-19 /* proofs/bounds.md B-2: R <= max(lx, ly)(1 + delta), delta = FFE_AXIS_TOLERANCE, with the rounding: delta (1 + delta) < 2^-19. */
#define FFE_MIN_CUBED_DISTANCE 0x1p-300 /* proofs/bounds.md B-4: distances below 2^-300 are not cubed (proofs/bounds.g proves the area chain from it up). */

/* ---- the certificate (src/certify.c) ---- */

#define FFE_OUTWARD_REL 0x1p-51 /* proofs/certify.md C-3: down(x) = x - (|x| 2^-51 + 2^-1073) <= r <= up(x) for x = fl(r) (Gappa, proofs/certify.g; exact rationals, proofs/check.py): the relative step. */
#define FFE_OUTWARD_ABS 0x1p-1073 /* proofs/certify.md C-3: the absolute step of down and up (covers subnormal r). */
#define FFE_COORDINATE_REL_ERROR 0x1p-52 /* proofs/certify.md C-3: the computed local coordinates are within 1.2 u relative of the exact ones (EFT-5, EFT-4; proofs/eft.g), below 2u = 2^-52. */
#define FFE_COORDINATE_ABS_ERROR 0x1p-1000 /* proofs/certify.md C-3: underflow adds at most 2^-1060 to a coordinate (24 terms of at most 2^-1075), below 2^-1000. */
#define FFE_RADIUS_INFLATION 0x1.00001p+0 /* proofs/certify.md C-3: radii are inflated by 1 + 2^-20 for the roundings of their own evaluation: (1 + u)^k <= 1 + 2^-20 for any chain of k <= 2^30 roundings. */
#define FFE_CERTIFY_TERM_ROUNDINGS 0x1.4147ae147ae14p+2 /* proofs/certify.md C-3: per secular term, the two roundings of t_i (Gappa: 2.2205e-16 = 2.0001 u, proofs/certify.g) and the summation's three: the coefficient of u sum |t_i| is below 5.02. */
#define FFE_CERTIFY_SUM_ROUNDINGS 0x1.8147ae147ae14p+1 /* proofs/certify.md C-3: the summation and the final subtraction 1 - sum, three roundings of results at most 1 + sum |t_i|: the constant coefficient of u is below 3.01. */
#define FFE_CERTIFY_MAX_EPS 0x1p-10 /* proofs/certify.md C-5: the solid-angle bound (K + 2 eps + eps^2)/(1 - eps)^2 is used only for eps < 2^-10. */

/* ---- stage (b) of the correctly rounded path (src/cr_stage.c, src/dd.h) ---- */

#define FFE_DD_OP_ERROR 0x1p-101 /* proofs/cr.md CR-2: each double-double operation of src/dd.h (sum, product, quotient, square root of normalized operands in the normal range) is within 32 u^2 = 2^-101 of the exact result, relatively: twice the largest published bound (15 u^2 + 56 u^3, the quotient; measured in exact rationals by proofs/check.py). */
#define FFE_DD_MIN_MAGNITUDE 0x1p-300 /* proofs/cr.md CR-2: the dd operands of src/cr_stage.c are checked to be 0 or of magnitude >= 2^-300, so that a product or quotient of up to three is >= 2^-900 and its error terms (>= 2^-106 of it) are normal. */
#define FFE_PI_LO 0x1.1a62633145c07p-53 /* proofs/cr.md CR-6: pi - (FFE_PI + FFE_PI_LO) is below 2^-109 pi (mpmath): pi as a double-double. */
#define FFE_SMALL_CONE_TRUNCATION 0x1p-100 /* proofs/solid_angle.md W-6: for A <= 2^-26 the series pi A B (1 - 3 (A^2 + B^2)/8) is within 2^-100 of Omega, relatively (mpmath at the threshold): the truncation term of stage (b)'s solid angle (proofs/cr.md CR-6). */
#define FFE_DD_MAX_MAGNITUDE 0x1p+300 /* proofs/cr.md CR-2: and <= 2^300, so that a product of up to three stays below 2^900 (no overflow). */
#define FFE_CR_AGM_TAIL_BOUND 0x1p-106 /* proofs/cr.md CR-7: stage (b)'s AGM stops only once its tail estimate |Q_{n+1} eps_{n+1}| <= 2^-106 sum (W-7's second test at double-double precision). */
#define FFE_CR_AGM_GAP_BOUND 0x1p-52 /* proofs/cr.md CR-7: and a - g <= 2^-52 a: one more mean is M to within 2^-107 (W-7's third test). */
#define FFE_CR_AGM_ERROR_TAIL 0x1p-103 /* proofs/cr.md CR-7: the tail term of stage (b)'s AGM bound (6 n^2 + 50 n + 60) eps + 2^-103, above the propagated bound for n = 1..FFE_AGM_MAX_STEPS (cr_agm_checks, exact rationals). */
#define FFE_CR_AGM_REGION_STEPS 20 /* proofs/cr.md CR-7: stage (b)'s AGM takes (1 + A^2)(1 + B^2) <= 9 * 4^k for k up to 20, where the exact sum of the Q_n is at least 2/(1 + 3 * 2^k), at a bound 2^k times that of k = 0 (cr_agm_checks for every k, exact rationals). */
#define FFE_CR_AGM_MAX_STEPS 32 /* proofs/cr.md CR-7: stage (b)'s AGM loop bound (beyond W-7's region the scaled start p0 = 1 is about log2 R steps from sqrt(a g), each halving Q); cr_agm_checks propagates the bound for every n from 1 up to it. */
#define FFE_CR_AGM_POSITIVE_MAX_STEPS 96 /* proofs/cr.md CR-7b: the loop bound of stage (b)'s positive-term AGM beyond CR-7's regions (about log2 sqrt((1 + A^2)(1 + B^2)) steps: 56 for A = B = 1e15); cr_agm_positive_checks propagates its bound for every n from 2 up to it. */
#define FFE_CR_AGM_POSITIVE_ERROR_CUBIC 1 /* proofs/cr.md CR-7b: the positive-term AGM's rounding bound (n^3 + 10 n^2 + 50 n + 60) eps for n computed eps_j lies above the propagated bound for n = 2..FFE_CR_AGM_POSITIVE_MAX_STEPS (cr_agm_positive_checks, exact rationals): its coefficient of n^3 eps; those of n and 1 are W-8's FFE_AGM_ERROR_LINEAR and FFE_AGM_ERROR_BASE. */
#define FFE_CR_AGM_POSITIVE_ERROR_QUADRATIC 10 /* proofs/cr.md CR-7b: its coefficient of n^2 eps. */
#define FFE_CR_SLOPE_REACH 0x1p-20 /* proofs/cr.md CR-4b: a root is enclosed by the slope only within 2^-20 of every pole's distance from the refined mu, so that the distances, and the slope's lower bound, change by at most that share over the enclosure. */
#define FFE_CR_SLOPE_MARGIN 0x1.ffffp-1 /* proofs/cr.md CR-4b: 1 - 2^-17, the factor on the computed slope sum_i w_lo_i / dist_up_i^2: below (1 + 2^-20)^-2 (the reach) times (1 + u)^-9 (its roundings) (cr_slope_checks, exact rationals). */
#define FFE_CR_SLOPE_WIDEST 0x1p-64 /* proofs/cr.md CR-4b: the widest relative enclosure taken from the slope (CR-4's widest bracket; CR-5 needs lam_rel <= 2^-60). */
#define FFE_CR_STOP_MARGIN 0x1p-40 /* proofs/cr.md CR-7: the relative margin by which stage (b)'s AGM stopping tests, evaluated in binary64 on the hi parts (a few roundings of 2^-53 each), are made stricter than the tests the bound assumes. */

/* ---- the exact path (src/exact/exact.cpp); its range of max_bits is public: FFE_EXACT_MIN_BITS in include/ffe_exact.h ---- */

#define FFE_EXACT_MAX_RATIONAL_BITS 40000 /* proofs/exact.md X-4: the size limit of an exact rational (bits of a numerator or denominator), far above ~2 (2 1074 + 53) 4 bits of any finite input's products. */
#define FFE_EXACT_TANGENT_GUARD_BITS 16 /* proofs/exact.md X-2: guard bits of the tangents' square roots above the roots' approximation precision (tuning: every MPFR step is rounded outward, so any value is sound). */
#define FFE_EXACT_OMEGA_GUARD_BITS 32 /* proofs/exact.md X-3: guard bits of the solid angle's working precision q = bits + 32 (X-3's written radius holds for any q). */
#define FFE_EXACT_DIRECTION_GUARD_BITS 64 /* proofs/exact.md X-5: guard bits of the directions' interval endpoints (tuning: the intervals are rounded outward, so any value is sound). */
#define FFE_EXACT_CARLSON_MAX_STEPS 100000 /* proofs/exact.md X-3: the duplication loop's bound in MPFR (not reached: the deviations shrink by 4 per step). */
#define FFE_EXACT_RJ_STOP_DIVISOR 6 /* proofs/exact.md X-3: the stopping deviation eps = 2^-(q/FFE_EXACT_RJ_STOP_DIVISOR + FFE_EXACT_RJ_STOP_OFFSET) of the MPFR duplication: its divisor. */
#define FFE_EXACT_RJ_STOP_OFFSET 4 /* proofs/exact.md X-3: the stopping deviation's offset (see FFE_EXACT_RJ_STOP_DIVISOR). */
#define FFE_EXACT_RJ_ROUNDINGS_PER_STEP 40 /* proofs/exact.md X-3: roundings per duplication step in the written radius (40 m + 120) 2^-q. */
#define FFE_EXACT_RJ_ROUNDINGS_BASE 120 /* proofs/exact.md X-3: roundings of the final series and products in the written radius. */
#define FFE_EXACT_RJ_TRUNCATION_BITS 17 /* proofs/exact.md X-3: the truncation term 2^-(q + 17) of the written radius: 3 eps^6/(1 - eps)^(3/2) with eps = 2^-(floor(q/6) + 4) <= 2^-(q/6 + 19/6) is below it for every q (the earlier 22 was false for q not a multiple of 6). */

/* ---- the tolerance option (src/tolerance.c, src/secular.c) ---- */

#define FFE_TOL_ENCLOSURE_SHARE 0x1p-2 /* proofs/certify.md C-7: the tol entry encloses each eigenvalue in [mu (1 - delta), mu (1 + delta)], delta = tol/4: with the computed tangent at its interval's centre the tangents' bound is at most 3 delta / (2 (1 - delta)^2) + 2^-48 <= tol/2 and the solid angle's (K + 2 e + e^2)/(1 - e)^2 <= tol for K = agm_error(4), every tol = 2^-3 .. 2^-42 (exact rationals; C-2 holds for any delta: tightness, not soundness). */
#define FFE_TOL_MIN_DELTA 0x1p-44 /* proofs/certify.md C-7: below this half-width (tol < 2^-42) the tol entry runs only the default evaluation, proved at half-width 2^-44: the solid angle's bound K + 2 eps + eps^2, with the kernel's K up to about 2^-45 (W-8), cannot be proved within tol below about 2^-42. */
#define FFE_TOL_FAR_FIELD_SHARE 0x1p-4 /* proofs/certify.md C-9: the far-field closed form is tried when eta = alpha1/(d^2 - alpha1) <= delta/16 (S-11: the implied eigenvalues within about 5 eta < delta/3); tuning: the enclosure proves the result or the full evaluation runs. */
#define FFE_TOL_CHECK_RATIO 0x1p-2 /* proofs/certify.md C-7: the secular iteration tests an enclosure once its last correction c (or, before any step, the refined start's move) satisfies |c|^3 <= delta |mu|^3 / 4 (the cubic model: the new iterate is then normally within delta of the root), at most twice per root; tuning: a failed test only costs time. */
#define FFE_TOL_PLAIN_COORD_RADIUS 0x1p-49 /* proofs/certify.md C-10: the plain double coordinates x = c.a, y = c.b, z = c.fl(a x b) of the scaled center (|c_i| < 1, |a|^2, |b|^2 <= 1 + 1.1e-6) are within gamma_5 sqrt(6)(1 + 1.1e-6) + 16 * 2^-1075 < 12.3 u of the exact ones, below 16 u = 2^-49 (exact rationals and sampled exact errors, proofs/check.py). */
#define FFE_TOL_PLAIN_COORD_SHARE 0x1p-6 /* proofs/certify.md C-10: the tol entry uses the plain coordinates when their radius is at most delta/64 of the smallest |x|, |y|, |z| (so each is proved nonzero and the height's share of the tangents' bound is below delta/64); tuning, not soundness: otherwise the accurate coordinates. */
#define FFE_TOL_TANGENT_ROUNDING 0x1.8p-51 /* proofs/certify.md C-11: the five roundings of each of solve_generic's S-3 tangent formulas, gamma_5 = 5u/(1 - 5u) < 6u = 0x1.8p-51. */
#define FFE_TOL_ROOTS_MIN 0x1p-500 /* proofs/certify.md C-11: with mu1 >= mu2, l2 and |z| at least 2^-500 (and mu1, l1 at most 1, |z| at most 2, scaled) every intermediate of the S-3 formulas is at least 2^-751 (normal: each rounding relative) and the product below 2^1000 (a final overflow is an infinite tangent, refused). */

/* ---- sampling (src/sample.c) ---- */

#define FFE_SAMPLE_MAX_TANGENT 0x1p+250 /* proofs/sampling.md SA-3: tan_major <= 2^250 keeps a^2, a^2 b^2 and the shifted R_J arguments finite (a^2 b^2 <= 2^1000). */
#define FFE_SAMPLE_MIN_TANGENT 0x1p-960 /* proofs/sampling.md SA-3: tan_major >= 2^-960 keeps 1/a and the slope 3/(a R_J) finite and a normal (tan_minor may be smaller: it enters only through b^2 and b cos chi). */
#define FFE_SAMPLE_MAX_STEPS 100 /* proofs/sampling.md SA-5: the Newton-bisection loop's bound; a bracket of width <= pi/2 halved 100 times is below an ulp of any slab angle above 2^-48 pi, and Newton steps inside it only shrink it faster. */
#define FFE_SAMPLE_TAIL_ROUNDINGS 16 /* proofs/sampling.md SA-6: the roundings of omega, the shifted arguments and the quotient, in units of u, with the sensitivity |omega T'(omega)/T| <= 3/2 (sympy): the tail's noise is (carlson_error(m) + carlson_error(m0) + 16 u) T. */
#define FFE_SAMPLE_STEP_RATIO 0x1p-52 /* proofs/sampling.md SA-5: the iteration stops once a Newton step moves the slab angle by at most 2^-52 of itself (one ulp): the residual is then at the evaluation's noise. */
#define FFE_SAMPLE_LOCAL_STEP 0x1p-16 /* proofs/sampling.md SA-5: the local stop (SA-5b's proved residual bound) is tried only for a last step below 2^-16 of the slab angle (a tuning bound: larger steps rarely pass it). */
#define FFE_SAMPLE_SLOPE_ROUNDINGS 18 /* proofs/sampling.md SA-5b: the computed slope |T'(X)| is within rj_center_error + (sigma/(1 - sigma) + 14.5) u of the exact one, relatively (its 14.5 u include cos^2 chi's 4 u), and the Halley step's two roundings add 2 u + u^2: 16.5 u, below 18 u (first order; the factor 1 + 2^-19 covers the rest while the bound is at most 2^-20). */
#define FFE_SAMPLE_LOCAL_RESIDUAL 0x1p-55 /* proofs/sampling.md SA-5: stop without a further evaluation once SA-5b's bound of the residual left by the step is below 2^-55 w (u/4 of the target). */
#define FFE_SAMPLE_INSIDE_SLACK 0x1p-50 /* proofs/sampling.md SA-7: the inverse accepts a direction whose normalized radius exceeds 1 by at most 2^-50 (1 + (1 + X^2 + y^2)/b): the rounding of a sample's unit vector (4 u per component) and of its frame, with margin. */
#define FFE_SAMPLE_SERIES_MAX_TERMS 32 /* proofs/sampling.md SA-10: the start's cosine series has at most 32 terms (the size of ffe_sampler.series less one); beyond it (tan_major above about 2.6) the start is the slab law of the limit a -> inf (a tuning bound: the start is not part of any bound). */
#define FFE_SAMPLE_SERIES_NATS 25 /* proofs/sampling.md SA-10: the series keeps n = ceil(25 / rho) terms, rho = acosh(1 + 2/a^2) the width of the strip of analyticity of the slab measure in 2 chi, so its coefficients beyond n are below about e^-25 = 1.4e-11 of the first (a tuning bound, measured: the start then needs one tail evaluation). */
#define FFE_SAMPLE_CENTER_ROUNDINGS 6 /* proofs/sampling.md SA-6: R_J(0, alpha, beta, 1) = 3 Omega / (4 a b) from the kernel's Omega (relative bound K <= 2^-40, W-8) is within K + 6 u: the roundings of a b, 3 Omega and the quotient and the clamp to fl(2 pi), (1 + K)(1 + u)^4 / (1 - u) <= 1 + K + 6 u (exact rationals). */
#define FFE_SAMPLE_SERIES_MIN_NATS 14 /* proofs/sampling.md SA-10: where n = ceil(25 / rho) would exceed 32 terms, the start still uses the 32-term series while 32 rho >= 14 (tan_major up to about 4.5; its start within about e^-14), beyond it the slab law of a -> inf (a tuning bound, measured: 3020-3090 -> 2240-2680 instructions per sample for a = 2.6..4, a loss at a = 5). */
#define FFE_SAMPLE_SERIES_STEP 0x1p-12 /* proofs/sampling.md SA-10: Halley's iteration on the series stops after a step below 2^-12 of min(chi, pi/2 - chi) (cubic convergence: the start is then within about 2^-36 relative, where one tail evaluation suffices; tuning, measured: 1.00-1.01 tail evaluations per sample on the bench scenes). */
#define FFE_SAMPLE_SERIES_MAX_STEPS 12 /* proofs/sampling.md SA-10: at most 12 Halley/Newton steps on the series (a bound on the work, not on any error). */

#endif /* FFE_CONSTANTS_H */
