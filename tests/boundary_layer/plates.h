// SPDX-License-Identifier: GPL-3.0-or-later
// Stations and edge velocities of the test cases (docs/validation.md C).
#pragma once
#include <cmath>
#include <functional>
#include <vector>

#include "core/constants.h"

namespace telltale::boundary_layer::test {

inline constexpr double kU_mps = 10.0;
inline constexpr double kNu_m2s = constants::kNuAir_m2s;

struct Line {
  std::vector<double> s_m, ue_mps;
};

/// n equally spaced stations on [0, length_m] with edge velocity ue(s).
inline Line line(int n, double length_m, const std::function<double(double)>& ue) {
  Line l;
  for (int i = 0; i < n; ++i) {
    l.s_m.push_back(length_m * i / (n - 1));
    l.ue_mps.push_back(ue(l.s_m.back()));
  }
  return l;
}

/// A flat plate (constant edge velocity) as long as Re_L.
inline Line flat_plate(int n, double re_l) {
  return line(n, re_l * kNu_m2s / kU_mps, [](double) { return kU_mps; });
}

inline double re_x(double s_m) {
  return kU_mps * s_m / kNu_m2s;
}

}  // namespace telltale::boundary_layer::test
