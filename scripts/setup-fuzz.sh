#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The fuzz layer (scripts/setup.sh): clang with libFuzzer (Debian) for
# make fuzz and make fuzz-exact, installed only if missing.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/setup-lib.sh
need=()
if ! command -v clang >/dev/null 2>&1 || ! echo 'int LLVMFuzzerTestOneInput(const char *d, long n){return 0;}' \
     | clang -x c -fsanitize=fuzzer - -o /dev/null 2>/dev/null; then
  need+=(clang libclang-rt-14-dev)
fi
install_or_explain fuzz "make fuzz, make fuzz-exact and .ci/run" ${need[@]+"${need[@]}"}
