# SPDX-License-Identifier: MIT
# Gappa proofs for src/certify.c (lemma C-3 of proofs/certify.md). Run by proofs/check.py.
# Binary64, round to nearest even; u = 2^-53.
# A template: proofs/check.py fills each ${FFE_...} field with the value src/ffe_constants.h ships
# (`python proofs/check.py --emit DIR` writes the filled-in files).
@rnd = float<ieee_64, ne>;

# C-3, outward rounding: x = fl(r) for a real r > 0 in the normal range; down(x) and up(x)
# as the code evaluates them (each operation rounded) satisfy down(x) <= r <= up(x), and are
# within 2^-40 of r (the written argument of C-3 covers subnormal r and r < 0 by symmetry).
x = rnd(r);
d1 rnd= x * ${FFE_OUTWARD_REL};
D = d1 + ${FFE_OUTWARD_ABS};
d = rnd(D);
lo rnd= x - d;
hi rnd= x + d;
X = x - d;
Y = x + d;
ELO = (r - x) / r + (d / x) * (x / r) - ((lo - X) / X) * (X / r);
EHI = (x - r) / r + (d / x) * (x / r) + ((hi - Y) / Y) * (Y / r);

# C-3, one term of the secular function: fl(w * fl(1 / den)) against w / den for the float
# data w (a weight) and den (a rounded denominator): two roundings, within 2u (1 + u)
# (no underflow in this range; below it the code's absolute term 3.01 u covers the
# subnormal error).
w = rnd(w_);
den = rnd(den_);
inv rnd= 1 / den;
t rnd= w * inv;
T = w / den;

{ r in [1b-960, 1b1000] /\ w in [1b-900, 1] /\ den in [1b-60, 4]
  -> ELO in [0, 1b-40] /\ (r - lo) / r - ELO in [0, 0]
  /\ EHI in [0, 1b-40] /\ (hi - r) / r - EHI in [0, 0]
  /\ (t - T) / T in [-2.2205e-16, 2.2205e-16] }

d / x -> (d / D) * (D / x);
d / D -> 1 + (d - D) / D;
D / x -> d1 / x + ${FFE_OUTWARD_ABS} * (1 / x);
X / r -> (x / r) * (1 - d / x);
X -> x * (1 - d / x);
Y / r -> (x / r) * (1 + d / x);
Y -> x * (1 + d / x);
x / r -> 1 + (x - r) / r;
(r - lo) / r - ELO -> 0;
(hi - r) / r - EHI -> 0;
(t - T) / T -> ((t - w * inv) / (w * inv)) * (inv * den) + (inv * den - 1);
inv * den -> 1 + (inv - 1 / den) / (1 / den);
