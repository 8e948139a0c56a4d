#!/usr/bin/env bash
# The main job on its built-in default workload: installs what it needs, then runs it.
# Extra arguments go to the job (for now the sphere example: [radius] [half_width]).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cargo run --quiet --release --example sphere -- "$@"
