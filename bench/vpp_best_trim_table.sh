#!/usr/bin/env bash
# The best-trim table of the default sloop (resources/examples/sloop-vpp.json) with the
# heel limit reached (docs/vpp.md §5.1c): AWA 20..60 deg in 5 deg steps, one AWS, the
# boat's own limit (its righting moment at stability.max_heel_deg) unless one is given,
# each AWA from its neighbour's optimum (or from the drawn trim), on the tests' coarse grid
# (bench/vpp_coarse_project.py: 12 x 5 aero panels per sail, relaxation from step 20, at most
# 60 steps per run). reef: "none" (the trim alone de-powers), "luff" (the reef search) or
# "scale" (the force-scaling reef). AWA_RANGE=MIN:MAX:STEP (default 20:60:5): another range.
# RUN_FORCE_TOLERANCE=F: vpp.run_force_tolerance_rel, the runs' convergence (default 2e-4;
# 1e-3, the example's coupling.force_tolerance_rel, is the table before it: docs/vpp.md §5.1c).
# GRID=example: the example's own grids and step schedule (docs/vpp.md §5.1g); MAX_STEPS=N:
# coupling.max_steps, each run's budget (docs/vpp.md §5.1f).
#   bench/vpp_best_trim_table.sh OUT_DIR [telltale-cli] [reef] [runs per AWA] [AWS m/s] [limit N m or ""] [awa_start: neighbour|drawn]
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(realpath -m "$1")
cli=$(realpath "${2:-build/release/app/cli/telltale-cli}")
reef=${3:-none}
runs=${4:-24}
aws=${5:-8}
limit=${6:-}
start=${7:-neighbour}
mkdir -p "$out"
python3 bench/vpp_coarse_project.py --reef "$reef" --runs "$runs" --aws "$aws" --limit "$limit" \
  --awa-start "$start" --awa-range "${AWA_RANGE:-20:60:5}" \
  --run-force-tolerance "${RUN_FORCE_TOLERANCE:-0}" --grid "${GRID:-coarse}" \
  --max-steps "${MAX_STEPS:-0}" >"$out/project.json"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/time -f "%e s wall, %U s user, %S s system" "$cli" vpp "$out/project.json" --trim-only --threads 1 --quiet --out "$out"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
