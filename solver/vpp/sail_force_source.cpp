// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/sail_force_source.h"

#include <cmath>

namespace telltale::vpp {

ApparentWind apparent_wind(double tws_mps, double twa_rad, double boat_speed_mps, double heel_rad) {
  // docs/theory.md §1: V_A = V_T (cos gamma, sin gamma) + V_B (1, 0) in the boat's axes
  // (X aft, Y to leeward on port tack); the heeled sail plane sees Y times cos(heel).
  const double u = tws_mps * std::cos(twa_rad) + boat_speed_mps;
  const double v = tws_mps * std::sin(twa_rad) * std::cos(heel_rad);
  return {std::atan2(v, u), std::hypot(u, v)};
}

SailForces sail_forces(const SailForceSource& source, const OperatingPoint& op, const SailTrim& trim,
                       double clr_depth_m, double rho_air_kgm3, double windage_cda_m2) {
  SailForces f;
  f.coefficients = source.coefficients(op, trim);
  f.wind = apparent_wind(op.tws_mps, op.twa_rad, op.boat_speed_mps, op.heel_rad);
  const SailCoefficients& c = f.coefficients;
  const double q = 0.5 * rho_air_kgm3 * f.wind.speed_mps * f.wind.speed_mps;
  const double qa = q * c.area_m2;
  const double b = f.wind.angle_rad;
  f.drive_N = qa * (c.cl * std::sin(b) - c.cd() * std::cos(b)) - q * windage_cda_m2 * std::cos(b);
  f.heeling_N = qa * (c.cl * std::cos(b) + c.cd() * std::sin(b)) + q * windage_cda_m2 * std::sin(b);
  f.heeling_moment_Nm = f.heeling_N * (c.ce_height_m + clr_depth_m);
  return f;
}

}  // namespace telltale::vpp
