/* SPDX-License-Identifier: MIT */
/* Replays fuzz inputs (tests/fuzz/regressions: every crash or inconsistency
 * the fuzzer found, and the seed corpus) through the harness without
 * libFuzzer, so `make test` checks them with any C compiler. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int main(int argc, char **argv)
{
    int n = 0;
    for (int i = 1; i < argc; ++i) {
        FILE *f = fopen(argv[i], "rb");
        if (!f) {
            fprintf(stderr, "cannot open %s\n", argv[i]);
            return 2;
        }
        uint8_t buf[4096];
        size_t len = fread(buf, 1, sizeof buf, f);
        fclose(f);
        LLVMFuzzerTestOneInput(buf, len); /* aborts on an inconsistency */
        ++n;
    }
    printf("%d passed, 0 failed (fuzz regressions and corpus replayed)\n", n);
    return 0;
}
