# SPDX-License-Identifier: MIT
# Gappa proof for src/solid_angle.c (lemma W-8 (a) of proofs/solid_angle.md). Run by
# proofs/check.py. Binary64, round to nearest even; u = 2^-53.
# A template: proofs/check.py fills each ${FFE_...} field with the value src/ffe_constants.h ships
# (`python proofs/check.py --emit DIR` writes the filled-in files).
@rnd = float<ieee_64, ne>;

# W-8 (a): the small-cone series fl(pi) A B (1 - 0.375 (A^2 + B^2)) for A, B < 2^-26 as the
# code evaluates it, against the same expression in exact arithmetic (fl(pi) as given):
# relative error below 3.89e-16 (3.5u); W-8 adds the distance of fl(pi) to pi (< u/8)
# and the series' truncation 2^-100 to reach the code's closed_form_error = 2^-50 = 8u.
pi_f = ${FFE_PI};
A = rnd(A_);
B = rnd(B_);
p1 rnd= pi_f * A;
p2 rnd= p1 * B;
aa rnd= A * A;
bb rnd= B * B;
s rnd= aa + bb;
s3 rnd= 0.375 * s;
f rnd= 1 - s3;
om rnd= p2 * f;
OM = pi_f * A * B * (1 - 0.375 * (A * A + B * B));

{ A in [1b-500, ${FFE_SMALL_CONE_THRESHOLD}] /\ B in [1b-500, ${FFE_SMALL_CONE_THRESHOLD}]
  -> (om - OM) / OM in [-3.89e-16, 3.89e-16] }
