// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/righting.h"

#include <cmath>
#include <vector>

#include "core/constants.h"

namespace telltale::vpp {

RightingMoment::RightingMoment(const Boat& boat, const Water& water)
    : weight_N_(boat.displacement_kg(water.rho_kgm3) * constants::kGravity_ms2),
      rm_per_deg_Nm_(boat.stability.rm_per_deg_Nm) {
  const auto& gz = boat.stability.gz_deg_m;
  if (gz.empty()) {
    max_heel_rad_ = 60.0 * constants::kDegToRad;
    return;
  }
  std::vector<double> x, y;
  for (const auto& [deg, m] : gz) {
    x.push_back(deg);
    y.push_back(m);
  }
  max_heel_rad_ = x.back() * constants::kDegToRad;
  gz_m_ = geometry::MonotoneCubic(std::move(x), std::move(y));
}

double RightingMoment::at_Nm(double heel_rad) const {
  const double deg = std::abs(heel_rad) / constants::kDegToRad;
  return gz_m_.empty() ? rm_per_deg_Nm_ * deg : weight_N_ * gz_m_(deg);
}

}  // namespace telltale::vpp
