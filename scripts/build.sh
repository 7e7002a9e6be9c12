#!/usr/bin/env bash
# Configure and build one flavour: build.sh release|asan
# release: RelWithDebInfo, everything (GUI, CLI, tests, benchmarks) in build/release
# asan:    solver + CLI + solver tests with ASan/UBSan in build/asan (no GUI)
set -euo pipefail
cd "$(dirname "$0")/.."
flavour=${1:-release}
gen=()
command -v ninja >/dev/null && gen=(-G Ninja)
jobs=${TELLTALE_JOBS:-$(nproc)}
# ccache: relative paths under the checkout and no cwd in the hash, so a fresh clone in
# another folder (as CI makes) reuses the cache of an earlier build.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
case "$flavour" in
  release) cmake -S . -B build/release "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo ;;
  # asan at -O1 -g1 (line tables for the reports): ASan's recommended level; it halves the
  # build (no ccache: 5 min against 10 at -O2 -g) and the solver tests take the same 23 s.
  asan)    cmake -S . -B build/asan "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTELLTALE_SANITIZE=ON \
                 "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
                 -DTELLTALE_BUILD_GUI=OFF -DTELLTALE_BUILD_BENCHMARKS=OFF ;;
  *) echo "build.sh: unknown flavour '$flavour' (release|asan)" >&2; exit 2 ;;
esac
cmake --build "build/$flavour" -j "$jobs"
