/* SPDX-License-Identifier: MIT */
/*
 * The lane kernel of the batch entry: the common paths of the robust solver
 * (ffe_front_facing_want) for LANES elements at once, in GNU C vector
 * extensions. Included by src/batch_simd.c once per ISA, with
 *     LANES    the number of lanes (elements per vector),
 *     KSUFFIX  the suffix of the names defined here,
 *     KTARGET  the function attribute selecting the ISA (may be empty),
 *     KHW      optional: the ISA's vector of doubles, KHW_LANES lanes; a lane
 *              vector is then KPARTS = LANES / KHW_LANES of them, with
 *              KHW_SQRT(h), KHW_FMA(a, b, c)  correctly rounded sqrt and fma,
 *              KHW_SEL(m, a, b)  the blend m ? a : b (m all ones or zeros),
 *              KHW_ANY(m)  whether any lane of the mask m is set.
 *     Without KHW: libm's sqrt and fma per lane, bitwise selects.
 *
 * In lanes: the input check's fast path, the scaling, the local coordinates
 * (both stages of the EFT filters, EFT-4/EFT-5), the generic secular
 * iteration (S-5, S-5a, S-6: both roots, per-lane stop masks, bisection and the
 * iteration cap included), circles (merged poles, S-7, S-7a), the far field
 * (S-11), the eigenvectors (S-3, S-4), finish_cone, to_world's first attempt,
 * and the solid angle's small-cone series (W-6) and AGM (W-7).
 *
 * Bit-identity with the single call: every lane performs exactly the
 * operations of the scalar code, in the same order, with the same constants
 * (IEEE +, -, *, /, sqrt and fma are correctly rounded in vector registers
 * too, and the Makefile's -ffp-contract=off applies to vector code). Branches
 * of the scalar code become selects, both sides being computed (or their
 * operands selected before one operation). A lane whose input takes any
 * other path (checks that fail, scaling out of the fast range, in-plane,
 * deflation, the frontal circle, segments, points, a squared norm outside
 * vec3_norm2_in_range's range, to_world's fallbacks) is marked as leaving
 * (mask ok = 0) and is solved again, from scratch, by the single call; so
 * are the solid angle's other branches (ffei_kind_solid_angle per lane).
 * Each block names the scalar function it transcribes; a change to one of
 * those must be made here too (tests/test_batch_simd.c compares every field
 * of every lane with the single call, on every available ISA, and fails on
 * a changed operation).
 */

/* every helper taking or returning vectors is inlined (no vector ABI) */
#define KINLINE static inline __attribute__((always_inline)) KTARGET

#define KCAT2(a, b) a##b
#define KCAT(a, b) KCAT2(a, b)
#define KN(name) KCAT(name, KSUFFIX)

typedef double KN(vd_) __attribute__((vector_size(8 * LANES)));
typedef long long KN(vi_) __attribute__((vector_size(8 * LANES)));
#define vd KN(vd_)
#define vi KN(vi_)

/* masks are vi with every bit of a lane set (true) or clear (false) */
#define VLT(a, b) ((vi)((a) < (b)))
#define VLE(a, b) ((vi)((a) <= (b)))
#define VGT(a, b) ((vi)((a) > (b)))
#define VGE(a, b) ((vi)((a) >= (b)))
#define VEQ(a, b) ((vi)((a) == (b)))
#define VNE(a, b) ((vi)((a) != (b)))

KINLINE vd KN(vsplat_)(double x)
{
    vd v;
    for (int l = 0; l < LANES; ++l)
        v[l] = x;
    return v;
}
#define VS(x) KN(vsplat_)(x)

#ifdef KHW
#define KPARTS (LANES / KHW_LANES)
typedef union KN(vparts_) {
    vd v;
    vi m;
    KHW h[KPARTS];
} KN(vparts_);
#define vparts KN(vparts_)

KINLINE vd KN(vsqrt_)(vd a)
{
    vparts u;
    u.v = a;
    for (int i = 0; i < KPARTS; ++i)
        u.h[i] = KHW_SQRT(u.h[i]);
    return u.v;
}

KINLINE vd KN(vfma_)(vd a, vd b, vd c)
{
    vparts ua, ub, uc;
    ua.v = a; ub.v = b; uc.v = c;
    for (int i = 0; i < KPARTS; ++i)
        ua.h[i] = KHW_FMA(ua.h[i], ub.h[i], uc.h[i]);
    return ua.v;
}

/* m ? a : b, lane-wise (bits, exact) */
KINLINE vd KN(vsel_)(vi m, vd a, vd b)
{
    vparts um, ua, ub;
    um.m = m; ua.v = a; ub.v = b;
    for (int i = 0; i < KPARTS; ++i)
        ua.h[i] = KHW_SEL(um.h[i], ua.h[i], ub.h[i]);
    return ua.v;
}

KINLINE int KN(vany_)(vi m)
{
    vparts um;
    um.m = m;
    int r = 0;
    for (int i = 0; i < KPARTS; ++i)
        r |= KHW_ANY(um.h[i]);
    return r;
}
#else
/* libm's sqrt and fma are correctly rounded */
KINLINE vd KN(vsqrt_)(vd a)
{
    for (int l = 0; l < LANES; ++l)
        a[l] = sqrt(a[l]);
    return a;
}

KINLINE vd KN(vfma_)(vd a, vd b, vd c)
{
    for (int l = 0; l < LANES; ++l)
        a[l] = fma(a[l], b[l], c[l]);
    return a;
}

