#!/usr/bin/env python3
"""The default sloop's VPP project (resources/examples/sloop-vpp.json) on the tests' coarse
grid (12 x 5 aero panels per sail, relaxation from step 20, at most 60 steps per run), for
the best-trim benchmarks (bench/vpp_best_trim_table.sh, bench/vpp_reef_bench.sh; docs/vpp.md
§5). Written to stdout. Run from the source tree's root.
  bench/vpp_coarse_project.py [--runs N] [--aws M/S] [--limit N_M] [--awas A,B,C | --awa-range MIN:MAX:STEP]
                              [--awa-start neighbour|drawn] [--reef none|luff|scale|joint] [--viscous]
                              [--run-force-tolerance F] [--grid coarse|example] [--max-steps N]
--reef none: no reef variable (vpp.reef_sail -1, the trim alone de-powers); luff or scale:
vpp.reef_search. Without --limit the boat's own limit (its righting moment at its heel limit).
--awas: AWA_min, AWA_max and an even step between them, as the table's range takes them.
--grid example: the example's own grids and step schedule (30 x 10 aero panels per sail,
relaxation from step 40, at most 120 steps per run) with the same vpp settings, for the
grid comparison (docs/vpp.md §5.1g). --max-steps N: coupling.max_steps (each continued run's
fresh budget) in place of the grid's, for the step-budget study (docs/vpp.md §5.1f)."""
import argparse
import json
import sys

p = argparse.ArgumentParser()
p.add_argument("--runs", type=int, default=24, help="vpp.max_evaluations (per AWA, per reef)")
p.add_argument("--aws", type=float, default=8.0)
p.add_argument("--limit", default="", help="vpp.heeling_moment_limit_Nm; empty: the boat's own")
p.add_argument("--awas", default="", help="comma-separated AWAs [deg]")
p.add_argument("--awa-range", default="20:60:5", help="MIN:MAX:STEP [deg], when --awas is not given")
p.add_argument("--awa-start", default="neighbour", choices=["neighbour", "drawn"])
p.add_argument("--reef", default="none", choices=["none", "luff", "scale", "joint"])
p.add_argument("--run-force-tolerance", type=float, default=0.0,
               help="vpp.run_force_tolerance_rel, the table's runs' convergence; 0: the default")
p.add_argument("--viscous", action="store_true", help="boundary_layer.enabled")
p.add_argument("--grid", default="coarse", choices=["coarse", "example"])
p.add_argument("--max-steps", type=int, default=0, help="coupling.max_steps; 0: the grid's")
a = p.parse_args()

if a.awas:
    awas = [float(x) for x in a.awas.split(",")]
    lo, hi = awas[0], awas[-1]
    step = (hi - lo) / max(1, len(awas) - 1) if len(awas) > 1 else 5.0
else:
    lo, hi, step = (float(x) for x in a.awa_range.split(":"))

doc = json.load(open("resources/examples/sloop-vpp.json"))
if a.grid == "coarse":
    for s in doc["sails"]:
        s["grids"]["aero_chord_panels"] = 12
        s["grids"]["aero_span_panels"] = 5
    doc["coupling"]["relaxation_start_step"] = 20
    doc["coupling"]["max_steps"] = 60
if a.max_steps > 0:
    doc["coupling"]["max_steps"] = a.max_steps
v = doc["vpp"]
v.update({"max_evaluations": a.runs, "aws_mps": [a.aws], "awa_start": a.awa_start,
          "awa_min_deg": lo, "awa_max_deg": hi, "awa_step_deg": step})
if a.run_force_tolerance > 0:
    v["run_force_tolerance_rel"] = a.run_force_tolerance
if a.limit:
    v["heeling_moment_limit_Nm"] = float(a.limit)
if a.reef == "none":
    v["reef_sail"] = -1
else:
    v["reef_search"] = a.reef
if a.viscous:
    doc.setdefault("boundary_layer", {})["enabled"] = True
json.dump(doc, sys.stdout, indent=1)
