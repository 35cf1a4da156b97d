/* SPDX-License-Identifier: MIT */
/*
 * ffe_front_facing_tol: accuracy on demand (proofs/certify.md, C-7..C-12).
 *
 * One pass solves in the tolerance mode (the local coordinates in plain
 * double with a proved radius where delta leaves room for it, C-10; the
 * secular iteration stopped at its first proved eigenvalue enclosure of
 * relative half-width delta = tol/4, C-12; the far-field closed form tried
 * as soon as S-11's model error is small against delta, C-9) and proves the
 * result with the certificate's enclosures (C-2..C-5; the tangents by C-11
 * where they are the S-3 formulas at the solver's roots): the bound returned is the one proved, whatever evaluation
 * produced the values. If it is not within tol, a second pass runs the
 * default evaluation (bit for bit ffe_front_facing_want's values) and proves
 * it the same way. Below tol = 2^-44 (delta < FFE_TOL_MIN_DELTA) only the
 * default pass runs: its bound is the certificate's, which cannot be proved
 * below about 2^-45, so certified = 0 there (README, "Tolerance").
 */
#include <math.h>
#include "internal.h"

/* Wider test widths tried when delta does not prove the result, so that an
 * ill-conditioned input still gets a finite (if loose) proved bound: any width
 * is sound (proofs/certify.md, C-2), these are the certificate's own. */
static const double wider_widths[] = {0x1p-40, 0x1p-34, 0x1p-26};

static void no_bound(ffe_error_bound *b)
{
    b->certified = 0;
    b->tan_major = INFINITY;
    b->tan_minor = INFINITY;
    b->solid_angle = INFINITY;
}

/* The enclosures of lambda1 and lambda2 of the pass's result (C-2): the
 * solver's own where it made them, else around the candidates, at the
 * half-width delta, then at the wider widths. 1 if both are enclosed. */
static int enclose_both(const ffei_local_problem *p, const ffei_local_cone *lc, double t1,
                        double t2, double delta, double lo[2], double hi[2], unsigned *work)
{
    double roots[2] = {lc->mu1, lc->mu2}, candidate[2];
    for (int k = 0; k < 2; ++k) {
        lo[k] = lc->lambda_lo[k];
        hi[k] = lc->lambda_hi[k];
    }
    if (lc->enclosed[0] == 1 && lc->enclosed[1] == 1)
        return 1;
    if (!ffei_certificate_candidates(p, t1, t2, roots, candidate))
        return 0;
    ffei_secular_data s;
    ffei_secular_data_init(p, &s);
    for (int k = 0; k < 2; ++k) {
        if (lc->enclosed[k] == 1)
            continue;
        int found = ffei_enclose_eigenvalue(&s, candidate[k], k, delta, &lo[k], &hi[k], work);
        for (size_t i = 0; !found && i < sizeof wider_widths / sizeof wider_widths[0]; ++i)
            if (wider_widths[i] > delta)
                found = ffei_enclose_eigenvalue(&s, candidate[k], k, wider_widths[i], &lo[k],
                                                &hi[k], work);
        if (!found)
            return 0;
    }
    return 1;
}

/* One pass: solve with the solver's half-width solver_delta (0: the default
 * evaluation), compute the solid angle if wanted, and prove the bound with
 * test half-width test_delta. Returns 2 if every selected bound is <= tol,
 * 1 if they are proved but not all within tol, 0 if not proved; *shortcut = 1
 * if the values are not the default evaluation's. */