/* m ? a : b, lane-wise (bits, exact) */
KINLINE vd KN(vsel_)(vi m, vd a, vd b)
{
    return (vd)((m & (vi)a) | (~m & (vi)b));
}

KINLINE int KN(vany_)(vi m)
{
    long long r = 0;
    for (int l = 0; l < LANES; ++l)
        r |= m[l];
    return r != 0;
}
#endif
#define KSQRT(v) KN(vsqrt_)(v)
#define KFMA(a, b, c) KN(vfma_)(a, b, c)
#define VSEL(m, a, b) KN(vsel_)(m, a, b)
#define VANY(m) KN(vany_)(m)

/* fabs */
KINLINE vd KN(vabs_)(vd a)
{
    return (vd)((vi)a & 0x7fffffffffffffffLL); /* clears the sign bit only */
}
#define VABS(a) KN(vabs_)(a)

/* vec3_max2 (src/vec3.h): a > b ? a : b */
#define VMAX2(a, b) VSEL(VGT(a, b), a, b)

/* eft_two_sum (src/eft.h, EFT-1) */
KINLINE vd KN(vtwo_sum_)(vd a, vd b, vd *e)
{
    vd s = a + b;
    vd bb = s - a;
    *e = (a - (s - bb)) + (b - bb);
    return s;
}

/* eft_two_prod (src/eft.h, EFT-2) */
KINLINE vd KN(vtwo_prod_)(vd a, vd b, vd *e)
{
    vd p = a * b;
    *e = KFMA(a, b, -p);
    return p;
}

/* a and b have the same bits (with double compares only: the xor of their
 * bits is +0 exactly when it compares equal to 0 and its sign bit is clear) */
KINLINE vi KN(vsame_)(vd a, vd b)
{
    vd x = (vd)((vi)a ^ (vi)b);
    return VEQ(x, VS(0.0)) & VEQ((vd)((vi)x | (vi)VS(1.0)), VS(1.0));
}

/* eft_accurate_sum (src/eft.h, EFT-4) of t[0..n-1] on the lanes of `lanes`
 * (t is overwritten). A lane stops where the scalar loop breaks, or when a
 * pass leaves its terms unchanged bit for bit: the pass is a function of the
 * terms alone, so every later pass would leave them so too and the scalar
 * loop ends (at its pass cap) with the same terms. */
KINLINE vd KN(vaccurate_sum_)(vd *t, int n, vi lanes)
{
    vi run = lanes;
    for (int pass = 0; pass < FFE_SUM_MAX_PASSES && VANY(run); ++pass) {
        vd rest = VS(0.0);
        vi same = run;
        vd prev = t[0];
        for (int i = 1; i < n; ++i) {
            vd e;
            vd ti = KN(vtwo_sum_)(prev, t[i], &e);
            same &= KN(vsame_)(e, t[i - 1]) & KN(vsame_)(ti, t[i]);
            t[i - 1] = VSEL(run, e, t[i - 1]);
            prev = ti;
            t[i] = VSEL(run, ti, t[i]);
        }
        for (int i = 0; i < n - 1; ++i)
            rest += VABS(t[i]);
        vi stop = VLE(rest, FFE_SUM_REST_RATIO * VABS(t[n - 1])) | VEQ(rest, VS(0.0));
        run &= ~(stop | same);
    }
    vd s = VS(0.0);
    for (int i = 0; i < n - 1; ++i)
        s += t[i];
    return t[n - 1] + s;
}

/* accurate_dot3 (src/ffe.c): stage 1 (EFT-5), and the exact sum (EFT-2,
 * EFT-4) on the lanes whose filter fails. */
KINLINE vd KN(vdot3_)(const vd a[3], const vd b[3], vi *ok)
{
    vd e0, e1, e2, q1, q2;
    vd p0 = KN(vtwo_prod_)(a[0], b[0], &e0);
    vd p1 = KN(vtwo_prod_)(a[1], b[1], &e1);
    vd p2 = KN(vtwo_prod_)(a[2], b[2], &e2);
    vd s = KN(vtwo_sum_)(p0, p1, &q1);
    s = KN(vtwo_sum_)(s, p2, &q2);
    vd res = s + (((e0 + e1) + e2) + (q1 + q2));
    vd mag = (VABS(p0) + VABS(p1)) + VABS(p2);
    vi exact = *ok & ~VLE(FFE_DOT_FILTER * mag, FFE_ACCEPT_RATIO * VABS(res)); /* dot_filter, accept_ratio */
    if (VANY(exact)) {
        vd t[6] = {p0, e0, p1, e1, p2, e2};
        res = VSEL(exact, KN(vaccurate_sum_)(t, 6, exact), res);
    }
    return res;
}

/* accurate_det3 (src/ffe.c): stage 1 (EFT-5), and stage 2 (24 exact
 * terms, EFT-3, EFT-4) on the lanes whose filter fails. */
