#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set up a machine for ffe, in layers (each installs, as root, only the Debian
# packages it lacks; idempotent):
#   runtime  a C compiler, make, pkg-config, Python and .venv (requirements.txt):
#            all that the C core, the binding and `make demo` need
#   exact    CGAL, GMP, MPFR, g++: libffe_exact and ffe.exact (make EXACT=1)
#   proofs   Gappa, Coq + Flocq: make proofs (and the proof checks of make test)
#   fuzz     clang with libFuzzer: make fuzz, make fuzz-exact
#   cmake    CMake: make test-cmake (the installed ffeConfig.cmake)
#   all      every layer (make test)
# Usage: scripts/setup.sh [LAYER...]   (default: runtime)
set -euo pipefail
cd "$(dirname "$0")"
layers=("$@"); [ ${#layers[@]} -gt 0 ] || layers=(runtime)
[ "${layers[*]}" != all ] || layers=(runtime exact proofs fuzz cmake)
for layer in "${layers[@]}"; do
  case $layer in
    runtime|exact|proofs|fuzz|cmake|bench) bash "./setup-$layer.sh" ;;
    *) echo "setup: unknown layer $layer (runtime, exact, proofs, fuzz, cmake, bench, all)" >&2; exit 2 ;;
  esac
done
