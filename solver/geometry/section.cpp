// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/section.h"

#include <algorithm>
#include <string>

#include "core/validation.h"

namespace telltale::geometry {
namespace {

void validate_input(const StructuredGrid& g, double h) {
  Validator v;
  v.in_range("height_fraction", h, 0.0, 1.0);
  v.require(g.ni >= 3 && g.nj >= 2 && g.points_gff_m.size() == static_cast<size_t>(g.ni) * g.nj,
            "grid = " + std::to_string(g.ni) + " x " + std::to_string(g.nj) +
                ", violated constraint: ni >= 3, nj >= 2, points = ni * nj");
  for (size_t k = 0; v.ok() && k < g.points_gff_m.size(); ++k)
    v.require(g.points_gff_m[k].allFinite(),
              "grid vertex " + std::to_string(k % g.ni) + "," + std::to_string(k / g.ni) + " is not finite");
  v.throw_if_any();
}

// Fractional j-line (j - 1 + t, t in [0,1]) at fraction h of the luff column's arc length.
struct GridLine {
  int j;
  double t;
};
GridLine luff_line_at(const StructuredGrid& g, double h) {
  std::vector<double> s(static_cast<size_t>(g.nj), 0.0);
  for (int j = 1; j < g.nj; ++j) s[j] = s[j - 1] + (g.at(0, j) - g.at(0, j - 1)).norm();
  const double target = h * s.back();
  int j = 1;
  while (j < g.nj - 1 && s[j] < target) ++j;
  const double seg = s[j] - s[j - 1];
  return {j, seg > 0.0 ? std::clamp((target - s[j - 1]) / seg, 0.0, 1.0) : 0.0};
}

}  // namespace

std::vector<Vec3> cut_section(const StructuredGrid& sail, double h) {
  validate_input(sail, h);
  std::vector<Vec3> p;
  p.reserve(static_cast<size_t>(sail.ni));
  const GridLine l = luff_line_at(sail, h);
  for (int i = 0; i < sail.ni; ++i) p.push_back((1.0 - l.t) * sail.at(i, l.j - 1) + l.t * sail.at(i, l.j));
  return p;
}

SectionFrame section_frame(const std::vector<Vec3>& p) {
  SectionFrame f;
  if (p.empty()) return f;
  f.luff_gff_m = p.front();
  f.chord_m = (p.back() - p.front()).norm();
  const Vec3 e1 = (p.back() - p.front()).normalized();
  f.chord_dir = e1;
  double best = -1.0;
  for (const Vec3& q : p) {
    const Vec3 r = q - p.front();
    const Vec3 perp = r - r.dot(e1) * e1;  // the offset from the chord line
    f.depth_m.push_back(perp.norm());
    if (perp.norm() > best) {
      best = perp.norm();
      f.camber_dir = perp;
    }
  }
  if (best > 0.0) f.camber_dir.normalize();
  for (const Vec3& q : p) {
    f.chordwise_m.push_back((q - p.front()).dot(e1));
    f.offset_m.push_back((q - p.front()).dot(f.camber_dir));
  }
  return f;
}

std::vector<double> camber_depth_m(const StructuredGrid& grid) {
  std::vector<double> depth(static_cast<size_t>(std::max(0, grid.ni * grid.nj)), 0.0);
  std::vector<Vec3> row(static_cast<size_t>(std::max(0, grid.ni)));
  for (int j = 0; j < grid.nj; ++j) {
    for (int i = 0; i < grid.ni; ++i) row[static_cast<size_t>(i)] = grid.at(i, j);
    if (grid.ni < 2 || (row.back() - row.front()).norm() <= 0.0) continue;  // no chord line: depth 0
    const std::vector<double> d = section_frame(row).depth_m;
    std::copy(d.begin(), d.end(), depth.begin() + static_cast<std::ptrdiff_t>(j) * grid.ni);
  }
  return depth;
}

}  // namespace telltale::geometry
