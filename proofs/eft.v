(* SPDX-License-Identifier: MIT *)
(* Coq/Flocq proofs of the error-free transformations of src/eft.h
   (lemmas EFT-1 and EFT-2 of proofs/eft.md). Checked by coqc (Coq 8.16,
   Flocq 4.1, both from Debian), run by proofs/check.py.

   The format is binary64 without overflow: Flocq's FLT format with
   emin = -1074 and 53 bits (subnormals included, exponents unbounded above),
   rounding to nearest, ties to even. *)
From Coq Require Import Reals ZArith Psatz.
From Flocq Require Import Core Mult_error Pff2Flocq.
Open Scope R_scope.

Definition emin := (-1074)%Z.
Definition prec := 53%Z.
Notation format := (generic_format radix2 (FLT_exp emin prec)).
Notation rnd := (round radix2 (FLT_exp emin prec) ZnearestE).

#[export] Instance prec_gt_0 : Prec_gt_0 prec.
Proof. unfold Prec_gt_0, prec; lia. Qed.

Lemma ties_to_even_sym : forall z : Z,
  negb (Z.even z) = negb (negb (Z.even (- (z + 1)))).
Proof.
  intros z. rewrite Bool.negb_involutive, Z.even_opp, Z.even_add.
  destruct (Z.even z); reflexivity.
Qed.

(* EFT-1: eft_two_sum (Knuth's TwoSum, six operations, no ordering
   precondition): s + e = a + b exactly. *)
Theorem eft_two_sum_exact : forall a b, format a -> format b ->
  let s := rnd (a + b) in
  let bb := rnd (s - a) in
  let e := rnd (rnd (a - rnd (s - bb)) + rnd (b - bb)) in
  s + e = a + b.
Proof.
  intros a b Ha Hb s bb e.
  apply (TwoSum_correct emin prec (fun t => negb (Z.even t))); try assumption.
  - unfold prec; lia.
  - unfold emin; lia.
  - exact ties_to_even_sym.
Qed.

(* EFT-2: eft_two_prod with an fma (one rounding of a*b - p): p + e = a*b
   exactly when the product is zero or at least 2^(emin + 2 prec - 1) = 2^-969
   in magnitude (the callers' scaling keeps the products of their inputs above
   it, proofs/eft.md). *)
Theorem eft_two_prod_exact : forall a b, format a -> format b ->
  (a * b <> 0 -> bpow radix2 (-969) <= Rabs (a * b)) ->
  let p := rnd (a * b) in
  let e := rnd (a * b - p) in
  p + e = a * b.
Proof.
  intros a b Ha Hb Hab p e.
  assert (F : format (p - a * b)).
  { apply (mult_error_FLT radix2 emin prec ZnearestE a b).
    - exact Ha.
    - exact Hb.
    - intros H. replace (emin + 2 * prec - 1)%Z with (-969)%Z by (unfold emin, prec; lia).
      now apply Hab. }
  assert (F' : format (a * b - p)).
  { replace (a * b - p) with (- (p - a * b)) by ring. now apply generic_format_opp. }
  unfold e. rewrite round_generic; [ring | apply valid_rnd_N | exact F'].
Qed.
