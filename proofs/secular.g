# SPDX-License-Identifier: MIT
# Gappa proofs for src/secular.c (lemmas in proofs/secular.md). Run by proofs/check.py.
# Binary64, round to nearest even; u = 2^-53, 3u = 3.33067e-16.
# A template: proofs/check.py fills each ${FFE_...} field with the value src/ffe_constants.h ships
# (`python proofs/check.py --emit DIR` writes the filled-in files).
@rnd = float<ieee_64, ne>;

# S-6: one term of the secular residual, t = fl(w * fl(1 / fl(p - tau))), against
# w / (p - tau) for the float data p (a shifted pole), tau and w: three roundings, a
# relative error within gamma_3 = 3u/(1 - 3u) < 3.3307e-16 (no underflow: the
# weights are at least 2^-600 after scaling and |p - tau| at least 2^-1000).
p = rnd(p_);
tau = rnd(tau_);
w = rnd(w_);
u rnd= p - tau;
r rnd= 1 / u;
t rnd= w * r;
U = p - tau;
T = w * (1 / U);

# The tangents of the generic case (S-1, S-3): tan_major = ((mu1/l1) (sqrt(mu2)/l2)) / |z|
# from the float roots mu1, mu2: five roundings (one a square root), relative error
# below 5u (1 + 3u) < 5.56e-16 with respect to the exact expression of the same floats.
mu1 = rnd(mu1_);
mu2 = rnd(mu2_);
l1 = rnd(l1_);
l2 = rnd(l2_);
az = rnd(az_);
q1 rnd= mu1 / l1;
q2 rnd= sqrt(mu2);
q3 rnd= q2 / l2;
q4 rnd= q1 * q3;
tmaj rnd= q4 / az;
TMAJ = ((mu1 / l1) * (sqrt(mu2) / l2)) / az;

{ |U| in [1b-1000, 4] /\ w in [${FFE_NEGLIGIBLE_SQUARE}, 1]
  /\ mu1 in [${FFE_NEGLIGIBLE_SQUARE}, 1] /\ mu2 in [${FFE_NEGLIGIBLE_SQUARE}, 1] /\ l1 in [1b-300, 1] /\ l2 in [1b-300, 1]
  /\ az in [1b-300, 1]
  -> (t - T) / T in [-3.3307e-16, 3.3307e-16]
  /\ (tmaj - TMAJ) / TMAJ in [-5.56e-16, 5.56e-16] }
