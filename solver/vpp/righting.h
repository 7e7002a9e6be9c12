// SPDX-License-Identifier: GPL-3.0-or-later
// Righting moment against heel: displacement x g x GZ(heel) from the boat's GZ curve
// (monotone cubic between its points), or a constant RM per degree.
#pragma once
#include "geometry/interp.h"
#include "vpp/boat.h"
#include "vpp/water.h"

namespace telltale::vpp {

class RightingMoment {
 public:
  RightingMoment(const Boat& boat, const Water& water = {});
  double at_Nm(double heel_rad) const;
  /// Largest heel the model covers: the GZ curve's last point, or 60 deg for the linear
  /// RM (beyond which "RM per degree" means nothing).
  double max_heel_rad() const { return max_heel_rad_; }

 private:
  geometry::MonotoneCubic gz_m_;  // against heel in degrees
  double weight_N_ = 0.0;
  double rm_per_deg_Nm_ = 0.0;
  double max_heel_rad_ = 0.0;
};

}  // namespace telltale::vpp
