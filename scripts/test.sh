#!/usr/bin/env bash
# The README's test command: set up, build, and pass the whole suite.
# 1) installs the Debian packages, 2) builds build/release and runs every test
# (GUI and rendering tests under Xvfb), 3) builds the solver with ASan + UBSan
# and runs the solver tests again under the sanitizers.
set -euo pipefail
cd "$(dirname "$0")/.."
t0=$(date +%s)
bash scripts/setup-debian.sh
t1=$(date +%s)
bash scripts/build.sh release
t2=$(date +%s)
# -noreset: Xvfb would otherwise reset whenever its last client disconnects, and a test
# process connecting during that reset aborts in VTK ("bad X server connection").
xvfb-run -a -s "-screen 0 1600x1200x24 -noreset" ctest --test-dir build/release --output-on-failure -j 2
t3=$(date +%s)
bash scripts/build.sh asan
t4=$(date +%s)
ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions="$PWD/scripts/lsan.supp" UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build/asan -L solver -LE heavy --output-on-failure -j 2
t5=$(date +%s)
echo "test.sh: setup $((t1-t0)) s, release build $((t2-t1)) s, tests $((t3-t2)) s, asan build $((t4-t3)) s, asan tests $((t5-t4)) s"
