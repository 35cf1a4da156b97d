/* SPDX-License-Identifier: MIT */
/*
 * The sampler's lanes: the strip map of src/sample.c (strip_start,
 * strip_solve, strip_tail with Carlson's R_J of src/solid_angle.c,
 * strip_slope, strip_q, slab_direction, to_world) for LANES samples of one
 * cone at once. Included by src/batch_lanes.h (whose ISA layer it uses), so
 * once per ISA of src/batch_simd.c.
 *
 * Bit-identity with ffe_sample: every lane performs exactly the operations
 * of the scalar code, in the same order and with the same constants (the
 * expressions are the scalar ones, written on vectors); a branch becomes a
 * select or a per-lane mask; the loops run while any lane is in them, each
 * lane frozen where its scalar loop would have stopped. Per lane, by the
 * scalar function itself: cbrt of the start's edge branch, the R_C terms
 * outside the series (ffei_carlson_rc1). A sample whose w is 0 or 1 (u1 = 0
 * or 1/2: the tip and the center slab) leaves the lanes and is solved by
 * ffei_sample_direction, as is every sample of a cone without a series
 * (tan_major above about 4.5: the start is not in lanes). The inverse
 * (ffe_sample_inverse's strip case) likewise, for directions whose squared
 * norm is in vec3_normalize's fast range, in front and inside by the slack
 * test; the others, with their statuses, by ffe_sample_inverse. Each block names the scalar
 * function it transcribes; a change to one of those must be made here too
 * (tests/test_batch_simd.c compares every sample with ffe_sample, on every
 * available ISA, and fails on a changed operation).
 */

/* proofs/sampling.md SA-10: start_sincos of src/sample.c */
KINLINE void KN(vstart_sincos_)(vd x, vd *sin_x, vd *cos_x)
{
    const double *sc = ffei_start_sin_coef, *cc = ffei_start_cos_coef;
    vi upper = VGT(x, VS(0.25 * FFE_PI));
    vd y = VSEL(upper, 0.5 * FFE_PI - x, x), y2 = y * y;
    /* the indices of the coefficients of proofs/sampling.md SA-10 */
    vd sy = y * (sc[0] + y2 * (sc[1] + y2 * (sc[2] + y2 * (sc[3] + y2 * (sc[4] + y2 * (sc[5] + y2 * (sc[6] + y2 * sc[7])))))));
    vd cy = cc[0] + y2 * (cc[1] + y2 * (cc[2] + y2 * (cc[3] + y2 * (cc[4] + y2 * (cc[5] + y2 * (cc[6] + y2 * (cc[7] + y2 * cc[8])))))));
    *sin_x = VSEL(upper, cy, sy);
    *cos_x = VSEL(upper, sy, cy);
}

/* strip_cos2_chi of src/sample.c: (1 - sigma)(1 + sigma), sigma = min(X / a, 1) in *sigma */
KINLINE vd KN(vstrip_cos2_chi_)(const ffe_sampler *s, vd X, vd *sigma)
{
    vd r = X / s->tan_major;
    r = VSEL(VLT(r, VS(1.0)), r, VS(1.0));
    *sigma = r;
    return (1.0 - r) * (1.0 + r);
}

/* strip_q of src/sample.c: q = b cos(chi) cx */
KINLINE vd KN(vstrip_q_)(const ffe_sampler *s, vd X, vd cx)
{
    vd sigma;
    vd cos_chi = KSQRT(KN(vstrip_cos2_chi_)(s, X, &sigma));
    return s->tan_minor * cos_chi * cx;
}

