#!/usr/bin/env bash
# Every test, on a fresh Debian 12 machine as root: installs what it needs, then `make test`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
make test
