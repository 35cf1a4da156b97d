/* SPDX-License-Identifier: MIT */
/*
 * libFuzzer harness: arbitrary bytes, read as doubles, fed to every public
 * entry. Asserts: no crash or sanitizer report, and every result is an error
 * status (output untouched) or finite where the kind says so and consistent:
 * unit orthonormal right-handed directions, tan_major >= tan_minor >= 0,
 * 0 <= solid angle <= 2 pi, values matching the kind (README, "Kinds").
 *
 *   make fuzz                 bounded run (FUZZ_SECONDS, default 60)
 *   make fuzz FUZZ_SECONDS=3600   a longer run
 *
 * The first byte selects how the doubles are used: raw (mostly rejected),
 * axes made orthonormal (to reach the solver), conjugate diameters, or the
 * cone solid angle; its upper bits choose the output flags, the culling
 * threshold and the thread count with which ffe_front_facing_want, the
 * bounds and the batch entry are compared against ffe_front_facing; the
 * robust result's sampler (check_sampler) and the tolerance entry against
 * the bounded one (their proved bounds) are checked too. The corpus in tests/fuzz/corpus seeds it.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ffe.h"
#include "../same_cone.h"
#ifdef FFE_FUZZ_EXACT
#include "ffe_exact.h"
#endif

static const double TWO_PI = 6.283185307179586476925;

static void fail(const char *what, const ffe_cone *c)
{
    fprintf(stderr, "inconsistent result: %s\n", what);
    if (c)
        fprintf(stderr, "kind %s tan %a %a omega %a dir %a %a %a\n", ffe_kind_name(c->kind),
                c->tan_major, c->tan_minor, c->solid_angle, c->dir[0], c->dir[1], c->dir[2]);
    abort();
}

static double dot(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void check_cone(const ffe_cone *c)
{
    const double tol = 1e-12;
    for (int i = 0; i < 3; ++i)
        if (!isfinite(c->dir[i]) || !isfinite(c->major[i]) || !isfinite(c->minor[i]))
            fail("non-finite direction", c);
    if (fabs(dot(c->dir, c->dir) - 1) > tol || fabs(dot(c->major, c->major) - 1) > tol
        || fabs(dot(c->minor, c->minor) - 1) > tol)
        fail("directions not unit", c);
    if (fabs(dot(c->dir, c->major)) > tol || fabs(dot(c->dir, c->minor)) > tol
        || fabs(dot(c->major, c->minor)) > tol)
        fail("directions not orthogonal", c);
    double cr[3] = {c->dir[1] * c->major[2] - c->dir[2] * c->major[1],
                    c->dir[2] * c->major[0] - c->dir[0] * c->major[2],
                    c->dir[0] * c->major[1] - c->dir[1] * c->major[0]};
    if (fabs(cr[0] - c->minor[0]) > tol || fabs(cr[1] - c->minor[1]) > tol || fabs(cr[2] - c->minor[2]) > tol)
        fail("not right-handed", c);
    if (isnan(c->tan_major) || isnan(c->tan_minor) || !(c->tan_minor >= 0) || c->tan_minor > c->tan_major)
        fail("tangents out of order", c);
    if (!(c->solid_angle >= 0 && c->solid_angle <= TWO_PI))
        fail("solid angle out of range", c);
    switch (c->kind) {
    case FFE_KIND_GENERIC:
    case FFE_KIND_CIRCULAR_CONE:
        if (!isfinite(c->tan_major))
            fail("infinite tangent for a finite kind", c);
        if (c->kind == FFE_KIND_CIRCULAR_CONE && c->tan_major != c->tan_minor)
            fail("circular cone with unequal tangents", c);
        /* generic: distinct tangents, or both rounded to 0 below the underflow */
        if (c->kind == FFE_KIND_GENERIC && !(c->tan_major > c->tan_minor || c->tan_major == 0))
            fail("generic cone with equal tangents", c);
        break;
    case FFE_KIND_EDGE_ON:
    case FFE_KIND_SEGMENT:
        if (c->tan_minor != 0 || c->solid_angle != 0)
            fail("flat kind with area", c);
        break;
    case FFE_KIND_OBSERVER_INSIDE:
        if (!isinf(c->tan_major) || !isinf(c->tan_minor) || c->solid_angle != TWO_PI)
            fail("observer_inside values", c);
        break;
    case FFE_KIND_OBSERVER_ON_RIM:
        if (!isinf(c->tan_major) || c->tan_minor != 1 || fabs(c->solid_angle - 3.141592653589793) > 1e-15)
            fail("observer_on_rim values", c);
        break;
    case FFE_KIND_POINT:
        if (c->tan_major != 0 || c->solid_angle != 0)
            fail("point values", c);
        break;
    default:
        fail("unknown kind", c);
    }
}

