#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Shared by the set-up layers (scripts/setup-*.sh): install the Debian
# packages a layer lacks when run as root; otherwise say which packages are
# missing and which make targets need them, and fail (the caller decides
# whether that stops make: optional layers are skipped by the Makefile).
#   install_or_explain LAYER "TARGETS" PACKAGE...
install_or_explain() {
  local layer=$1 targets=$2; shift 2
  [ $# -gt 0 ] || return 0
  if [ "$(id -u)" != 0 ] || [ "${FFE_SETUP_NO_INSTALL:-0}" = 1 ]; then
    echo "setup-$layer: missing Debian package(s) $*, needed by $targets;" \
         "install them (as root: apt-get install $*) or run that target as root" >&2
    return 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q "$@"
}
