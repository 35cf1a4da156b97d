#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The cmake layer (scripts/setup.sh): CMake (Debian) for make test-cmake, which
# builds examples/ against the installed ffeConfig.cmake; only if missing.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/setup-lib.sh
need=()
command -v cmake >/dev/null 2>&1 || need+=(cmake)
install_or_explain cmake "make test-cmake and make test" ${need[@]+"${need[@]}"}
