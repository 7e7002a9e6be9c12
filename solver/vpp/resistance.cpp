// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/resistance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/constants.h"

namespace telltale::vpp {

double foil_form_factor(double tc) {
  return 1.0 + 2.0 * tc + 60.0 * tc * tc * tc * tc;
}

Resistance::Resistance(Boat boat, Water water)
    : boat_(std::move(boat)),
      water_(water),
      residuary_(boat_.hull, water_),
      sc_m2_(canoe_wetted_area_m2(boat_.hull)) {}

double Resistance::froude(double speed_mps) const {
  return speed_mps / std::sqrt(constants::kGravity_ms2 * boat_.hull.lwl_m);
}

double Resistance::max_speed_mps() const {
  return HullResiduary::kFnMax * std::sqrt(constants::kGravity_ms2 * boat_.hull.lwl_m);
}

double Resistance::foil_friction_N(const Foil& foil, double v) const {
  const double re = v * foil.mean_chord_m() / water_.nu_m2s;
  return 0.5 * water_.rho_kgm3 * v * v * foil.wetted_area_m2() * ittc57_cf(re) *
         foil_form_factor(foil.thickness_ratio);
}

ResistanceBreakdown Resistance::at(double v, double heel_rad, double heeling_force_N) const {
  // The top of the speed scan is max_speed_mps(): allow its rounding (1e-12) above 0.75.
  const double fn_raw = froude(v);
  if (!(v > 0.0) || fn_raw > HullResiduary::kFnMax * (1.0 + 1e-12))
    throw std::out_of_range("Resistance: boat speed " + std::to_string(v) + " m/s (Fn " +
                            std::to_string(fn_raw) + "), valid 0 < Fn <= 0.75 (DSYHS 2008)");
  const double fn = std::min(fn_raw, HullResiduary::kFnMax);
  ResistanceBreakdown r;
  const double q = 0.5 * water_.rho_kgm3 * v * v;
  // DSYHS: Reynolds number of the canoe body on 0.7 Lwl (docs/vpp.md §2.3).
  r.friction_hull_N = q * sc_m2_ * ittc57_cf(v * 0.7 * boat_.hull.lwl_m / water_.nu_m2s);
  r.friction_keel_N = foil_friction_N(boat_.keel, v);
  r.friction_rudder_N = foil_friction_N(boat_.rudder, v);
  r.residuary_hull_N = residuary_.resistance_N(fn);
  r.residuary_hull_heel_N = hull_residuary_heel_delta_N(boat_.hull, fn, heel_rad, water_);
  r.viscous_heel_N = hull_viscous_heel_delta_N(boat_, v, heel_rad, water_);
  r.residuary_keel_N = keel_residuary_N(boat_, fn, water_);
  r.residuary_keel_heel_N = keel_residuary_heel_delta_N(boat_, fn, heel_rad, water_);
  r.induced_N = induced_resistance_N(boat_, heeling_force_N, v, heel_rad, water_);
  return r;
}

}  // namespace telltale::vpp
