#!/usr/bin/env bash
# The best-trim table of the default sloop (resources/examples/sloop-vpp.json) with the
# heel limit reached (docs/vpp.md §5.1c): AWA 20..60 deg in 5 deg steps, one AWS, the
# boat's own limit (its righting moment at stability.max_heel_deg) unless one is given,
# each AWA from its neighbour's optimum (or from the drawn trim), on the tests' coarse grid (12 x 5 aero panels per
# sail, relaxation from step 20, at most 60 steps per run). reef: "none" (the trim alone
# de-powers), "luff" (the reef search) or "scale" (the force-scaling reef).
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
python3 - "$reef" "$runs" "$aws" "$limit" "$start" >"$out/project.json" <<'PY'
import json, sys
reef, runs, aws, limit, start = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4], sys.argv[5]
doc = json.load(open("resources/examples/sloop-vpp.json"))
for s in doc["sails"]:
    s["grids"]["aero_chord_panels"] = 12
    s["grids"]["aero_span_panels"] = 5
doc["coupling"]["relaxation_start_step"] = 20
doc["coupling"]["max_steps"] = 60
v = doc["vpp"]
v.update({"max_evaluations": runs, "aws_mps": [aws], "awa_start": start,
          "awa_min_deg": 20, "awa_max_deg": 60, "awa_step_deg": 5})
if limit:
    v["heeling_moment_limit_Nm"] = float(limit)
if reef == "none":
    v["reef_sail"] = -1
else:
    v["reef_search"] = reef
json.dump(doc, sys.stdout, indent=1)
PY
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/time -f "%e s wall, %U s user, %S s system" "$cli" vpp "$out/project.json" --trim-only --threads 1 --quiet --out "$out"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
