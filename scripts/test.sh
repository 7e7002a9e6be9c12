#!/usr/bin/env bash
# The README's test command: set up, check the rules, build, and pass the whole suite.
# 1) installs the Debian packages, 2) checks the formatting of every C++ file
# (clang-format, root .clang-format), 3) builds build/release, lints the files changed since
# the last landing (scripts/tidy.sh, root .clang-tidy) and runs every test (GUI and
# rendering tests under Xvfb), 4) builds the solver with ASan + UBSan and runs the solver
# tests again under the sanitizers, 5) builds the run-control and mailbox tests with
# ThreadSanitizer and runs them under Xvfb (TELLTALE_TSAN=0 skips this).
set -euo pipefail
cd "$(dirname "$0")/.."
xvfb=(xvfb-run -a -s "-screen 0 1600x1200x24 -noreset")
t0=$(date +%s)
# The free disk, first and last: CI once failed at a link with "No space left on device". A
# full run keeps build/release (1.6 GB at -g1), the ASan, TSan and fuzz builds (2.6 GB
# together) and ccache (at most 5 GB).
df -h . | tail -1 | awk '{print "test.sh: disk free " $4 " of " $2}'
bash scripts/setup-debian.sh
t1=$(date +%s)
git ls-files -z '*.cpp' '*.h' | xargs -0 clang-format --dry-run --Werror
echo "format: $(git ls-files '*.cpp' '*.h' | wc -l) files as .clang-format has them"
t2=$(date +%s)
bash scripts/build.sh release
t3=$(date +%s)
bash scripts/tidy.sh build/release
t4=$(date +%s)
# -noreset: Xvfb would otherwise reset whenever its last client disconnects, and a test
# process connecting during that reset aborts in VTK ("bad X server connection").
# OMP_WAIT_POLICY=PASSIVE: the test programs run with the wait policy that telltale and
# telltale-cli choose for themselves (solver/core/thread_policy.h). With libgomp's default,
# two tests at once on two cores each spin their idle OpenMP threads against the other's:
# DefaultSloop.ConvergesWithoutNan... took 13-15 s of CPU at load 10-12 against 6.7-6.8 s
# passive, the same results.
export OMP_WAIT_POLICY=PASSIVE
"${xvfb[@]}" ctest --test-dir build/release --output-on-failure -j 2
t5=$(date +%s)
bash scripts/build.sh asan
t6=$(date +%s)
ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions="$PWD/scripts/lsan.supp" UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build/asan -L solver -LE heavy --output-on-failure -j 2
t7=$(date +%s)
t8=$t7
# The TSan pass: TELLTALE_TSAN=0 skips it (for a quick local run; CI runs it).
if [ "${TELLTALE_TSAN:-1}" = 1 ]; then
  bash scripts/build.sh tsan
  t8=$(date +%s)
  # OMP_NUM_THREADS=1: libgomp is not instrumented, so TSan cannot see its barriers and would
  # report every parallel loop; the threads under test are the run worker, the export thread
  # and the GUI. scripts/tsan.supp: the uninstrumented Qt, Mesa and GLib (why, in the file).
  OMP_NUM_THREADS=1 TSAN_OPTIONS="second_deadlock_stack=1 suppressions=$PWD/scripts/tsan.supp" \
    "${xvfb[@]}" ctest --test-dir build/tsan -R '^(LatestMailbox|RunControl)\.' --no-tests=error --output-on-failure -j 2
fi
t9=$(date +%s)
# The fuzzers, briefly: a fixed count of inputs with a fixed seed (-seed=1), not a fixed
# time, so that every run tries the same inputs whatever the machine's load (a timed run
# tries fewer on a loaded CI machine, and different ones each time). The project loader
# runs ~1100 inputs/s at load ~15 (20000 inputs, ~20 s); the sweep reader checks every
# case's project and runs ~90/s (2000 inputs, ~25 s). A 117-case sweep takes over 1 s under
# ASan (found after ~5,450 inputs; README, not done yet). scripts/fuzz.sh runs 10^6 each
# (its own mktemp folder: it races nothing).
if [ "${TELLTALE_FUZZ:-1}" = 1 ]; then
  bash scripts/fuzz.sh 20000 2000
fi
t10=$(date +%s)
df -h . | tail -1 | awk '{print "test.sh: disk free at the end " $4}'
echo "test.sh: setup $((t1-t0)) s, format $((t2-t1)) s, release build $((t3-t2)) s, tidy $((t4-t3)) s," \
  "tests $((t5-t4)) s, asan build $((t6-t5)) s, asan tests $((t7-t6)) s, tsan build $((t8-t7)) s," \
  "tsan tests $((t9-t8)) s, fuzz $((t10-t9)) s"
