#!/usr/bin/env bash
# Builds the test programs with AddressSanitizer + UndefinedBehaviorSanitizer (gcc,
# -DCOFLUME_SANITIZE=ON, -O0 -g1 with assertions on, the solver libraries at -O1) in ./build-asan
# and runs the test suite there;
# CI calls it after scripts/test.sh (.ci/run). Any sanitizer report fails the test that triggered
# it: UBSan is built with -fno-sanitize-recover, ASan halts on the first error, LeakSanitizer
# reports at exit (each ctest test is its own process). See docs/robustness.md for the measured
# times and findings.
#
# Built: the three test programs and what they run (coupling_tests needs the flume CLI, the two
# FMUs and the incomplete-FMU fixture); not the benchmarks (COFLUME_BENCH=OFF) nor the fuzz targets.
# -g1 (line tables only) is enough for file:line in sanitizer stack traces and compiles about a
# quarter faster than -g. With UBSan's checks an -O1 compile takes up to twice as long as an -O0
# one, so only the two libraries the tests spend their time in, coflume_sph and coflume_wavemaker,
# get -O1 (COFLUME_SOLVER_COMPILE_OPTIONS); the tests, the coupling layer, the CLI and the FMUs get
# -O0, where the sanitizers also see every access. Build and tests together: 526 s against 597 s
# with -O1 everywhere (docs/robustness.md, "-O0 outside the solver").
# COFLUME_SANITIZE_OPT (default -O0) and COFLUME_SANITIZE_SOLVER_OPT (default -O1) change the two;
# COFLUME_SANITIZE_OPT=-O1 COFLUME_SANITIZE_SOLVER_OPT= is the earlier all -O1 build.
#
# COFLUME_SANITIZE_EXCLUDE (a ctest -E regex) skips validation runs too slow under ASan. Default:
#   ^StillWater\.                      the 2 s still-water validations (about 9,500 steps each;
#                                      258 s for one under this build on the loaded CI-size machine);
#   ^PacketAbsorption\..*AtT400$       the wavemaker packet tests at the fine step T/400 (their
#                                      T/100 versions, same code, still run);
#   FullScaleDamBreak                  RepulsiveWalls.HardenedWallHoldsTheFullScaleDamBreakAtTheFarCorner
#                                      (two dam breaks of about 7,000 steps; the same wall code runs
#                                      in the other RepulsiveWalls.* and StabilityHardCases.* tests);
#   ^DamBreakWall\.                    the dam break on a wall against the 2D reference (about
#                                      15,500 steps; the Adami walls' code runs in
#                                      StabilityHardCases.AdamiWalls* and AdamiWalls.*).
# The SPH time stepping is still sanitized: DamBreak.*, StabilityHardCases.*, MonitorTrip.*,
# PhysicsOptions.*, FluidFromGeometry.* and the coupling run tests all step the solver.
# Set COFLUME_SANITIZE_EXCLUDE='' to run everything.
# COFLUME_JOBS sets the build and test parallelism (default: nproc).
# COFLUME_SANITIZE_BUILD_DIR sets the build folder (default: build-asan).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${COFLUME_SANITIZE_BUILD_DIR:-build-asan}"
jobs="${COFLUME_JOBS:-$(nproc)}"
opt="${COFLUME_SANITIZE_OPT:--O0}"
solver_opt="${COFLUME_SANITIZE_SOLVER_OPT--O1}"
exclude=()
COFLUME_SANITIZE_EXCLUDE="${COFLUME_SANITIZE_EXCLUDE-^StillWater\.|^PacketAbsorption\..*AtT400$|FullScaleDamBreak|^DamBreakWall\.}"
if [[ -n "$COFLUME_SANITIZE_EXCLUDE" ]]; then exclude=(-E "$COFLUME_SANITIZE_EXCLUDE"); fi

start_s=$(date +%s)
cmake -S . -B "$build" -G Ninja -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="$opt -g1" -DCMAKE_C_FLAGS_DEBUG="$opt -g1" \
  -DCOFLUME_SOLVER_COMPILE_OPTIONS="$solver_opt" \
  -DCOFLUME_SANITIZE=ON -DCOFLUME_BENCH=OFF -DCOFLUME_FUZZ=OFF -DCOFLUME_PORTABLE=OFF >/dev/null
cmake --build "$build" -j "$jobs" --target sph_tests wavemaker_tests coupling_tests
build_s=$(date +%s)

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir "$build" --output-on-failure -j "$jobs" "${exclude[@]}"
end_s=$(date +%s)
echo "sanitized build: $((build_s - start_s)) s, sanitized tests: $((end_s - build_s)) s"
