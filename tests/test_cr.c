/* SPDX-License-Identifier: MIT */
/*
 * The C contract of ffe_front_facing_correctly_rounded (include/ffe_exact.h)
 * that the Python tests do not reach: statuses and their order, info may be
 * NULL, want writes only what it selects, out placed over each input, and
 * the values bit-equal to ffe_exact_front_facing's (the oracle) on a small
 * random sample. Exit status 1 on the first failure, with the reason.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ffe.h"
#include "ffe_exact.h"
#include "random_frame.h"

static int failures;

static void expect(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "test_cr: FAILED: %s\n", what);
        ++failures;
    }
}

/* rand()'s uniform [0, 1] for tests/random_frame.h's generators */
static double rand_uniform(void) { return rand() / (double)RAND_MAX; }

static int same(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

static int same_values(const ffe_cone *a, const ffe_cone *b)
{
    int ok = a->kind == b->kind && same(a->tan_major, b->tan_major) && same(a->tan_minor, b->tan_minor) &&
             same(a->solid_angle, b->solid_angle);
    for (int j = 0; j < 3; ++j)
        ok = ok && same(a->dir[j], b->dir[j]) && same(a->major[j], b->major[j]) && same(a->minor[j], b->minor[j]);
    return ok;
}

/* every value of the correctly rounded cone bit-equal to the exact path's
 * (the directions where the exact path defines them) */
static int equal_to_exact(const ffe_cone *got, const ffe_exact_cone *e)
{
    int ok = got->kind == e->kind && same(got->tan_major, e->tan_major) && same(got->tan_minor, e->tan_minor) &&
             same(got->solid_angle, e->solid_angle);
    for (int j = 0; j < 3 && e->directions >= 1; ++j)
        ok = ok && same(got->dir[j], e->dir[j]);
    for (int j = 0; j < 3 && e->directions >= 2; ++j)
        ok = ok && same(got->major[j], e->major[j]) && same(got->minor[j], e->minor[j]);
    return ok;
}

/* The correctly rounded tangents and solid angle of the ellipse (lx, ly) in
 * the frame turned by t (axes (cos t, 0.6 sin t, 0.8 sin t), (-sin t,
 * 0.6 cos t, 0.8 cos t), normal (0, -0.8, 0.6)), the observer at lc in that
 * frame, against the exact path bit for bit (the checks named "WHERE: call"
 * and "WHERE: bit-equal to the exact path"); 1, with *info and *e, when both
 * calls succeed. */
static int turned_frame_check(double t, const double lc[3], double lx, double ly, const char *where,
                              ffe_cr_info *info, ffe_exact_cone *e)
{
    double ct = cos(t), st = sin(t), ce[3];
    double ax[3] = {ct, st * 0.6, st * 0.8}, ay[3] = {-st, ct * 0.6, ct * 0.8}, nz[3] = {0.0, -0.8, 0.6};
    for (int k = 0; k < 3; ++k)
        ce[k] = lc[0] * ax[k] + lc[1] * ay[k] + lc[2] * nz[k];
    ffe_cone got;
    char what[160];
    if (ffe_front_facing_correctly_rounded_want(ce, ax, ay, lx, ly, FFE_WANT_TANGENTS | FFE_WANT_SOLID_ANGLE, &got,
                                                info) != FFE_OK ||
        ffe_exact_front_facing(ce, ax, ay, lx, ly, FFE_EXACT_DEFAULT_MAX_BITS, e) != FFE_OK) {
        snprintf(what, sizeof what, "%s: call", where);
        expect(0, what);
        return 0;
    }
    snprintf(what, sizeof what, "%s: bit-equal to the exact path", where);
    expect(got.kind == e->kind && same(got.tan_major, e->tan_major) && same(got.tan_minor, e->tan_minor) &&
               same(got.solid_angle, e->solid_angle),
           what);
    return 1;
}

int main(void)
{
    const double c[3] = {0.3, 0.2, 2.0}, ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0};
    ffe_cone ref, got;
    ffe_cr_info info;

    /* statuses: inputs first, then out, then want */
    expect(ffe_front_facing_correctly_rounded(c, ex, ey, -1.0, 0.5, &got, &info) == FFE_ERR_NEGATIVE_LENGTH,
           "negative length");
    expect(ffe_front_facing_correctly_rounded(c, ex, ey, 1.0, 0.5, NULL, &info) == FFE_ERR_NULL_POINTER,
           "NULL out");
    expect(ffe_front_facing_correctly_rounded_want(c, ex, ey, 1.0, 0.5, 16u, &got, &info) == FFE_ERR_BAD_OPTION,
           "want outside FFE_WANT_ALL");
    expect(ffe_front_facing_correctly_rounded(c, ex, ey, 1.0, 0.5, &ref, NULL) == FFE_OK, "info NULL");

    /* the oracle: the exact path */
    ffe_exact_cone e;
    expect(ffe_exact_front_facing(c, ex, ey, 1.0, 0.5, FFE_EXACT_DEFAULT_MAX_BITS, &e) == FFE_OK, "exact path");
    expect(same(ref.tan_major, e.tan_major) && same(ref.tan_minor, e.tan_minor) &&
           same(ref.solid_angle, e.solid_angle) && same(ref.dir[0], e.dir[0]), "values of the exact path");

    /* want: only the selected fields are written */
    memset(&got, 0x7f, sizeof got);
    expect(ffe_front_facing_correctly_rounded_want(c, ex, ey, 1.0, 0.5, FFE_WANT_TANGENTS, &got, &info) == FFE_OK,
           "want tangents");
    expect(same(got.tan_major, ref.tan_major) && same(got.tan_minor, ref.tan_minor), "want: tangents equal");
    {
        ffe_cone untouched;
        memset(&untouched, 0x7f, sizeof untouched);
        expect(same(got.solid_angle, untouched.solid_angle) && same(got.dir[0], untouched.dir[0]),
               "want: the others untouched");
    }
    expect(info.tan_major != FFE_CR_STAGE_NONE && info.solid_angle == FFE_CR_STAGE_NONE &&
           info.dir == FFE_CR_STAGE_NONE, "want: info names only the computed outputs");

    /* out over each input (the inputs copied into one buffer, the cone written over it) */
    for (int where = 0; where < 3; ++where) {
        union { ffe_cone cone; double d[64]; } buf;
        memset(&buf, 0, sizeof buf);
        double *in = buf.d + where; /* center at offset where, axes after it */
        memcpy(in, c, sizeof c);
        memcpy(in + 3, ex, sizeof ex);
        memcpy(in + 6, ey, sizeof ey);
        expect(ffe_front_facing_correctly_rounded(in, in + 3, in + 6, 1.0, 0.5, &buf.cone, NULL) == FFE_OK,
               "aliased call");
        expect(same_values(&buf.cone, &ref), "out over the inputs gives the same result");
    }

    /* a random sample against the exact path, bit for bit: the axis frame,
     * then random frames, disks (CR-9's circle) and near circles in random
     * frames, and exactly zero coordinates (the directions of stage (b),
     * CR-9, must be decided for most generic inputs) */
    srand(20);
    int generic = 0, dirs_by_dd = 0;
    for (int i = 0; i < 500; ++i) {
        double ce[3], lx = 0.1 + rand() / (double)RAND_MAX, ly = lx * (0.05 + 0.9 * rand() / (double)RAND_MAX);
        double ax[3] = {ex[0], ex[1], ex[2]}, ay[3] = {ey[0], ey[1], ey[2]};
        for (int k = 0; k < 3; ++k)
            ce[k] = 4.0 * (rand() / (double)RAND_MAX - 0.5);
        if (i >= 100)
            random_frame(rand_uniform, ax, ay);
        if (i >= 200 && i < 300)
            ly = lx; /* a disk */
        else if (i >= 300 && i < 400)
            ly = lx * (1.0 - pow(10.0, -1.0 - 11.0 * rand_uniform())); /* 1 - 10^-1 .. 1 - 10^-12 */
        if (i >= 400) { /* exactly zero coordinates (CR-4's deflation) in the axis frame */
            for (int k = 0; k < 3; ++k) {
                ax[k] = ex[k];
                ay[k] = ey[k];
            }
            if (i % 3 != 1)
                ce[0] = 0.0;
            if (i % 3 != 0)
                ce[1] = 0.0; /* i % 3 == 2: both, the frontal view */
            if (i % 2) { /* the longer axis along y */
                double t = lx;
                lx = ly;
                ly = t;
            }
        }
        if (ffe_front_facing_correctly_rounded(ce, ax, ay, lx, ly, &got, &info) != FFE_OK ||
            ffe_exact_front_facing(ce, ax, ay, lx, ly, FFE_EXACT_DEFAULT_MAX_BITS, &e) != FFE_OK) {
            expect(0, "sample call");
            continue;
        }
        expect(equal_to_exact(&got, &e), "sample: bit-equal to the exact path");
        expect(info.directions == e.directions, "sample: info.directions");
        generic += e.kind == FFE_KIND_GENERIC;
        dirs_by_dd += e.kind == FFE_KIND_GENERIC && info.dir == FFE_CR_STAGE_DD;
    }
    expect(generic >= 400 && dirs_by_dd >= generic * 9 / 10, "sample: directions decided by stage (b)");
    printf("test_cr: sample, directions decided by stage (b) for %d of %d generic cones\n", dirs_by_dd, generic);
    /* roots that hug a pole (a coordinate about 1e-8 of the others: a tiny
     * weight), from make bench-cr-stages' scenes (generic, far, thin): the
     * float start lies on the pole or beyond it, and without the one-pole
     * model's start (CR-4b 7.) the tangents went to the exact stage */
    {
        static const double hug[3][11] = {
            {-0x1.fc552c3cccb31p+0, -0x1.d803bc8b8641ep+0, 0x1.6176b6e6dad29p-1, -0x1.f30c78ba020ap-3,
             -0x1.94c32c72dcf18p-4, -0x1.edfb781dd086ep-1, -0x1.d111daf70b495p-1, 0x1.7cd575451180cp-2,
             0x1.87d3bd91f9c1ep-3, 0x1.0b2157c17286p-1, 0x1.739f62d396616p-3},
            {0x1.45ada7a6160dap+42, -0x1.6829ddd3bca06p+42, 0x1.22677b4ba8389p+41, 0x1.1621a2178ep-1,
             0x1.5f599bb362536p-1, 0x1.ef56b0bd9b222p-2, 0x1.8a8e2c259339ap-1, -0x1.6e4301ac8353p-3,
             -0x1.392fc420ef1aap-1, 0x1.0b2157c17286p-1, 0x1.739f62d396616p-3},
            {0x1.cbfeb2ce2395cp+0, -0x1.fcb3d9858419ep+0, 0x1.9a2c4ada5720cp-1, 0x1.1621a2178ep-1,
             0x1.5f599bb362536p-1, 0x1.ef56b0bd9b222p-2, 0x1.8a8e2c259339ap-1, -0x1.6e4301ac8353p-3,
             -0x1.392fc420ef1aap-1, 0x1.0b2157c17286p-1, 0x1.6937718368defp-13}};
        for (int i = 0; i < 3; ++i) {
            const double *h = hug[i];
            if (ffe_front_facing_correctly_rounded(h, h + 3, h + 6, h[9], h[10], &got, &info) != FFE_OK ||
                ffe_exact_front_facing(h, h + 3, h + 6, h[9], h[10], FFE_EXACT_DEFAULT_MAX_BITS, &e) != FFE_OK) {
                expect(0, "a root on its pole: call");
                continue;
            }
            expect(equal_to_exact(&got, &e), "a root on its pole: bit-equal to the exact path");
            expect(info.tan_major == FFE_CR_STAGE_DD && info.tan_minor == FFE_CR_STAGE_DD &&
                       info.dir == FFE_CR_STAGE_DD,
                   "a root on its pole: decided by stage (b)");
        }
    }
    /* near circles, 1 - l2/l1 from 10^-16 to 10^-9, in random frames: major's
     * eigenvector c_i / (d_i - lambda1) needs lambda1's distance to the poles
     * (both within about the gap of it) to more digits than lambda1's own dd
     * holds; CR-4c's shifted enclosure gives it (before it, stage (b) decided
     * the directions of 84 of these 120, and the test failed) */
    {
        int n = 0, by_dd = 0;
        srand(21);
        for (int i = 0; i < 120; ++i) {
            double ce[3], lx = 0.1 + rand_uniform(), ax[3], ay[3];
            double ly = lx * (1.0 - pow(10.0, -16.0 + 7.0 * rand_uniform()));
            for (int k = 0; k < 3; ++k)
                ce[k] = 4.0 * (rand_uniform() - 0.5);
            random_frame(rand_uniform, ax, ay);
            if (ffe_front_facing_correctly_rounded(ce, ax, ay, lx, ly, &got, &info) != FFE_OK ||
                ffe_exact_front_facing(ce, ax, ay, lx, ly, FFE_EXACT_DEFAULT_MAX_BITS, &e) != FFE_OK) {
                expect(0, "near circles: call");
                continue;
            }
            expect(equal_to_exact(&got, &e), "near circles: bit-equal to the exact path");
            n += e.kind == FFE_KIND_GENERIC;
            by_dd += e.kind == FFE_KIND_GENERIC && info.dir == FFE_CR_STAGE_DD;
        }
        expect(n >= 100 && by_dd >= 0.9 * n, "near circles: directions of at least 90% decided by stage (b)");
        printf("test_cr: near circles, directions decided by stage (b) for %d of %d generic cones\n", by_dd, n);
    }
    /* near the rim seen from the plane (CR-8): observers within 1e-15 .. 1e-9
     * (relative) of the rim and of the plane, in a rotated frame; the values
     * bit-equal to the exact path's, and the tangents decided by stage (b)
     * for most of them (before the rim form, 39% of such inputs) */
    {
        int n = 0, by_dd = 0, omega_by_dd = 0;
        srand(8);
        for (int i = 0; i < 60; ++i) {
            double t = 6.283185307179586 * rand() / (double)RAND_MAX;
            double lx = 0.5 + rand_uniform(), ly = lx * (0.1 + 0.8 * rand_uniform()), lc[3];
            near_rim_point(rand_uniform, lx, ly, -15.0, -9.0, lc);
            if (!turned_frame_check(t, lc, lx, ly, "near the rim", &info, &e))
                continue;
            n += e.kind == FFE_KIND_GENERIC;
            by_dd += e.kind == FFE_KIND_GENERIC && info.tan_major == FFE_CR_STAGE_DD && info.tan_minor == FFE_CR_STAGE_DD;
            omega_by_dd += e.kind == FFE_KIND_GENERIC && info.solid_angle == FFE_CR_STAGE_DD;
        }
        expect(n >= 50 && by_dd >= 0.9 * n, "near the rim: the tangents of at least 90% decided by stage (b)");
        /* the wide cones among them, (1 + A^2)(1 + B^2) beyond 9 * 4^20, by CR-7b's
         * positive-term AGM (before it, about a third of such inputs went to the exact stage) */
        expect(omega_by_dd >= 0.9 * n, "near the rim: the solid angle of at least 90% decided by stage (b)");
        /* just above the ellipse (1e-16 .. 1e-6 of l1 off the plane, inside the rim):
         * cones with Omega near 2 pi and both tangents large, beyond CR-7's regions
         * for most; CR-7b decides their solid angle (before it, the exact stage did) */
        int above = 0, above_by_dd = 0;
        for (int i = 0; i < 40; ++i) {
            double t = 6.283185307179586 * rand_uniform();
            double lx = 0.5 + rand_uniform(), ly = i % 4 ? lx * (0.1 + 0.8 * rand_uniform()) : lx;
            double r = 0.95 * sqrt(rand_uniform()), phi = 6.283185307179586 * rand_uniform();
            double lc[3] = {lx * r * cos(phi), ly * r * sin(phi), (i % 2 ? 1.0 : -1.0) * lx * pow(10.0, -16.0 + 10.0 * rand_uniform())};
            if (!turned_frame_check(t, lc, lx, ly, "just above the ellipse", &info, &e))
                continue;
            int wide = (1.0 + e.tan_major * e.tan_major) * (1.0 + e.tan_minor * e.tan_minor) > 0x1.2p+43; /* proofs/cr.md CR-7: 9 * 4^20 */
            above += wide;
            above_by_dd += wide && info.solid_angle == FFE_CR_STAGE_DD;
        }
        expect(above >= 25 && above_by_dd >= 0.9 * above, "just above the ellipse: the solid angle of at least 90% of the wide cones decided by stage (b)");
        printf("test_cr: just above the ellipse, solid angles of %d of %d wide cones decided by stage (b)\n", above_by_dd, above);
        /* the same near the rim in a frame with a component of 2^-400, whose
         * product with the center is below CR-3's exact range: the rim form is
         * not available (CR-8), CR-4's attempts run from the robust start */
        double ax[3] = {1.0, 0x1p-400, 0.0}, ay[3] = {0.0, 1.0, 0.0};
        for (int i = 0; i < 8; ++i) {
            double lx = 1.0, ly = 0.25 + 0.5 * rand() / (double)RAND_MAX, phi = 0.3 + 0.7 * i;
            double gx = ly * cos(phi), gy = lx * sin(phi), gn = sqrt(gx * gx + gy * gy);
            double out = (i % 2 ? -1.0 : 1.0) * pow(10.0, -12.0 + i * 0.5);
            double ce[3] = {lx * cos(phi) + out * gx / gn, ly * sin(phi) + out * gy / gn, (i % 3 ? 1e-12 : -1e-10)};
            if (ffe_front_facing_correctly_rounded_want(ce, ax, ay, lx, ly, FFE_WANT_TANGENTS, &got, &info) != FFE_OK ||
                ffe_exact_front_facing(ce, ax, ay, lx, ly, FFE_EXACT_DEFAULT_MAX_BITS, &e) != FFE_OK) {
                expect(0, "near the rim, tiny frame component: call");
                continue;
            }
            expect(got.kind == e.kind && same(got.tan_major, e.tan_major) && same(got.tan_minor, e.tan_minor),
                   "near the rim, tiny frame component: bit-equal to the exact path");
        }
        printf("test_cr: near the rim, tangents decided by stage (b) for %d, solid angles for %d, of %d generic cones\n",
               by_dd, omega_by_dd, n);
    }
    /* every want (0..15) on every kind: the kind is the exact one (also for want 0, the
     * kind alone, which may be proved by stage (a)), each selected value the full call's
     * (itself checked against the exact path above), and where the exact path defines no
     * direction (directions 0) the directions are the robust call's */
    {
        static const double scenes[][5] = {
            {0.3, 0.2, 2.0, 1.0, 0.5},   /* generic */
            {0.0, 0.0, 3.0, 1.0, 1.0},   /* circular cone (frontal disk) */
            {0.4, 0.1, 2.0, 0.7, 0.7},   /* disk, oblique */
            {1.5, 0.5, 0.0, 1.0, 0.5},   /* observer in the plane, outside */
            {0.2, 0.1, 0.0, 1.0, 0.5},   /* observer in the plane, inside */
            {0.3, 0.2, 1e-300, 1.0, 0.5}, /* near the plane */
            {0.3, 0.2, 2.0, 1.0, 0.0},   /* segment */
        };
        for (size_t s = 0; s < sizeof scenes / sizeof scenes[0]; ++s) {
            const double *sc = scenes[s];
            ffe_cone full, robust;
            ffe_cr_info fi;
            if (ffe_front_facing_correctly_rounded(sc, ex, ey, sc[3], sc[4], &full, &fi) != FFE_OK ||
                ffe_exact_front_facing(sc, ex, ey, sc[3], sc[4], FFE_EXACT_DEFAULT_MAX_BITS, &e) != FFE_OK ||
                ffe_front_facing(sc, ex, ey, sc[3], sc[4], &robust) != FFE_OK) {
                expect(0, "kinds: call");
                continue;
            }
            expect(full.kind == e.kind, "kinds: the exact kind (want all)");
            for (int j = 0; j < 3 && e.directions == 0; ++j)
                expect(same(full.dir[j], robust.dir[j]) && same(full.major[j], robust.major[j]) &&
                           same(full.minor[j], robust.minor[j]),
                       "kinds: directions 0 are the robust call's");
            for (unsigned want = 0; want <= FFE_WANT_ALL; ++want) {
                memset(&got, 0x7f, sizeof got);
                if (ffe_front_facing_correctly_rounded_want(sc, ex, ey, sc[3], sc[4], want, &got, &info) != FFE_OK) {
                    expect(0, "kinds: want call");
                    continue;
                }
                int ok = got.kind == e.kind && info.kind != FFE_CR_STAGE_NONE;
                if (want & FFE_WANT_TANGENTS)
                    ok = ok && same(got.tan_major, full.tan_major) && same(got.tan_minor, full.tan_minor);
                if (want & FFE_WANT_SOLID_ANGLE)
                    ok = ok && same(got.solid_angle, full.solid_angle);
                for (int j = 0; j < 3; ++j) {
                    if (want & FFE_WANT_DIR)
                        ok = ok && same(got.dir[j], full.dir[j]);
                    if (want & FFE_WANT_AXES)
                        ok = ok && same(got.major[j], full.major[j]) && same(got.minor[j], full.minor[j]);
                }
                expect(ok, "kinds: every want gives the exact kind and the full call's values");
            }
        }
    }
    if (failures)
        return 1;
    printf("test_cr: correctly rounded entry: statuses, want, info, aliasing, 500 inputs bit-equal to the exact path, 60 near the rim, every want on every kind\n");
    return 0;
}
