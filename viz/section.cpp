// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/section.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>  // cross()

namespace telltale::viz {

namespace {

constexpr double kPlaneMargin =
    0.15;  // of the cut's chord, each side: the plane reads as a plane, not a line

}  // namespace

SailSection cut_at_luff_fraction(const StructuredGrid& g, double fraction) {
  if (!(fraction >= 0.0 && fraction <= 1.0)) {
    throw std::invalid_argument("section fraction = " + std::to_string(fraction) +
                                ", violated constraint: 0 <= fraction <= 1");
  }
  if (g.ni < 2 || g.nj < 2 || g.points_gff_m.size() != static_cast<std::size_t>(g.ni * g.nj)) {
    throw std::invalid_argument("section grid " + std::to_string(g.ni) + " x " + std::to_string(g.nj) +
                                ", violated constraint: ni >= 2 and nj >= 2 with ni*nj points");
  }
  SailSection cut;
  cut.fraction = fraction;
  const double z_tack = g.at(0, 0).z(), z_head = g.at(0, g.nj - 1).z();
  cut.height_m = z_tack + fraction * (z_head - z_tack);
  const double zc = cut.height_m;
  std::vector<Vec3> run;
  for (int i = 0; i < g.ni; ++i) {
    bool found = false;
    for (int j = 0; j + 1 < g.nj && !found; ++j) {
      const Vec3& a = g.at(i, j);
      const Vec3& b = g.at(i, j + 1);
      const double da = a.z() - zc, db = b.z() - zc;
      if ((da <= 0.0 && db >= 0.0) || (da >= 0.0 && db <= 0.0)) {
        const double dz = b.z() - a.z();
        const double w = dz != 0.0 ? std::clamp(-da / dz, 0.0, 1.0) : 0.0;
        run.push_back(a + w * (b - a));
        found = true;
      }
    }
    if (!found && !run.empty()) {
      cut.curves.push_back(std::move(run));
      run.clear();
    }
  }
  if (!run.empty()) cut.curves.push_back(std::move(run));
  cut.curves.erase(
      std::remove_if(cut.curves.begin(), cut.curves.end(), [](const auto& c) { return c.size() < 2; }),
      cut.curves.end());
  if (cut.curves.empty()) return cut;
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& c : cut.curves) {
    for (const Vec3& p : c) {
      lo = lo.cwiseMin(p.head<2>());
      hi = hi.cwiseMax(p.head<2>());
    }
  }
  const double m = kPlaneMargin * std::max(section_chord_m(cut), 1e-3);
  lo -= Eigen::Vector2d(m, m);
  hi += Eigen::Vector2d(m, m);
  cut.plane_corners = {Vec3(lo.x(), lo.y(), zc), Vec3(hi.x(), lo.y(), zc), Vec3(hi.x(), hi.y(), zc),
                       Vec3(lo.x(), hi.y(), zc)};
  return cut;
}

double section_chord_m(const SailSection& s) {
  if (s.curves.empty()) return 0.0;
  return (s.curves.back().back() - s.curves.front().front()).norm();
}

double section_depth_m(const SailSection& s) {
  const double c = section_chord_m(s);
  if (c <= 0.0) return 0.0;
  const Vec3 l = s.curves.front().front();
  const Vec3 dir = (s.curves.back().back() - l) / c;
  double depth = 0.0;
  for (const auto& curve : s.curves)
    for (const Vec3& p : curve) depth = std::max(depth, (p - l).cross(dir).norm());
  return depth;
}

}  // namespace telltale::viz
