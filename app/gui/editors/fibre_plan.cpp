// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/editors/fibre_plan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>

#include "geometry/sail.h"

namespace telltale::gui {

std::vector<structure::Fibre> expand_layout(const coupling::FibreLayout& l) {
  return coupling::expand_fibre_layout(l);
}

std::optional<Planform> Planform::of(const geometry::SailPlan& plan) {
  geometry::SailPlan flat = plan;
  flat.sheeting_angle_deg = 0.0;
  for (auto& st : flat.stations) st.twist_deg = 0.0;
  try {
    Planform p;
    p.mould_ = std::make_shared<const geometry::MouldSurface>(flat);
    return p;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

QPointF Planform::xz(const Vec2& uv) const {
  const Vec3 p = mould_->point(uv.x(), uv.y());
  return {p.x(), p.z()};
}

Vec2 Planform::uv(const QPointF& q) const {
  // Start from the nearest point of an 11 x 11 lattice, then Newton with a difference
  // Jacobian; the map is smooth and one-to-one on a valid plan.
  Vec2 best(0.5, 0.5);
  double best_d = 1e300;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) {
      const Vec2 t(i / 10.0, j / 10.0);
      const QPointF p = xz(t);
      const double d = std::hypot(p.x() - q.x(), p.y() - q.y());
      if (d < best_d) best_d = d, best = t;
    }
  constexpr double h = 1e-5;
  for (int it = 0; it < 12; ++it) {
    const QPointF p = xz(best);
    const Vec2 r(q.x() - p.x(), q.y() - p.y());
    const QPointF pu = xz(best + Vec2(h, 0)), pv = xz(best + Vec2(0, h));
    Eigen::Matrix2d J;
    J << (pu.x() - p.x()) / h, (pv.x() - p.x()) / h, (pu.y() - p.y()) / h, (pv.y() - p.y()) / h;
    if (std::abs(J.determinant()) < 1e-12) break;
    best = (best + J.inverse() * r).cwiseMax(0.0).cwiseMin(1.0);
  }
  return best;
}

QColor strength_colour(double t) {
  static constexpr std::array<std::array<int, 3>, 5> kStops{
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int k = std::min(3, static_cast<int>(t));
  const double w = t - k;
  const auto mix = [&](int c) {
    return static_cast<int>(std::lround((1 - w) * kStops[k][c] + w * kStops[k + 1][c]));
  };
  return {mix(0), mix(1), mix(2)};
}

}  // namespace telltale::gui
