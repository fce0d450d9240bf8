#!/usr/bin/env bash
# CI step: installs Slurm and munge (scripts/setup.sh --slurm) and runs the accuracy study's job array
# on a single-node cluster of the test's own (tests/slurm_array_test.sh); unlike under ctest, a
# missing Slurm fails here instead of skipping.
#   scripts/test_slurm.sh [BUILD_DIR]      (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build="$(cd "${1:-build}" && pwd)"
bash scripts/setup.sh --slurm
bash tests/slurm_array_test.sh "$build/flume"