KINLINE vd KN(vdet3_)(const vd c[3], const vd u[3], const vd v[3], vi *ok)
{
    vd res_hi = VS(0.0), res_err = VS(0.0), small = VS(0.0), mag = VS(0.0);
    for (int i = 0; i < 3; ++i) {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        vd pl, ql, ns, e, q;
        vd ph = KN(vtwo_prod_)(u[j], v[k], &pl);
        vd qh = KN(vtwo_prod_)(u[k], v[j], &ql);
        vd nh = KN(vtwo_sum_)(ph, -qh, &ns);
        vd nl = (pl - ql) + ns;
        vd h = KN(vtwo_prod_)(c[i], nh, &e);
        res_hi = KN(vtwo_sum_)(res_hi, h, &q);
        res_err += e + q;
        small += c[i] * nl;
        mag += VABS(c[i]) * (VABS(ph) + VABS(qh));
    }
    vd res = res_hi + (res_err + small);
    vi exact = *ok & ~VLE(FFE_DET_FILTER * mag, FFE_ACCEPT_RATIO * VABS(res)); /* det_filter, accept_ratio */
    if (VANY(exact)) {
        vd t[24];
        int n = 0;
        for (int i = 0; i < 3; ++i) {
            int j = (i + 1) % 3, k = (i + 2) % 3;
            vd q4[4]; /* eft_det2(u[j], v[k], u[k], v[j], q4) */
            q4[0] = KN(vtwo_prod_)(u[j], v[k], &q4[1]);
            q4[2] = KN(vtwo_prod_)(u[k], v[j], &q4[3]);
            q4[2] = -q4[2];
            q4[3] = -q4[3];
            for (int m = 0; m < 4; ++m) {
                t[n] = KN(vtwo_prod_)(c[i], q4[m], &t[n + 1]);
                n += 2;
            }
        }
        res = VSEL(exact, KN(vaccurate_sum_)(t, 24, exact), res);
    }
    return res;
}

/* vec3_dot (src/vec3.h) */
#define VDOT(a, b) ((a)[0] * (b)[0] + (a)[1] * (b)[1] + (a)[2] * (b)[2])

/* the fast range of vec3_norm2_in_range (src/vec3.h): outside it the lane leaves */
#define VIN_RANGE(s) (VGE(s, VS(FFE_NORM2_SAFE_MIN)) & VLE(s, VS(FFE_NORM2_SAFE_MAX)))

/* two_pole_model_root (src/secular.c, S-5), both branches and selects */
KINLINE vd KN(vmodel_root_)(vd c, vd w_near, vd w_other, vd gap)
{
    vd b = c * gap - w_near - w_other;
    vd disc = b * b + 4.0 * c * w_near * gap;
    vd sq = VSEL(VGT(disc, VS(0.0)), KSQRT(disc), VS(0.0));
    /* b > 0 ? (b + sq) / (2 c) : (2 w_near gap) / (sq - b): the operands are
     * selected, then one division (the same operation on each lane) */
    vi bpos = VGT(b, VS(0.0));
    vd s = VSEL(bpos, b + sq, 2.0 * w_near * gap) / VSEL(bpos, 2.0 * c, sq - b);
    s = VSEL(VGT(s, VS(0.0)), s, 0x1p-1000 * gap); /* the clamps of two_pole_model_root: proofs/secular.md, S-5 */
    s = VSEL(VLT(s, gap), s, gap * (1.0 - 0x1p-53)); /* proofs/secular.md, S-5 */
    return s;
}

/* two_pole_model_step (src/secular.c, S-5b) without its rescaling (the
 * lanes' data are at least 2^-450) */
KINLINE vd KN(vmodel_step_)(vd c, vd w_near, vd w_other, vd near_dist, vd other_dist, vd value,
                            vd gap)
{
    vd beta = c * (other_dist - near_dist) - w_near - w_other;
    vd big_f = (near_dist * other_dist) * value;
    vd disc = beta * beta + 4.0 * c * big_f;
    vd sq = VSEL(VGT(disc, VS(0.0)), KSQRT(disc), VS(0.0));
    /* beta > 0 ? (beta + sq) / (2 c) : (2 F) / (sq - beta): operands selected, one division */
    vi bpos = VGT(beta, VS(0.0));
    vd delta = VSEL(bpos, beta + sq, 2.0 * big_f) / VSEL(bpos, 2.0 * c, sq - beta);
    vd s = near_dist + delta;
    s = VSEL(VGT(s, VS(0.0)), s, 0x1p-1000 * gap); /* the clamps of two_pole_model_step: proofs/secular.md, S-5 */
    s = VSEL(VLT(s, gap), s, gap * (1.0 - 0x1p-53)); /* proofs/secular.md, S-5 */
    vi direct = VLT(delta, -0.5 * near_dist); /* the root itself (S-5b) */
    if (VANY(direct))
        s = VSEL(direct, KN(vmodel_root_)(c, w_near, w_other, gap), s);
    return s;
}

/* secular_iteration (src/secular.c) over the lanes; lo, hi and far are
 * the same for every lane (constants of the root), origin is per lane:
 * org_lo = (origin == lo). */
typedef struct KN(vroot_) {
    vd pole[3], tau, lower, upper, gap, steps, k_lo, k_hi;
    vi org_lo, done;
} KN(vroot_);
#define vroot KN(vroot_)

/* far_expansion (src/secular.c, S-5a): *fin marks the lanes where the
 * scalar function returns 1 */
KINLINE void KN(vfar_expansion_)(const vroot *it, vd w_far, vd u_lo, vd u_hi, vd r_far,
                                 vd *beta_lo, vd *beta_hi, vd *m_lo, vd *m_hi, vi *fin)
{
    vd q_lo = u_lo * r_far, q_hi = u_hi * r_far;
    *m_lo = it->k_lo * (q_lo * q_lo);
    *m_hi = it->k_hi * (q_hi * q_hi);
    *beta_lo = (w_far * q_lo) * *m_lo;
    *beta_hi = (w_far * q_hi) * *m_hi;
    *fin = VLE(VABS(*m_lo) + VABS(*m_hi), VS(FFE_SECULAR_EXPANSION_MAX))
           & VLE(*beta_lo + *beta_hi, VS(DBL_MAX));
}