/* strip_start of src/sample.c for a cone with a series (n > 0), w in (0, 1) */
KINLINE vd KN(vstrip_start_)(const ffe_sampler *s, vd w)
{
    double a = s->tan_major;
    int n = s->series_terms;
    const double *coef = s->series;
    double scale = s->series_scale, half_pi = 0.5 * FFE_PI;
    double a2 = a * a, b2 = s->tan_minor * s->tan_minor;
    /* proofs/sampling.md SA-10: T'(0) = -2 scale/sqrt(beta); the edge's cubic; 1.5 = 3/2 */
    vd center = (1.0 - w) * sqrt(s->beta) / (2.0 * scale);
    vd edge_arg = 1.5 * w * s->alpha * sqrt(s->alpha) / scale;
    vi at_center = VGT(w, VS(0.3));
    vd edge = center;
    for (int l = 0; l < LANES; ++l)
        if (!at_center[l])
            edge[l] = half_pi - cbrt(edge_arg[l]);
    vd chi = VSEL(at_center, center, edge);
    chi = VSEL(VGT(chi, VS(0.0)), VSEL(VLT(chi, VS(half_pi)), chi, VS(half_pi)), VS(0.0));
    vd X = VS(0.0);
    vi run = VEQ(w, w); /* every lane */
    for (int it = 0; it < FFE_SAMPLE_SERIES_MAX_STEPS && VANY(run); ++it) {
        vd sn, cs;
        KN(vstart_sincos_)(chi, &sn, &cs);
        vd c2t = (cs - sn) * (cs + sn), s2t = 2.0 * sn * cs;
        vd b1 = VS(0.0), b2k = VS(0.0); /* Clenshaw: sum_k coef[k] sin(k theta) = b1 sin(theta) */
        for (int k = n; k >= 1; --k) {
            vd bk = coef[k] + 2.0 * c2t * b1 - b2k;
            b2k = b1;
            b1 = bk;
        }
        vd T = (coef[0] * (FFE_PI - 2.0 * chi) - b1 * s2t) * scale;
        vd cs2 = cs * cs;
        /* slab_density */
        vd sin2 = sn * sn;
        vd e = 1.0 + a2 * sin2, g = e + b2 * cs2;
        vd f = cs2 / (e * KSQRT(g));
        vi flat = run & ~VGT(f, VS(0.0));
        X = VSEL(flat, a * sn, X);
        run &= ~flat;
        /* Halley's step: f'/f = -sin chi (2/cos chi + cos chi (2 a^2/e + (a^2 - b^2)/g)) (SA-10) */
        vd newton = (T - w) / (2.0 * f * scale);
        vd log_slope_cs = -sn * (2.0 + cs2 * (2.0 * a2 / e + (a2 - b2) / g)); /* (f'/f) cos chi */
        vd denominator = 1.0 + 0.5 * newton * log_slope_cs / cs;
        vd next = chi + VSEL(VGT(denominator, VS(0.5)), newton / denominator, newton);
        next = VSEL(VLT(next, VS(0.0)), VS(0.0), VSEL(VGT(next, VS(half_pi)), VS(half_pi), next));
        vd moved = next - chi;
        vd room = VSEL(VLT(next, half_pi - next), next, half_pi - next);
        vi done = run & VLE(VABS(moved), FFE_SAMPLE_SERIES_STEP * room);
        X = VSEL(done, a * (sn + cs * moved), X); /* sin(chi + moved), to within moved^2 */
        run &= ~done;
        chi = VSEL(run, next, chi);
    }
    if (VANY(run)) {
        vd sn, cs;
        KN(vstart_sincos_)(chi, &sn, &cs);
        X = VSEL(run, a * sn, X);
    }
    return X;
}

/* strip_tail of src/sample.c (with ffei_carlson_rj of src/solid_angle.c) on
 * the lanes of `lanes`; *steps: the duplication steps (0 where the tail is 0
 * without R_J), as doubles. */
