#!/usr/bin/env bash
# Installs what building and testing oxvdb needs on a fresh Debian 12 machine (as root).
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
# OpenVDB 10.0.1 is the oracle and the rival: its headers include Boost, which the
# package does not pull in; libopenvdb-tools brings vdb_print.
pkgs="build-essential pkg-config valgrind cmake libopenvdb-dev libboost-dev libopenvdb-tools"
missing=""
for p in $pkgs; do dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"; done
if [ -n "$missing" ]; then
  apt-get update -qq
  apt-get install -y -qq $missing
fi
rustup component add rustfmt clippy >/dev/null 2>&1 || true
# cbindgen generates include/oxvdb.h; `make header-check` regenerates it with this version.
CBINDGEN_VERSION=0.29.4
export PATH="$HOME/.cargo/bin:$PATH"
if [ "$(cbindgen --version 2>/dev/null)" != "cbindgen $CBINDGEN_VERSION" ]; then
  cargo install cbindgen --locked --version "$CBINDGEN_VERSION"
fi
