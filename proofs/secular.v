(* SPDX-License-Identifier: MIT *)
(* Coq proof of the sign structure (+, +, -) of the dual cone, lemma S-2 of
   proofs/secular.md (supports src/secular.c: the brackets of the secular
   iteration, and every use of mu1 > mu2 > 0 > mu3). Checked by coqc (Coq
   8.16 from Debian, the standard library's classical reals only), run by
   proofs/check.py.

   P = diag(a1, a2, 0) - c c^T with c = (x, y, z) (a1 = lx^2, a2 = ly^2 in
   the principal order). chi m is det(P - m I) written out by cofactors along
   the first row; chi_form is the expanded form (a1 - m)(a2 - m)(-m) f(m) of
   S-2. For a1 > a2 > 0 and x, y, z nonzero (the generic case of the
   solver), sign_structure proves: chi has three simple real roots
   r3 < 0 < r2 < a2 < r1 < a1 and factors as -(m - r1)(m - r2)(m - r3), so the
   eigenvalues of P, the roots of chi, have the signs (+, +, -) and are
   bracketed as the iteration assumes. (Proof: chi(0) < 0 < chi(a2) and
   chi(a2) > 0 > chi(a1) give r2 and r1 by the intermediate value theorem;
   r3 is the trace minus r1 and r2, the remainder chi + (m - r1)(m - r2)(m - r3)
   is then linear in m and vanishes at r1 and r2, and chi(0) = r1 r2 r3 < 0.)
   The deflated cases (x = 0, y = 0, a1 = a2) keep the written argument of
   S-2. *)
Require Import Reals Psatz.
Open Scope R_scope.

Definition chi (a1 a2 x y z m : R) : R :=
  let A := a1 - x * x - m in let B := - (x * y) in let C := - (x * z) in
  let D := a2 - y * y - m in let E := - (y * z) in let F := - (z * z) - m in
  A * (D * F - E * E) - B * (B * F - C * E) + C * (B * E - D * C).

Lemma chi_form : forall a1 a2 x y z m,
  chi a1 a2 x y z m = - m * (a1 - m) * (a2 - m) + x * x * m * (a2 - m)
                      + y * y * m * (a1 - m) - z * z * (a1 - m) * (a2 - m).
Proof. intros. unfold chi. ring. Qed.

Lemma chi_continuous : forall a1 a2 x y z, continuity (fun m => chi a1 a2 x y z m).
Proof.
  intros. unfold chi. reg.
Qed.

Section Generic.
Variables a1 a2 x y z : R.
Hypothesis H12 : a2 < a1.
Hypothesis H2 : 0 < a2.
Hypothesis Hx : x <> 0.
Hypothesis Hy : y <> 0.
Hypothesis Hz : z <> 0.

Let f := fun m => chi a1 a2 x y z m.

Lemma chi_at_0 : f 0 = - (a1 * a2 * (z * z)).
Proof. unfold f. rewrite chi_form. ring. Qed.
Lemma chi_at_a2 : f a2 = (a1 - a2) * a2 * (y * y).
Proof. unfold f. rewrite chi_form. ring. Qed.
Lemma chi_at_a1 : f a1 = - ((a1 - a2) * a1 * (x * x)).
Proof. unfold f. rewrite chi_form. ring. Qed.

Lemma sq_pos : forall t, t <> 0 -> 0 < t * t.
Proof. intros t Ht. destruct (Rlt_or_le 0 t) as [H|H]; nra. Qed.

Lemma f0_neg : f 0 < 0.
Proof. rewrite chi_at_0. pose proof (sq_pos z Hz). assert (0 < a1 * a2) by nra. nra. Qed.
Lemma fa2_pos : 0 < f a2.
Proof. rewrite chi_at_a2. pose proof (sq_pos y Hy). assert (0 < (a1 - a2) * a2) by nra. nra. Qed.
Lemma fa1_neg : f a1 < 0.
Proof. rewrite chi_at_a1. pose proof (sq_pos x Hx). assert (0 < (a1 - a2) * a1) by nra. nra. Qed.

(* The sign structure (+, +, -) of the dual cone P = diag(a1, a2, 0) - c c^T
   (proofs/secular.md, S-2): its characteristic polynomial det(P - m I) has
   three simple real roots r3 < 0 < r2 < a2 < r1 < a1, and no others. *)
Theorem sign_structure :
  exists r1 r2 r3, r3 < 0 /\ 0 < r2 /\ r2 < a2 /\ a2 < r1 /\ r1 < a1 /\
    forall m, f m = - ((m - r1) * (m - r2) * (m - r3)).
Proof.
  destruct (IVT f 0 a2 (chi_continuous a1 a2 x y z) H2 f0_neg fa2_pos) as [r2 [[L2 U2] R2]].
  destruct (IVT (fun m => - f m) a2 a1) as [r1 [[L1 U1] R1]].
  - apply continuity_opp. apply chi_continuous.
  - exact H12.
  - pose proof fa2_pos. lra.
  - pose proof fa1_neg. lra.
  - assert (R1' : f r1 = 0) by lra.
    assert (r2 <> 0) by (intro E; subst r2; pose proof f0_neg; lra).
    assert (r2 <> a2) by (intro E; subst r2; pose proof fa2_pos; lra).
    assert (r1 <> a2) by (intro E; rewrite E in R1'; pose proof fa2_pos; lra).
    assert (r1 <> a1) by (intro E; rewrite E in R1'; pose proof fa1_neg; lra).
    set (r3 := (a1 + a2 - x * x - y * y - z * z) - r1 - r2).
    set (D := fun m => f m + (m - r1) * (m - r2) * (m - r3)).
    assert (Lin : forall m, D m = D 0 + m * (D 1 - D 0)).
    { intro m. unfold D, f, r3. rewrite !chi_form. ring. }
    assert (D1 : D r1 = 0) by (unfold D; rewrite R1'; ring).
    assert (D2 : D r2 = 0) by (unfold D; rewrite R2; ring).
    assert (Slope : D 1 - D 0 = 0).
    { rewrite Lin in D1, D2.
      assert (Prod : (r1 - r2) * (D 1 - D 0) = 0) by lra.
      destruct (Rmult_integral _ _ Prod) as [E|E]; lra. }
    assert (Zero : forall m, D m = 0).
    { intro m. rewrite Lin. rewrite Lin in D2. rewrite Slope in *. lra. }
    assert (Fact : forall m, f m = - ((m - r1) * (m - r2) * (m - r3))).
    { intro m. pose proof (Zero m) as Z. unfold D in Z. lra. }
    exists r1, r2, r3. repeat split; try lra.
    + (* r3 < 0: f 0 = r1 r2 r3 < 0 with r1, r2 > 0 *)
      pose proof (Fact 0) as F0. pose proof f0_neg.
      assert (0 < r1 * r2) by nra.
      destruct (Rlt_or_le r3 0) as [N|N]; [exact N|].
      assert (0 <= r1 * r2 * r3) by nra. nra.
    + exact Fact.
Qed.
End Generic.