KINLINE vd KN(vstrip_tail_)(const ffe_sampler *s, vd X, vi lanes, vd *steps)
{
    double a = s->tan_major, b = s->tan_minor;
    *steps = VS(0.0);
    vd sigma = X / a;
    vi in = lanes & VLT(sigma, VS(1.0));
    vd omega = s->alpha * ((sigma * sigma) / ((1.0 - sigma) * (1.0 + sigma)));
    in &= VLE(omega, VS(FFE_NORM2_SAFE_MAX));
    if (!VANY(in))
        return VS(0.0);
    /* ffei_carlson_rj(omega, alpha + omega, beta + omega, 1 + omega, a^2 b^2) */
    vd x = omega, y = s->alpha + omega, z = s->beta + omega, p = 1.0 + omega;
    double delta = (a * a) * (b * b);
    /* proofs/solid_angle.md W-5: Carlson's a0 */
    vd a0 = (x + y + z + 2.0 * p) / 5.0;
    vd am = a0;
    vd dev = VMAX2(VMAX2(VABS(a0 - x), VABS(a0 - y)), VMAX2(VABS(a0 - z), VABS(a0 - p)));
    vd x0 = x, y0 = y, z0 = z;
    vd sum = VS(0.0), scale = VS(1.0), m = VS(0.0);
    vi run = in;
    for (int k = 0; k < FFE_CARLSON_MAX_STEPS; ++k) {
        run &= ~VLE(scale * dev, FFE_RJ_DEVIATION_BOUND * VABS(am));
        if (!VANY(run))
            break;
        vd sx = KSQRT(x), sy = KSQRT(y), sz = KSQRT(z), sp = KSQRT(p);
        vd lambda = sx * sy + sx * sz + sy * sz;
        vd d = (sp + sx) * (sp + sy) * (sp + sz);
        vd e = (scale * scale * scale) * delta / (d * d);
        /* ffei_carlson_rc1: the series in lanes, the rest per lane */
        vd rc = FFEI_CARLSON_RC1_SERIES(e);
        vi series = VLT(VABS(e), VS(FFE_RC_SERIES_THRESHOLD));
        if (VANY(run & ~series))
            for (int l = 0; l < LANES; ++l)
                if (run[l] && !series[l])
                    rc[l] = ffei_carlson_rc1(e[l]);
        sum = VSEL(run, sum + scale * rc / d, sum);
        am = VSEL(run, 0.25 * (am + lambda), am);
        x = VSEL(run, 0.25 * (x + lambda), x);
        y = VSEL(run, 0.25 * (y + lambda), y);
        z = VSEL(run, 0.25 * (z + lambda), z);
        p = VSEL(run, 0.25 * (p + lambda), p);
        scale = VSEL(run, scale * 0.25, scale);
        m = VSEL(run, m + 1.0, m);
    }
    *steps = VSEL(in, m, VS(0.0));
    vd inv = scale / am;
    vd Xd = (a0 - x0) * inv, Yd = (a0 - y0) * inv, Zd = (a0 - z0) * inv;
    vd series;
    FFEI_CARLSON_RJ_SERIES(vd, Xd, Yd, Zd, series);
    vd rj = scale * series / (am * KSQRT(am)) + 6.0 * sum;
    return VSEL(in, rj / s->rj_center, VS(0.0));
}

