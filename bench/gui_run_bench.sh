#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The desktop application's run against the command line's, on the default sloop, one after
# the other (README.md, "Not done yet", GUI: the figures): the CLI's run (summary.json's
# wall_time_s, its process CPU) and the GUI's (tests/app/run_test.cpp
# RunInWindow.WholeDefaultRunWithEventLoopDelayMeasured: start_run to finished, the
# process's CPU over the run, the 3-D view's paints a second) plus the X server's CPU over
# the GUI's run, under a private Xvfb at 1400x950. Prints one line per pair with the load
# average before it. steps/s is the GUI run's steps a second: the 3-D view cannot refresh
# faster than new steps come (a presentation draws the newest step), so where it is below the
# pacing's 4 a second (app/gui/main_window_run.cpp) it bounds paint/s.
#
#   bench/gui_run_bench.sh [BUILD_DIR] [PAIRS]     (default build/release, 3)
set -euo pipefail
build=${1:-build/release}
pairs=${2:-3}
cli=$build/app/cli/telltale-cli
gui_test=$build/tests/app/test_app_run
project=resources/examples/default-sloop.json
scratch=$(mktemp -d)
display=
for n in $(seq 60 200); do
  if [ ! -e /tmp/.X11-unix/X$n ] && [ ! -e /tmp/.X$n-lock ]; then display=$n; break; fi
done
Xvfb :$display -screen 0 1400x950x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$scratch"' EXIT
sleep 1
# CPU seconds (user + system) of a process so far, from /proc/PID/stat.
cpu_of() { awk -v hz="$(getconf CLK_TCK)" '{ printf "%.2f", ($14 + $15) / hz }' /proc/$1/stat; }
printf "%-16s %8s %8s %8s %8s %8s %8s %8s %7s %7s\n" load cli_s cli_cpu gui_s gui_cpu x_cpu ratio cpu_rat paint/s steps/s
for k in $(seq 1 "$pairs"); do
  load=$(cut -d' ' -f1-3 /proc/loadavg | tr ' ' '/')
  rm -rf "$scratch/cli"
  cli_cpu=$(python3 -c '
import resource, subprocess, sys
subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
r = resource.getrusage(resource.RUSAGE_CHILDREN)
print("%.2f" % (r.ru_utime + r.ru_stime))' "$cli" run "$project" --out "$scratch/cli" --quiet)
  cli_s=$(python3 -c 'import json,sys; print("%.2f" % json.load(open(sys.argv[1]))["wall_time_s"])' "$scratch/cli/summary.json")
  x0=$(cpu_of $xvfb)
  DISPLAY=:$display "$gui_test" --gtest_filter='RunInWindow.WholeDefault*' >"$scratch/gui.out" 2>/dev/null
  x1=$(cpu_of $xvfb)
  line=$(grep '^run:' "$scratch/gui.out")
  gui_s=$(sed -E 's/.* steps in ([0-9.]+) s.*/\1/' <<<"$line")
  steps=$(sed -E 's/^run: ([0-9]+) steps.*/\1/' <<<"$line")
  gui_cpu=$(sed -E 's/.*process CPU ([0-9.]+) s.*/\1/' <<<"$line")
  rate=$(grep '^3-D view painted' "$scratch/gui.out" | sed -E 's/.*\(([0-9.]+) a second.*/\1/')
  python3 -c '
import sys
load, cs, cc, gs, gc, x0, x1, rate, steps = sys.argv[1:]
cs, cc, gs, gc, xc = float(cs), float(cc), float(gs), float(gc), float(x1) - float(x0)
print("%-16s %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %7.2f %7.2f" % (load, cs, cc, gs, gc, xc, gs / cs, (gc + xc) / cc, float(rate), float(steps) / gs))
' "$load" "$cli_s" "$cli_cpu" "$gui_s" "$gui_cpu" "$x0" "$x1" "$rate" "$steps"
done
