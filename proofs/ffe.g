# Gappa proof for src/ffe.c: the compensated stage of accurate_dot3 (Dot2 for three
# products, lemma EFT-5 of proofs/eft.md). Run by proofs/check.py. Binary64, round to
# nearest even, subnormals included; u = 2^-53.
#
# P0, P1, P2 are the exact products a_i b_i, scaled (by homogeneity: every operation
# commutes with a power-of-two scaling barring underflow, EFT-2's precondition) so that
# max |P_i| is in [1/2, 1]; then A = sum |P_i| >= 1/2. The code forms p_i = fl(P_i) with
# e_i = P_i - p_i exactly (EFT-2, proofs/eft.v), (s1, q1) = TwoSum(p0, p1) and
# (s2, q2) = TwoSum(s1, p2) exactly (EFT-1, proofs/eft.v), so a.b = s2 + SMALL with
# SMALL = e0 + e1 + e2 + q1 + q2, and sums the small terms plainly as
# ((e0 + e1) + e2) + (q1 + q2). Proved: that plain sum is within 2^-103 of SMALL,
# i.e. within 2^-102 A = 16 u^2 A (Ogita-Rump-Oishi's gamma_3^2 A is 9.01 u^2 A), below
# dot_filter A = 2^-98 A. With the final rounding, |r - a.b| <= u |r| + 2^-102 A.
@rnd = float<ieee_64, ne>;
p0 = rnd(P0);
p1 = rnd(P1);
p2 = rnd(P2);
e0 = P0 - p0;
e1 = P1 - p1;
e2 = P2 - p2;
s1 = rnd(p0 + p1);
q1 = (p0 + p1) - s1;
s2 = rnd(s1 + p2);
q2 = (s1 + p2) - s2;
t1 = rnd(e0 + e1);
t2 = rnd(t1 + e2);
t3 = rnd(q1 + q2);
small = rnd(t2 + t3);
SMALL = e0 + e1 + e2 + q1 + q2;

{ P0 in [-1, 1] /\ P1 in [-1, 1] /\ P2 in [-1, 1]
  -> small - SMALL in [-1b-103, 1b-103] }

# hint: the error is the sum of the four roundings of the plain sum
small - SMALL -> (small - (t2 + t3)) + (t2 - (t1 + e2)) + (t1 - (e0 + e1)) + (t3 - (q1 + q2));
