// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/overlay_content.h"

#include <algorithm>
#include <cmath>

namespace telltale::viz {

void PolylineSet::add(const std::vector<Vec3>& points, const std::vector<double>& point_values) {
  line_starts.push_back(static_cast<int>(points_gff_m.size()));
  points_gff_m.insert(points_gff_m.end(), points.begin(), points.end());
  values.insert(values.end(), point_values.begin(), point_values.end());
}

namespace {

void validate_lines(Validator& v, const std::string& name, const PolylineSet& s) {
  v.require(s.values.empty() || s.values.size() == s.points_gff_m.size(),
            name + ".values has " + std::to_string(s.values.size()) + " values, expected 0 or " +
                std::to_string(s.points_gff_m.size()) + " (one per point)");
  bool ordered = true;
  for (std::size_t k = 0; k < s.line_starts.size(); ++k) {
    const int end =
        k + 1 < s.line_starts.size() ? s.line_starts[k + 1] : static_cast<int>(s.points_gff_m.size());
    ordered = ordered && s.line_starts[k] >= 0 && end - s.line_starts[k] >= 2;
  }
  v.require(ordered, name + ".line_starts: every line needs at least 2 points, in order");
  v.require(
      std::all_of(s.points_gff_m.begin(), s.points_gff_m.end(), [](const Vec3& p) { return p.allFinite(); }),
      name + " has a non-finite point");
  v.require(std::all_of(s.values.begin(), s.values.end(), [](double x) { return std::isfinite(x); }),
            name + " has a non-finite value");
}

}  // namespace

Validator validate(const OverlayContent& c) {
  SceneContent ghosts;  // the surface checks of SceneContent
  ghosts.sails = c.ghosts;
  Validator v = validate(ghosts);
  validate_lines(v, "streamlines_windward", c.streamlines_windward);
  validate_lines(v, "streamlines_leeward", c.streamlines_leeward);
  validate_lines(v, "cords", c.cords);
  validate_lines(v, "transition_lines", c.transition_lines);
  validate_lines(v, "separation_lines", c.separation_lines);
  validate_lines(v, "mast", c.mast);
  validate_lines(v, "flow_lines", c.flow_lines);
  if (c.flow_slice) {  // the surface checks of SceneContent (grid size, values per node)
    SceneContent slice;
    slice.sails = {*c.flow_slice};
    const Validator checked = validate(slice);
    for (const std::string& m : checked.problems()) v.require(false, "flow_slice: " + m);
  }
  if (c.wind) {
    v.require(c.wind->masthead_gff_m.allFinite() && c.wind->velocity_gff_mps.allFinite() &&
                  c.wind->velocity_gff_mps.norm() > 0.0 && c.wind->length_m > 0.0,
              "wind: a non-finite or zero apparent wind, or a length <= 0, at the masthead");
  }
  v.require(std::all_of(c.cords.values.begin(), c.cords.values.end(), [](double t) { return t >= 0.0; }),
            "cords.values: a negative tension, violated constraint: tension >= 0 (slack cords carry 0)");
  for (const auto& f : c.forces) {
    v.require(f.centre_of_effort_gff_m.allFinite() && f.force_gff_N.allFinite(),
              "forces['" + f.sail + "'] has a non-finite centre of effort or force");
  }
  v.require(c.force_scale_m_per_N > 0.0 && std::isfinite(c.force_scale_m_per_N),
            "force_scale_m_per_N = " + std::to_string(c.force_scale_m_per_N) + ", violated constraint: > 0");
  v.require(c.marker_radius_m > 0.0 && std::isfinite(c.marker_radius_m),
            "marker_radius_m = " + std::to_string(c.marker_radius_m) + ", violated constraint: > 0");
  for (const auto& s : c.section_grids) {
    v.require(s.grid.ni >= 2 && s.grid.nj >= 2 &&
                  s.grid.points_gff_m.size() == static_cast<std::size_t>(s.grid.ni * s.grid.nj),
              "section_grids['" + s.sail + "'] = " + std::to_string(s.grid.ni) + " x " +
                  std::to_string(s.grid.nj) + ", violated constraint: ni, nj >= 2 with ni*nj points");
  }
  return v;
}

double fitted_force_scale_m_per_N(double largest_force_N, double sail_height_m) {
  if (!(largest_force_N > 0.0) || !(sail_height_m > 0.0)) return 1e-3;
  const double target_m_per_kN = 0.35 * sail_height_m / (largest_force_N * 1e-3);
  const double decade = std::pow(10.0, std::floor(std::log10(target_m_per_kN)));
  double best = decade;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (std::abs(std::log(m * decade / target_m_per_kN)) < std::abs(std::log(best / target_m_per_kN)))
      best = m * decade;
  }
  return best * 1e-3;
}

}  // namespace telltale::viz
