// SPDX-License-Identifier: GPL-3.0-or-later
// A 1-D scan of the drive and the heeling moment along one trim variable around a given
// trim, the other variables fixed (docs/vpp.md §5.1c, "Why the genoa's twist stepped back"),
// with the same continued coupled runs as the best-trim table (vpp/detail/trim_evaluator.h).
//   vpp_trim_scan PROJECT AWA_deg X VAR VALUES [--trade SHEET_VAR]
//   vpp_trim_scan PROJECT AWA_deg X --line X1 T_VALUES [--steps]
// PROJECT: a project with a vpp section (e.g. bench/vpp_coarse_project.py's, reef "none", so
// that X is 3 numbers per sail: sheeting_deg, twist_deg, flat). X: the trim, comma-separated
// (the table row's). VAR: the index in X of the variable scanned; VALUES: its values,
// comma-separated. The runs go: the drawn trim from the mould, X, then for each value the
// trim with X[VAR] = value followed by X again, so that each scan point is continued from
// X's state and X's repeats measure the runs' own path noise (the drive at one trim reached
// from different predecessors). --trade SHEET_VAR: at each value, SHEET_VAR is also moved
// (secant, at most 4 runs) until the heeling moment is back within 0.1 % of the limit, so
// that the drive is compared at the limit (the trade the optimiser sees).
// --line X1 T_VALUES: the trims X + t (X1 - X) for each t of T_VALUES in turn, each continued
// from the one before (no repeats): the feasibility step's line (vpp/detail/trim_evaluator.h),
// X COBYLA's end and X1 the eased end, to see whether the moment along it is monotone.
// One line per run: the kind (base, point, repeat, trade, line), the trim, drive N, M_h /
// limit, the smallest sail gap in panels (aero/sail_gap.h) or "refused", the run's steps and
// how it ended.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "aero/sail_gap.h"
#include "io/project.h"
#include "vpp/detail/trim_evaluator.h"
#include "vpp/project_vpp.h"

namespace {

using namespace telltale;

std::vector<double> numbers(const std::string& s) {
  std::vector<double> v;
  std::stringstream in(s);
  for (std::string x; std::getline(in, x, ',');) v.push_back(std::stod(x));
  return v;
}

struct Scan {
  vpp::detail::Evaluator& ev;
  const vpp::BestTrimOptions& o;
  double aws, awa;
  bool steps = false;  // --steps: every step of each run, after its line

