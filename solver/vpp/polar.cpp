// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/polar.h"

#include <cmath>

#include "core/constants.h"
#include "vpp/detail/roots.h"
#include "wind/wind.h"

namespace telltale::vpp {
namespace {

constexpr double kDeg = constants::kDegToRad;

VmgPoint best_vmg(const EquilibriumSolver& solver, const Boat& boat, double tws_kn, const PolarOptions& o) {
  VmgPoint best;
  best.tws_kn = tws_kn;
  auto vmg = [&](double twa_deg) {
    const TrimmedPoint p = polar_point(solver, boat, tws_kn, twa_deg, o.depower);
    // No equilibrium (pinching): a value below any VMG that rises with the angle, so the
    // golden section moves away from the infeasible side.
    return p.found ? p.eq.boat_speed_mps * std::cos(twa_deg * kDeg) : -1.0 + 1e-3 * twa_deg;
  };
  const MaxResult m = golden_max(vmg, o.vmg_twa_min_deg, o.vmg_twa_max_deg, o.vmg_twa_xtol_deg);
  const TrimmedPoint p = polar_point(solver, boat, tws_kn, m.x, o.depower);
  if (!p.found) return best;
  best.found = true;
  best.twa_deg = m.x;
  best.boat_speed_kn = wind::mps_to_knots(p.eq.boat_speed_mps);
  best.vmg_kn = best.boat_speed_kn * std::cos(m.x * kDeg);
  best.heel_deg = p.eq.heel_rad / kDeg;
  return best;
}

}  // namespace

TrimmedPoint polar_point(const EquilibriumSolver& solver, const Boat& boat, double tws_kn, double twa_deg,
                         const DepowerOptions& depower) {
  return fastest_trim(solver, wind::knots_to_mps(tws_kn), twa_deg * kDeg, boat.stability.max_heel_deg * kDeg,
                      depower);
}

Polar compute_polar(const Boat& boat, const SailForceSource& sails, const PolarOptions& o,
                    const std::function<void(int, int)>& progress) {
  const Resistance hull(boat, o.water);
  const RightingMoment righting(boat, o.water);
  const EquilibriumSolver solver(hull, righting, sails, o.equilibrium);
  Polar polar;
  const int total = static_cast<int>(o.tws_kn.size() * (o.twa_deg.size() + 1));
  int done = 0;
  for (double tws : o.tws_kn) {
    for (double twa : o.twa_deg) {
      polar.points.push_back({tws, twa, polar_point(solver, boat, tws, twa, o.depower)});
      if (progress) progress(++done, total);
    }
  }
  for (double tws : o.tws_kn) {
    polar.vmg.push_back(best_vmg(solver, boat, tws, o));
    if (progress) progress(++done, total);
  }
  return polar;
}

io::CsvTable polar_table(const Polar& polar) {
  io::CsvTable t;
  t.header = {"tws_kn",
              "twa_deg",
              "status",
              "boat_speed_kn",
              "vmg_kn",
              "heel_deg",
              "leeway_deg",
              "awa_deg",
              "aws_kn",
              "flat",
              "reef",
              "drive_N",
              "resistance_N",
              "heeling_moment_Nm",
              "righting_moment_Nm",
              "force_residual_N",
              "moment_residual_Nm",
              "reason"};
  for (const auto& p : polar.points) {
    const Equilibrium& e = p.point.eq;
    const bool ok = p.point.found;
    const double v_kn = ok ? wind::mps_to_knots(e.boat_speed_mps) : 0.0;
    auto num = [&](double x) -> io::CsvCell { return ok ? io::CsvCell(x) : io::CsvCell(std::string()); };
    t.rows.push_back({p.tws_kn, p.twa_deg, std::string(ok ? "converged" : "not_found"), num(v_kn),
                      num(v_kn * std::cos(p.twa_deg * kDeg)), num(e.heel_rad / kDeg),
                      num(e.leeway_rad / kDeg), num(e.sails.wind.angle_rad / kDeg),
                      num(wind::mps_to_knots(e.sails.wind.speed_mps)), num(p.point.trim.flat),
                      num(p.point.trim.reef), num(e.sails.drive_N), num(e.resistance.total_N()),
                      num(e.sails.heeling_moment_Nm), num(e.righting_moment_Nm), num(e.force_residual_N),
                      num(e.moment_residual_Nm), ok ? std::string() : p.point.reason});
  }
  return t;
}

io::CsvTable vmg_table(const Polar& polar) {
  io::CsvTable t;
  t.header = {"tws_kn", "status", "twa_deg", "boat_speed_kn", "vmg_kn", "heel_deg"};
  for (const auto& v : polar.vmg) {
    auto num = [&](double x) -> io::CsvCell { return v.found ? io::CsvCell(x) : io::CsvCell(std::string()); };
    t.rows.push_back({v.tws_kn, std::string(v.found ? "converged" : "not_found"), num(v.twa_deg),
                      num(v.boat_speed_kn), num(v.vmg_kn), num(v.heel_deg)});
  }
  return t;
}

void write_polar(const std::filesystem::path& dir, const Polar& polar) {
  io::write_csv(dir / "polar.csv", polar_table(polar));
  io::write_csv(dir / "vmg.csv", vmg_table(polar));
}

}  // namespace telltale::vpp
