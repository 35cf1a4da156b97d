#!/usr/bin/env bash
# CGAL (header-only), GMP and MPFR for the exact path (libffe_exact), from
# Debian, installed only if missing. Run by the default `make` target.
set -euo pipefail
have() { [ -f "/usr/include/$1" ] || [ -f "/usr/include/x86_64-linux-gnu/$1" ]; }
if ! have CGAL/Algebraic_kernel_d_1.h || ! have mpfr.h || ! have gmp.h || ! command -v g++ >/dev/null 2>&1; then
  if [ "$(id -u)" != 0 ]; then
    echo "setup-exact: libcgal-dev, libgmp-dev, libmpfr-dev or g++ is missing; run as root or install them" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q libcgal-dev libgmp-dev libmpfr-dev g++
fi
