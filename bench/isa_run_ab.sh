#!/usr/bin/env bash
# Whole `flume run`s of the LNEC scene (cases/lnec_breakwater/scene.yaml, 247,433 particles, 2 threads)
# alternated in rounds: a reference flume (OLD, e.g. a copy of an earlier build), the `flume` command
# (NEW: its best level on this CPU) and the same command with COFLUME_ISA=x86-64 (the x86-64 build,
# fewer steps: it is several times slower). Prints the M particle-steps/s each run reports.
#   bench/isa_run_ab.sh OLD_FLUME NEW_FLUME [ROUNDS] [STEPS]     (from the repository root)
set -euo pipefail
old=$1; new=$2; rounds=${3:-3}; steps=${4:-1500}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
for round in $(seq "$rounds"); do
  for b in old new x86-64; do
    case $b in
      old) cmd=("$old") ;;
      new) cmd=("$new") ;;
      x86-64) cmd=(env COFLUME_ISA=x86-64 "$new") ;;
    esac
    n=$steps; [[ $b == x86-64 ]] && n=$((steps / 5))
    rate=$("${cmd[@]}" run cases/lnec_breakwater/scene.yaml --out "$work/$b" --overwrite --threads 2 \
             --stop-after-steps "$n" 2>&1 | grep -o "[0-9.]* M particle-steps/s" | tail -1)
    echo "round $round $b ($n steps): $rate"
  done
done
