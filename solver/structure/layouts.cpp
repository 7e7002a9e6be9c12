// SPDX-License-Identifier: GPL-3.0-or-later
#include "structure/layouts.h"

#include <algorithm>
#include <array>

namespace telltale::structure {
namespace {

// End points on the two edges of the unit (u,v) square that do not meet at the corner,
// equally spaced along their joined length (corner excluded, far corner included once).
std::vector<Vec2> far_edge_points(SailCorner c, int count) {
  const Vec2 o = corner_uv(c);
  // Far edges: u = 1 - o.u (the edge opposite in u) and v = 1 - o.v, walked as one polyline.
  const Vec2 start(1.0 - o.x(), o.y()), mid(1.0 - o.x(), 1.0 - o.y()), end(o.x(), 1.0 - o.y());
  std::vector<Vec2> pts;
  for (int k = 0; k < count; ++k) {
    const double t = 2.0 * (k + 0.5) / count;  // 0..2 along start -> mid -> end
    pts.push_back(t <= 1.0 ? Vec2(start + t * (mid - start)) : Vec2(mid + (t - 1.0) * (end - mid)));
  }
  return pts;
}

}  // namespace

Vec2 corner_uv(SailCorner c) {
  switch (c) {
    case SailCorner::kTack:
      return {0.0, 0.0};
    case SailCorner::kClew:
      return {1.0, 0.0};
    case SailCorner::kHead:
      return {0.0, 1.0};
  }
  return {0.0, 0.0};
}

std::vector<Fibre> cross_cut_layout(int count, double strength_N_each) {
  std::vector<Fibre> f;
  for (int k = 0; k < count; ++k) {
    const double v = (k + 0.5) / count;
    f.push_back({{Vec2(0.0, v), Vec2(1.0, v)}, {}, strength_N_each});
  }
  return f;
}

std::vector<Fibre> radial_layout(SailCorner corner, int count, double strength_N_each) {
  std::vector<Fibre> f;
  for (const Vec2& e : far_edge_points(corner, count))
    f.push_back({{corner_uv(corner), e}, {}, strength_N_each});
  return f;
}

std::vector<Fibre> string_layout(SailCorner corner, int count, double strength_N_each, double bow,
                                 int segments) {
  std::vector<Fibre> f;
  const Vec2 o = corner_uv(corner);
  const Vec2 centre(0.5, 0.5);
  for (const Vec2& e : far_edge_points(corner, count)) {
    // Bow towards the sail's centre, as load paths curve into the body of the sail.
    const Vec2 d = e - o;
    Vec2 side(-d.y(), d.x());
    if (side.dot(centre - 0.5 * (o + e)) < 0.0) side = -side;
    const Vec2 ctrl = 0.5 * (o + e) + 2.0 * bow * side;
    Fibre fib;
    fib.strength_N = strength_N_each;
    for (int s = 0; s <= segments; ++s) {
      const double t = static_cast<double>(s) / segments;
      const Vec2 p = (1 - t) * (1 - t) * o + 2 * t * (1 - t) * ctrl + t * t * e;
      fib.points_uv.push_back(p.cwiseMax(0.0).cwiseMin(1.0));
    }
    f.push_back(fib);
  }
  return f;
}

std::vector<Fibre> tri_radial_layout(int count_per_corner, double strength_N_each) {
  std::vector<Fibre> all;
  for (SailCorner c : {SailCorner::kTack, SailCorner::kClew, SailCorner::kHead}) {
    auto f = radial_layout(c, count_per_corner, strength_N_each);
    all.insert(all.end(), f.begin(), f.end());
  }
  return all;
}

}  // namespace telltale::structure
