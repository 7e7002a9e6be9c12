#!/usr/bin/env bash
# Configure and build one flavour: build.sh release|asan|tsan|fuzz
# release: RelWithDebInfo (-O2 -g1), everything (GUI, CLI, tests, benchmarks) in build/release
# asan:    solver + CLI + solver tests with ASan/UBSan in build/asan (no GUI)
# tsan:    ThreadSanitizer in build/tsan, only the two test programs of the threads handing
#          frames to the GUI: test_app_run_control (app/gui/run) and test_viz_mailbox
#          (viz/latest_mailbox.h); scripts/test.sh runs them under Xvfb
# fuzz:    clang with libFuzzer, ASan and UBSan in build/fuzz, only the fuzz targets of fuzz/
#          (fuzz_project, fuzz_sweep); scripts/fuzz.sh runs them
set -euo pipefail
cd "$(dirname "$0")/.."
flavour=${1:-release}
gen=()
targets=()  # all
command -v ninja >/dev/null && gen=(-G Ninja)
jobs=${TELLTALE_JOBS:-$(nproc)}
# ccache: relative paths under the checkout and no cwd in the hash, so a fresh clone in
# another folder (as CI makes) reuses the cache of an earlier build.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
case "$flavour" in
  # release at -O2 -g1: line tables only (backtraces and perf keep file:line). Full -g made
  # each of the ~60 test programs 130-180 MB (6.5 GB for build/release) and CI's disk ran
  # out while linking; -g does not change the generated code, so the numbers are the same.
  release) cmake -S . -B build/release "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
                 "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" ;;
  # asan at -O1 -g1 (line tables for the reports): ASan's recommended level; it halves the
  # build (no ccache: 5 min against 10 at -O2 -g) and the solver tests take the same 23 s.
  asan)    cmake -S . -B build/asan "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTELLTALE_SANITIZE=ON \
                 "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
                 -DTELLTALE_BUILD_GUI=OFF -DTELLTALE_BUILD_BENCHMARKS=OFF ;;
  # tsan at -O1 -g1 as asan. The flags go in CMAKE_*_FLAGS, so only Telltale's code is
  # instrumented (Qt, VTK and libgomp are Debian's): their locks are invisible to TSan. No
  # precompiled header: for two test units it costs (~11 s of CPU) more than it saves (~1 s a unit).
  tsan)    cmake -S . -B build/tsan "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
                 "-DCMAKE_CXX_FLAGS=-fsanitize=thread" "-DCMAKE_C_FLAGS=-fsanitize=thread" \
                 "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread" "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread" \
                 "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
                 -DTELLTALE_BUILD_BENCHMARKS=OFF -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON
           targets=(--target test_app_run_control test_viz_mailbox) ;;
  # fuzz at -O1 -g1 as asan; every library is instrumented for coverage (fuzzer-no-link).
  fuzz)    CC=clang CXX=clang++ cmake -S . -B build/fuzz "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTELLTALE_FUZZ=ON \
                 "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
                 -DTELLTALE_BUILD_GUI=OFF -DTELLTALE_BUILD_TESTS=OFF -DTELLTALE_BUILD_BENCHMARKS=OFF
           targets=(--target fuzz_project fuzz_sweep) ;;
  *) echo "build.sh: unknown flavour '$flavour' (release|asan|tsan|fuzz)" >&2; exit 2 ;;
esac
cmake --build "build/$flavour" -j "$jobs" "${targets[@]}"
