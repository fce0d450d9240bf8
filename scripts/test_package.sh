#!/usr/bin/env bash
# Builds the Debian package from a build folder (cpack -G DEB) and checks it as a user gets it:
# its Depends name the shared libraries' packages (computed by dpkg-shlibdeps), its files unpack to
# /usr/bin/flume, /usr/libexec/coflume/flume-{x86-64-v3,x86-64}, /usr/share/coflume/{fmu,scripts,cases}
# and /usr/share/doc/coflume; and the flume it holds (each instruction-set level) runs the dam-break scene for a few steps and the controller design tool (finding its
# installed plot script) from a folder outside the source and build trees.
# As root on a system without a flume in /usr/bin (a fresh CI tree), the package is also installed
# with `apt-get install ./coflume_*.deb`, used the same way and removed again.
#   scripts/test_package.sh [BUILD_DIR]      (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
build="$(cd "${1:-build}" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
(cd "$build" && cpack -G DEB -B "$work/pkg" > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log" >&2; exit 1; }
deb="$(ls "$work"/pkg/coflume_*.deb)"
depends="$(dpkg-deb -f "$deb" Depends)"
echo "package: $(basename "$deb"), Depends: $depends"
for lib in libsundials-cvode libyaml-cpp libhdf5 libzip libc6; do
  grep -q "$lib" <<< "$depends" || { echo "test_package: Depends lacks $lib" >&2; exit 1; }
done

use() {   # use PREFIX: the packaged flume, from a scratch folder
  local prefix="$1" here
  here="$(mktemp -d -p "$work")"
  (cd "$here" &&
    COFLUME_ISA=x86-64-v3 "$prefix/bin/flume" --version | grep -q "built for x86-64-v3)" &&
    COFLUME_ISA=x86-64 "$prefix/bin/flume" --version | grep -q "built for x86-64)" &&
    "$prefix/bin/flume" run "$prefix/share/coflume/cases/dam_break/collapse.yaml" --out run --quiet \
      --threads 1 --stop-after-steps 5 > /dev/null &&
    grep -q '"status": "stopped"' run/manifest.json &&
    "$prefix/bin/flume" controller --depth-m 0.325 --filter shallow_water_gain --drift none \
      --skip-surrogate --out design > /dev/null &&
    ls design/*.png > /dev/null &&
    test -f "$prefix/share/coflume/fmu/coflume_piston_controller.fmu" &&
    test -f "$prefix/share/doc/coflume/physics.md")
}

dpkg-deb -x "$deb" "$work/root"
use "$work/root/usr" || { echo "test_package: the unpacked package does not work" >&2; exit 1; }
echo "test_package: the unpacked package runs flume run and flume controller"

if [ "$(id -u)" -eq 0 ] && [ ! -e /usr/bin/flume ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y -q --no-install-recommends "$deb" > "$work/apt.log" || { cat "$work/apt.log" >&2; exit 1; }
  status=0
  use /usr || status=$?
  apt-get remove -y -q coflume > /dev/null
  [ "$status" -eq 0 ] || { echo "test_package: the installed package does not work" >&2; exit 1; }
  echo "test_package: apt-get install ./$(basename "$deb") installs a flume that works; removed again"
fi
