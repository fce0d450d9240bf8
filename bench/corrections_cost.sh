#!/usr/bin/env bash
# Cost of the kernel gradient and hydrostatic corrections, of the walls' pressure term and of the wall models, side by side in one run (docs/performance_sph.md):
# the seed-resolution tank of sph_step_bench, one thread, STEPS steps (default 20), each configuration
# ROUNDS times in turn (default 2), so that machine noise hits them alike.
#   bash bench/corrections_cost.sh [STEPS] [ROUNDS]
set -euo pipefail
bench="${COFLUME_BENCH:-$(dirname "$0")/../build/bench/sph_step_bench}"
steps="${1:-20}"
rounds="${2:-2}"
configs=(
  "seed: quadratic, repulsive walls, continuity|"
  "+ kernel gradient correction|--gradient-correction"
  "dynamic boundary, delta-SPH|--walls dynamic_boundary --density delta_sph"
  "dynamic boundary, delta-SPH, both corrections|--walls dynamic_boundary --density delta_sph --gradient-correction --hydrostatic-correction"
  "repulsive walls, delta-SPH, both corrections|--density delta_sph --gradient-correction --hydrostatic-correction"
  "repulsive walls with the pressure term, delta-SPH, both corrections|--density delta_sph --gradient-correction --hydrostatic-correction --wall-pressure-term"
  "Adami walls, delta-SPH, both corrections|--walls adami_walls --density delta_sph --gradient-correction --hydrostatic-correction"
  "mDBC walls, delta-SPH, both corrections|--walls mdbc_walls --density delta_sph --gradient-correction --hydrostatic-correction"
)
for round in $(seq 1 "$rounds"); do
  echo "== round $round"
  for c in "${configs[@]}"; do
    echo "-- ${c%%|*}"
    # shellcheck disable=SC2086
    "$bench" --steps "$steps" --threads-list 1 ${c#*|} | grep -E "^threads|CPU time"
  done
done