  double gap_panels() const {
    std::vector<StructuredGrid> grids;
    for (const auto& s : ev.runner().snapshot().sails) grids.push_back(s.flying_aero);
    const auto g = aero::closest_surfaces(grids);
    return g ? g->in_panels() : -1.0;
  }
  // One continued run at x (never from the cache: each line is a run of its own).
  const vpp::detail::Evaluation& run(const char* kind, const std::vector<double>& x) {
    ev.forget();
    const auto& e = ev.evaluate(x, aws, awa);
    std::printf("%-7s", kind);
    for (double xi : x) std::printf(" %8.4f", xi);
    if (e.refused)
      std::printf("  refused (sails touch)\n");
    else
      std::printf("  drive %9.3f N  Mh/limit %8.5f  gap %6.3f panels  steps %d  %s\n", e.row.drive_N,
                  e.row.heeling_moment_Nm / o.heeling_moment_limit_Nm, gap_panels(), e.steps,
                  to_string(ev.runner().summary().termination).c_str());
    if (steps && !e.refused) print_steps(e.steps);
    if (steps && !e.refused) print_sails();
    std::fflush(stdout);
    return e;
  }
  // The last n steps: drive (-Fx, unreefed), the force change, the largest node move and
  // the largest deflection from the mould.
  void print_steps(int n) const {
    const auto& h = ev.runner().summary().history;
    for (size_t k = h.size() - static_cast<size_t>(std::min<int>(n, static_cast<int>(h.size())));
         k < h.size(); ++k)
      std::printf("    step %4d  drive %9.3f N  dF/F %9.2e  move %9.2e m  deflection %7.4f m  %s\n",
                  h[k].step, -h[k].total.force_gff_N.x(), h[k].force_change_rel, h[k].shape_change_m,
                  h[k].max_deflection_m, h[k].structure_status.c_str());
  }
  // Per sail: the largest deflection from the mould, its node (i along the chord, j up the
  // luff) and the share of nodes loaded the other way from a drawing sail (pressure > 0 along
  // the +normal: on the sloop a drawing genoa has none; the sail backed).
  void print_sails() const {
    for (const auto& st : ev.runner().snapshot().sails) {
      const auto& d = st.node_deflection_m;
      if (d.empty()) continue;
      const size_t k = static_cast<size_t>(std::max_element(d.begin(), d.end()) - d.begin());
      const int ni = st.mould_structure.ni;
      size_t backed = 0;
      for (double p : st.node_pressure_Pa) backed += p > 0.0 ? 1 : 0;
      std::printf("    %-6s deflection %.4f m at node i %d j %d of %d x %d, backed %.1f %%\n",
                  st.name.c_str(), d[k], static_cast<int>(k) % ni, static_cast<int>(k) / ni, ni,
                  st.mould_structure.nj,
                  100.0 * static_cast<double>(backed) / static_cast<double>(st.node_pressure_Pa.size()));
    }
  }
  double g(const vpp::detail::Evaluation& e) const {
    return e.row.heeling_moment_Nm / o.heeling_moment_limit_Nm - 1;
  }
  // SHEET_VAR moved until the moment is at the limit (secant from x's own sheeting).
  void trade(std::vector<double> x, size_t sheet) {
    double s0 = x[sheet], g0 = g(run("trade", x));
    double s1 = s0 + (g0 > 0 ? 0.5 : -0.5);
    for (int k = 0; k < 4; ++k) {
      x[sheet] = s1;
      const auto& e = run("trade", x);
      if (e.refused) return;
      const double g1 = g(e);
      if (std::abs(g1) < 1e-3 || g1 == g0) return;
      const double s2 = s1 - g1 * (s1 - s0) / (g1 - g0);
      s0 = s1, g0 = g1, s1 = s2;
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::cerr << "usage: vpp_trim_scan PROJECT AWA_deg X VAR VALUES [--trade SHEET_VAR]\n"
                 "       vpp_trim_scan PROJECT AWA_deg X --line X1 T_VALUES\n";
    return 2;
  }
  const io::LoadedProject lp = io::load_project(argv[1]);
  const auto section = vpp::read_project_vpp(lp.project, argv[1]);
  if (!section) {
    std::cerr << argv[1] << ": no vpp section\n";
    return 2;
  }
  const vpp::BestTrimOptions o = vpp::best_trim_options(*section);
  const double awa = std::stod(argv[2]);
  const std::vector<double> x = numbers(argv[3]);
  const bool line = std::string(argv[4]) == "--line";
  if (line && argc < 7) {
    std::cerr << "vpp_trim_scan: --line needs X1 and T_VALUES\n";
    return 2;
  }
  const size_t var = line ? 0 : std::stoul(argv[4]);
  const std::vector<double> x1 = line ? numbers(argv[5]) : std::vector<double>{};
  const std::vector<double> values = numbers(argv[line ? 6 : 5]);
  const bool trade = !line && argc >= 8 && std::string(argv[6]) == "--trade";
  const size_t sheet = trade ? std::stoul(argv[7]) : 0;
  vpp::detail::Evaluator ev(lp.project.analysis, o);
  Scan scan{ev, o, o.aws_mps.at(0), awa};
  scan.steps = std::string(argv[argc - 1]) == "--steps";
  std::vector<double> drawn;
  for (size_t k = 0; k < ev.sail_count(); ++k) drawn.insert(drawn.end(), {0.0, 0.0, 1.0});
  scan.run("drawn", drawn);
  scan.run("base", x);
  if (line) {
    if (x1.size() != x.size()) {
      std::cerr << "vpp_trim_scan: X1 has " << x1.size() << " numbers, X " << x.size() << "\n";
      return 2;
    }
    for (double t : values) {
      std::vector<double> y = x;
      for (size_t i = 0; i < y.size(); ++i) y[i] += t * (x1[i] - x[i]);
      std::printf("t %.4f ", t);
      scan.run("line", y);
    }
    return 0;
  }
  for (double v : values) {
    std::vector<double> y = x;
    y[var] = v;
    if (trade)
      scan.trade(y, sheet);
    else
      scan.run("point", y);
    scan.run("repeat", x);
  }
  return 0;
}