static int tol_pass(const double center[3], const double axis_x[3], const double axis_y[3],
                    double len_x, double len_y, unsigned want, double solver_delta,
                    double test_delta, double tol, ffe_cone *cone, ffe_error_bound *b,
                    unsigned *work, int *shortcut)
{
    unsigned inner = (want | FFE_WANT_TANGENTS) & ~(unsigned)FFE_WANT_SOLID_ANGLE;
    ffei_local_problem p;
    ffei_local_cone lc;
    int has_local = ffei_robust_local_tol(center, axis_x, axis_y, len_x, len_y, inner,
                                          solver_delta, cone, &p, &lc);
    *shortcut = has_local && lc.shortcut;
    if (has_local)
        *work += lc.work;
    double omega_error = INFINITY; /* set by the kernel for the finite cones (W-8) */
    if (want & FFE_WANT_SOLID_ANGLE)
        cone->solid_angle = ffei_kind_solid_angle(cone->kind, cone->tan_major, cone->tan_minor,
                                                  &omega_error);
    no_bound(b);
    if (cone->kind == FFE_KIND_POINT && len_x == 0.0 && len_y == 0.0) {
        /* both half-lengths zero as given: the exact cone is the point, its
         * tangents and solid angle exactly 0 (S-12b) */
        b->certified = 1;
        b->tan_major = b->tan_minor = b->solid_angle = 0.0;
        return 2;
    }
    /* C-7: the finite cones off the plane, with both half-lengths positive as given */
    if (!has_local || !(cone->kind == FFE_KIND_GENERIC || cone->kind == FFE_KIND_CIRCULAR_CONE)
        || !(len_x > 0.0 && len_y > 0.0))
        return 0;
    double t1 = cone->tan_major, t2 = cone->tan_minor;
    if (!(t2 > 0.0) || !(t1 >= t2) || !(t1 < INFINITY))
        return 0;
    double lo[2], hi[2], e_major, e_minor, mu[2] = {lc.mu1, lc.mu2};
    if (!enclose_both(&p, &lc, t1, t2, test_delta, lo, hi, work))
        return 0;
    /* C-11 where the tangents are the S-3 formulas at the roots, else C-4 */
    if (!(lc.from_roots && ffei_tangent_bounds_at_roots(&p, mu, lo, hi, &e_major, &e_minor))
        && !ffei_tangent_bounds(&p, t1, t2, lo, hi, &e_major, &e_minor))
        return 0;
    b->tan_major = e_major;
    b->tan_minor = e_minor;
    int ok = e_major <= tol && e_minor <= tol;
    if (want & FFE_WANT_SOLID_ANGLE) {
        b->solid_angle = ffei_solid_angle_bound(fmax(e_major, e_minor), omega_error);
        ok = ok && b->solid_angle <= tol;
    }
    b->certified = ok;
    return ok ? 2 : 1;
}

ffe_status ffei_front_facing_tol_work(const double center[3], const double axis_x[3],
                                      const double axis_y[3], double len_x, double len_y,
                                      unsigned want, double tol, ffe_cone *out,
                                      ffe_error_bound *bound, unsigned *work)
{
    ffe_status st = ffe_check_ellipse(center, axis_x, axis_y, len_x, len_y, NULL);
    if (st != FFE_OK)
        return st;
    if (!out || !bound)
        return FFE_ERR_NULL_POINTER;
    if ((want & ~FFE_WANT_ALL) || !(tol >= FFE_TOL_MIN && tol <= FFE_TOL_MAX))
        return FFE_ERR_BAD_OPTION;
    unsigned ignored = 0;
    if (!work)
        work = &ignored;
    double delta = FFE_TOL_ENCLOSURE_SHARE * tol;
    double test_delta = delta > FFE_TOL_MIN_DELTA ? delta : FFE_TOL_MIN_DELTA;
    ffe_cone cone;
    ffe_error_bound b;
    int proved = 0, shortcut = 1;
    if (delta >= FFE_TOL_MIN_DELTA)
        proved = tol_pass(center, axis_x, axis_y, len_x, len_y, want, delta, test_delta, tol,
                          &cone, &b, work, &shortcut);
    /* the default evaluation, proved at the same width, when the first pass
     * proved nothing (a proved bound above tol is kept: the default values,
     * proved at the same width, would not do better), unless that pass already
     * produced the default values (no root stopped early, no far field: the
     * same steps in the same order), and so their proof */
    if (proved == 0 && shortcut)
        (void)tol_pass(center, axis_x, axis_y, len_x, len_y, want, 0.0, test_delta, tol, &cone,
                       &b, work, &shortcut);
    /* every input was read: out may overlap them */
    out->kind = cone.kind;
    if (want & FFE_WANT_TANGENTS) {
        out->tan_major = cone.tan_major;
        out->tan_minor = cone.tan_minor;
    }
    if (want & FFE_WANT_SOLID_ANGLE)
        out->solid_angle = cone.solid_angle;
    for (int i = 0; i < 3; ++i) {
        if (want & FFE_WANT_DIR)
            out->dir[i] = cone.dir[i];
        if (want & FFE_WANT_AXES) {
            out->major[i] = cone.major[i];
            out->minor[i] = cone.minor[i];
        }
    }
    *bound = b;
    return FFE_OK;
}

ffe_status ffe_front_facing_tol(const double center[3], const double axis_x[3],
                                const double axis_y[3], double len_x, double len_y, unsigned want,
                                double tol, ffe_cone *out, ffe_error_bound *bound)
{
    return ffei_front_facing_tol_work(center, axis_x, axis_y, len_x, len_y, want, tol, out, bound,
                                      NULL);
}
