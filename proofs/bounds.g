# SPDX-License-Identifier: MIT
# Gappa proofs for src/bounds.c (lemma B-4 of proofs/bounds.md). Run by proofs/check.py.
# Each chain of correctly rounded operations in the bounds has a relative rounding error
# far below the margin rel_margin = 2^-40 that the code applies to it (B-4 turns these into
# the direction of the bounds). Ranges: the scaled inputs (largest magnitude in [1/2, 1)),
# with the area bound used only for distances >= 2^-300 (min_cubed_distance).
# A template: proofs/check.py fills each ${FFE_...} field with the value src/ffe_constants.h ships
# (`python proofs/check.py --emit DIR` writes the filled-in files).
@rnd = float<ieee_64, ne>;

# the numerator pi lx ly |det| of the area bound (pi_up = succ(fl(pi)))
lx = rnd(lx_);
ly = rnd(ly_);
dh = rnd(dh_);
pi_up = ${FFE_PI_UP};
a1 rnd= pi_up * lx;
a2 rnd= a1 * ly;
a3 rnd= a2 * dh;
A = pi_up * lx * ly * dh;

# the denominator r^3 and the quotient of the area bound
r = rnd(r_);
c1 rnd= r * r;
c2 rnd= c1 * r;
q rnd= a3 / c2;
Q = A / (r * r * r);

# the cap of the bounding sphere: 2 pi s^2 / (1 + sqrt(1 - s^2)) for s = R / d
rr = rnd(rr_);
dl = rnd(dl_);
s rnd= rr / dl;
s2 rnd= s * s;
om rnd= 1 - s2;
sq rnd= sqrt(om);
den rnd= 1 + sq;
two_pi_up = ${FFE_TWO_PI_UP};
num rnd= two_pi_up * s2;
cap rnd= num / den;
S2 = (rr / dl) * (rr / dl);
CAP = two_pi_up * S2 / (1 + sqrt(1 - S2));

{ lx in [1b-300, 1] /\ ly in [1b-300, 1] /\ dh in [1b-300, 4] /\ r in [${FFE_MIN_CUBED_DISTANCE}, 4]
  /\ rr in [1b-300, 2] /\ dl in [1b-300, 2] /\ rr / dl in [1b-200, 0.999]
  -> (a3 - A) / A in [-3.3307e-16, 3.3307e-16]
  /\ (q - Q) / Q in [-6.67e-16, 6.67e-16]
  /\ (cap - CAP) / CAP in [-1b-48, 1b-48] }
