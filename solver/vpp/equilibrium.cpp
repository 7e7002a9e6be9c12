// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/equilibrium.h"

#include <cmath>
#include <sstream>

#include "core/constants.h"
#include "vpp/detail/roots.h"

namespace telltale::vpp {
namespace {

constexpr double kHeelScanStep_rad = 2.5 * constants::kDegToRad;
constexpr double kHeelXtol_rad = 1e-13;  // Brent stops at ~1e-13 rad: RM error ~1e-8 N m
constexpr double kSpeedXtol_mps = 1e-12;

// Whicker & Fehlner lift-curve slope per rad of an unswept foil of effective aspect ratio ar.
double lift_slope_per_rad(double ar) {
  return 5.7 * ar / (1.8 + std::sqrt(ar * ar + 4.0));
}

std::string describe(const char* what, double v_mps, double value, const char* unit) {
  std::ostringstream os;
  os << what << " (at boat speed " << v_mps << " m/s: " << value << unit << ")";
  return os.str();
}

}  // namespace

const char* to_string(EquilibriumStatus s) {
  switch (s) {
    case EquilibriumStatus::kConverged:
      return "converged";
    case EquilibriumStatus::kNoDrive:
      return "no_drive";
    case EquilibriumStatus::kTooFast:
      return "too_fast";
    case EquilibriumStatus::kOverpowered:
      return "overpowered";
    case EquilibriumStatus::kNotConverged:
      return "not_converged";
  }
  return "unknown";
}

EquilibriumSolver::EquilibriumSolver(const Resistance& hull, const RightingMoment& righting,
                                     const SailForceSource& sails, EquilibriumOptions options)
    : hull_(hull), righting_(righting), sails_(sails), opt_(options) {}

double EquilibriumSolver::clr_depth_m() const {
  return hull_.boat().clr_lever_m();
}

EquilibriumSolver::HeelSolve EquilibriumSolver::heel_at(double tws, double twa, double v,
                                                        const SailTrim& trim) const {
  HeelSolve out;
  SailForces last;
  auto residual = [&](double phi) {
    last = sail_forces(sails_, {tws, twa, v, phi}, trim, clr_depth_m(), opt_.rho_air_kgm3,
                       hull_.boat().rig.windage_cda_m2);
    ++out.evaluations;
    return last.heeling_moment_Nm - righting_.at_Nm(phi);
  };
  double lo = 0.0, f_lo = residual(0.0);
  if (f_lo <= 0.0) {  // no heeling moment: upright
    out.ok = true;
    out.sails = last;
    return out;
  }
  const double phi_max = righting_.max_heel_rad();
  for (double hi = kHeelScanStep_rad; lo < phi_max; hi += kHeelScanStep_rad) {
    hi = std::min(hi, phi_max);
    const double f_hi = residual(hi);
    if (f_hi <= 0.0) {
      const RootResult r = brent_root(residual, lo, hi, f_lo, f_hi, kHeelXtol_rad);
      out.heel_rad = r.x;
      residual(r.x);  // leave `last` at the root
      out.sails = last;
      out.ok = true;
      return out;
    }
    lo = hi;
    f_lo = f_hi;
  }
  out.sails = last;
  return out;  // heeling moment above the righting moment up to phi_max
}

double EquilibriumSolver::leeway_rad(double side_force_N, double v) const {
  const Boat& b = hull_.boat();
  // Effective aspect ratio 2 span^2 / area: the hull acts as an end plate (mirror).
  auto lift = [](const Foil& f) {
    return f.area_m2() * lift_slope_per_rad(2.0 * f.span_m * f.span_m / f.area_m2());
  };
  const double q = 0.5 * hull_.water().rho_kgm3 * v * v;
  return side_force_N / (q * (lift(b.keel) + lift(b.rudder)));
}

Equilibrium EquilibriumSolver::solve(double tws, double twa, const SailTrim& trim) const {
  Equilibrium eq;
  HeelSolve heel;
  auto force_residual = [&](double v) {
    heel = heel_at(tws, twa, v, trim);
    eq.evaluations += heel.evaluations;
    if (!heel.ok) return std::nan("");
    eq.resistance = hull_.at(v, heel.heel_rad, heel.sails.heeling_N);
    return heel.sails.drive_N - eq.resistance.total_N();
  };
  // Scan the whole DSYHS speed range and keep the fastest stable root (drive - resistance
  // falling through 0): at low Fn the induced-resistance floor can make a spurious slow
  // root (a boat stuck at 1 kn in 20 kn of wind) below the real one.
  const double v_max = hull_.max_speed_mps();
  const double v_min = v_max * opt_.min_froude / HullResiduary::kFnMax;
  const double dv = (v_max - v_min) / opt_.speed_scan_steps;
  double lo = v_min, f_lo = force_residual(lo);
  if (std::isnan(f_lo)) {
    eq.status = EquilibriumStatus::kOverpowered;
    eq.reason = describe("heeling moment above the righting moment at every heel", lo,
                         heel.sails.heeling_moment_Nm, " N m");
    return eq;
  }
  bool bracketed = false;
  double a = 0.0, b = 0.0, fa = 0.0, fb = 0.0;
  for (int k = 1; k <= opt_.speed_scan_steps; ++k) {
    const double hi = k == opt_.speed_scan_steps ? v_max : v_min + k * dv;
    const double f_hi = force_residual(hi);
    if (std::isnan(f_hi)) break;  // over-powered from here up: the roots below stand
    if (f_lo > 0.0 && f_hi <= 0.0) {
      bracketed = true;
      a = lo, b = hi, fa = f_lo, fb = f_hi;
    }
    lo = hi;
    f_lo = f_hi;
  }
  if (!bracketed) {
    const bool overpowered = lo < v_max;
    eq.status = overpowered  ? EquilibriumStatus::kOverpowered
                : f_lo > 0.0 ? EquilibriumStatus::kTooFast
                             : EquilibriumStatus::kNoDrive;
    eq.reason =
        overpowered ? describe("heeling moment above the righting moment at every heel", lo + dv,
                               heel.sails.heeling_moment_Nm, " N m")
        : f_lo > 0.0
            ? describe("drive above resistance at Fn 0.75, the end of the DSYHS range", v_max, f_lo, " N")
            : describe("drive below resistance at every speed up to Fn 0.75", v_max, f_lo, " N");
    return eq;
  }
  const RootResult r = brent_root(force_residual, a, b, fa, fb, kSpeedXtol_mps);
  eq.boat_speed_mps = r.x;
  eq.force_residual_N = force_residual(r.x);  // leaves heel, resistance at the root
  eq.heel_rad = heel.heel_rad;
  eq.sails = heel.sails;
  eq.righting_moment_Nm = righting_.at_Nm(heel.heel_rad);
  eq.moment_residual_Nm = heel.sails.heeling_moment_Nm - eq.righting_moment_Nm;
  eq.leeway_rad = leeway_rad(heel.sails.heeling_N * std::cos(heel.heel_rad), r.x);
  const bool ok = std::abs(eq.force_residual_N) <= opt_.force_tolerance_N &&
                  std::abs(eq.moment_residual_Nm) <= opt_.moment_tolerance_Nm;
  eq.status = ok ? EquilibriumStatus::kConverged : EquilibriumStatus::kNotConverged;
  if (!ok) {
    std::ostringstream os;
    os << "residuals above tolerance: force " << eq.force_residual_N << " N, moment " << eq.moment_residual_Nm
       << " N m";
    eq.reason = os.str();
  }
  return eq;
}

}  // namespace telltale::vpp
