#!/usr/bin/env bash
# The cost of the reef search (vpp.reef_search "luff", docs/vpp.md §5 "Reef") against the
# force-scaling reef ("scale"): the default boat (resources/examples/sloop-vpp.json) on the
# tests' coarse grid (bench/vpp_coarse_project.py: 12 x 5 aero panels per sail, relaxation
# from step 20, at most 60 steps per run), each AWA from the drawn trim (awa_start "drawn"),
# with a heeling-moment limit given low enough to bind. Per AWA: the status, the reef found, the reefs tried,
# the coupled runs and steps and the wall time (best_trim.csv), and per table the wall and
# CPU time with the load average beside them (the machine may be shared).
# SEARCHES="scale" (or "luff", "joint": the luff factor inside COBYLA) runs those only.
#   bench/vpp_reef_bench.sh [telltale-cli] [limit N m] [runs per reef] [AWAs, comma-separated] [viscous: 0|1]
set -euo pipefail
cd "$(dirname "$0")/.."
cli=$(realpath "${1:-build/release/app/cli/telltale-cli}")
limit=${2:-30000}
runs=${3:-9}
awas=${4:-30,50}
viscous=${5:-0}
work=$(mktemp -d /tmp/telltale-vpp-reef.XXXXXX)
trap 'rm -rf "$work"' EXIT
source bench/measure.sh  # measure CMD...: "wall cpu" in seconds
for search in ${SEARCHES:-scale luff}; do
  python3 bench/vpp_coarse_project.py --limit "$limit" --runs "$runs" --awas "$awas" --awa-start drawn \
    --reef "$search" $([ "$viscous" = 1 ] && echo --viscous) >"$work/$search.json"
  before=$(cut -d' ' -f1-3 /proc/loadavg)
  read -r w c < <(measure "$cli" vpp "$work/$search.json" --trim-only --threads 1 --quiet --out "$work/$search")
  echo "reef_search $search: limit $limit N m, $runs runs per reef, AWAs $awas, boundary layer $viscous: $w s wall, $c s CPU (load $before before, $(cut -d' ' -f1-3 /proc/loadavg) after)"
  python3 - "$work/$search/best_trim.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for r in rows:
    print("  AWA %5.1f  %-24s reef %.3f  reefs %s  runs %3s  steps %4s  wall %6.1f s  M_h %7.0f N m  drive %6.1f N  CL %.3f  CDi %.4f  CDv %.4f" % (
        float(r["awa_deg"]), r["status"], float(r["reef"]), r["reef_evaluations"], r["evaluations"], r["steps"],
        float(r["wall_s"]), float(r["heeling_moment_Nm"]), float(r["drive_N"]), float(r["cl"]), float(r["cd_induced"]), float(r["cd_viscous"])))
PY
done
