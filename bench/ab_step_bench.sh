#!/usr/bin/env bash
# Two builds of sph_step_bench side by side in one run (docs/performance_sph.md): each round runs A then
# B with the same arguments, so that machine noise hits both alike; prints each run's M particle-steps
# per CPU-second and the median B/A ratio.
#   bash bench/ab_step_bench.sh A_BENCH B_BENCH ROUNDS [sph_step_bench arguments ...]
# e.g. an old build in a git worktree against this one:
#   git worktree add /tmp/old HEAD~1 && cmake -S /tmp/old -B /tmp/old/build -G Ninja && \
#   cmake --build /tmp/old/build --target sph_step_bench && \
#   bash bench/ab_step_bench.sh /tmp/old/build/bench/sph_step_bench build/bench/sph_step_bench 5 --steps 20
set -euo pipefail
if [ $# -lt 3 ]; then
  sed -n 2,9p "$0" >&2
  exit 2
fi
a="$1" b="$2" rounds="$3"
shift 3
rate() {  # M particle-steps per CPU-second of one one-thread run
  "$1" --threads-list 1 "${@:2}" | sed -n 's/.*CPU time .*: \([0-9.]*\) M particle-steps per CPU-second.*/\1/p' | head -1
}
ratios=()
for round in $(seq 1 "$rounds"); do
  ra=$(rate "$a" "$@")
  rb=$(rate "$b" "$@")
  ratio=$(awk -v x="$ra" -v y="$rb" 'BEGIN { printf "%.3f", y / x }')
  ratios+=("$ratio")
  echo "round $round: A $ra, B $rb M particle-steps/CPU-s, B/A $ratio"
done
median=$(printf '%s\n' "${ratios[@]}" | sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')
echo "median B/A over $rounds rounds: $median (args: $*)"
