/* SPDX-License-Identifier: MIT */
/* Bit-for-bit comparison of results, shared by the C tests, the fuzz harness
 * and the stress driver. */
#ifndef FFE_TESTS_SAME_CONE_H
#define FFE_TESTS_SAME_CONE_H
#include <string.h>
#include "ffe.h"

/* The fields selected by want are bit-identical; kind always. */
static int same_selected(const ffe_cone *a, const ffe_cone *b, unsigned want)
{
    if (a->kind != b->kind)
        return 0;
    if ((want & FFE_WANT_TANGENTS) && (memcmp(&a->tan_major, &b->tan_major, sizeof(double)) != 0
                                      || memcmp(&a->tan_minor, &b->tan_minor, sizeof(double)) != 0))
        return 0;
    if ((want & FFE_WANT_SOLID_ANGLE) && memcmp(&a->solid_angle, &b->solid_angle, sizeof(double)) != 0)
        return 0;
    if ((want & FFE_WANT_DIR) && memcmp(a->dir, b->dir, sizeof a->dir) != 0)
        return 0;
    if ((want & FFE_WANT_AXES) && (memcmp(a->major, b->major, sizeof a->major) != 0
                                  || memcmp(a->minor, b->minor, sizeof a->minor) != 0))
        return 0;
    return 1;
}
#endif
