#!/usr/bin/env bash
# LAPACKE (Debian liblapacke-dev, for the dsyevr baseline of `make bench`
# only: the library never links it), installed only if missing.
set -euo pipefail
if [ ! -f /usr/include/lapacke.h ]; then
  if [ "$(id -u)" != 0 ]; then
    echo "setup-bench: liblapacke-dev is missing; run as root or install it" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q liblapacke-dev
fi