/* secular_start (src/secular.c): diff_far_lo = pt.diff[far][lo], diff_hi_far
 * = pt.diff[hi][far], pole_if_lo and pole_if_hi the columns diff[.][lo] and
 * diff[.][hi] of the pole table. */
KINLINE void KN(vstart_)(vroot *it, const vd w[3], int lo, int hi, int far, vd gap,
                                      vd diff_far_lo, vd diff_hi_far, const vd pole_if_lo[3],
                                      const vd pole_if_hi[3])
{
    vd half = 0.5 * gap;
    vd far_term = w[far] / (diff_far_lo - half);
    vd f_mid = 1.0 + (w[lo] - w[hi]) * (1.0 / half) - far_term;
    vi org_lo = ~VGE(f_mid, VS(0.0)); /* origin = f_mid >= 0 ? hi : lo */
    vd sgn = VSEL(org_lo, VS(1.0), VS(-1.0));
    for (int i = 0; i < 3; ++i)
        it->pole[i] = VSEL(org_lo, pole_if_lo[i], pole_if_hi[i]);
    vd c0 = 1.0 - far_term;
    vd s = KN(vmodel_root_)(VSEL(org_lo, c0, -c0), VSEL(org_lo, w[lo], w[hi]),
                           VSEL(org_lo, w[hi], w[lo]), gap);
    it->gap = gap;
    it->k_lo = diff_hi_far / gap;
    it->k_hi = diff_far_lo / gap;
    /* the refinement of S-5a */
    vd tau0 = sgn * s;
    vd u_lo = it->pole[lo] - tau0, u_hi = it->pole[hi] - tau0;
    vd r_far = 1.0 / (it->pole[far] - tau0);
    vd beta_lo, beta_hi, m_lo, m_hi;
    vi fin;
    KN(vfar_expansion_)(it, w[far], u_lo, u_hi, r_far, &beta_lo, &beta_hi, &m_lo, &m_hi, &fin);
    vd c1 = 1.0 - (w[far] * r_far) * ((1.0 - m_lo) - m_hi);
    if (VANY(fin)) {
        vd s1 = KN(vmodel_root_)(VSEL(org_lo, c1, -c1), VSEL(org_lo, w[lo] + beta_lo, w[hi] + beta_hi),
                                VSEL(org_lo, w[hi] + beta_hi, w[lo] + beta_lo), gap);
        s = VSEL(fin, s1, s);
    }
    it->tau = sgn * s;
    it->lower = VSEL(org_lo, VS(0.0), -gap);
    it->upper = VSEL(org_lo, gap, VS(0.0));
    it->org_lo = org_lo;
    it->steps = VS(0.0);
}

/* secular_step (src/secular.c) on the lanes not done */
KINLINE void KN(vstep_)(vroot *it, const vd w[3], int lo, int hi, int far)
{
    vd tau = it->tau, u[3], r[3], t[3];
    for (int i = 0; i < 3; ++i) {
        u[i] = it->pole[i] - tau;
        r[i] = 1.0 / u[i];
        t[i] = w[i] * r[i];
    }
    vd abs_sum = VABS(t[0]) + VABS(t[1]) + VABS(t[2]);
    vd f = 1.0 - (t[0] + t[1] + t[2]);
    vi active = ~it->done;
    vi converged = VLE(VABS(f), FFE_SECULAR_RESIDUAL_BOUND * (1.0 + abs_sum)); /* secular_residual_bound */
    vi go = active & ~converged;
    it->steps += VSEL(go, VS(1.0), VS(0.0)); /* ++steps on the lanes that did not converge */
    vi capped = go & VGE(it->steps, VS((double)FFE_SECULAR_MAX_ITERATIONS)); /* SECULAR_MAX_ITERATIONS */
    go &= ~capped;
    it->done |= active & (converged | capped);
    if (!VANY(go))
        return; /* every lane converged or stopped: no model step */
    vi fpos = VGT(f, VS(0.0));
    vd lower = VSEL(go & fpos, tau, it->lower);
    vd upper = VSEL(go & ~fpos, tau, it->upper);
    /* S-5a's second-order model, else (far_expansion declines) S-5's */
    vd b_lo, b_hi, beta_lo, beta_hi, m_lo, m_hi;
    vi fin;
    KN(vfar_expansion_)(it, w[far], u[lo], u[hi], r[far], &beta_lo, &beta_hi, &m_lo, &m_hi, &fin);
    if (far == 2) {
        b_hi = VSEL(fin, -(w[hi] + beta_hi), -w[hi]);
        b_lo = VSEL(fin, -(w[lo] + beta_lo), -(w[lo] + t[far] * (u[lo] * u[lo]) * r[far]));
    } else {
        b_lo = VSEL(fin, -(w[lo] + beta_lo), -w[lo]);
        b_hi = VSEL(fin, -(w[hi] + beta_hi), -(w[hi] + t[far] * (u[hi] * u[hi]) * r[far]));
    }
    vd cm = f - b_lo * r[lo] - b_hi * r[hi];
    vi ol = it->org_lo;
    vd mr = KN(vmodel_step_)(VSEL(ol, cm, -cm), VSEL(ol, -b_lo, -b_hi), VSEL(ol, -b_hi, -b_lo),
                            VSEL(ol, -u[lo], u[hi]), VSEL(ol, u[hi], -u[lo]), VSEL(ol, f, -f),
                            it->gap);
    vd next = VSEL(ol, mr, -mr);
    next = VSEL(VGT(next, lower) & VLT(next, upper), next, 0.5 * (lower + upper));
    it->done |= go & VEQ(next, tau);
    it->tau = VSEL(go, next, tau);
    it->lower = lower;
    it->upper = upper;
}

