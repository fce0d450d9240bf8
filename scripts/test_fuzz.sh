#!/usr/bin/env bash
# CI's fuzz step: installs clang (scripts/setup.sh --fuzz), builds the three libFuzzer targets and
# runs each for COFLUME_FUZZ_SECONDS (default 30) on the seed corpus (scripts/fuzz.sh). A fuzz build
# that breaks, a crash, a leak, a hang (> 10 s per input) or a sanitizer report fails the job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --fuzz
bash scripts/fuzz.sh "${COFLUME_FUZZ_SECONDS:-30}"
