#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The runtime layer (scripts/setup.sh): the few Debian packages the C core and
# the binding need (as root, only those missing), then .venv with the pinned
# Python packages. No proof tool, no CGAL: those are the proofs and exact
# layers. Idempotent; run by `make setup` (and so by `make`, `make demo`).
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/setup-lib.sh

need=()
command -v cc >/dev/null 2>&1 || need+=(gcc)
command -v make >/dev/null 2>&1 || need+=(make)
command -v pkg-config >/dev/null 2>&1 || need+=(pkg-config)
command -v python3 >/dev/null 2>&1 || need+=(python3 python3-venv python3-dev)
if command -v python3 >/dev/null 2>&1 && ! python3 -c 'import venv, ensurepip' >/dev/null 2>&1; then need+=(python3-venv); fi
install_or_explain runtime "make, make demo and every other target" ${need[@]+"${need[@]}"}

if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
if ! cmp -s requirements.txt .venv/.requirements-installed 2>/dev/null; then
  .venv/bin/python -m pip install -q --disable-pip-version-check -r requirements.txt
  cp requirements.txt .venv/.requirements-installed
fi

# Make `import ffe` work with .venv/bin/python from anywhere: point the venv
# at this checkout's python/ directory (rewritten on every set-up).
site=$(.venv/bin/python -c "import sysconfig; print(sysconfig.get_paths()['purelib'])")
echo "$(pwd)/python" > "$site/ffe-checkout.pth"