/* Make (u, v) orthonormal by Gram-Schmidt when possible; returns 0 if not. */
static int orthonormalize(double *u, double *v)
{
    double nu = sqrt(dot(u, u));
    if (!(nu > 0) || !isfinite(nu)) return 0;
    for (int i = 0; i < 3; ++i) u[i] /= nu;
    double d = dot(u, v);
    for (int i = 0; i < 3; ++i) v[i] -= d * u[i];
    double nv = sqrt(dot(v, v));
    if (!(nv > 0) || !isfinite(nv)) return 0;
    for (int i = 0; i < 3; ++i) v[i] /= nv;
    return 1;
}

#ifdef FFE_FUZZ_EXACT

/* The exact path on the same input (make fuzz-exact; at most 512 bits):
 * the same status as the float path's checks, kind of classify equal to that
 * of front_facing, enclosures ordered around the values, values in range;
 * and the correctly rounded entry bit-equal to it (the differential target of
 * issue 20). */
static void check_exact(const double *c, const double *u, const double *v, double lx, double ly,
                        ffe_status float_status)
{
    ffe_exact_classification k;
    ffe_exact_cone e;
    ffe_status sk = ffe_exact_classify(c, u, v, lx, ly, &k);
    ffe_status se = ffe_exact_front_facing(c, u, v, lx, ly, 512, &e);
    if (sk != float_status && sk != FFE_ERR_EXACT_LIMIT)
        fail("exact classify status differs from the float path's", NULL);
    if (se != float_status && se != FFE_ERR_EXACT_LIMIT)
        fail("exact front_facing status differs", NULL);
    if (sk != FFE_OK || se != FFE_OK)
        return;
    if (e.kind != k.kind || k.stage < 1 || k.stage > 2)
        fail("exact kinds or stage inconsistent", NULL);
    if (!(e.tan_major_lo <= e.tan_major && e.tan_major <= e.tan_major_hi)
        || !(e.tan_minor_lo <= e.tan_minor && e.tan_minor <= e.tan_minor_hi)
        || !(e.solid_angle_lo <= e.solid_angle && e.solid_angle <= e.solid_angle_hi))
        fail("exact enclosure does not contain its value", NULL);
    if (!(e.tan_minor >= 0 && e.tan_minor <= e.tan_major) || !(e.solid_angle >= 0 && e.solid_angle <= TWO_PI + 1e-15))
        fail("exact values out of range", NULL);
    /* the correctly rounded entry (its stages (b) and (c), proofs/cr.md)
     * against the exact path, bit for bit: correctly rounded values are
     * unique, so where both decided they agree whatever the precision */
    ffe_cone r;
    ffe_cr_info info;
    ffe_status sr = ffe_front_facing_correctly_rounded(c, u, v, lx, ly, &r, &info);
    if (sr != float_status && sr != FFE_ERR_EXACT_LIMIT)
        fail("correctly rounded status differs", NULL);
    if (sr != FFE_OK)
        return;
    if (r.kind != e.kind || memcmp(&r.tan_major, &e.tan_major, sizeof r.tan_major) != 0 ||
        memcmp(&r.tan_minor, &e.tan_minor, sizeof r.tan_minor) != 0 ||
        memcmp(&r.solid_angle, &e.solid_angle, sizeof r.solid_angle) != 0)
        fail("correctly rounded values differ from the exact path's", &r);
    if (info.directions >= 1 && e.directions >= 1 && memcmp(r.dir, e.dir, sizeof r.dir) != 0)
        fail("correctly rounded dir differs from the exact path's", &r);
    if (info.directions >= 2 && e.directions >= 2 &&
        (memcmp(r.major, e.major, sizeof r.major) != 0 || memcmp(r.minor, e.minor, sizeof r.minor) != 0))
        fail("correctly rounded major or minor differs from the exact path's", &r);
}
#endif

