// SPDX-License-Identifier: GPL-3.0-or-later
#include "wind/wind.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "wind/wind_table.h"

namespace telltale::wind {
namespace {

constexpr double kDeg = constants::kDegToRad;

double table_factor(const std::vector<std::pair<double, double>>& t, double z) {
  if (z <= t.front().first) return t.front().second;
  if (z >= t.back().first) return t.back().second;
  const auto hi = std::upper_bound(
      t.begin(), t.end(), z, [](double zz, const std::pair<double, double>& p) { return zz < p.first; });
  const auto lo = hi - 1;
  const double s = (z - lo->first) / (hi->first - lo->first);
  return lo->second + s * (hi->second - lo->second);
}

void validate_table(const std::vector<std::pair<double, double>>& t, const std::string& pre, Validator& v) {
  v.require(!t.empty(), pre + "table.size() = 0, violated constraint: >= 1 (z, factor) pair");
  for (size_t k = 0; k < t.size(); ++k) {
    const std::string f = pre + "table[" + std::to_string(k) + "].";
    v.in_range(f + "z_m", t[k].first, 0.0, 1000.0, " m");
    v.in_range(f + "factor", t[k].second, 0.0, 10.0);
    if (k > 0)
      v.require(t[k].first > t[k - 1].first, f + "z_m = " + std::to_string(t[k].first) +
                                                 ", violated constraint: > table[" + std::to_string(k - 1) +
                                                 "].z_m = " + std::to_string(t[k - 1].first) +
                                                 " (strictly increasing)");
  }
}

}  // namespace

std::string to_string(GradientKind kind) {
  return opt::name_of(kGradientKindNames, kind);
}

GradientKind gradient_kind_from_string(const std::string& name) {
  if (const auto k = opt::value_of(kGradientKindNames, name)) return *k;
  throw ValidationError(
      {"gradient.kind = \"" + name + "\", violated constraint: one of uniform, power_law, log_law, table"});
}

double WindGradient::factor(double z_m, double h_w) const {
  const double z = std::max(z_m, kMinGradientHeight_m);
  switch (kind) {
    case GradientKind::kUniform:
      return 1.0;
    case GradientKind::kPowerLaw:
      return std::pow(z / h_w, power_exponent);
    case GradientKind::kLogLaw:
      // Below z0 the log law turns negative: hold f = 0 there.
      return std::log(std::max(z, roughness_z0_m) / roughness_z0_m) / std::log(h_w / roughness_z0_m);
    case GradientKind::kTable:
      return table.empty() ? 1.0 : table_factor(table, z);
  }
  return 1.0;
}

Validator WindGradient::validate(const std::string& pre) const {
  Validator v;
  opt::check_fields(gradient_table(), *this, pre, v);
  if (kind == GradientKind::kTable) validate_table(table, pre, v);
  return v;
}

Validator WindSpec::validate(const std::string& pre) const {
  Validator v;
  // Every field's range (wind_table.cpp), whichever the mode, so that what validates
  // also loads; the rules between fields below apply to the mode that uses them.
  opt::check_fields(wind_table(), *this, pre, v);
  opt::check_fields(gradient_table(), gradient, pre + "gradient.", v);
  if (mode == WindMode::kApparentDirect) return v;
  v.require(!(true_wind_speed_mps == 0.0 && boat_speed_mps == 0.0),
            pre + "true_wind_speed_mps = 0 and " + pre +
                "boat_speed_mps = 0, violated constraint: at least one > 0 (no apparent wind)");
  if (gradient.kind == GradientKind::kTable) validate_table(gradient.table, pre + "gradient.", v);
  if (gradient.kind == GradientKind::kLogLaw && std::isfinite(gradient.roughness_z0_m))
    v.require(reference_height_m > gradient.roughness_z0_m,
              pre + "reference_height_m = " + std::to_string(reference_height_m) +
                  " m, violated constraint: > gradient.roughness_z0_m = " +
                  std::to_string(gradient.roughness_z0_m) + " m");
  return v;
}

TrueWindOnsetFlow::TrueWindOnsetFlow(const WindSpec& spec) : spec_(spec) {
  spec_.validate().throw_if_any();
  const double g = spec_.true_wind_angle_deg * kDeg;
  true_dir_ = Vec3(std::cos(g), std::sin(g), 0.0);
}

Vec3 TrueWindOnsetFlow::true_velocity_gff_mps(double z_m) const {
  return spec_.true_wind_speed_mps * spec_.gradient.factor(z_m, spec_.reference_height_m) * true_dir_;
}

Vec3 TrueWindOnsetFlow::apparent_velocity_gff_mps(double z_m) const {
  // The boat moves along -X at V_B; in the boat's view the air gains +V_B along X.
  return true_velocity_gff_mps(z_m) + spec_.boat_speed_mps * Vec3::UnitX();
}

std::unique_ptr<OnsetFlow> make_onset_flow(const WindSpec& spec) {
  spec.validate().throw_if_any();
  if (spec.mode == WindMode::kApparentDirect)
    return std::make_unique<UniformApparentWind>(spec.apparent_angle_deg, spec.apparent_speed_mps);
  return std::make_unique<TrueWindOnsetFlow>(spec);
}

double reference_speed_mps(const OnsetFlow& flow, double z_ref_m) {
  return flow.apparent_speed_mps(z_ref_m);
}

double total_head_H(const OnsetFlow& flow, double z_m, double V_R_mps) {
  Validator v;
  v.positive("V_R_mps", V_R_mps, " m/s");
  v.throw_if_any();
  const double va = flow.apparent_speed_mps(z_m);
  return 1.0 - va * va / (V_R_mps * V_R_mps);
}

}  // namespace telltale::wind
