// SPDX-License-Identifier: GPL-3.0-or-later
// A fixed test sail for the viz tests, independent of solver/geometry so that the
// image baselines only change when the drawing changes: the Test 2 planform
// (validation A3: foot 1 m above the water, foot chord 5 m, head chord 2 m, luff 10 m,
// sheeting 13.5 deg, port tack) with a PARABOLIC camber line of f/c = 0.125.
#pragma once
#include <cmath>

#include "core/constants.h"
#include "core/types.h"

namespace telltale::viz::test {

inline constexpr double kCamberRatio = 0.125;
inline constexpr double kSheeting_deg = 13.5;

inline double chord_m(double v) {
  return 5.0 - 3.0 * v;
}

/// (ni x nj) nodes: equal chordwise, full-cosine spanwise (docs/theory.md §2).
inline StructuredGrid fixture_sail(int ni = 31, int nj = 11) {
  StructuredGrid g(ni, nj);
  const double d = kSheeting_deg * constants::kDegToRad;
  const Vec3 chord_dir(std::cos(d), std::sin(d), 0.0);  // leech moves to +Y (leeward)
  const Vec3 camber_dir(-std::sin(d), std::cos(d), 0.0);
  for (int j = 0; j < nj; ++j) {
    const double v = 0.5 * (1.0 - std::cos(constants::kPi * j / (nj - 1)));
    const double c = chord_m(v);
    for (int i = 0; i < ni; ++i) {
      const double u = static_cast<double>(i) / (ni - 1);
      const double camber = 4.0 * kCamberRatio * c * u * (1.0 - u);  // parabola, max f*c at u = 0.5
      g.at(i, j) = Vec3(0.0, 0.0, 1.0 + 10.0 * v) + u * c * chord_dir + camber * camber_dir;
    }
  }
  return g;
}

}  // namespace telltale::viz::test