/* The output flags, the bounds and the batch entry against the full result
 * `full` (status st) of ffe_front_facing on the same input. */
static void check_variants(unsigned mode, const double *c, const double *u, const double *v,
                           double lx, double ly, ffe_status st, const ffe_cone *full)
{
    unsigned want = mode & FFE_WANT_ALL;
    ffe_cone part, sentinel;
    memset(&part, 0x5a, sizeof part);
    sentinel = part;
    if (ffe_front_facing_want(c, u, v, lx, ly, want, &part) != st)
        fail("ffe_front_facing_want status differs", NULL);
    if (st == FFE_OK) {
        if (part.kind != full->kind)
            fail("want: kind differs", &part);
        int tangents = (want & FFE_WANT_TANGENTS) != 0, sa = (want & FFE_WANT_SOLID_ANGLE) != 0;
        int dir = (want & FFE_WANT_DIR) != 0, axes = (want & FFE_WANT_AXES) != 0;
        const ffe_cone *t = tangents ? full : &sentinel, *s = sa ? full : &sentinel;
        const ffe_cone *d = dir ? full : &sentinel, *a = axes ? full : &sentinel;
        if (memcmp(&part.tan_major, &t->tan_major, sizeof(double)) || memcmp(&part.tan_minor, &t->tan_minor, sizeof(double))
            || memcmp(&part.solid_angle, &s->solid_angle, sizeof(double)) || memcmp(part.dir, d->dir, sizeof part.dir)
            || memcmp(part.major, a->major, sizeof part.major) || memcmp(part.minor, a->minor, sizeof part.minor))
            fail("want: selected fields differ or others written", &part);
    } else if (memcmp(&part, &sentinel, sizeof part) != 0) {
        fail("want: output written on error", NULL);
    }
    double lo = -1, hi = -1;
    if (ffe_solid_angle_bounds(c, u, v, lx, ly, &lo, &hi) != st)
        fail("bounds status differs", NULL);
    if (st == FFE_OK) {
        double om = full->solid_angle;
        if (!(lo >= 0 && lo <= hi && hi <= 0x1.921fb54442d19p+2))
            fail("bounds out of order", full);
        /* the robust value is accurate in the documented range (README,
         * "Range": half-lengths down to about 1e-60 of the distance); outside
         * it only consistency is asserted */
        double far = fmax(fmax(fabs(c[0]), fabs(c[1])), fmax(fabs(c[2]), fmax(lx, ly)));
        int in_range = fmin(lx, ly) >= 0x1p-190 * far;
        /* the bounds are for the ellipse as given, the robust path takes the
         * axes as orthonormal: a deviation dev moves its value by O(dev) */
        double dev = fmax(fmax(fabs(dot(u, u) - 1), fabs(dot(v, v) - 1)), fabs(dot(u, v)));
        double tol = 1e-9 + 16 * dev;
        if (in_range && !(lo <= om * (1 + tol) + 0x1p-200 && hi >= om * (1 - tol)))
            fail("bounds exclude the solid angle", full);
    }
    /* the bounded entry: same status, the robust values bit for bit, and a
     * certificate only for the generic kind with finite positive bounds */
    ffe_cone bc;
    ffe_error_bound bnd;
    if (ffe_front_facing_bounded(c, u, v, lx, ly, &bc, &bnd) != st)
        fail("bounded status differs", NULL);
    if (st == FFE_OK) {
        if (!same_selected(&bc, full, FFE_WANT_ALL))
            fail("bounded: values differ from the robust path", &bc);
        if (bnd.certified) {
            if (bc.kind != FFE_KIND_GENERIC || !(bnd.tan_major > 0 && bnd.tan_major < 0x1p-10)
                || !(bnd.tan_minor > 0 && bnd.tan_minor < 0x1p-10)
                || !(bnd.solid_angle > 0 && bnd.solid_angle < 0x1p-8))
                fail("bounded: certificate out of range", &bc);
        } else if (!isinf(bnd.tan_major) || !isinf(bnd.solid_angle)) {
            fail("bounded: uncertified bounds must be inf", &bc);
        }
    }
    /* the tolerance entry: same status; the same kind (generic and circular
     * are told apart by its own tangents); certified bounds at most tol; and
     * where it and the bounded entry both prove bounds, their values agree
     * within the sum of the two (each is within its bound of the exact value) */
    double tol_v = ldexp(1.0, -3 - (int)(mode % 50));
    ffe_cone tc;
    ffe_error_bound tb;
    if (ffe_front_facing_tol(c, u, v, lx, ly, FFE_WANT_ALL, tol_v, &tc, &tb) != st)
        fail("tol: status differs", NULL);
    if (st == FFE_OK) {
        int round_kinds = (tc.kind == FFE_KIND_GENERIC || tc.kind == FFE_KIND_CIRCULAR_CONE)
                          && (full->kind == FFE_KIND_GENERIC || full->kind == FFE_KIND_CIRCULAR_CONE);
        if (tc.kind != full->kind && !round_kinds)
            fail("tol: kind differs", &tc);
        if (tb.certified && !(tb.tan_major <= tol_v && tb.tan_minor <= tol_v && tb.solid_angle <= tol_v))
            fail("tol: certified bound above tol", &tc);
        if (tb.certified && bnd.certified) {
            const double got[3] = {tc.tan_major, tc.tan_minor, tc.solid_angle};
            const double ref[3] = {bc.tan_major, bc.tan_minor, bc.solid_angle};
            const double b1[3] = {tb.tan_major, tb.tan_minor, tb.solid_angle};
            const double b2[3] = {bnd.tan_major, bnd.tan_minor, bnd.solid_angle};
            for (int k = 0; k < 3; ++k)
                if (!(fabs(got[k] - ref[k]) <= (b1[k] + b2[k]) * ref[k] / (1 - b2[k]) * (1 + 0x1p-40) + 0x1p-1070))
                    fail("tol: values and the bounded entry's disagree beyond their proved bounds", &tc);
        }
    }
    ffe_batch_options opt = {want, (mode & 0x10) ? hi * (mode & 0x20 ? 1.5 : 0.5) : 0.0,
                             (mode & 0x40) ? 2 : 1};
    if (!(opt.min_solid_angle >= 0))
        opt.min_solid_angle = 0;
    double cs[9], us[9], vs[9], lxs[3] = {lx, lx, lx}, lys[3] = {ly, ly, ly};
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) { cs[3 * k + i] = c[i]; us[3 * k + i] = u[i]; vs[3 * k + i] = v[i]; }
    ffe_cone out[3];
    ffe_status ist[3];
    memset(out, 0x5a, sizeof out);
    if (ffe_front_facing_batch(3, cs, us, vs, lxs, lys, &opt, out, ist) != FFE_OK)
        fail("batch call failed", NULL);
    for (int k = 0; k < 3; ++k) {
        if (ist[k] == FFE_CULLED) {
            if (!(st == FFE_OK && hi < opt.min_solid_angle) || memcmp(&out[k], &sentinel, sizeof out[k]))
                fail("batch: culled wrongly or written", NULL);
        } else if (ist[k] != st || (st == FFE_OK && memcmp(&out[k], &part, sizeof part))) {
            fail("batch differs from the single call", &out[k]);
        }
    }
}

