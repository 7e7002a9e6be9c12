// SPDX-License-Identifier: GPL-3.0-or-later
// The onset flow the sails see: the apparent wind at every height (docs/theory.md §1).
#pragma once
#include <cmath>
#include "core/constants.h"
#include "core/types.h"

namespace telltale::wind {

/// Apparent-wind field as a function of height above the water (twisted flow).
/// Horizontal, in the GFF: X downwind, Y starboard. On port tack (gamma > 0) the
/// apparent wind blows towards +Y: V_A = |V_A| (cos beta, sin beta, 0).
class OnsetFlow {
 public:
  virtual ~OnsetFlow() = default;
  /// Apparent wind velocity at height z_m [m above the water], GFF [m/s].
  virtual Vec3 apparent_velocity_gff_mps(double z_m) const = 0;
  /// Apparent wind angle beta(z) from the course [deg].
  double apparent_angle_deg(double z_m) const {
    const Vec3 v = apparent_velocity_gff_mps(z_m);
    return std::atan2(v.y(), v.x()) / constants::kDegToRad;
  }
  double apparent_speed_mps(double z_m) const { return apparent_velocity_gff_mps(z_m).norm(); }
};

/// Uniform apparent wind given directly (angle beta and speed): the paper's Test 2.
class UniformApparentWind final : public OnsetFlow {
 public:
  UniformApparentWind(double beta_deg, double speed_mps)
      : v_(speed_mps * std::cos(beta_deg * constants::kDegToRad),
           speed_mps * std::sin(beta_deg * constants::kDegToRad), 0.0) {}
  Vec3 apparent_velocity_gff_mps(double) const override { return v_; }

 private:
  Vec3 v_;
};

}  // namespace telltale::wind
