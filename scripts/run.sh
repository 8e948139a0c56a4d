#!/usr/bin/env bash
# The main job on its built-in default workload: the head-to-head run of oxvdb against
# Debian's OpenVDB (bench-compare/, radius-100 sphere; results in bench-compare/results).
# Installs what it needs first. Extra arguments go to the harness, e.g. `--radius 300`;
# `make -C bench-compare full` is the full-size version.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
make -C bench-compare ARGS="$*"