/* The sampler of a cone the robust path returned (src/sample.c): init
 * refuses exactly the flat kinds and tangents outside its documented range;
 * a sample at (u1, u2) in [0,1)^2 is a finite unit vector inside the cone,
 * and the inverse accepts it and returns u in [0,1)^2; u outside the range is
 * refused with nothing written. u1, u2 are the input's own doubles. */
static void check_sampler(const ffe_cone *c, double u1, double u2)
{
    ffe_sampler s;
    ffe_status st = ffe_sampler_init(c, &s);
    int flat = c->kind == FFE_KIND_EDGE_ON || c->kind == FFE_KIND_SEGMENT || c->kind == FFE_KIND_POINT;
    int finite_cone = c->kind == FFE_KIND_GENERIC || c->kind == FFE_KIND_CIRCULAR_CONE;
    int in_range = !finite_cone || (c->tan_major >= 0x1p-960 && c->tan_major <= 0x1p+250 && c->tan_minor > 0);
    if (flat ? st != FFE_ERR_ZERO_SOLID_ANGLE : (in_range ? st != FFE_OK : st != FFE_ERR_BAD_CONE))
        fail("ffe_sampler_init: unexpected status", c);
    if (st != FFE_OK)
        return;
    double d[3] = {7, 7, 7};
    int u_ok = u1 >= 0 && u1 < 1 && u2 >= 0 && u2 < 1;
    st = ffe_sample(&s, u1, u2, d);
    if (!u_ok) {
        if (st != FFE_ERR_SAMPLE_RANGE || d[0] != 7 || d[1] != 7 || d[2] != 7)
            fail("ffe_sample: u outside [0,1) not refused cleanly", c);
        /* the fractional parts, to reach the map */
        u1 = isfinite(u1) ? fabs(u1) - floor(fabs(u1)) : 0.5;
        u2 = isfinite(u2) ? fabs(u2) - floor(fabs(u2)) : 0.5;
        st = ffe_sample(&s, u1, u2, d);
    }
    if (st != FFE_OK)
        fail("ffe_sample refused u in [0,1)", c);
    if (!isfinite(d[0]) || !isfinite(d[1]) || !isfinite(d[2]) || fabs(dot(d, d) - 1) > 1e-12)
        fail("ffe_sample: not a finite unit vector", c);
    if (finite_cone) {
        /* inside, homogeneously ((x/a)^2 + (y/b)^2 <= z^2, no division by z, no
         * squares of x/a, y/b), within the world-frame vector's rounding E = 1e-12
         * per component */
        const double E = 1e-12;
        double z = dot(d, s.dir), x = fabs(dot(d, s.major)), y = fabs(dot(d, s.minor));
        double zu = z + E, sa = fmax(x - E, 0) / (s.tan_major * zu);
        double room = sa < 1 ? s.tan_minor * zu * sqrt((1 - sa) * (1 + sa)) : 0;
        if (!(z >= -E) || !(x <= s.tan_major * zu + E) || !(y <= room + E)) {
            fprintf(stderr, "u %a %a: x %a y %a z %a (room %a)\n", u1, u2, x, y, z, room);
            fail("ffe_sample: outside the cone", c);
        }
    }
    double back[2] = {-1, -1};
    if (ffe_sample_inverse(&s, d, back) != FFE_OK || !(back[0] >= 0 && back[0] < 1 && back[1] >= 0 && back[1] < 1))
        fail("ffe_sample_inverse refused its own sample", c);
    /* the batch (its lanes, src/sample_lanes.h) is ffe_sample bit for bit: this
     * u in each lane position of a group of 8, among derived u */
    double ub[2 * 9], db[3 * 9], ds[3];
    for (int k = 0; k < 9; ++k) {
        ub[2 * k] = k % 3 == 0 ? u1 : k % 3 == 1 ? 0.5 * u1 : 1.0 - 0.5 * (1.0 - u1);
        ub[2 * k + 1] = k % 2 ? u2 : 1.0 - 0.5 * (1.0 - u2);
        ub[2 * k] = ub[2 * k] < 1.0 ? ub[2 * k] : 0.0;
        ub[2 * k + 1] = ub[2 * k + 1] < 1.0 ? ub[2 * k + 1] : 0.0;
    }
    if (ffe_sample_batch(&s, 9, ub, db) != FFE_OK)
        fail("ffe_sample_batch refused u in [0,1)", c);
    for (int k = 0; k < 9; ++k)
        if (ffe_sample(&s, ub[2 * k], ub[2 * k + 1], ds) != FFE_OK || memcmp(ds, db + 3 * k, sizeof ds) != 0) {
            fprintf(stderr, "u %a %a: batch %a %a %a, single %a %a %a\n", ub[2 * k], ub[2 * k + 1], db[3 * k],
                    db[3 * k + 1], db[3 * k + 2], ds[0], ds[1], ds[2]);
            fail("ffe_sample_batch differs from ffe_sample", c);
        }
    /* and the inverse batch is ffe_sample_inverse bit for bit (values and statuses) */
    double ui[2 * 9], us[2];
    ffe_status sti[9];
    if (ffe_sample_inverse_batch(&s, 9, db, ui, sti) != FFE_OK)
        fail("ffe_sample_inverse_batch refused its arguments", c);
    for (int k = 0; k < 9; ++k) {
        ffe_status st1 = ffe_sample_inverse(&s, db + 3 * k, us);
        if (st1 != sti[k] || (st1 == FFE_OK && memcmp(us, ui + 2 * k, sizeof us) != 0))
            fail("ffe_sample_inverse_batch differs from ffe_sample_inverse", c);
    }
}

