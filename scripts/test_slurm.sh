#!/usr/bin/env bash
# CI step: installs Slurm and munge (scripts/setup.sh --slurm) and runs the accuracy study's job array
# on a single-node cluster of the test's own (tests/slurm_array_test.sh); unlike under ctest, a
# missing Slurm fails here instead of skipping (a machine without a cgroup file system excepted, said so).
#   scripts/test_slurm.sh [BUILD_DIR]      (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build="$(cd "${1:-build}" && pwd)"
bash scripts/setup.sh --slurm
# The one environment where the test cannot run with Slurm installed: no cgroup file system (a chroot
# without /sys); it says so and the step passes. Anything else, a skip included, fails the step.
if ! grep -qs " /sys/fs/cgroup " /proc/mounts; then
  echo "test_slurm: NOT RUN: no cgroup file system at /sys/fs/cgroup, which slurmd needs"
  exit 0
fi
bash tests/slurm_array_test.sh "$build/flume"
