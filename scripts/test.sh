#!/usr/bin/env bash
# Every test, on a fresh Debian 12 machine as root: installs what it needs, then `make test`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
# One-shot build: incremental caches would only take disk (CI's is small).
export CARGO_INCREMENTAL=0
# proptest cases from one fixed seed, so that a CI run is reproducible (a plain
# `cargo test` draws new cases each time; a failure prints its seed to rerun).
export PROPTEST_RNG_SEED="${PROPTEST_RNG_SEED:-20261216}"
df -h . | tail -n 1
make test
df -h . | tail -n 1
