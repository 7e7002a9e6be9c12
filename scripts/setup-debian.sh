#!/usr/bin/env bash
# Installs every Debian 12 package Telltale needs to build, test and run.
# Idempotent: packages already present are skipped; `apt-get update` runs once.
# Nothing is downloaded from anywhere but Debian's archive.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git dpkg-dev file
  # the linker (CMakeLists.txt TELLTALE_LINKER: about ten times GNU ld's speed on our programs)
  lld
  # solver
  libeigen3-dev libnanoflann-dev nlohmann-json3-dev libcli11-dev libfmt-dev libnlopt-dev
  # the lattice's dense LU: a tuned, runtime-dispatched BLAS / LAPACK whose threads are OpenMP's
  libopenblas-openmp-dev
  # the membranes' sparse tangent LU (UMFPACK)
  libsuitesparse-dev
  # geometry export (STEP / IGES)
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libocct-data-exchange-dev libocct-ocaf-dev
  # GUI and visualisation (Qt 6; VTK without its Qt 5 module)
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev libvtk9-dev libgl1-mesa-dri
  # the 3-D view's ΔCp definition (Δ and −; VTK's embedded font has neither; ASCII without it)
  fonts-dejavu-core
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth xdotool imagemagick
  # rules scripts/test.sh checks: formatting (root .clang-format), lint (root .clang-tidy)
  clang-format clang-tidy
  # fuzzing (scripts/fuzz.sh): clang with libFuzzer and its sanitizer runtimes, and its OpenMP
  clang libclang-rt-14-dev libomp-14-dev
  # sweeps on Slurm: the one-node cluster of scripts/slurm-one-node.sh and its test
  slurm-wlm munge
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
