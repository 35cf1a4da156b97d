#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The exact layer (scripts/setup.sh): CGAL (header-only), GMP, MPFR and g++
# for the exact path (libffe_exact, ffe.exact), from Debian, only if missing.
#   setup-exact.sh          install what is missing (as root), else explain and fail
#   setup-exact.sh --check  install nothing: exit 0 if all is there, else say what is missing
# The Makefile runs --check to decide EXACT=auto, and the installing form for
# EXACT=1 (forced by make test and the targets that use the exact path).
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/setup-lib.sh
have() { [ -f "/usr/include/$1" ] || [ -f "/usr/include/x86_64-linux-gnu/$1" ] || [ -f "/usr/local/include/$1" ]; }
need=()
have CGAL/Algebraic_kernel_d_1.h || need+=(libcgal-dev)
have gmp.h || need+=(libgmp-dev)
have mpfr.h || need+=(libmpfr-dev)
command -v "${CXX:-g++}" >/dev/null 2>&1 || need+=(g++)
if [ "${1:-}" = --check ]; then
  [ ${#need[@]} -eq 0 ] && exit 0
  echo "setup-exact: missing Debian package(s) ${need[*]}: building without the exact path" \
       "(libffe_exact, ffe.exact, make stress/bench/fuzz-exact); as root, make EXACT=1 installs them" >&2
  exit 1
fi
install_or_explain exact "libffe_exact, ffe.exact, make EXACT=1, make test, stress, bench, fuzz-exact" \
  ${need[@]+"${need[@]}"}
