#!/usr/bin/env bash
# CI step: installs ParaView and Xvfb (scripts/setup.sh --paraview) and runs the ParaView test on
# the build; unlike under ctest, a missing ParaView fails here instead of skipping.
#   scripts/test_paraview.sh [BUILD_DIR]      (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build="$(cd "${1:-build}" && pwd)"
bash scripts/setup.sh --paraview
bash tests/paraview_test.sh "$build/flume" "$PWD"