/* ffei_kind_solid_angle for the finite kinds (src/solid_angle.c):
 * clamp_two_pi(cone_omega_unclamped(A, B)) on the branches of the small cone
 * (W-6) and of the AGM (omega_agm, W-7); the lanes of the other branches
 * (B == 0, the wedge, Carlson's R_J, an AGM not converged within its loop's
 * bound) are set in *scalar, for the scalar function itself. */
KINLINE vd KN(vomega_)(vd A, vd B, vi lanes, vi *scalar)
{
    vi nz = lanes & VNE(B, VS(0.0)) & ~VGT(A, VS(FFE_WEDGE_THRESHOLD)); /* wedge_threshold */
    vi small = nz & VLT(A, VS(FFE_SMALL_CONE_THRESHOLD));                     /* small_cone_threshold */
    vd omega = FFE_PI * A * B * (1.0 - 0.375 * (A * A + B * B));
    vi region = nz & ~small & VLE((1.0 + A * A) * (1.0 + B * B), VS(FFE_AGM_REGION)); /* agm_region */
    vi agm_ok = (vi)VS(0.0);
    if (VANY(region)) {
        vd a = KSQRT(1.0 + A * A), g = KSQRT(1.0 + B * B), pp = VS(1.0), p = VS(1.0);
        vd q = VS(1.0), sum = VS(1.0), ag = a * g;
        vi run = region;
        for (int n = 0; n < FFE_AGM_MAX_STEPS && VANY(run); ++n) {
            vd eps = (pp - ag) / (pp + ag);
            vd pn = (pp + ag) / (2.0 * p);
            vd ppn = pn * pn;
            vd qn = q * (0.5 * eps);
            vd sumn = sum + qn;
            vd an = 0.5 * (a + g);
            vd gn = KSQRT(ag);
            vd agn = an * gn;
            vi term_small = VLE(VABS(qn), FFE_AGM_TERM_BOUND * sumn);                             /* agm_term_bound */
            vi tail_small = VLE(VABS(qn) * VABS(ppn - agn), FFE_AGM_TAIL_BOUND * sumn * (ppn + agn)); /* agm_tail_bound */
            vi gap_small = VLE(an - gn, FFE_AGM_GAP_BOUND * an);                                 /* agm_gap_bound */
            p = VSEL(run, pn, p);
            pp = VSEL(run, ppn, pp);
            q = VSEL(run, qn, q);
            sum = VSEL(run, sumn, sum);
            a = VSEL(run, an, a);
            g = VSEL(run, gn, g);
            ag = VSEL(run, agn, ag);
            vi stop = run & term_small & tail_small & gap_small;
            agm_ok |= stop;
            run &= ~stop;
        }
        vd m = 0.5 * (a + g);
        omega = VSEL(agm_ok, FFE_PI * A * B * sum / m, omega);
    }
    *scalar = lanes & ~(small | agm_ok);
    return VSEL(VGT(omega, VS(FFE_TWO_PI)), VS(FFE_TWO_PI), omega); /* clamp_two_pi */
}

/* One element by the single call (a lane that left). */
static void KN(single_)(const ffei_batch_job *job, size_t i)
{
    job->item_status[i] = ffe_front_facing_want(job->centers + 3 * i, job->axes_x + 3 * i,
                                                job->axes_y + 3 * i, job->len_x[i], job->len_y[i],
                                                job->want, &job->out[i]);
}

/* The group: elements idx[0..k-1] (k <= LANES, culling already done). The
 * kept lanes are written (out, FFE_OK); the others are solved by the single
 * call. Returns the number of lanes that left. */
