#!/usr/bin/env bash
# Installs the build into a fresh prefix and uses it as a user would, from a folder outside both the
# source and the build tree: the default scene runs (a few steps), the controller design tool finds
# its installed plot script and writes its PNG, the accuracy study plans its scenes from its installed
# table, and the installed FMU and cases are where the docs say.
#   tests/install_test.sh BUILD_DIR
set -euo pipefail
build="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" > /dev/null
cd "$work"
test -x "$prefix/bin/flume"
test -x "$prefix/libexec/coflume/flume-x86-64-v3"
# The command finds the program of each level where it is installed (coupling/launcher).
for level in x86-64-v3 x86-64; do
  if [[ -x "$prefix/libexec/coflume/flume-$level" ]]; then
    COFLUME_ISA=$level "$prefix/bin/flume" --version | grep -q "built for $level)"
  fi
done
test -f "$prefix/share/coflume/fmu/coflume_piston_controller.fmu"
test -f "$prefix/share/coflume/scripts/plot_controller.py"
"$prefix/bin/flume" run "$prefix/share/coflume/cases/dam_break/collapse.yaml" --out run --quiet --threads 1 \
  --stop-after-steps 5 > /dev/null
grep -q '"status": "stopped"' run/manifest.json
"$prefix/bin/flume" controller --depth-m 0.325 --filter shallow_water_gain --drift none --skip-surrogate \
  --out design > controller.txt
ls design/*.png > /dev/null
# The installed study script reads its installed table and writes scenes the installed flume composes.
/usr/bin/python3 "$prefix/share/coflume/scripts/accuracy_cost.py" plan --study study --base adami_corrected \
  --flume "$prefix/bin/flume" > /dev/null
"$prefix/bin/flume" check --resolved study/opt_wendland/scene.yaml | grep -q "name: adami_walls"
echo "install test: flume, the FMU, the scripts and the cases work from $prefix"
