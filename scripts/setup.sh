#!/usr/bin/env bash
# Installs CoFlume's build and run dependencies from Debian 12 packages, non-interactively.
# Idempotent: packages already present are left alone and nothing is fetched when all are there.
#   scripts/setup.sh          what the build, the tests and the studies need
#   scripts/setup.sh --fuzz   also clang with libFuzzer and its OpenMP runtime (scripts/fuzz.sh)
#   scripts/setup.sh --paraview  also ParaView 5.11 with its Python and Xvfb (tests/paraview_test.sh,
#                             scripts/paraview_view.py headless)
#   scripts/setup.sh --slurm  also Slurm's controller and node daemons and munge (tests/slurm_array_test.sh
#                             brings up a single-node cluster of its own; nothing is configured system-wide)
set -euo pipefail

packages=(
  build-essential cmake ninja-build git pkg-config
  libeigen3-dev libhdf5-dev libsundials-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libfmt-dev libspdlog-dev
  libzip-dev libtinyxml2-dev nlohmann-json3-dev zlib1g-dev zip unzip file
  qemu-user   # tests/portable_cpu_test.sh: the x86-64 flume on an emulated CPU without AVX
  python3 python3-numpy python3-scipy python3-matplotlib python3-h5py python3-yaml
)
for option in "$@"; do
  case "$option" in
    --fuzz) packages+=(clang libclang-rt-dev libomp-dev) ;;
    --paraview) packages+=(paraview python3-paraview xvfb xauth) ;;
    --slurm) packages+=(slurmctld slurmd slurm-client munge) ;;
    *) echo "setup: unknown option '$option' (expected --fuzz, --paraview, --slurm or nothing)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=""
[ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -q
$sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
