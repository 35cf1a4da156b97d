# SPDX-License-Identifier: MIT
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
#
# Second property: the compensated stage of accurate_det3 (det[c, u, v] = sum_i c_i
# (U_i - V_i) with U_i = u_j v_k, V_i = u_k v_j exact products; EFT-5). Normalization,
# by homogeneity (the same power-of-two argument): A = sum_i |c_i| (|U_i| + |V_i|) is
# brought to [1/2, 1] by scaling c; then each term is rescaled on its own, (c_i, U_i, V_i)
# -> (c_i 2^k, U_i 2^-k, V_i 2^-k) with max(|U_i|, |V_i|) in [1/2, 1], which leaves every
# value the code forms from c_i and the term unchanged (each leaves the term only through
# a product with c_i) and gives |c_i| <= 2 |c_i| (|U_i| + |V_i|) <= 2. Per term the code
# forms hp + lp = U, hq + lq = V (EFT-2), nh + ns = hp - hq (EFT-1), nl = fl(fl(lp - lq) + ns),
# h + eh = c nh (EFT-2); the high parts are summed by TwoSum from res_hi = 0 (so the first
# step is exact with no error), res_err accumulates fl(eh + q), small accumulates fl(c nl),
# and the result before the final rounding is hs3 + fl(res_err + small). Proved: that is
# within 2^-99 of det over the box (Gappa finds 75 u^2), so within 2^-98 A; the code's
# filter det_filter mag = 2^-97 mag with mag >= A (1 - 4u) covers it. (The rounding model
# of proofs/check.py gives the sharper 22.01 u^2 A; the filter holds either way.)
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

# the det stage: three terms, t = 0, 1, 2
hp0 = rnd(U0); lp0 = U0 - hp0; hq0 = rnd(V0); lq0 = V0 - hq0;
nh0 = rnd(hp0 - hq0); ns0 = (hp0 - hq0) - nh0; dl0 = rnd(lp0 - lq0); nl0 = rnd(dl0 + ns0);
h0 = rnd(C0 * nh0); eh0 = C0 * nh0 - h0;
hp1 = rnd(U1); lp1 = U1 - hp1; hq1 = rnd(V1); lq1 = V1 - hq1;
nh1 = rnd(hp1 - hq1); ns1 = (hp1 - hq1) - nh1; dl1 = rnd(lp1 - lq1); nl1 = rnd(dl1 + ns1);
h1 = rnd(C1 * nh1); eh1 = C1 * nh1 - h1;
hp2 = rnd(U2); lp2 = U2 - hp2; hq2 = rnd(V2); lq2 = V2 - hq2;
nh2 = rnd(hp2 - hq2); ns2 = (hp2 - hq2) - nh2; dl2 = rnd(lp2 - lq2); nl2 = rnd(dl2 + ns2);
h2 = rnd(C2 * nh2); eh2 = C2 * nh2 - h2;
hs2 = rnd(h0 + h1); qs1 = (h0 + h1) - hs2;
hs3 = rnd(hs2 + h2); qs2 = (hs2 + h2) - hs3;
r1 = rnd(eh1 + qs1); er1 = rnd(eh0 + r1);
r2 = rnd(eh2 + qs2); er2 = rnd(er1 + r2);
m0 = rnd(C0 * nl0); m1 = rnd(C1 * nl1); m2 = rnd(C2 * nl2);
sm1 = rnd(m0 + m1); sm2 = rnd(sm1 + m2);
fin = rnd(er2 + sm2);
DERR = eh0 + eh1 + eh2 + qs1 + qs2;
DSMALL = C0 * (lp0 - lq0 + ns0) + C1 * (lp1 - lq1 + ns1) + C2 * (lp2 - lq2 + ns2);
DET = C0 * (U0 - V0) + C1 * (U1 - V1) + C2 * (U2 - V2);

{ P0 in [-1, 1] /\ P1 in [-1, 1] /\ P2 in [-1, 1] /\
  C0 in [-2, 2] /\ C1 in [-2, 2] /\ C2 in [-2, 2] /\
  U0 in [-1, 1] /\ V0 in [-1, 1] /\ U1 in [-1, 1] /\ V1 in [-1, 1] /\ U2 in [-1, 1] /\ V2 in [-1, 1]
  -> small - SMALL in [-1b-103, 1b-103] /\ hs3 + fin - DET in [-1b-99, 1b-99] }


# hint: the error is the sum of the four roundings of the plain sum
small - SMALL -> (small - (t2 + t3)) + (t2 - (t1 + e2)) + (t1 - (e0 + e1)) + (t3 - (q1 + q2));
# hint: det's error is its roundings outside the EFTs, grouped by accumulator
hs3 + fin - DET -> (fin - (er2 + sm2)) + (er2 - DERR) + (sm2 - DSMALL);
er2 - DERR -> (er2 - (er1 + r2)) + (r2 - (eh2 + qs2)) + (er1 - (eh0 + r1)) + (r1 - (eh1 + qs1));
sm2 - DSMALL -> (sm2 - (sm1 + m2)) + (sm1 - (m0 + m1))
   + (m0 - C0 * nl0) + (m1 - C1 * nl1) + (m2 - C2 * nl2)
   + C0 * (nl0 - (dl0 + ns0)) + C1 * (nl1 - (dl1 + ns1)) + C2 * (nl2 - (dl2 + ns2))
   + C0 * (dl0 - (lp0 - lq0)) + C1 * (dl1 - (lp1 - lq1)) + C2 * (dl2 - (lp2 - lq2));
