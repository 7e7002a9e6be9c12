// SPDX-License-Identifier: GPL-3.0-or-later
// Wind specification -> onset flow (docs/theory.md §1). GFF: X downwind, Y starboard, Z up.
// True wind direction: the wind blows along (cos gamma, sin gamma, 0), gamma measured
// from the course (-X is the course, so gamma = 0 is a head wind blowing along +X) and
// positive on port tack (blowing towards +Y). The boat moves along -X at V_B, so the
// apparent wind is V_A(z) = V_W(z) (cos gamma, sin gamma, 0) + V_B (1, 0, 0).
#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/validation.h"
#include "wind/onset_flow.h"

namespace telltale::wind {

inline constexpr double kMpsPerKnot = 1852.0 / 3600.0;  // 1 kn = 1852 m/h (exact)
inline constexpr double knots_to_mps(double kn) {
  return kn * kMpsPerKnot;
}
inline constexpr double mps_to_knots(double mps) {
  return mps / kMpsPerKnot;
}

/// Heights at or below this are evaluated here (power and log laws are singular at 0).
inline constexpr double kMinGradientHeight_m = 1e-3;

enum class WindMode {
  kTrueWind,        ///< V_T at H_W with a gradient, gamma, V_B -> twisted apparent wind
  kApparentDirect,  ///< beta and |V_A| given, uniform with height (the paper's Test 2)
};

enum class GradientKind {
  kUniform,   ///< f = 1
  kPowerLaw,  ///< f = (z / H_W)^exponent
  kLogLaw,    ///< f = ln(z / z0) / ln(H_W / z0), z clamped to >= z0 (f >= 0)
  kTable,     ///< f from (z [m], factor) pairs, linear between, end values held outside
};

std::string to_string(GradientKind kind);  ///< "uniform", "power_law", "log_law", "table"
GradientKind gradient_kind_from_string(const std::string& name);  ///< throws ValidationError

struct WindGradient {
  GradientKind kind = GradientKind::kPowerLaw;
  double power_exponent = 1.0 / 7.0;  ///< docs/theory.md §1 default
  double roughness_z0_m = 2e-4;       ///< open sea (WMO / Wieringa 1992: ~0.0002 m)
  /// (height z [m], factor) pairs, z strictly increasing: V_W(z) = V_T * factor(z).
  std::vector<std::pair<double, double>> table;

  /// f(z) for a reference height H_W; z <= 0 is clamped to kMinGradientHeight_m.
  double factor(double z_m, double reference_height_m) const;
  Validator validate(const std::string& prefix = "") const;
};

struct WindSpec {
  WindMode mode = WindMode::kTrueWind;
  double true_wind_speed_mps = 6.0;  ///< V_T at reference_height_m
  double reference_height_m = 10.0;  ///< H_W
  WindGradient gradient;
  double true_wind_angle_deg = 40.0;  ///< gamma from the course, > 0 port tack
  double boat_speed_mps = 3.0;        ///< V_B along the course (-X)
  double apparent_angle_deg = 25.0;   ///< beta, kApparentDirect only
  double apparent_speed_mps = 10.0;   ///< |V_A|, kApparentDirect only

  /// Every field the mode uses is checked (name, value, limit).
  Validator validate(const std::string& prefix = "wind.") const;
};

/// Apparent wind from true wind, gradient and boat speed (twisted flow).
class TrueWindOnsetFlow final : public OnsetFlow {
 public:
  explicit TrueWindOnsetFlow(const WindSpec& spec);  ///< throws ValidationError
  Vec3 apparent_velocity_gff_mps(double z_m) const override;
  /// True wind velocity V_W(z) (cos gamma, sin gamma, 0) [m/s].
  Vec3 true_velocity_gff_mps(double z_m) const;

 private:
  WindSpec spec_;
  Vec3 true_dir_;
};

/// The onset flow of a spec: TrueWindOnsetFlow or UniformApparentWind. Throws
/// ValidationError when the spec is invalid.
std::unique_ptr<OnsetFlow> make_onset_flow(const WindSpec& spec);

/// Reference speed V_R = |V_A(z_ref)| (docs/theory.md §1 default: z_ref = centre-of-effort height).
double reference_speed_mps(const OnsetFlow& flow, double z_ref_m);

/// Total-head adjustment H(z) = 1 - |V_A(z)|^2 / V_R^2 (docs/theory.md §1), so that
/// Cp = 1 - (V/V_R)^2 - H(z) is 0 in the undisturbed flow. Throws ValidationError if
/// V_R is not positive and finite.
double total_head_H(const OnsetFlow& flow, double z_m, double V_R_mps);

}  // namespace telltale::wind