/* local_residual_bound of src/sample.c (SA-5b), the same operations in the same order */
KINLINE vd KN(vlocal_residual_bound_)(const ffe_sampler *s, vd X, vd next, vd r, vd slope, vd den)
{
    double a = s->tan_major, b = s->tan_minor;
    vi below = VLT(next, X);
    vd x1 = VSEL(below, next, X), x2 = VSEL(below, X, next), step = x2 - x1;
    vd edge = x2 / (a - x2);
    /* proofs/sampling.md SA-5b: the slope's relative bound, used up to 2^-20 */
    vd slope_rel = (s->rj_center_error + (edge + FFE_SAMPLE_SLOPE_ROUNDINGS) * FFE_UNIT_ROUNDOFF) * (1.0 + 0x1p-19);
    double rr = b / a, k = (1.0 - rr) * (1.0 + rr);
    vd rest = VSEL(VLT(x2, VS(0.5)), x2 * (2.0 + k), VS(1.0 + 0.5 * k)); /* proofs/sampling.md SA-5b */
    vd curv = (x2 / ((a - x2) * (a + x2)) + rest) * (1.0 + 0x1p-40); /* proofs/sampling.md SA-5b */
    vi usable = VLT(x2, VS(a)) & VLE(slope_rel, VS(0x1p-20)) & VLT(curv * step, VS(0.5)); /* proofs/sampling.md SA-5b */
    vd linear = 2.0 * VABS(r) * (VABS(den - 1.0) + slope_rel);
    vd quadratic = slope * (1.0 + slope_rel) * curv * step * step;
    return VSEL(usable, (linear + quadratic) * (1.0 + 0x1p-40), VS(INFINITY)); /* proofs/sampling.md SA-5b */
}

/* strip_solve of src/sample.c for w in (0, 1), the cone with a series */
KINLINE vd KN(vstrip_solve_)(const ffe_sampler *s, vd w)
{
    double a = s->tan_major, b = s->tan_minor;
    vd lo = VS(0.0), hi = VS(a); /* T(lo) = 1 > w > 0 = T(hi) */
    double center_error = s->rj_center_error;
    vd X = KN(vstrip_start_)(s, w);
    X = VSEL(VGT(X, lo) & VLT(X, hi), X, 0.5 * (lo + hi));
    vd best = X, best_r = VS(INFINITY), last_step = VS(INFINITY);
    vi act = VEQ(w, w);
    for (int it = 0; it < FFE_SAMPLE_MAX_STEPS && VANY(act); ++it) {
        vd steps;
        vd T = KN(vstrip_tail_)(s, X, act, &steps);
        vd r = T - w;
        vi better = act & VLT(VABS(r), best_r);
        best = VSEL(better, X, best);
        best_r = VSEL(better, VABS(r), best_r);
        act &= ~VEQ(r, VS(0.0));
        /* rj_error(steps) of src/sample.c (proofs/solid_angle.md W-8) */
        vd rj_err = ((double)FFE_CARLSON_ERROR_PER_STEP * steps + (double)FFE_CARLSON_ERROR_BASE) * FFE_UNIT_ROUNDOFF
                    + FFE_CARLSON_ERROR_TAIL;
        vd noise = (rj_err + center_error + FFE_SAMPLE_TAIL_ROUNDINGS * FFE_UNIT_ROUNDOFF) * T
                   + FFE_UNIT_ROUNDOFF * w;
        vi above = VGT(r, noise);
        lo = VSEL(act & above, X, lo);
        hi = VSEL(act & ~above & VLT(r, -noise), X, hi);
        /* strip_slope */
        vd sigma;
        vd cos2_chi = KN(vstrip_cos2_chi_)(s, X, &sigma);
        double rr = b / a;
        vd e = 1.0 + X * X, g = e + (b * b) * cos2_chi;
        vd curvature = -(sigma / a) / cos2_chi - 2.0 * X / e - X * ((1.0 - rr) * (1.0 + rr)) / g;
        vd slope = 3.0 * KSQRT(cos2_chi) / (a * s->rj_center * e * KSQRT(g));
        vd newton = r / slope;
        vd denominator = 1.0 + 0.5 * newton * curvature;
        vi halley = VGT(denominator, VS(0.5));
        vd next = X + VSEL(halley, newton / denominator, newton);
        vi bisected = ~(VGT(next, lo) & VLT(next, hi));
        next = VSEL(bisected, 0.5 * (lo + hi), next);
        vd step = VABS(next - X);
        act &= ~(VLE(step, FFE_SAMPLE_STEP_RATIO * X) | (VLE(VABS(r), noise) & VGT(step, 0.5 * last_step)));
        vi local = act & ~bisected & VLE(step, FFE_SAMPLE_LOCAL_STEP * X)
                   & VLE(KN(vlocal_residual_bound_)(s, X, next, r, slope, VSEL(halley, denominator, VS(1.0))),
                         FFE_SAMPLE_LOCAL_RESIDUAL * w);
        best = VSEL(local, next, best);
        act &= ~local;
        last_step = VSEL(act, step, last_step);
        X = VSEL(act, next, X);
    }
    return best;
}

