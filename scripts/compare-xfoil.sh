#!/usr/bin/env bash
# Compares the boundary-layer march (solver/boundary_layer) with XFoil 6.99 on thin
# cambered sections at Re 1e6 and rewrites the tables of docs/boundary-layer-vs-xfoil.md
# (between its <!-- tables --> markers; the text around them is kept).
# Not part of the test suite (it needs the `xfoil` package: apt-get install -y xfoil).
#   scripts/compare-xfoil.sh [output.md]
# The Debian/Ubuntu xfoil binary is built with floating-point traps and dies with SIGFPE
# in its first solve; a preloaded no-op _gfortran_set_fpe leaves the traps off.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/docs/boundary-layer-vs-xfoil.md}
work=$(mktemp -d "${TMPDIR:-/tmp}/compare-xfoil.XXXXXX")
trap 'rm -rf "$work"' EXIT
command -v xfoil >/dev/null || { echo "xfoil not found (apt-get install -y xfoil)" >&2; exit 1; }
cd "$work"

printf 'void _gfortran_set_fpe(int m) { (void)m; }\n' >nofpe.c
gcc -shared -fPIC -o nofpe.so nofpe.c
cat >march_dump.cpp <<'CPP'
// Reads XFoil DUMP files, marches the boundary layer of each surface from the stagnation
// point with the dumped edge velocity, prints markdown rows (scripts/compare-xfoil.sh).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "boundary_layer/march.h"

