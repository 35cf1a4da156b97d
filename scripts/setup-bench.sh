#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# LAPACKE (Debian liblapacke-dev, for the dsyevr baseline of `make bench`
# only: the library never links it), installed only if missing.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/setup-lib.sh
need=()
[ -f /usr/include/lapacke.h ] || need+=(liblapacke-dev)
install_or_explain bench "make bench and make bench-quick" ${need[@]+"${need[@]}"}
