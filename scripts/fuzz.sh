#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in ./build-fuzz and runs them, each on one core
# at low priority, for SECONDS each (default 600):
#   scene_fuzzer              the scene loader (coupling/scene)
#   scene_build_fuzzer        flume check's work: load, the particle and memory estimate, the build
#   model_description_fuzzer  the FMU modelDescription.xml parser
# The two scene targets run side by side, then the model description one. Seeds: the scenes in
# cases/ and tests/coupling/bad_scenes/ for the scene targets; tests/fuzz/seeds/model_description/
# for the XML one. The growing corpora live in build-fuzz/fuzz/corpus/<target>/ (kept between runs),
# crashes, timeouts and leaks in build-fuzz/fuzz/artifacts/<target>/, the logs (with the final exec
# counts and coverage) in build-fuzz/fuzz/<target>.log. Exits non-zero when the build fails or a
# fuzzer found something. CI runs it with a short time (scripts/test_fuzz.sh). See docs/robustness.md.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
build=build-fuzz

cmake -S . -B "$build" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOFLUME_FUZZ=ON -DCOFLUME_BENCH=OFF >/dev/null
nice -n 10 cmake --build "$build" -j "$(nproc)" --target coflume_fuzzers

out="$build/fuzz"
targets=(scene_fuzzer scene_build_fuzzer model_description_fuzzer)
for name in "${targets[@]}"; do mkdir -p "$out/corpus/$name" "$out/artifacts/$name"; done
for name in scene_fuzzer scene_build_fuzzer; do
  for scene in cases/*/*.yaml; do  # every case folder holds a scene.yaml: name the copies by folder
    cp "$scene" "$out/corpus/$name/case_$(basename "$(dirname "$scene")")_$(basename "$scene")"
  done
  cp tests/coupling/bad_scenes/*.yaml "$out/corpus/$name/"
done
cp tests/fuzz/seeds/model_description/*.xml "$out/corpus/model_description_fuzzer/"

# Runs one target; -timeout: an input taking longer than 10 s is a hang; -rss_limit_mb: a run
# growing past 2 GiB is a memory bug; -max_len: well above the largest seed.
run_fuzzer() {
  local name="$1" dict="$2" max_len="$3"
  nice -n 10 "$out/$name" "$out/corpus/$name" -dict="$dict" -max_total_time="$seconds" \
    -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$out/artifacts/$name/" >"$out/$name.log" 2>&1
}
status=0
run_fuzzer scene_fuzzer tests/fuzz/scene.dict 16384 & scene_pid=$!
run_fuzzer scene_build_fuzzer tests/fuzz/scene.dict 16384 & build_pid=$!
wait "$scene_pid" || status=1
wait "$build_pid" || status=1
run_fuzzer model_description_fuzzer tests/fuzz/model_description.dict 16384 || status=1
for name in "${targets[@]}"; do
  echo "== $name: $(grep -E 'stat::number_of_executed_units|cov:' "$out/$name.log" | tail -2 | tr '\n' ' ')"
  ls "$out/artifacts/$name"
done
if [ "$status" -ne 0 ]; then
  for name in "${targets[@]}"; do
    grep -E "ERROR|==[0-9]+==|scene_fuzzer:|scene_build_fuzzer:|model_description_fuzzer:" "$out/$name.log" | head -20 || true
  done
fi
exit "$status"