/* LANES samples (u + 2 l, dirs + 3 l for lane l) of a strip-map sampler with
 * a series: sample_local's MAP_STRIP case, then to_world. Returns how many
 * lanes were finished by ffei_sample_direction (w = 0 or 1). */
static KTARGET int KN(sample_strip_group_)(const ffe_sampler *s, const double *u, double *dirs)
{
    vd u1, u2;
    for (int l = 0; l < LANES; ++l) {
        u1[l] = u[2 * l];
        u2[l] = u[2 * l + 1];
    }
    vi lower = VLT(u1, VS(0.5));
    vd w = VSEL(lower, 2.0 * u1, 2.0 * (1.0 - u1));
    vi inside = VGT(w, VS(0.0)) & VLT(w, VS(1.0));
    int left = 0;
    if (VANY(~inside)) {
        for (int l = 0; l < LANES; ++l)
            if (!inside[l]) {
                ffei_sample_direction(s, u1[l], u2[l], dirs + 3 * l);
                ++left;
            }
        if (left == LANES)
            return left;
        /* the others solve at a harmless w (their results are not written) */
        w = VSEL(inside, w, VS(0.5));
    }
    vd X = KN(vstrip_solve_)(s, w);
    /* cos(xi) and sin(xi) of X = tan(xi), algebraically */
    vd cx = 1.0 / KSQRT(1.0 + X * X), sx = X * cx;
    vd q = KN(vstrip_q_)(s, X, cx); /* w > 0 here */
    /* slab_direction */
    vd sxs = VSEL(lower, -sx, sx);
    vd q2 = q * q;
    vd sg = (2.0 * u2 - 1.0) * (q / KSQRT(1.0 + q2));
    vd cg = KSQRT((4.0 * u2 * (1.0 - u2) * q2 + 1.0) / (1.0 + q2));
    vd d0 = sxs * cg, d1 = sg, d2 = cx * cg;
    /* to_world */
    vd o[3];
    for (int i = 0; i < 3; ++i)
        o[i] = d0 * s->major[i] + d1 * s->minor[i] + d2 * s->dir[i];
    for (int l = 0; l < LANES; ++l)
        if (inside[l])
            for (int i = 0; i < 3; ++i)
                dirs[3 * l + i] = o[i][l];
    return left;
}

/* n samples: the strip map with a series in groups of LANES, the rest (and
 * every other map) by ffei_sample_direction. */
static KTARGET void KN(sample_batch_)(const ffe_sampler *s, size_t n, const double *u, double *dirs,
                                      size_t *lanes_left)
{
    size_t i = 0, left = 0;
    if (s->map == FFEI_SAMPLE_MAP_STRIP && s->series_terms > 0)
        for (; i + LANES <= n; i += LANES)
            left += (size_t)KN(sample_strip_group_)(s, u + 2 * i, dirs + 3 * i);
    for (; i < n; ++i)
        ffei_sample_direction(s, u[2 * i], u[2 * i + 1], dirs + 3 * i);
    if (lanes_left)
        *lanes_left += left;
}

/* LANES inverses (dirs + 3 l -> u + 2 l, item_status[l]) of a strip-map
 * sampler with a series: ffe_sample_inverse's strip case for directions
 * whose squared norm is in vec3_normalize's fast range, strictly in front
 * (dz > 0) and inside the cone by its slack test; the others (and their
 * statuses) by ffe_sample_inverse. Returns how many lanes ffe_sample_inverse
 * finished. */
