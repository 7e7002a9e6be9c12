// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/grid_parameters.h"

#include <cmath>
#include <string>

#include "core/constants.h"
#include "core/validation.h"

namespace telltale {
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

std::vector<double> spacing_values(int n, Spacing spacing) {
  constexpr int kMaxPanels = 2000;
  Validator val;
  val.require(n >= 1 && n <= kMaxPanels,
              "n_panels = " + std::to_string(n) +
                  ", violated constraint: 1 <= n_panels <= " + std::to_string(kMaxPanels));
  val.throw_if_any();
  std::vector<double> t(static_cast<size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    switch (spacing) {
      case Spacing::kEqual:
        t[k] = s;
        break;
      case Spacing::kFullCosine:
        t[k] = 0.5 * (1.0 - std::cos(constants::kPi * s));
        break;
      case Spacing::kHalfCosine:
        t[k] = 1.0 - std::cos(0.5 * constants::kPi * s);
        break;
    }
  }
  t.front() = 0.0;  // exact ends whatever the round-off of cos
  t.back() = 1.0;
  return t;
}

std::vector<double> batten_aligned_values(int n, const std::vector<double>& batten_heights,
                                          std::vector<int>& batten_rows) {
  std::vector<double> edges = {0.0};
  edges.insert(edges.end(), batten_heights.begin(), batten_heights.end());
  edges.push_back(1.0);
  const std::vector<int> m = region_intervals(edges, n);
  std::vector<double> t = {0.0};
  batten_rows.clear();
  for (size_t k = 0; k < m.size(); ++k) {
    for (int s = 1; s <= m[k]; ++s) t.push_back(edges[k] + (edges[k + 1] - edges[k]) * s / m[k]);
    if (k + 1 < m.size()) batten_rows.push_back(static_cast<int>(t.size()) - 1);
  }
  t.back() = 1.0;
  return t;
}

GridParameters GridParameters::equal(int ni, int nj) {
  return {spacing_values(ni - 1, Spacing::kEqual), spacing_values(nj - 1, Spacing::kEqual)};
}

}  // namespace telltale
