// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/centre_of_effort.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>  // cross()

namespace telltale::geometry {

Vec3 centre_of_effort_gff_m(const Vec3& F, const Vec3& M, double plane_y_m) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double F2 = F.squaredNorm();
  // 1e-9 of |F|: below it the axis runs within a nanoradian of the plane, the crossing
  // point is rounding noise.
  if (!(F2 > 0.0) || !(std::abs(F.y()) > 1e-9 * std::sqrt(F2))) return Vec3(nan, nan, nan);
  const Vec3 r0 = F.cross(M) / F2;  // central axis point nearest the origin
  return r0 + (plane_y_m - r0.y()) / F.y() * F;
}

double centre_of_effort_plane_y_m(const std::vector<double>& area, const std::vector<Vec3>& centre) {
  double a = 0.0, ya = 0.0;
  for (size_t p = 0; p < std::min(area.size(), centre.size()); ++p) {
    a += area[p];
    ya += area[p] * centre[p].y();
  }
  return a > 0.0 ? ya / a : 0.0;
}

}  // namespace telltale::geometry