static void run_entry(ffe_status (*fn)(const double *, const double *, const double *, double, double, ffe_cone *),
                      const double *c, const double *u, const double *v, double lx, double ly,
                      unsigned mode)
{
    ffe_cone out, untouched;
    memset(&out, 0x3c, sizeof out);
    untouched = out;
    ffe_status st = fn(c, u, v, lx, ly, &out);
    if (st == FFE_OK)
        check_cone(&out);
    else if (memcmp(&out, &untouched, sizeof out) != 0)
        fail("output written on error", NULL);
    double om = -1;
    if (fn == ffe_front_facing) {
        ffe_status s2 = ffe_solid_angle(c, u, v, lx, ly, &om);
        if (s2 != st || (st == FFE_OK && om != out.solid_angle))
            fail("ffe_solid_angle disagrees with ffe_front_facing", NULL);
        int bad;
        if (ffe_check_ellipse(c, u, v, lx, ly, &bad) != st || (st != FFE_OK) != (bad >= 0))
            fail("ffe_check_ellipse disagrees", NULL);
        check_variants(mode, c, u, v, lx, ly, st, &out);
        if (st == FFE_OK)
            check_sampler(&out, u[0], u[1]);
#ifdef FFE_FUZZ_EXACT
        check_exact(c, u, v, lx, ly, st); /* the exact target (make fuzz-exact) */
#endif
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    double d[11] = {0};
    size_t n = (size - 1) / sizeof(double);
    if (n > 11) n = 11;
    memcpy(d, data + 1, n * sizeof(double));
    double c[3] = {d[0], d[1], d[2]}, u[3] = {d[3], d[4], d[5]}, v[3] = {d[6], d[7], d[8]};
    switch (data[0] % 4) {
    case 0:
        run_entry(ffe_front_facing, c, u, v, d[9], d[10], data[0] >> 2);
        run_entry(ffe_front_facing_seed, c, u, v, d[9], d[10], 0);
        break;
    case 1:
        if (orthonormalize(u, v)) {
            double lx = fabs(d[9]), ly = fabs(d[10]);
            run_entry(ffe_front_facing, c, u, v, lx, ly, data[0] >> 2);
            run_entry(ffe_front_facing_seed, c, u, v, lx, ly, 0);
        }
        break;
    case 2: {
        ffe_cone out;
        ffe_status st = ffe_front_facing_conjugate(c, u, v, &out);
        int bad;
        if (ffe_check_conjugate(c, u, v, &bad) != st && st != FFE_OK)
            fail("ffe_check_conjugate disagrees", NULL);
        if (st == FFE_OK)
            check_cone(&out);
        break;
    }
    default: {
        double om = -1;
        ffe_status st = ffe_cone_solid_angle(d[0], d[1], &om);
        if (st == FFE_OK && !(om >= 0 && om <= TWO_PI))
            fail("cone solid angle out of range", NULL);
        if (st != FFE_OK && om != -1)
            fail("cone solid angle written on error", NULL);
        break;
    }
    }
    return 0;
}
