/* SPDX-License-Identifier: MIT */
/* The exact path from C (make test-cmake: CMake ffe::exact, ffe::exact_static
 * and pkg-config ffe_exact): certified kind and correctly rounded tangents
 * of the README's ellipse, and the library version against the header's. */
#include <ffe_exact.h>
#include <stdio.h>
#include <string.h>

int main(void)
{
    const double center[3] = {0.0, 0.0, 2.0}, axis_x[3] = {1.0, 0.0, 0.0}, axis_y[3] = {0.0, 1.0, 0.0};
    ffe_exact_cone e;
    ffe_status st = ffe_exact_front_facing(center, axis_x, axis_y, 1.0, 0.5, FFE_EXACT_DEFAULT_MAX_BITS, &e);
    if (st != FFE_OK) {
        fprintf(stderr, "ffe_exact_front_facing: %s\n", ffe_strerror(st));
        return 1;
    }
    printf("ffe %s: kind %s, tan_major %.17g, tan_minor %.17g\n", ffe_version(), ffe_kind_name(e.kind),
           e.tan_major, e.tan_minor);
    if (ffe_version_number() != FFE_VERSION_NUMBER)
        return 1;
    return e.tan_major == 0.5 && e.tan_minor == 0.25 ? 0 : 1;
}
