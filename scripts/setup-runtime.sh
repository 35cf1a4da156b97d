#!/usr/bin/env bash
# Set up a fresh machine for ffe: the few Debian packages the build needs (as
# root, only those missing), then .venv with the pinned Python packages.
# Idempotent; run by `make setup` (and so by `make demo` and `make test`).
set -euo pipefail
cd "$(dirname "$0")/.."

need=()
command -v cc >/dev/null 2>&1 || need+=(gcc)
command -v make >/dev/null 2>&1 || need+=(make)
command -v pkg-config >/dev/null 2>&1 || need+=(pkg-config)
command -v python3 >/dev/null 2>&1 || need+=(python3 python3-venv python3-dev)
command -v gappa >/dev/null 2>&1 || need+=(gappa)  # the floating-point proofs (make proofs)
# Coq with the Flocq library: the proofs of the error-free transformations (proofs/eft.v)
if ! command -v coqc >/dev/null 2>&1 || [ ! -d "$(coqc -where 2>/dev/null)/user-contrib/Flocq" ]; then
  need+=(coq libcoq-flocq)
fi
if [ ${#need[@]} -gt 0 ]; then
  if [ "$(id -u)" != 0 ]; then
    echo "setup: missing ${need[*]}; run as root or install them" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q "${need[@]}"
fi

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
