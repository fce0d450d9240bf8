#!/usr/bin/env bash
# The x86-64 flume on a CPU without AVX: qemu-user emulates an Intel Nehalem (SSE4.2, no AVX, no
# FMA) and runs
#   1. the x86-64-v3 flume, which must die of an illegal instruction (else the emulated CPU has AVX
#      and the rest proves nothing);
#   2. the `flume` command, which must choose the x86-64 flume there (qemu-user does not follow an
#      exec, so the chosen program then runs natively and only reports its level);
#   3. the fluid's unit tests on the x86-64 library (tests/sph, less the long validation runs);
#   4. a dam break, whose probes and snapshots must be bit-identical to the same run on this machine
#      with COFLUME_ISA=x86-64: the x86-64 library computes the same on any x86-64 CPU.
# Skipped (77) without qemu-x86_64 (Debian's qemu-user, scripts/setup.sh installs it) or without
# the x86-64 programs (COFLUME_PORTABLE=OFF). Usage: portable_cpu_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1"); src=$(realpath "$2")
qemu=$(command -v qemu-x86_64 || true)
if [[ -z "$qemu" ]]; then echo "skipped: qemu-x86_64 not installed (apt install qemu-user)"; exit 77; fi
if [[ ! -x "$build/flume-x86-64" || ! -x "$build/tests/sph/sph_tests_x86_64" ]]; then
  echo "skipped: $build has no flume-x86-64 / sph_tests_x86_64 (configured with COFLUME_PORTABLE=OFF)"; exit 77
fi
emulate=("$qemu" -cpu Nehalem)
# flume starts itself again with OMP_WAIT_POLICY=passive unless it is set (coupling/app/main.cpp);
# that new start would leave the emulator.
export OMP_WAIT_POLICY=passive
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
scene="$src/cases/dam_break/collapse.yaml"
run_args=(--quiet --threads 2 --set end_time_s=0.05)

rc=0; "${emulate[@]}" "$build/flume-x86-64-v3" run "$scene" --out v3 "${run_args[@]}" 2> v3.err || rc=$?
if [[ $rc -ne 132 ]]; then
  echo "FAIL: the x86-64-v3 flume exited $rc on the emulated Nehalem, expected 132 (illegal instruction)"; cat v3.err; exit 1
fi
echo "1. x86-64-v3 flume on the emulated Nehalem: illegal instruction, as it must"

version=$("${emulate[@]}" "$build/flume" --version)
if [[ "$version" != *"built for x86-64)"* ]]; then echo "FAIL: flume chose '$version' on the emulated Nehalem"; exit 1; fi
echo "2. flume on the emulated Nehalem starts: $version"

long_runs='StillWater.*:StabilityHardCases.*:FluidFromGeometry.StillWaterStaysCalm*:RepulsiveWalls.HardenedWall*'
long_runs+=':DamBreak.FrontFollowsMartinAndMoyce*:DamBreak.RunsStable*:DamBreak.EveryPassGives*'
long_runs+=':PhysicsOptions.EveryDensityTreatmentAndIntegratorAndWallModelRuns'
"${emulate[@]}" "$build/tests/sph/sph_tests_x86_64" --gtest_brief=1 "--gtest_filter=-$long_runs" > sph_tests.log 2>&1 ||
  { echo "FAIL: the fluid's tests on the emulated Nehalem"; cat sph_tests.log; exit 1; }
echo "3. the fluid's tests on the emulated Nehalem: $(grep -E '^\[  PASSED' sph_tests.log)"

"${emulate[@]}" "$build/flume-x86-64" run "$scene" --out emulated "${run_args[@]}"
COFLUME_ISA=x86-64 "$build/flume" run "$scene" --out native "${run_args[@]}"
/usr/bin/python3 - <<'PY'
import glob, json, os, sys
import h5py, numpy as np
m = json.load(open("emulated/manifest.json"))["machine"]
assert m["instruction_set"] == "x86-64" and m["simd_lanes"] == "SSE2", m
assert open("emulated/probes.csv").read() == open("native/probes.csv").read(), "probes.csv differ"
snaps = sorted(glob.glob("emulated/snapshots/*.h5"))
assert snaps, "no snapshots"
for f in snaps:
    with h5py.File(f) as a, h5py.File(f.replace("emulated", "native")) as b:
        for name in a:
            assert np.array_equal(a[name][()], b[name][()]), f"{f}: {name} differs"
print(f"4. the dam break on the emulated Nehalem and here (COFLUME_ISA=x86-64): probes and {len(snaps)} snapshots bit-identical")
PY
