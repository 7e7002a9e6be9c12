// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/scene_content.h"

#include <algorithm>
#include <cmath>

namespace telltale::viz {

std::size_t expected_scalar_count(const StructuredGrid& grid, ScalarLocation location) {
  if (grid.ni < 2 || grid.nj < 2) return 0;
  return location == ScalarLocation::kNode ? static_cast<std::size_t>(grid.ni * grid.nj)
                                           : static_cast<std::size_t>(grid.panel_count());
}

namespace {

void validate_layer(Validator& v, const std::string& name, const SurfaceLayer& layer) {
  const auto& g = layer.grid;
  v.require(g.ni >= 2 && g.nj >= 2, name + ".grid = " + std::to_string(g.ni) + " x " + std::to_string(g.nj) +
                                        ", violated constraint: ni >= 2 and nj >= 2");
  v.require(
      g.points_gff_m.size() == static_cast<std::size_t>(std::max(0, g.ni * g.nj)),
      name + ".grid.points_gff_m has " + std::to_string(g.points_gff_m.size()) + " points, expected ni*nj");
  const bool finite_points =
      std::all_of(g.points_gff_m.begin(), g.points_gff_m.end(), [](const Vec3& p) { return p.allFinite(); });
  v.require(finite_points, name + ".grid has a non-finite point");
  const auto& s = layer.scalar;
  if (s.values.empty()) return;
  const std::size_t want = expected_scalar_count(g, s.location);
  v.require(s.values.size() == want, name + ".scalar.values has " + std::to_string(s.values.size()) +
                                         " values, expected " + std::to_string(want));
  const bool finite =
      std::all_of(s.values.begin(), s.values.end(), [](double x) { return std::isfinite(x); });
  v.require(finite, name + ".scalar '" + s.title + "' has a non-finite value");
}

void validate_body(Validator& v, const std::string& name, const BodyLayer& body) {
  const int nv = static_cast<int>(body.vertices_gff_m.size());
  bool in_range = true;
  for (const auto& p : body.panels)
    for (int c = 0; c < (p[3] < 0 ? 3 : 4); ++c) in_range = in_range && p[c] >= 0 && p[c] < nv;
  v.require(in_range, name + ".panels: a vertex index out of range [0, " + std::to_string(nv) + ")");
  const bool finite_points = std::all_of(body.vertices_gff_m.begin(), body.vertices_gff_m.end(),
                                         [](const Vec3& p) { return p.allFinite(); });
  v.require(finite_points, name + ".vertices_gff_m has a non-finite point");
  bool finite_lines = true;
  for (const auto& l : body.lines_gff_m)
    for (const Vec3& p : l) finite_lines = finite_lines && p.allFinite();
  v.require(finite_lines, name + ".lines_gff_m has a non-finite point");
  const auto& s = body.scalar;
  if (s.values.empty()) return;
  v.require(s.location == ScalarLocation::kPanel && s.values.size() == body.panels.size(),
            name + ".scalar.values has " + std::to_string(s.values.size()) +
                " values, expected one per panel (" + std::to_string(body.panels.size()) + ")");
  v.require(std::all_of(s.values.begin(), s.values.end(), [](double x) { return std::isfinite(x); }),
            name + ".scalar '" + s.title + "' has a non-finite value");
}

template <class Layer>
std::optional<ScalarRange> range_of(const std::vector<Layer>& layers) {
  std::optional<ScalarRange> range;
  for (const auto& layer : layers) {
    for (double x : layer.scalar.values) {
      if (!range) range = ScalarRange{x, x};
      range->min = std::min(range->min, x);
      range->max = std::max(range->max, x);
    }
  }
  if (range && !(range->min < range->max)) {
    range->min -= 1e-9;
    range->max += 1e-9;
  }
  return range;
}

}  // namespace

Validator validate(const SceneContent& scene) {
  Validator v;
  for (std::size_t k = 0; k < scene.sails.size(); ++k)
    validate_layer(v, "sails[" + std::to_string(k) + "]", scene.sails[k]);
  for (std::size_t k = 0; k < scene.wakes.size(); ++k)
    validate_layer(v, "wakes[" + std::to_string(k) + "]", scene.wakes[k]);
  for (std::size_t k = 0; k < scene.bodies.size(); ++k)
    validate_body(v, "bodies[" + std::to_string(k) + "]", scene.bodies[k]);
  if (scene.sail_range) {
    v.require(std::isfinite(scene.sail_range->min) && std::isfinite(scene.sail_range->max) &&
                  scene.sail_range->min < scene.sail_range->max,
              "sail_range = [" + std::to_string(scene.sail_range->min) + ", " +
                  std::to_string(scene.sail_range->max) + "], violated constraint: finite and min < max");
  }
  return v;
}

double leeward_sign_y(const StructuredGrid& grid) {
  // Sum over rows of the bulge (mid-chord node minus the chord line's midpoint): the
  // mould is convex to leeward, so its Y component points to the leeward side.
  double bulge_y = 0.0;
  for (int j = 0; j < grid.nj; ++j) {
    const Vec3 mid_chord = 0.5 * (grid.at(0, j) + grid.at(grid.ni - 1, j));
    bulge_y += grid.at(grid.ni / 2, j).y() - mid_chord.y();
  }
  return bulge_y < 0.0 ? -1.0 : 1.0;
}

std::optional<ScalarRange> data_range(const std::vector<SurfaceLayer>& layers) {
  return range_of(layers);
}
std::optional<ScalarRange> data_range(const std::vector<BodyLayer>& layers) {
  return range_of(layers);
}

}  // namespace telltale::viz
