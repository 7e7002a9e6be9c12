#!/usr/bin/env bash
# Plots a best_trim.csv (docs/vpp.md §5.1c) against AWA: each sail's flat, twist and
# sheeting change, and the heeling moment over the limit with the reef. gnuplot, PNG.
#   bench/vpp_best_trim_plot.sh best_trim.csv OUT.png LIMIT_N_m [title]
set -euo pipefail
csv=$1
png=$2
limit=$3
title=${4:-best trim}
# gnuplot is a plotting aid, not a build or test dependency: scripts/setup-debian.sh leaves it out.
command -v gnuplot >/dev/null || { echo "vpp_best_trim_plot: needs gnuplot (sudo apt-get install gnuplot-nox)" >&2; exit 2; }
work=$(mktemp -d /tmp/telltale-vpp-plot.XXXXXX)
trap 'rm -rf "$work"' EXIT
python3 - "$csv" "$limit" "$work" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
limit, work = float(sys.argv[2]), sys.argv[3]
sails = [h[:-len("_flat")] for h in rows[0] if h.endswith("_flat")]
open(work + "/sails", "w").write(" ".join(sails) + "\n")
with open(work + "/data", "w") as f:
    for r in rows:
        f.write(" ".join([r["awa_deg"], "%.6f" % (float(r["heeling_moment_Nm"]) / limit), r["reef"]] +
                         [r[s + c] for s in sails for c in ("_flat", "_twist_deg", "_sheeting_deg")]) + "\n")
PY
read -r -a sails <"$work/sails"
gp="set terminal pngcairo size 1100,760 font 'DejaVu Sans,10'
set output '$png'
set multiplot layout 2,2 title '$title'
set grid
set key left top
set xlabel 'AWA [deg]'"
plot_of() {  # column offset within a sail's three, y label
  local off=$1 label=$2 cmd="plot" i=0
  for s in "${sails[@]}"; do
    cmd+=" '$work/data' using 1:$((4 + 3 * i + off)) with linespoints lw 2 pt 7 title '$s',"
    i=$((i + 1))
  done
  printf "set ylabel '%s'\n%s\n" "$label" "${cmd%,}"
}
gp+=$'\n'"$(plot_of 0 'flat (camber scale)')"
gp+=$'\n'"$(plot_of 1 'twist change [deg]')"
gp+=$'\n'"$(plot_of 2 'sheeting change [deg] (+ = eased)')"
gp+=$'\n'"set ylabel 'M_h / limit, reef'
plot '$work/data' using 1:2 with linespoints lw 2 pt 7 title 'M_h / limit', '' using 1:3 with linespoints lw 2 pt 5 title 'reef'
unset multiplot"
gnuplot <<<"$gp"
