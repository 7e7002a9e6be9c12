// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/sail_gap.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace telltale::aero {
namespace {

// Distance from p to panel (i, j) of g: to its plane (the normal of its diagonals) when
// p's foot falls inside the panel, else to its nearest corner.
double panel_distance_m(const StructuredGrid& g, int i, int j, const Vec3& p) {
  const Vec3 v[4] = {g.at(i, j), g.at(i + 1, j), g.at(i + 1, j + 1), g.at(i, j + 1)};
  double corner = std::numeric_limits<double>::infinity();
  for (const Vec3& c : v) corner = std::min(corner, (p - c).norm());
  const Vec3 n = (v[2] - v[0]).cross(v[3] - v[1]);
  if (!(n.norm() > 0.0)) return corner;
  const Vec3 u = n.normalized();
  const Vec3 c = 0.25 * (v[0] + v[1] + v[2] + v[3]);
  const double d = u.dot(p - c);
  const Vec3 foot = p - d * u;
  for (int e = 0; e < 4; ++e)
    if ((v[(e + 1) % 4] - v[e]).cross(foot - v[e]).dot(u) * (v[1] - v[0]).cross(v[3] - v[0]).dot(u) < 0.0)
      return corner;
  return std::min(corner, std::abs(d));
}

// A panel's bounding sphere: its corners' centroid and the farthest corner's distance.
// |p - centre| - radius bounds panel_distance_m from below (a corner is within the radius;
// a foot inside the panel lies in the convex hull of the projected corners, within the
// radius too), so a panel whose bound is not below the gap found so far is skipped: the
// same gap, without the distance to every panel.
struct Sphere {
  Vec3 centre;
  double radius;
};

std::vector<Sphere> panel_spheres(const StructuredGrid& g) {
  std::vector<Sphere> s;
  for (int j = 0; j + 1 < g.nj; ++j)
    for (int i = 0; i + 1 < g.ni; ++i) {
      const Vec3 v[4] = {g.at(i, j), g.at(i + 1, j), g.at(i + 1, j + 1), g.at(i, j + 1)};
      const Vec3 c = 0.25 * (v[0] + v[1] + v[2] + v[3]);
      double r = 0.0;
      for (const Vec3& x : v) r = std::max(r, (x - c).norm());
      s.push_back({c, r});
    }
  return s;
}

double one_way_gap_m(const StructuredGrid& from, const StructuredGrid& to, double gap) {
  const std::vector<Sphere> spheres = panel_spheres(to);
  const int pi = to.ni - 1;
  for (const Vec3& p : from.points_gff_m)
    for (size_t k = 0; k < spheres.size(); ++k) {
      if ((p - spheres[k].centre).norm() - spheres[k].radius >= gap) continue;
      gap = std::min(gap, panel_distance_m(to, static_cast<int>(k) % pi, static_cast<int>(k) / pi, p));
    }
  return gap;
}

}  // namespace

double surface_gap_m(const StructuredGrid& a, const StructuredGrid& b) {
  if (a.ni < 2 || a.nj < 2 || b.ni < 2 || b.nj < 2) return std::numeric_limits<double>::infinity();
  return one_way_gap_m(b, a, one_way_gap_m(a, b, std::numeric_limits<double>::infinity()));
}

double mean_panel_size_m(const StructuredGrid& g) {
  double sum = 0.0;
  int n = 0;
  for (int j = 0; j + 1 < g.nj; ++j)
    for (int i = 0; i + 1 < g.ni; ++i, ++n)
      sum += 0.5 * ((g.at(i + 1, j) - g.at(i, j)).norm() + (g.at(i, j + 1) - g.at(i, j)).norm());
  return n > 0 ? sum / n : 0.0;
}

std::optional<SurfaceGap> closest_surfaces(const std::vector<StructuredGrid>& grids) {
  std::optional<SurfaceGap> best;
  std::vector<double> panel;
  panel.reserve(grids.size());
  for (const auto& g : grids) panel.push_back(mean_panel_size_m(g));
  for (size_t a = 0; a < grids.size(); ++a)
    for (size_t b = a + 1; b < grids.size(); ++b) {
      const double p = std::min(panel[a], panel[b]);
      if (!(p > 0.0)) continue;
      const SurfaceGap g{a, b, surface_gap_m(grids[a], grids[b]), p};
      if (!best || g.in_panels() < best->in_panels()) best = g;
    }
  return best;
}

std::string touching_message(const SurfaceGap& g, const std::string& name_a, const std::string& name_b,
                             double wake_standoff_fraction) {
  std::ostringstream os;
  os << name_a << " and " << name_b << " come within " << g.gap_m << " m of each other (" << g.in_panels()
     << " panels of " << g.panel_m
     << " m), violated constraint: gap >= aero.wake_standoff_fraction = " << wake_standoff_fraction
     << " panel (coincident or touching sails leave no room for the wake between them, and the lattice "
        "cannot run them: a trim that lays one sail on the other, e.g. the forward sail sheeted in behind "
        "an eased aft one)";
  return os.str();
}

}  // namespace telltale::aero
