/* SPDX-License-Identifier: MIT */
/*
 * Stage (b) of the correctly rounded path built for the FMA instruction
 * (proofs/cr.md CR-2): src/cr_stage.c compiled again with FMA enabled for
 * every function of this file, so that the fma() calls of src/eft.h and
 * src/dd.h (about 40 per input) become one instruction each instead of a call
 * into libm. fma is correctly rounded either way and -ffp-contract=off fuses
 * nothing else, so ffei_cr_tangents_dd_fma returns exactly what
 * ffei_cr_tangents_dd_portable does (tests/test_cr_variants.c); src/cr_stage.c
 * calls it when the processor has FMA. Elsewhere this file defines nothing.
 */
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__)) /* internal.h's FFEI_CR_HAVE_FMA_BUILD */
/* before any header, so that every inline function of src/eft.h and src/dd.h has FMA */
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("fma"))), apply_to = function)
#else
#pragma GCC target("fma")
#endif
#define FFEI_CR_STAGE_FMA_BUILD 1
#include "cr_stage.c"
#if defined(__clang__)
#pragma clang attribute pop
#endif
#else
typedef int ffei_cr_stage_fma_empty; /* ISO C: a translation unit declares something */
#endif
