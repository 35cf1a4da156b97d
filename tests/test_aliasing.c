/* SPDX-License-Identifier: MIT */
/* The output may overlap any input (include/ffe.h): every entry reads all of
 * its inputs before it writes. For each entry, the ellipse's 11 doubles are
 * laid out in one buffer and the output is placed over every 8-byte offset
 * that overlaps them; the result must equal, bit for bit, the result of the
 * same call with separate storage. Before the fix, ffe_front_facing wrote dir
 * and then read the axes it had overwritten (8 of 21 placements gave a wrong
 * major). Prints "N passed, N failed". */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ffe.h"
#include "same_cone.h"

static int passed, failed;

enum { NDOUBLES = 11, SLOTS = 64 };

/* the inputs at slot offset base: center, axis_x, axis_y, len_x, len_y */
static void lay_out(double *buf, int base, const double in[NDOUBLES])
{
    memcpy(buf + base, in, NDOUBLES * sizeof *in);
}

typedef ffe_status (*entry)(const double *buf, int base, ffe_cone *out);

static ffe_status call_want(const double *b, int k, ffe_cone *out)
{
    return ffe_front_facing_want(b + k, b + k + 3, b + k + 6, b[k + 9], b[k + 10], FFE_WANT_ALL, out);
}
static ffe_status call_robust(const double *b, int k, ffe_cone *out)
{
    return ffe_front_facing(b + k, b + k + 3, b + k + 6, b[k + 9], b[k + 10], out);
}
static ffe_status call_conjugate(const double *b, int k, ffe_cone *out)
{
    double a[3], bb[3];
    for (int i = 0; i < 3; ++i) {
        a[i] = b[k + 9] * b[k + 3 + i];
        bb[i] = b[k + 10] * b[k + 6 + i];
    }
    /* the semi-diameters live in the buffer too: write them over the axes */
    double *w = (double *)b;
    memcpy(w + k + 3, a, sizeof a);
    memcpy(w + k + 6, bb, sizeof bb);
    return ffe_front_facing_conjugate(b + k, b + k + 3, b + k + 6, out);
}
static ffe_status call_seed(const double *b, int k, ffe_cone *out)
{
    return ffe_front_facing_seed(b + k, b + k + 3, b + k + 6, b[k + 9], b[k + 10], out);
}
static ffe_status call_bounded(const double *b, int k, ffe_cone *out)
{
    ffe_error_bound bound;
    return ffe_front_facing_bounded(b + k, b + k + 3, b + k + 6, b[k + 9], b[k + 10], out, &bound);
}

static void check_entry(const char *name, entry call, const double in[NDOUBLES])
{
    const int base = 16;
    double *ref_buf = malloc(SLOTS * sizeof *ref_buf);
    ffe_cone ref;
    lay_out(ref_buf, base, in);
    ffe_status ref_st = call(ref_buf, base, &ref);
    /* ffe_cone is an int and 15 doubles: placed at double offsets from
     * base - 15 to base + 10, it overlaps the inputs */
    int sz = (int)(sizeof(ffe_cone) / sizeof(double));
    for (int off = base - sz + 1; off <= base + NDOUBLES - 1; ++off) {
        double *buf = malloc(SLOTS * sizeof *buf);
        memset(buf, 0, SLOTS * sizeof *buf);
        lay_out(buf, base, in);
        ffe_cone *out = (ffe_cone *)(void *)(buf + off);
        ffe_status st = call(buf, base, out);
        ffe_cone got;
        memcpy(&got, out, sizeof got);
        if (st == ref_st && (st != FFE_OK || same_selected(&got, &ref, FFE_WANT_ALL))) {
            ++passed;
        } else {
            ++failed;
            printf("FAIL %s: output at double offset %d from the inputs: status %d (want %d), "
                   "kind %d, tan_major %a, major %a %a %a (want %a %a %a)\n", name, off - base, st,
                   ref_st, got.kind, got.tan_major, got.major[0], got.major[1], got.major[2],
                   ref.major[0], ref.major[1], ref.major[2]);
        }
        free(buf);
    }
    free(ref_buf);
}

int main(void)
{
    /* a generic view in a rotated frame, a circle, and an in-plane observer */
    const double c = 0.6, s = 0.8;
    const double cases[][NDOUBLES] = {
        {0.3, -1.2, 2.5, c, s, 0.0, -s, c, 0.0, 1.5, 0.7},
        {0.4, 0.2, 3.0, c, 0.0, s, 0.0, 1.0, 0.0, 1.0, 1.0},
        {3.0, 0.5, 0.0, 1.0, 0.0, 0.0, 0.0, c, s, 1.0, 0.5},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        check_entry("ffe_front_facing", call_robust, cases[i]);
        check_entry("ffe_front_facing_want", call_want, cases[i]);
        check_entry("ffe_front_facing_bounded", call_bounded, cases[i]);
        check_entry("ffe_front_facing_seed", call_seed, cases[i]);
        check_entry("ffe_front_facing_conjugate", call_conjugate, cases[i]);
    }
    printf("%d passed, %d failed\n", passed, failed);
    return failed != 0;
}
