#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The default sloop over STEPS steps (default 200) with the direct and the treecode wake
# velocities (EVALUATORS: "direct treecode" unless set, e.g. EVALUATORS="direct auto"), one
# thread each, one after the other: the CPU time per step in blocks of 20
# steps, the wake points, the peak memory (/usr/bin/time -v) and the force difference at the
# last step. Timing on a shared machine is noisy: the load average is printed with it.
#   bench/sloop_wake_bench.sh [build dir] [steps] [coupled|aero] [merge chords: 0 = off]
set -euo pipefail
build=${1:-build/release}
steps=${2:-200}
kind=${3:-coupled}
merge=${4:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
evaluators=(${EVALUATORS:-direct treecode})
for e in "${evaluators[@]}"; do
  echo "load before $e: $(cut -d' ' -f1-3 /proc/loadavg)"
  /usr/bin/time -v "$build/bench/sloop_wake_bench" "$e" "$steps" "$kind" $merge >"$tmp/$e.txt" 2>"$tmp/$e.time"
  echo "load after $e: $(cut -d' ' -f1-3 /proc/loadavg)"
done
python3 - "$tmp" "$steps" "$kind${merge:+, wake_merge_after_chords $merge}" <<'PY'
import re, sys
tmp, steps, kind = sys.argv[1], int(sys.argv[2]), sys.argv[3]
def rows(e):
    return [list(map(float, l.split()[:7])) for l in open(f"{tmp}/{e}.txt").read().splitlines()[1:]]
def peak(e):
    return int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(f"{tmp}/{e}.time").read()).group(1))
import os
names = os.environ.get("EVALUATORS", "direct treecode").split()
d, t = rows(names[0]), rows(names[1])
print(f"default sloop ({kind}), {steps} steps, 1 thread: CPU s per step (mean of each block), wake points at its end")
print(f"| steps | wake points | {names[0]} | {names[1]} | ratio |")
print("|---|---|---|---|---|")
for a in range(0, steps, 20):
    b = min(a + 20, steps)
    cd = sum(r[2] for r in d[a:b]) / (b - a)
    ct = sum(r[2] for r in t[a:b]) / (b - a)
    print(f"| {a + 1}-{b} | {int(d[b - 1][3])} | {cd:.4f} | {ct:.4f} | {cd / ct:.2f}x |")
cd, ct = sum(r[2] for r in d), sum(r[2] for r in t)
wd, wt = sum(r[1] for r in d), sum(r[1] for r in t)
print(f"total CPU: {names[0]} {cd:.2f} s, {names[1]} {ct:.2f} s ({cd / ct:.2f}x); wall {wd:.2f} s / {wt:.2f} s")
print(f"peak memory: {names[0]} {peak(names[0]) / 1024:.1f} MB, {names[1]} {peak(names[1]) / 1024:.1f} MB")
worst = max(sum((x - y) ** 2 for x, y in zip(p[4:7], q[4:7])) ** 0.5 / sum(x * x for x in p[4:7]) ** 0.5
            for p, q in zip(d, t))
last = sum((x - y) ** 2 for x, y in zip(d[-1][4:7], t[-1][4:7])) ** 0.5 / sum(x * x for x in d[-1][4:7]) ** 0.5
print(f"|F_tree - F_direct| / |F_direct|: {last:.2e} at step {steps}, largest {worst:.2e} over the run")
PY
