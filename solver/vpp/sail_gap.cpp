// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/detail/sail_gap.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace telltale::vpp::detail {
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

double one_way_gap_m(const StructuredGrid& from, const StructuredGrid& to) {
  double gap = std::numeric_limits<double>::infinity();
  for (const Vec3& p : from.points_gff_m)
    for (int j = 0; j + 1 < to.nj; ++j)
      for (int i = 0; i + 1 < to.ni; ++i) gap = std::min(gap, panel_distance_m(to, i, j, p));
  return gap;
}

}  // namespace

double sail_gap_m(const StructuredGrid& a, const StructuredGrid& b) {
  return std::min(one_way_gap_m(a, b), one_way_gap_m(b, a));
}

double mean_panel_size_m(const StructuredGrid& g) {
  double sum = 0.0;
  int n = 0;
  for (int j = 0; j + 1 < g.nj; ++j)
    for (int i = 0; i + 1 < g.ni; ++i, ++n)
      sum += 0.5 * ((g.at(i + 1, j) - g.at(i, j)).norm() + (g.at(i, j + 1) - g.at(i, j)).norm());
  return n > 0 ? sum / n : 0.0;
}

double smallest_gap_in_panels(const std::vector<StructuredGrid>& grids) {
  double gap = std::numeric_limits<double>::infinity();
  for (size_t a = 0; a < grids.size(); ++a)
    for (size_t b = a + 1; b < grids.size(); ++b) {
      const double panel = std::min(mean_panel_size_m(grids[a]), mean_panel_size_m(grids[b]));
      if (panel > 0.0) gap = std::min(gap, sail_gap_m(grids[a], grids[b]) / panel);
    }
  return gap;
}

}  // namespace telltale::vpp::detail
