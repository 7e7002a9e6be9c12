// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/depower.h"

#include <cmath>
#include <limits>

#include "vpp/detail/roots.h"

namespace telltale::vpp {
namespace {

bool feasible(const Equilibrium& e, double max_heel_rad) {
  return e.converged() && e.heel_rad <= max_heel_rad;
}

}  // namespace

TrimmedPoint fastest_trim(const EquilibriumSolver& solver, double tws, double twa, double max_heel_rad,
                          const DepowerOptions& o) {
  TrimmedPoint best;
  auto solve = [&](double flat, double reef) {
    ++best.equilibria;
    return solver.solve(tws, twa, SailTrim{flat, reef});
  };
  std::string last_reason;
  for (double reef = 1.0; reef >= o.reef_min - 1e-9; reef -= o.reef_step) {
    const Equilibrium at_min = solve(o.flat_min, reef);
    if (!feasible(at_min, max_heel_rad)) {
      last_reason = at_min.converged() ? "heel above the limit at the lowest flat and reef" : at_min.reason;
      if (at_min.status == EquilibriumStatus::kNoDrive || at_min.status == EquilibriumStatus::kTooFast) break;
      continue;  // over-powered or over-heeled: reef further
    }
    // Largest feasible flat: heel grows with flat, so bisect on feasibility.
    double f_ok = o.flat_min, f_bad = 1.0;
    if (feasible(solve(1.0, reef), max_heel_rad)) {
      f_ok = 1.0;
    } else {
      while (f_bad - f_ok > o.flat_xtol) {
        const double mid = 0.5 * (f_ok + f_bad);
        (feasible(solve(mid, reef), max_heel_rad) ? f_ok : f_bad) = mid;
      }
    }
    auto speed = [&](double flat) {
      const Equilibrium e = solve(flat, reef);
      return feasible(e, max_heel_rad) ? e.boat_speed_mps : -std::numeric_limits<double>::infinity();
    };
    const double flat =
        f_ok - o.flat_min > o.flat_xtol ? golden_max(speed, o.flat_min, f_ok, o.flat_xtol).x : f_ok;
    // The golden section's best may sit a hair inside the bracket: compare with f_ok.
    Equilibrium e = solve(flat, reef), e_top = solve(f_ok, reef);
    const bool top = feasible(e_top, max_heel_rad) &&
                     (!feasible(e, max_heel_rad) || e_top.boat_speed_mps >= e.boat_speed_mps);
    best.found = true;
    best.trim = SailTrim{top ? f_ok : flat, reef};
    best.eq = top ? e_top : e;
    return best;
  }
  best.reason = last_reason.empty() ? "no trim gives an equilibrium" : last_reason;
  return best;
}

}  // namespace telltale::vpp