static KTARGET int KN(group_)(const ffei_batch_job *job, const size_t *idx, int k)
{
    const unsigned want = job->want;
    vd c[3], ax[3], ay[3], lx, ly;
    for (int l = 0; l < LANES; ++l) {
        size_t i = idx[l < k ? l : 0]; /* the unused lanes repeat the first element */
        for (int q = 0; q < 3; ++q) {
            c[q][l] = job->centers[3 * i + q];
            ax[q][l] = job->axes_x[3 * i + q];
            ay[q][l] = job->axes_y[3 * i + q];
        }
        lx[l] = job->len_x[i];
        ly[l] = job->len_y[i];
    }
    /* ffe_check_ellipse (src/ffe.c): the fast path; its slow path leaves */
    vd sum = ((c[0] + c[1]) + (c[2] + lx)) + ((ax[0] + ax[1]) + (ax[2] + ly))
             + ((ay[0] + ay[1]) + ay[2]);
    vd nx = VDOT(ax, ax), ny = VDOT(ay, ay), nxy = VDOT(ax, ay);
    vi ok = VEQ(sum - sum, VS(0.0)) & VGE(lx, VS(0.0)) & VGE(ly, VS(0.0))
            & VLE(VABS(nx - 1.0), VS(FFE_AXIS_TOLERANCE)) & VLE(VABS(ny - 1.0), VS(FFE_AXIS_TOLERANCE))
            & VLE(VABS(nxy), VS(FFE_AXIS_TOLERANCE));

    /* ffei_robust_local (src/ffe.c) */
    vd normal[3] = {ax[1] * ay[2] - ax[2] * ay[1], ax[2] * ay[0] - ax[0] * ay[2],
                    ax[0] * ay[1] - ax[1] * ay[0]}; /* vec3_cross */
    vd m = VMAX2(VMAX2(VABS(c[0]), VMAX2(VABS(c[1]), VABS(c[2]))), VMAX2(lx, ly));
    /* scale_exponent (src/vec3.h) for normal m, scale3/scale1 in their fast range */
    vi biased = ((vi)m >> 52) & 0x7ff;
    vi e = 1022 - biased;
    /* biased != 0 and -1000 < e < 1000, i.e. 23 <= biased <= 2021: as a
     * range of m (double compares only: no 64-bit integer compares, which
     * SSE2 lacks) */
    ok &= VGE(m, VS(0x1p-1000)) & VLT(m, VS(0x1p+999));
    vd f2 = (vd)((e + 1023) << 52); /* vec3_pow2 */
    vd cs[3] = {c[0] * f2, c[1] * f2, c[2] * f2};
    vd lxs = lx * f2, lys = ly * f2;
    vd x0 = KN(vdot3_)(cs, ax, &ok);
    vd y0 = KN(vdot3_)(cs, ay, &ok);
    vd z0 = KN(vdet3_)(cs, ax, ay, &ok);
    vi swap = VGT(lys, lxs); /* principal order: (Vy, Vx, -Vz) */
    vd l1 = VSEL(swap, lys, lxs), l2 = VSEL(swap, lxs, lys);
    vd x = VSEL(swap, y0, x0), y = VSEL(swap, x0, y0), z = VSEL(swap, -z0, z0);
    vd e1[3], e2[3], e3[3];
    for (int q = 0; q < 3; ++q) {
        e1[q] = VSEL(swap, ay[q], ax[q]);
        e2[q] = VSEL(swap, ax[q], ay[q]);
        e3[q] = VSEL(swap, -normal[q], normal[q]);
    }
    vd a1 = l1 * l1, a2 = l2 * l2, gap = (l1 - l2) * (l1 + l2);
    ok &= ~VLT(z * z, VS(FFE_NEGLIGIBLE_SQUARE)); /* the in-plane cases */

    /* ffei_solve_local (src/secular.c): the generic case, circles (merged
     * poles) and the far field stay; the other paths leave */
    vd w[3] = {x * x, y * y, z * z};
    vd az = VABS(z);
    vi small0 = VLT(w[0], VS(FFE_NEGLIGIBLE_SQUARE)), small1 = VLT(w[1], VS(FFE_NEGLIGIBLE_SQUARE));
    ok &= ~VLT(w[2], VS(FFE_NEGLIGIBLE_SQUARE)) & VNE(l1, VS(0.0)); /* in plane, point */
    vi far_case = ok & VGT(l2, VS(0.0)) & VLE(l1, VS(FFE_FAR_FIELD_THRESHOLD)); /* far_field_threshold */
    /* negligible_but_nonzero: the far field on its own scale (S-13b) leaves
     * (and is still the far field's case: not a circle or generic lane) */
    vi far = far_case & ~(small0 & VNE(x, VS(0.0))) & ~(small1 & VNE(y, VS(0.0)))
             & ~VLT(a2, VS(FFE_NEGLIGIBLE_SQUARE));
    ok &= far_case | VNE(a2, VS(0.0));                         /* segment */
    vd w0z = VSEL(small0, VS(0.0), w[0]), w1z = VSEL(small1, VS(0.0), w[1]); /* deflated */
    vd wxy = w0z + w1z;
    vi circle = ok & ~far_case & VEQ(gap, VS(0.0));
    circle &= VNE(wxy, VS(0.0)); /* the frontal circle leaves */
    vi generic = ok & ~far_case & VNE(gap, VS(0.0)) & ~small0 & ~small1; /* deflation leaves */
    /* the thin-ellipse closed form of mu2 (S-12a) leaves, and so do brackets
     * below two_pole_model_root's rescaling threshold (S-7b): with alpha2 and
     * gap at least 2^-450 neither root's model data is rescaled */
    vi thin = VLE(a2 * (gap + w[0]), FFE_THIN_RATIO_BOUND * (gap * (w[1] + w[2])));
    generic &= ~thin & VGE(a2, VS(FFE_TWO_POLE_RESCALE_BELOW)) & VGE(gap, VS(FFE_TWO_POLE_RESCALE_BELOW));
    ok = far | circle | generic;
    if (!VANY(ok)) {
        for (int l = 0; l < k; ++l)
            KN(single_)(job, idx[l]);
        return k;
    }
    vd tan_major = VS(0.0), tan_minor = VS(0.0);
    vd dl[3] = {VS(0.0), VS(0.0), VS(0.0)}, ml[3] = {VS(0.0), VS(0.0), VS(0.0)};
    const int vectors = (want & FFEI_WANT_VECTORS) != 0;
    if (VANY(generic)) {
        /* Generic: pole table (pole_table_init) columns and the two roots */
        vd col0[3] = {VS(0.0), -gap, -a1}; /* diff[.][0] */
        vd col1[3] = {gap, VS(0.0), -a2};  /* diff[.][1] */
        vd col2[3] = {a1, a2, VS(0.0)};    /* diff[.][2] */
        vroot i1, i2;
        /* mu1 in (alpha2, alpha1): lo 1, hi 0, far 2 */
        KN(vstart_)(&i1, w, 1, 0, 2, gap, -a2, a1, col1, col0);
        /* mu2 in (0, alpha2): lo 2, hi 1, far 0 */
        KN(vstart_)(&i2, w, 2, 1, 0, a2, a1, -gap, col2, col1);
        i1.done = ~generic;
        i2.done = ~generic;
        for (;;) { /* the scalar loop steps each root until it is done */
            int more1 = VANY(~i1.done), more2 = VANY(~i2.done);
            if (!more1 && !more2)
                break;
            if (more1)
                KN(vstep_)(&i1, w, 1, 0, 2);
            if (more2)
                KN(vstep_)(&i2, w, 2, 1, 0);
        }
        vd mu1 = VSEL(i1.org_lo, a2, a1) + i1.tau; /* pole_value[origin] + tau */
        vd mu2 = VSEL(i2.org_lo, VS(0.0), a2) + i2.tau;
        tan_major = VSEL(generic, ((mu1 / l1) * (KSQRT(mu2) / l2)) / az, tan_major);
        tan_minor = VSEL(generic, ((mu2 / l2) * (KSQRT(mu1) / l1)) / az, tan_minor);
        if (vectors) {
            /* -mu3 (S-3) and the eigenvectors (S-4), as in ffei_solve_local */
            vd m3 = (a1 / mu1) * (a2 / mu2) * w[2];
            vd inv_m3 = 1.0 / m3;
            vd near = -i1.tau;
            vd gd[3] = {x / (1.0 + a1 * inv_m3), y / (1.0 + a2 * inv_m3), z};
            vd gm[3] = {VSEL(i1.org_lo, x * (near / (i1.pole[0] - i1.tau)), x), /* origin 0 or 1 */
                        VSEL(i1.org_lo, y, y * (near / (i1.pole[1] - i1.tau))),
                        z * (near / (i1.pole[2] - i1.tau))};
            for (int q = 0; q < 3; ++q) {
                dl[q] = VSEL(generic, gd[q], dl[q]);
                ml[q] = VSEL(generic, gm[q], ml[q]);
            }
        }
    }
    if (VANY(circle)) {
        /* circle (ffei_solve_local, merged poles, S-7, S-7a): two_pole_stable_root */
        vd lz = l1 * az;
        vd beta = (a1 - wxy) - w[2];
        vd sq = KSQRT(beta * beta + 4.0 * a1 * w[2]);
        vi pos = VGE(beta, VS(0.0));
        vd root = VSEL(pos, 0.5 * (beta + sq), 0.5 * (sq - beta));
        vd mu_pos = VSEL(VLT(root, a1), root, a1);
        vd ratio = VSEL(pos, mu_pos, a1) / VSEL(pos, w[2], root); /* operands selected */
        vd tmin = VSEL(pos, mu_pos, lz) / VSEL(pos, lz, root);
        tan_major = VSEL(circle, KSQRT(ratio), tan_major);
        tan_minor = VSEL(circle, tmin, tan_minor);
        if (vectors) {
            vd cd[3] = {x, y, z * (1.0 + ratio)}, cm[3] = {-y, x, VS(0.0)};
            for (int q = 0; q < 3; ++q) {
                dl[q] = VSEL(circle, cd[q], dl[q]);
                ml[q] = VSEL(circle, cm[q], ml[q]);
            }
        }
    }
    if (VANY(far)) {
        /* solve_far_field (src/secular.c, S-11) */
        vd rho = l2 / l1, r2 = rho * rho;
        vd s = y * y + z * z;
        vd d2 = x * x + s, dd = KSQRT(d2);
        vd n11 = r2 * (z * z) * (d2 / s);
        vd n12 = r2 * (x * y) * (z * dd / s);
        vd n22 = s + r2 * (x * y) * (x * y / s);
        vd h = 0.5 * (n11 - n22), hyp;
        for (int l = 0; l < LANES; ++l)
            hyp[l] = far[l] ? hypot(h[l], n12[l]) : 1.0; /* libm's, per lane */
        vd lambda1 = 0.5 * (n11 + n22) + hyp;
        vd root = KSQRT(lambda1);
        tan_major = VSEL(far, l1 * root / d2, tan_major);
        tan_minor = VSEL(far, (l2 * (az / dd)) / root, tan_minor);
        if (vectors) {
            /* sym2_top_eigenvector (src/vec3.h) */
            vi hpos = VGE(h, VS(0.0));
            vd v0 = VSEL(hpos, h + hyp, n12), v1 = VSEL(hpos, n12, hyp - h);
            v0 = VSEL(VEQ(v0, VS(0.0)) & VEQ(v1, VS(0.0)), VS(1.0), v0);
            vd rs = KSQRT(s), pa = v0 / rs, qa = v1 / (dd * rs);
            vd fm[3] = {-s * qa, z * pa + x * y * qa, -y * pa + x * z * qa};
            vd fd[3] = {x, y, z};
            for (int q = 0; q < 3; ++q) {
                dl[q] = VSEL(far, fd[q], dl[q]);
                ml[q] = VSEL(far, fm[q], ml[q]);
            }
        }
    }
    /* finish_cone */
    tan_minor = VSEL(VGT(tan_minor, tan_major), tan_major, tan_minor);
    vi circular = VEQ(tan_major, tan_minor);
    vd d[3] = {VS(0.0), VS(0.0), VS(0.0)}, mj[3] = {VS(0.0), VS(0.0), VS(0.0)};
    if (vectors) {
        ok &= VIN_RANGE(VDOT(dl, dl)); /* finish_cone's vec3_norm2_in_range(dir) */
        ml[0] = VSEL(circular, VS(1.0), ml[0]); /* the canonical major */
        ml[1] = VSEL(circular, VS(0.0), ml[1]);
        ml[2] = VSEL(circular, VS(0.0), ml[2]);
        /* to_world (src/ffe.c): map_to_world, normalize */
        for (int q = 0; q < 3; ++q)
            d[q] = e1[q] * dl[0] + e2[q] * dl[1] + e3[q] * dl[2];
        vd sd = VDOT(d, d);
        ok &= VIN_RANGE(sd);
        vd inv_d = 1.0 / KSQRT(sd);
        for (int q = 0; q < 3; ++q)
            d[q] *= inv_d;
        if (want & FFE_WANT_AXES) {
            /* attempt 0 of to_world's loop; later attempts leave */
            vd mm[3];
            for (int q = 0; q < 3; ++q)
                mm[q] = e1[q] * ml[0] + e2[q] * ml[1] + e3[q] * ml[2];
            vd sm0 = VDOT(mm, mm);
            ok &= VIN_RANGE(sm0);
            vd kk = VDOT(mm, d);
            for (int q = 0; q < 3; ++q)
                mm[q] -= kk * d[q];
            vd sm = VDOT(mm, mm);
            vi again = VLT(sm, 0.25 * sm0);
            vd k2 = VDOT(mm, d), m2[3];
            for (int q = 0; q < 3; ++q)
                m2[q] = mm[q] - k2 * d[q];
            vd sm2 = VDOT(m2, m2);
            for (int q = 0; q < 3; ++q)
                mm[q] = VSEL(again, m2[q], mm[q]);
            sm = VSEL(again, sm2, sm);
            ok &= VGE(sm, FFE_MAJOR_RESIDUAL_SQ * sm0);
            vd inv_m = 1.0 / KSQRT(sm);
            vd n[3] = {d[1] * mm[2] - d[2] * mm[1], d[2] * mm[0] - d[0] * mm[2],
                       d[0] * mm[1] - d[1] * mm[0]}; /* vec3_cross(d, m) */
            for (int q = 0; q < 3; ++q) {
                mj[q] = mm[q] * inv_m;
                ml[q] = n[q] * inv_m; /* minor */
            }
            for (int q = 0; q < 3; ++q)
                e3[q] = ml[q]; /* e3 no longer needed: holds minor */
        }
    }
    vd omega = VS(0.0);
    vi omega_scalar = ok;
    if (want & FFE_WANT_SOLID_ANGLE)
        omega = KN(vomega_)(tan_major, tan_minor, ok, &omega_scalar);
    int left = 0;
    for (int l = 0; l < k; ++l) {
        size_t i = idx[l];
        if (!ok[l]) {
            KN(single_)(job, i);
            ++left;
            continue;
        }
        ffe_cone *o = &job->out[i];
        /* finish_cone: equal tangents that are not both 0 */
        o->kind = circular[l] && tan_major[l] > 0.0 ? FFE_KIND_CIRCULAR_CONE : FFE_KIND_GENERIC;
        if (want & FFE_WANT_TANGENTS) {
            o->tan_major = tan_major[l];
            o->tan_minor = tan_minor[l];
        }
        if (want & FFE_WANT_SOLID_ANGLE) /* the scalar function itself on its other branches */
            o->solid_angle = omega_scalar[l] ? ffei_kind_solid_angle(o->kind, tan_major[l], tan_minor[l], NULL)
                                             : omega[l];
        if (want & FFE_WANT_DIR)
            for (int q = 0; q < 3; ++q)
                o->dir[q] = d[q][l];
        if (want & FFE_WANT_AXES)
            for (int q = 0; q < 3; ++q) {
                o->major[q] = mj[q][l];
                o->minor[q] = e3[q][l];
            }
        job->item_status[i] = FFE_OK;
    }
    return left;
}

