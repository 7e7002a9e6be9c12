// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/section.h"

#include <algorithm>

#include <Eigen/Geometry>  // cross()

#include "geometry/section.h"

namespace telltale::viz {

namespace {

constexpr double kPlaneMargin =
    0.15;  // of the cut's chord, each side: the plane reads as a plane, not a line

// Normal of the plane through the chord and the camber direction, Z >= 0; a straight
// section lies in the plane through its chord and the horizontal normal to it.
Vec3 plane_normal(const geometry::SectionFrame& f) {
  Vec3 camber = f.camber_dir;
  if (camber.norm() <= 0.0) camber = Vec3::UnitZ().cross(f.chord_dir);
  Vec3 n = f.chord_dir.cross(camber);
  if (!(n.norm() > 0.0)) return Vec3::UnitZ();  // a vertical straight section: any plane holds it
  n.normalize();
  return n.z() < 0.0 ? Vec3(-n) : n;
}

}  // namespace

SectionDrawing section_drawing(const StructuredGrid& g, double fraction) {
  SectionDrawing s;
  s.fraction = fraction;
  s.curve_gff_m = geometry::cut_section(g, fraction);
  const geometry::SectionFrame f = geometry::section_frame(s.curve_gff_m);
  if (!(f.chord_m > 0.0)) return s;  // a collapsed section: no plane to draw
  s.plane_normal = plane_normal(f);
  // In-plane axes: X projected onto the plane (Y when X lies in it), then n x a.
  Vec3 a = Vec3::UnitX() - Vec3::UnitX().dot(s.plane_normal) * s.plane_normal;
  if (a.norm() < 1e-6) a = Vec3::UnitY() - Vec3::UnitY().dot(s.plane_normal) * s.plane_normal;
  a.normalize();
  const Vec3 b = s.plane_normal.cross(a);
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const Vec3& p : s.curve_gff_m) {
    const Eigen::Vector2d q(p.dot(a), p.dot(b));
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const double m = kPlaneMargin * std::max(f.chord_m, 1e-3);
  lo -= Eigen::Vector2d(m, m);
  hi += Eigen::Vector2d(m, m);
  const Vec3 height = f.luff_gff_m.dot(s.plane_normal) * s.plane_normal;
  auto corner = [&](double x, double y) { return Vec3(x * a + y * b + height); };
  s.plane_corners = {corner(lo.x(), lo.y()), corner(hi.x(), lo.y()), corner(hi.x(), hi.y()),
                     corner(lo.x(), hi.y())};
  return s;
}

}  // namespace telltale::viz