using namespace telltale::boundary_layer;
namespace {
constexpr double kV = 15.0, kC = 1.0;  // Re = V c / nu = 1e6 with nu = 1.5e-5 (air)
struct Row {
  double s, x, ue, dstar, theta, cf, h;
};
std::vector<Row> read_dump(const char* path) {
  std::vector<Row> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    std::vector<double> v;
    for (double d; is >> d;) v.push_back(d);
    if (v.size() < 12) break;  // the wake rows have fewer columns
    rows.push_back({v[0], v[1], v[3], v[4], v[5], v[6], v[7]});
  }
  return rows;
}
struct Surface {
  std::vector<double> s, ue, x;
  Row te;
};
// upper: from the stagnation point back to row 0; lower: on to the last row.
Surface surface(const std::vector<Row>& r, bool upper) {
  std::size_t k = 0;
  while (k + 1 < r.size() && !(r[k].ue > 0.0 && r[k + 1].ue <= 0.0)) ++k;
  const double t = r[k].ue / (r[k].ue - r[k + 1].ue);
  const double s0 = r[k].s + t * (r[k + 1].s - r[k].s), x0 = r[k].x + t * (r[k + 1].x - r[k].x);
  Surface f{{0.0}, {0.0}, {x0}, upper ? r.front() : r.back()};
  const auto add = [&](const Row& w) {
    const double s = std::abs(w.s - s0);
    if (s <= f.s.back() + 1e-9) return;
    f.s.push_back(s);
    f.ue.push_back(std::abs(w.ue) * kV);
    f.x.push_back(w.x);
  };
  if (upper) {
    for (std::size_t i = k + 1; i-- > 0;) add(r[i]);
  } else {
    for (std::size_t i = k + 1; i < r.size(); ++i) add(r[i]);
  }
  return f;
}
double x_at(const Surface& f, double s) {
  for (std::size_t i = 1; i < f.s.size(); ++i)
    if (f.s[i] >= s) return f.x[i - 1] + (s - f.s[i - 1]) / (f.s[i] - f.s[i - 1]) * (f.x[i] - f.x[i - 1]);
  return f.x.back();
}
double sy(const Station& te) { return squire_young_cd(te.theta_m, te.h, te.ue_bl_mps / kV, kC); }
double sy_xfoil(const Row& te) { return squire_young_cd(te.theta, te.h, std::abs(te.ue), kC); }
std::string tr(const Surface& f, const Result& r) {
  char b[64];
  if (!r.transition_s_m) return "none";
  std::snprintf(b, sizeof b, "%.3f%s", x_at(f, *r.transition_s_m),
                r.laminar_separation_s_m && *r.laminar_separation_s_m < *r.transition_s_m ? " (b)" : "");
  return b;
}
const char* te_state(const Result& r) { return to_string(r.stations.back().state); }
}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "--header") {
    std::printf(
        "| alpha | upper x_tr XFoil | march (visc U_e) | march (inv U_e) | lower x_tr XFoil | march (visc "
        "U_e) | Cd XFoil | Cd SY@TE of XFoil's layers | Cd SY march (visc U_e) | Cd SY march (inv U_e) | "
        "upper TE state (visc / inv U_e) |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
    return 0;
  }
  if (mode == "--row" && argc == 8) {
    const auto vis = read_dump(argv[3]), inv = read_dump(argv[4]);
    const Surface uv = surface(vis, true), lv = surface(vis, false), ui = surface(inv, true),
                  li = surface(inv, false);
    const Result ruv = march(uv.s, uv.ue), rlv = march(lv.s, lv.ue), rui = march(ui.s, ui.ue),
                 rli = march(li.s, li.ue);
    std::printf("| %s | %.3f | %s | %s | %.3f | %s | %.5f | %.5f | %.5f | %.5f | %s / %s |\n", argv[2],
                std::atof(argv[6]), tr(uv, ruv).c_str(), tr(ui, rui).c_str(), std::atof(argv[7]),
                tr(lv, rlv).c_str(), std::atof(argv[5]), sy_xfoil(uv.te) + sy_xfoil(lv.te),
                sy(ruv.stations.back()) + sy(rlv.stations.back()),
                sy(rui.stations.back()) + sy(rli.stations.back()), te_state(ruv), te_state(rui));
    return 0;
  }
  if (mode == "--profile" && argc == 4) {
    const auto vis = read_dump(argv[3]);
    const Surface u = surface(vis, true);
    const Result r = march(u.s, u.ue);
    std::printf(
        "alpha %s deg:\n\n| x/c | Cf XFoil | Cf march | H XFoil | H march | state "
        "|\n|---|---|---|---|---|---|\n",
        argv[2]);
    for (double xc : {0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.98}) {
      std::size_t i = 1;
      while (i + 1 < u.x.size() && u.x[i] < xc) ++i;
      std::size_t j = 0;
      while (j + 1 < vis.size() && !(vis[j].x <= u.x[i] + 1e-12 && vis[j].x >= u.x[i] - 1e-12)) ++j;
      const Station& st = r.stations[i];
      const double q = std::pow(st.ue_bl_mps / kV, 2);  // XFoil's Cf is on q_inf
      std::printf("| %.3f | %.5f | %.5f | %.3f | %.3f | %s |\n", u.x[i], vis[j].cf, st.cf * q, vis[j].h, st.h,
                  to_string(st.state));
    }
    std::printf("\n");
    return 0;
  }
  std::fprintf(
      stderr,
      "usage: --header | --row alpha visc.dat inv.dat cd xtr_top xtr_bot | --profile alpha visc.dat\n");
  return 2;
}
CPP
# The march's own sources (the sail ones, the streamlines and the separation model, need the
# geometry and aero libraries).
srcs=()
for f in "$root"/solver/boundary_layer/*.cpp; do
  case $(basename "$f") in sail_*.cpp | separation_model.cpp) ;; *) srcs+=("$f") ;; esac
done
g++ -std=c++20 -O2 -I"$root/solver" -I/usr/include/eigen3 "${srcs[@]}" march_dump.cpp -o march_dump

# 10 % circular-arc camber line, 1.5 % thick (NACA 4-digit thickness form), closed TE.
python3 - <<'PY'
import math
n, f, t = 100, 0.10, 0.015
r = (0.25 + f * f) / (2 * f)
pts_u, pts_l = [], []
for i in range(n + 1):
    x = 0.5 * (1 - math.cos(math.pi * i / n))
    yc = math.sqrt(r * r - (x - 0.5) ** 2) - (r - f)
    th = math.atan2(-(x - 0.5), math.sqrt(r * r - (x - 0.5) ** 2))
    yt = 5 * t * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x**2 + 0.2843 * x**3 - 0.1036 * x**4)
    pts_u.append((x - yt * math.sin(th), yc + yt * math.cos(th)))
    pts_l.append((x + yt * math.sin(th), yc - yt * math.cos(th)))
with open("arc.dat", "w") as fo:
    fo.write("ARC10T015\n")
    for x, y in pts_u[::-1] + pts_l[1:]:
        fo.write(f"{x:.7f} {y:.7f}\n")
PY

alphas="0 2 4 6 8 10 12"
run_xfoil() {  # $1 tag, $2 load command, $3 VISC or INV
  {
    printf 'PLOP\nG\n\n%s\nPANE\nOPER\n' "$2"
    if [ "$3" = VISC ]; then printf 'VISC 1e6\nITER 300\nPACC\n%s_pol.dat\n\n' "$1"; fi
    for a in $alphas; do printf 'ALFA %s\nDUMP %s_%s_%s.dat\n' "$a" "$1" "$3" "$a"; done
    printf '\nQUIT\n'
  } | LD_PRELOAD="$PWD/nofpe.so" timeout 300 xfoil >"$1_$3.log" 2>&1 || true
}
for sec in naca2412 arc; do
  load="NACA 2412"; [ $sec = arc ] && load="LOAD arc.dat"
  run_xfoil $sec "$load" INV
  run_xfoil $sec "$load" VISC
done

tables() {
  for sec in naca2412 arc; do
    name="NACA 2412"; [ $sec = arc ] && name="10 % circular arc, 1.5 % thick"
    printf '\n### %s, Re 1e6, N_crit 9\n\n' "$name"
    ./march_dump --header
    for a in $alphas; do
      pol=$(awk -v a="$a" '$1 ~ /^-?[0-9.]+$/ && NF >= 9 && $1+0 == a+0 {print $3, $6, $7; exit}' \
        ${sec}_pol.dat 2>/dev/null || true)
      if [ -f ${sec}_VISC_$a.dat ] && [ -n "$pol" ]; then
        ./march_dump --row "$a" ${sec}_VISC_$a.dat ${sec}_INV_$a.dat $pol
      else
        printf '| %s | XFoil did not converge | | | | | | | | | |\n' "$a"
      fi
    done
  done
  printf '\n### Along the upper surface (NACA 2412, viscous U_e fed to the march)\n\n'
  for a in 4 8; do if [ -f naca2412_VISC_$a.dat ]; then ./march_dump --profile "$a" naca2412_VISC_$a.dat; fi; done
}
tables >tables.md
# Text before and after the markers is kept; a missing file gets the markers alone.
[ -f "$out" ] || printf '<!-- tables -->\n<!-- /tables -->\n' >"$out"
awk -v t=tables.md '/<!-- tables -->/ {print; while ((getline l < t) > 0) print l; skip = 1; next}
  /<!-- \/tables -->/ {skip = 0} !skip {print}' "$out" >"$out.tmp"
mv "$out.tmp" "$out"
echo "wrote $out"