/* ffei_batch_range for this ISA: culling per element (as the scalar loop),
 * then groups of LANES elements through the kernel, grouped by the path
 * batch_path_hint predicts (a group pays for the paths of all its lanes:
 * the far field and circles are much cheaper than the iteration). The
 * grouping is scheduling only: each lane's result depends on its own inputs. */
static KTARGET void KN(range_)(const ffei_batch_job *job, size_t begin, size_t end,
                               size_t *lanes_left, size_t *lanes_total)
{
    size_t idx[BATCH_PATHS][LANES];
    int k[BATCH_PATHS] = {0};
    size_t left = 0, total = 0;
    for (size_t i = begin; i < end; ++i) {
        if (batch_culled(job, i))
            continue;
        int h = batch_path_hint(job, i);
        idx[h][k[h]++] = i;
        if (k[h] == LANES) {
            left += (size_t)KN(group_)(job, idx[h], LANES);
            total += LANES;
            k[h] = 0;
        }
    }
    for (int h = 0; h < BATCH_PATHS; ++h)
        if (k[h] > 0) {
            left += (size_t)KN(group_)(job, idx[h], k[h]);
            total += (size_t)k[h];
        }
    if (lanes_left)
        *lanes_left += left;
    if (lanes_total)
        *lanes_total += total;
}

/* the sampler's lanes share this ISA layer */
#include "sample_lanes.h"

#undef vd
#undef vi
#undef vroot
#undef vparts
#undef KPARTS
#undef KSQRT
#undef KFMA
#undef VS
#undef VSEL
#undef VABS
#undef VMAX2
#undef VANY
#undef VDOT
#undef VIN_RANGE
#undef VLT
#undef VLE
#undef VGT
#undef VGE
#undef VEQ
#undef VNE
#undef KINLINE
#undef KN
#undef KCAT
#undef KCAT2
