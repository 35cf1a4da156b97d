#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The proofs layer (scripts/setup.sh): Gappa (the floating-point rounding
# bounds) and Coq with Flocq (proofs/eft.v), from Debian, only if missing.
# Needed by make proofs and the proof checks of make test / make test-python.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/setup-lib.sh
need=()
command -v gappa >/dev/null 2>&1 || need+=(gappa)
if ! command -v coqc >/dev/null 2>&1 || [ ! -d "$(coqc -where 2>/dev/null)/user-contrib/Flocq" ]; then
  need+=(coq libcoq-flocq)
fi
install_or_explain proofs "make proofs, make test-python and make test" ${need[@]+"${need[@]}"}