static KTARGET int KN(inverse_strip_group_)(const ffe_sampler *s, const double *dirs, double *u,
                                            ffe_status *item_status)
{
    double a = s->tan_major, b = s->tan_minor;
    vd v[3];
    for (int l = 0; l < LANES; ++l)
        for (int i = 0; i < 3; ++i)
            v[i][l] = dirs[3 * l + i];
    /* vec3_normalize's common case */
    vd n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    vi ok = VGE(n2, VS(FFE_NORM2_SAFE_MIN)) & VLE(n2, VS(FFE_NORM2_SAFE_MAX));
    vd in = 1.0 / KSQRT(VSEL(ok, n2, VS(1.0)));
    for (int i = 0; i < 3; ++i)
        v[i] *= in;
    /* vec3_dot with the frame */
    vd dx = v[0] * s->major[0] + v[1] * s->major[1] + v[2] * s->major[2];
    vd dy = v[0] * s->minor[0] + v[1] * s->minor[1] + v[2] * s->minor[2];
    vd dz = v[0] * s->dir[0] + v[1] * s->dir[1] + v[2] * s->dir[2];
    ok &= VGT(dz, VS(0.0));
    vd dzs = VSEL(ok, dz, VS(1.0));
    vd X = VABS(dx) / dzs, y = dy / dzs;
    vd rho = X; /* hypot(X / a, y / b), per lane (libm's hypot) */
    for (int l = 0; l < LANES; ++l)
        rho[l] = ok[l] ? hypot(X[l] / a, y[l] / b) : 0.0;
    double slack = FFE_SAMPLE_INSIDE_SLACK;
    ok &= VLE(rho, 1.0 + slack * (1.0 + (1.0 + X * X + y * y) / b));
    int left = 0;
    for (int l = 0; l < LANES; ++l)
        if (!ok[l]) {
            item_status[l] = ffe_sample_inverse(s, dirs + 3 * l, u + 2 * l);
            ++left;
        }
    if (left == LANES)
        return left;
    X = VSEL(ok, X, VS(0.0));
    vd steps;
    vd T = KN(vstrip_tail_)(s, X, ok, &steps);
    vd u1 = VSEL(VLT(dx, VS(0.0)), 0.5 * T, 1.0 - 0.5 * T);
    vd q = KN(vstrip_q_)(s, X, dzs / KSQRT(dx * dx + dzs * dzs));
    /* slab_u2 */
    vd sin_edge = q / KSQRT(1.0 + q * q);
    vd u2 = VSEL(VGT(sin_edge, VS(0.0)), 0.5 * (1.0 + dy / sin_edge), VS(0.5));
    /* clamp_unit */
    const double below = 1.0 - FFE_UNIT_ROUNDOFF;
    for (int l = 0; l < LANES; ++l)
        if (ok[l]) {
            double w1 = u1[l], w2 = u2[l];
            u[2 * l] = w1 > 0.0 ? fmin(w1, below) : 0.0;
            u[2 * l + 1] = w2 > 0.0 ? fmin(w2, below) : 0.0;
            item_status[l] = FFE_OK;
        }
    return left;
}

/* n inverses: the strip map with a series in groups of LANES, the rest by
 * ffe_sample_inverse. */
static KTARGET void KN(inverse_batch_)(const ffe_sampler *s, size_t n, const double *dirs, double *u,
                                       ffe_status *item_status, size_t *lanes_left)
{
    size_t i = 0, left = 0;
    if (s->map == FFEI_SAMPLE_MAP_STRIP && s->series_terms > 0)
        for (; i + LANES <= n; i += LANES)
            left += (size_t)KN(inverse_strip_group_)(s, dirs + 3 * i, u + 2 * i, item_status + i);
    for (; i < n; ++i)
        item_status[i] = ffe_sample_inverse(s, dirs + 3 * i, u + 2 * i);
    if (lanes_left)
        *lanes_left += left;
}
