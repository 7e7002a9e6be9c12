// SPDX-License-Identifier: GPL-3.0-or-later
// Closest point on a mould surface: projected Gauss-Newton on (u, v) with backtracking.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "geometry/sail.h"

namespace telltale::geometry {
namespace {

constexpr double kTolUv = 1e-10;

double dist2(const MouldSurface& s, double u, double v, const Vec3& q) {
  return (s.point(u, v) - q).squaredNorm();
}

// Best of a coarse 11 x 11 lattice: a start inside the right basin of attraction.
std::array<double, 2> coarse_start(const MouldSurface& s, const Vec3& q) {
  std::array<double, 2> best{0.5, 0.5};
  double best_d = INFINITY;
  for (int j = 0; j <= 10; ++j)
    for (int i = 0; i <= 10; ++i) {
      const double d = dist2(s, i / 10.0, j / 10.0, q);
      if (d < best_d) {
        best_d = d;
        best = {i / 10.0, j / 10.0};
      }
    }
  return best;
}

// Gauss-Newton step for F = |S - q|^2 / 2; a variable on a bound whose descent
// direction points outwards is frozen (active set) and the other solved alone.
Eigen::Vector2d gn_step(const MouldSurface& s, double u, double v, const Vec3& q) {
  const Vec3 r = s.point(u, v) - q;
  const Vec3 su = s.d_du(u, v), sv = s.d_dv(u, v);
  const Eigen::Vector2d g(su.dot(r), sv.dot(r));
  Eigen::Matrix2d h;
  h << su.dot(su), su.dot(sv), su.dot(sv), sv.dot(sv);
  const bool fix_u = (u <= 0.0 && g.x() > 0.0) || (u >= 1.0 && g.x() < 0.0);
  const bool fix_v = (v <= 0.0 && g.y() > 0.0) || (v >= 1.0 && g.y() < 0.0);
  if (fix_u && fix_v) return Eigen::Vector2d::Zero();
  if (fix_u) return {0.0, -g.y() / h(1, 1)};
  if (fix_v) return {-g.x() / h(0, 0), 0.0};
  return h.ldlt().solve(-g);
}

}  // namespace

SurfaceProjection project(const MouldSurface& s, const Vec3& q, int max_iterations) {
  Validator val;
  val.require(q.allFinite(), "project: point = (" + std::to_string(q.x()) + ", " + std::to_string(q.y()) +
                                 ", " + std::to_string(q.z()) + "), violated constraint: finite coordinates");
  val.in_range("project: max_iterations", max_iterations, 1, 10000);
  val.throw_if_any();
  auto [u, v] = coarse_start(s, q);
  SurfaceProjection out;
  double f = dist2(s, u, v, q);
  for (int it = 1; it <= max_iterations; ++it) {
    out.iterations = it;
    const Eigen::Vector2d d = gn_step(s, u, v, q);
    double t = 1.0, un = u, vn = v, fn = f;
    for (int half = 0; half < 30; ++half, t *= 0.5) {  // backtrack until F does not grow
      un = std::clamp(u + t * d.x(), 0.0, 1.0);
      vn = std::clamp(v + t * d.y(), 0.0, 1.0);
      fn = dist2(s, un, vn, q);
      if (fn <= f) break;
    }
    const double moved = std::max(std::abs(un - u), std::abs(vn - v));
    if (fn <= f) {
      u = un;
      v = vn;
      f = fn;
    }
    if (moved < kTolUv || !(fn <= f)) {
      out.status = ProjectionStatus::kConverged;
      break;
    }
  }
  out.u = u;
  out.v = v;
  out.point_gff_m = s.point(u, v);
  out.distance_m = (out.point_gff_m - q).norm();
  return out;
}

}  // namespace telltale::geometry
