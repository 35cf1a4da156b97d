/* SPDX-License-Identifier: MIT */
/* A C user's first program: the front-facing ellipse of a tilted disk light.
 * Built by `make test` against the installed library through pkg-config:
 *   cc example.c $(pkg-config --cflags --libs ffe) */
#include <ffe.h>
#include <math.h>
#include <stdio.h>

int main(void)
{
    const double center[3] = {0.3, 0.2, 2.0};
    const double axis_x[3] = {1.0, 0.0, 0.0};
    const double axis_y[3] = {0.0, 0.8, 0.6};
    ffe_cone cone;
    ffe_status st = ffe_front_facing(center, axis_x, axis_y, 0.5, 0.5, &cone);
    if (st != FFE_OK) {
        fprintf(stderr, "ffe_front_facing: %s\n", ffe_strerror(st));
        return 1;
    }
    printf("kind %s\n", ffe_kind_name(cone.kind));
    printf("dir (%.6f, %.6f, %.6f)\n", cone.dir[0], cone.dir[1], cone.dir[2]);
    printf("tan_major %.17g tan_minor %.17g\n", cone.tan_major, cone.tan_minor);
    printf("solid angle %.17g sr\n", cone.solid_angle);

    /* The solid angle from the tangents alone agrees with the cone's. */
    double omega;
    if (ffe_cone_solid_angle(cone.tan_major, cone.tan_minor, &omega) != FFE_OK
        || omega != cone.solid_angle)
        return 1;

    /* Bad input gets a status, never a NaN. */
    const double not_unit[3] = {2.0, 0.0, 0.0};
    st = ffe_front_facing(center, not_unit, axis_y, 0.5, 0.5, &cone);
    printf("axis of length 2: %s\n", ffe_strerror(st));
    return st == FFE_ERR_AXIS_NOT_UNIT ? 0 : 1;
}
