// SPDX-License-Identifier: GPL-3.0-or-later
// A flat plate and a uniform panel field with known streamlines, for the surface-flow
// tracer (tests/geometry) and its drawing policy (tests/viz).
#pragma once
#include <cstddef>
#include <vector>

#include "core/types.h"

namespace telltale::test {

/// A flat plate in the plane Y = 0: i along +X (chord `chord_m`), j along +Z (span
/// `span_m`), so dP/di x dP/dj = -Y is the windward normal. Cells are 20 x 100 cm at the
/// defaults: far from square, so a wrong parameter mapping would bend the lines.
inline StructuredGrid flat_plate(int ni = 26, int nj = 11, double chord_m = 5.0, double span_m = 10.0) {
  StructuredGrid g(ni, nj);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) g.at(i, j) = Vec3(chord_m * i / (ni - 1), 0.0, span_m * j / (nj - 1));
  return g;
}

/// The same velocity on every panel of `g`.
inline std::vector<Vec3> uniform(const StructuredGrid& g, const Vec3& v) {
  return std::vector<Vec3>(static_cast<std::size_t>(g.panel_count()), v);
}

}  // namespace telltale::test
