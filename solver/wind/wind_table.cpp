// SPDX-License-Identifier: GPL-3.0-or-later
// The one place where the limits of the wind fields are written.
#include "wind/wind_table.h"

namespace telltale::wind {

const opt::EnumNames<WindMode> kWindModeNames{{WindMode::kTrueWind, "true_wind"},
                                              {WindMode::kApparentDirect, "apparent"}};
const opt::EnumNames<GradientKind> kGradientKindNames{{GradientKind::kPowerLaw, "power_law"},
                                                      {GradientKind::kUniform, "uniform"},
                                                      {GradientKind::kLogLaw, "log_law"},
                                                      {GradientKind::kTable, "table"}};

namespace {

#define TT_REF(member)   \
  [](auto& o) -> auto& { \
    return o.member;     \
  }

opt::Table<WindSpec> make_wind() {
  using W = WindSpec;
  return {
      opt::enumeration<W>("mode", "Mode", kWindModeNames,
                          "true wind + gradient + boat speed, or a uniform apparent wind", TT_REF(mode)),
      opt::scalar<W>("true_wind_speed_mps", "True wind speed", "m/s", 0.0, 60.0, "V_T at reference_height_m",
                     TT_REF(true_wind_speed_mps)),
      opt::scalar<W>("reference_height_m", "Reference height", "m", 0.1, 200.0, "H_W",
                     TT_REF(reference_height_m)),
      opt::scalar<W>("true_wind_angle_deg", "True wind angle", "deg", -180.0, 180.0,
                     "gamma from the course, + port tack", TT_REF(true_wind_angle_deg)),
      opt::scalar<W>("boat_speed_mps", "Boat speed", "m/s", 0.0, 30.0, "V_B", TT_REF(boat_speed_mps)),
      opt::scalar<W>("apparent_angle_deg", "Apparent angle", "deg", -180.0, 180.0, "beta (`apparent`)",
                     TT_REF(apparent_angle_deg)),
      opt::scalar<W>("apparent_speed_mps", "Apparent speed", "m/s", 0.01, 80.0, "abs(V_A) (`apparent`)",
                     TT_REF(apparent_speed_mps)),
  };
}

opt::Table<WindGradient> make_gradient() {
  using G = WindGradient;
  return {
      opt::enumeration<G>("kind", "Gradient", kGradientKindNames, "wind gradient", TT_REF(kind)),
      opt::scalar<G>("power_exponent", "Power-law exponent", "", 0.0, 1.0, "power law",
                     TT_REF(power_exponent)),
      opt::scalar<G>("roughness_z0_m", "Roughness z0", "m", 1e-6, 1.0, "log law", TT_REF(roughness_z0_m)),
  };
}

#undef TT_REF

}  // namespace

const opt::Table<WindSpec>& wind_table() {
  static const opt::Table<WindSpec> t = make_wind();
  return t;
}
const opt::Table<WindGradient>& gradient_table() {
  static const opt::Table<WindGradient> t = make_gradient();
  return t;
}

}  // namespace telltale::wind
