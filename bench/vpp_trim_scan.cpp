// SPDX-License-Identifier: GPL-3.0-or-later
// A 1-D scan of the drive and the heeling moment along one trim variable around a given
// trim, the other variables fixed (docs/vpp.md §5.1c, "Why the genoa's twist stepped back"),
// with the same continued coupled runs as the best-trim table (vpp/detail/trim_evaluator.h).
//   vpp_trim_scan PROJECT AWA_deg X VAR VALUES [--trade SHEET_VAR]
// PROJECT: a project with a vpp section (e.g. bench/vpp_coarse_project.py's, reef "none", so
// that X is 3 numbers per sail: sheeting_deg, twist_deg, flat). X: the trim, comma-separated
// (the table row's). VAR: the index in X of the variable scanned; VALUES: its values,
// comma-separated. The runs go: the drawn trim from the mould, X, then for each value the
// trim with X[VAR] = value followed by X again, so that each scan point is continued from
// X's state and X's repeats measure the runs' own path noise (the drive at one trim reached
// from different predecessors). --trade SHEET_VAR: at each value, SHEET_VAR is also moved
// (secant, at most 4 runs) until the heeling moment is back within 0.1 % of the limit, so
// that the drive is compared at the limit (the trade the optimiser sees).
// One line per run: the kind (base, point, repeat, trade), the trim, drive N, M_h / limit,
// the smallest sail gap in panels (aero/sail_gap.h) or "refused".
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
      std::printf("  drive %9.3f N  Mh/limit %8.5f  gap %6.3f panels  steps %d\n", e.row.drive_N,
                  e.row.heeling_moment_Nm / o.heeling_moment_limit_Nm, gap_panels(), e.steps);
    std::fflush(stdout);
    return e;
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
    std::cerr << "usage: vpp_trim_scan PROJECT AWA_deg X VAR VALUES [--trade SHEET_VAR]\n";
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
  const size_t var = std::stoul(argv[4]);
  const std::vector<double> values = numbers(argv[5]);
  const bool trade = argc >= 8 && std::string(argv[6]) == "--trade";
  const size_t sheet = trade ? std::stoul(argv[7]) : 0;
  std::vector<double> reference;
  vpp::detail::Evaluator ev(lp.project.analysis, o, reference);
  Scan scan{ev, o, o.aws_mps.at(0), awa};
  std::vector<double> drawn;
  for (size_t k = 0; k < ev.sail_count(); ++k) drawn.insert(drawn.end(), {0.0, 0.0, 1.0});
  scan.run("drawn", drawn);
  scan.run("base", x);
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
