# SPDX-License-Identifier: MIT
# Gappa checks of the constants of src/ffe.c and src/eft.h (lemma EFT-5 of proofs/eft.md),
# in Gappa's exact arithmetic. Run by proofs/check.py. u = 2^-53.
# A template: proofs/check.py fills each ${FFE_...} field with the value src/ffe_constants.h ships
# (`python proofs/check.py --emit DIR` writes the filled-in files).
# EFT-5: gamma_3^2 = (3u/(1 - 3u))^2 < 9.01 u^2 < dot_filter = 2^-98, and the det stage's
# 22.01 u^2 (its rounding-model bound, proofs/check.py) < 2^-101.5 < det_filter = 2^-97; the acceptance
# |r - a.b| <= u |a.b| + 2^-56 |r| gives a relative error (u + 2^-56)/(1 - u) < 1.2u, the
# coordinate radius of C-3 (proofs/certify.md), below coordinate_rel_error = 2^-52.
# EFT-4: the stopping test R <= 2^-55 |t[n-1]| of eft_accurate_sum leaves, for n <= 24, a
# relative error u (1 + k) with k = (1 + u) gamma_23 / u 2^-55 / (1 - 2^-55) <= 2^-50.
g3 = 3 * 0x1p-53 / (1 - 3 * 0x1p-53);
k4 = (1 + 0x1p-53) * (23 / (1 - 23 * 0x1p-53)) * ${FFE_SUM_REST_RATIO} / (1 - ${FFE_SUM_REST_RATIO});
{ k4 in [0, 0x1p-50] /\ g3 * g3 / (0x1p-106) in [0, 9.01] /\ g3 * g3 in [0, ${FFE_DOT_FILTER}]
  /\ 22.01 * 0x1p-106 in [0, ${FFE_DET_FILTER}]
  /\ (0x1p-53 + ${FFE_ACCEPT_RATIO}) / (1 - 0x1p-53) / 0x1p-53 in [0, 1.2]
  /\ (0x1p-53 + ${FFE_ACCEPT_RATIO}) / (1 - 0x1p-53) in [0, ${FFE_COORDINATE_REL_ERROR}] }
