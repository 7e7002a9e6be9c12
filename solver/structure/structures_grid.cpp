// SPDX-License-Identifier: GPL-3.0-or-later
#include "structure/structures_grid.h"

#include <algorithm>
#include <cmath>

namespace telltale::structure {

Validator StructuresGridSpec::validate() const {
  Validator v;
  v.in_range("intervals_u", intervals_u, 1, 2000);
  v.in_range("intervals_v", intervals_v, 1, 2000);
  double prev = 0.0;
  for (size_t k = 0; k < batten_heights_v.size(); ++k) {
    const std::string f = "batten_heights_v[" + std::to_string(k) + "]";
    v.in_range(f, batten_heights_v[k], prev + 1e-9, 1.0 - 1e-9);
    prev = batten_heights_v[k];
  }
  v.require(static_cast<int>(batten_heights_v.size()) < intervals_v,
            "batten_heights_v has " + std::to_string(batten_heights_v.size()) +
                " battens, violated constraint: fewer than intervals_v = " + std::to_string(intervals_v));
  return v;
}

namespace {

// Intervals per region proportional to the region height, at least one each, summing to n.
std::vector<int> region_intervals(const std::vector<double>& edges, int n) {
  const size_t r = edges.size() - 1;
  std::vector<int> m(r, 1);
  int left = n - static_cast<int>(r);
  while (left-- > 0) {  // give the next interval to the region with the largest spacing
    size_t best = 0;
    double worst = -1.0;
    for (size_t k = 0; k < r; ++k) {
      const double h = (edges[k + 1] - edges[k]) / m[k];
      if (h > worst) {
        worst = h;
        best = k;
      }
    }
    ++m[best];
  }
  return m;
}

}  // namespace

StructuresGrid build_structures_grid(const MouldSurfaceFn& surface, const StructuresGridSpec& spec) {
  spec.validate().throw_if_any();
  StructuresGrid out;
  const int ni = spec.intervals_u + 1;
  for (int i = 0; i < ni; ++i) out.u.push_back(static_cast<double>(i) / spec.intervals_u);
  std::vector<double> edges = {0.0};
  edges.insert(edges.end(), spec.batten_heights_v.begin(), spec.batten_heights_v.end());
  edges.push_back(1.0);
  const std::vector<int> m = region_intervals(edges, spec.intervals_v);
  out.v.push_back(0.0);
  for (size_t k = 0; k < m.size(); ++k) {
    for (int s = 1; s <= m[k]; ++s) out.v.push_back(edges[k] + (edges[k + 1] - edges[k]) * s / m[k]);
    if (k + 1 < m.size()) out.batten_rows.push_back(static_cast<int>(out.v.size()) - 1);
  }
  out.v.back() = 1.0;
  const int nj = static_cast<int>(out.v.size());
  out.grid = StructuredGrid(ni, nj);
  Validator v;
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const Vec3 p = surface(out.u[static_cast<size_t>(i)], out.v[static_cast<size_t>(j)]);
      if (!p.allFinite())
        v.require(false, "mould surface S(" + std::to_string(out.u[static_cast<size_t>(i)]) + ", " +
                             std::to_string(out.v[static_cast<size_t>(j)]) + ") is not finite");
      out.grid.at(i, j) = p;
    }
  v.throw_if_any();
  return out;
}

}  // namespace telltale::structure
