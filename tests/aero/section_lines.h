// SPDX-License-Identifier: GPL-3.0-or-later
// Camber lines for the aero tests, built here so that the tests do not depend on the
// geometry module: circular arc (validation A1) and the NACA a = 0.8 mean line
// (validation B1; Abbott & von Doenhoff, Theory of Wing Sections, eq. 4.26).
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace telltale::aero::test {

/// y/c of a circular arc of camber f/c through (0,0) and (1,0).
inline double circular_arc_y(double x, double f) {
  if (f == 0.0) return 0.0;
  const double R = (0.25 + f * f) / (2.0 * f);
  return std::sqrt(R * R - (x - 0.5) * (x - 0.5)) + f - R;
}

/// NACA a-series mean line y/c for design lift c_li (a < 1).
inline double naca_a_y(double x, double a, double cli) {
  const auto xlnx = [](double t) { return t > 0.0 ? t * t * std::log(t) : 0.0; };
  const double g = -1.0 / (1.0 - a) * (a * a * (0.5 * std::log(a) - 0.25) + 0.25);
  const double h =
      1.0 / (1.0 - a) * (0.5 * (1.0 - a) * (1.0 - a) * std::log(1.0 - a) - 0.25 * (1.0 - a) * (1.0 - a)) + g;
  const double am = std::abs(a - x), om = 1.0 - x;
  const double bracket =
      1.0 / (1.0 - a) * (0.5 * xlnx(am) - 0.5 * xlnx(om) + 0.25 * om * om - 0.25 * (a - x) * (a - x)) -
      (x > 0.0 ? x * std::log(x) : 0.0) + g - h * x;
  return cli / (2.0 * M_PI * (a + 1.0)) * bracket;
}

/// Ideal angle of attack [rad] of the a-series mean line (Abbott & von Doenhoff eq. 4.27).
inline double naca_a_ideal_alpha(double a, double cli) {
  const double g = -1.0 / (1.0 - a) * (a * a * (0.5 * std::log(a) - 0.25) + 0.25);
  const double h =
      1.0 / (1.0 - a) * (0.5 * (1.0 - a) * (1.0 - a) * std::log(1.0 - a) - 0.25 * (1.0 - a) * (1.0 - a)) + g;
  return -cli * h / (2.0 * M_PI * (a + 1.0));  // h < 0: alpha_i > 0
}

/// n + 1 points at equal chordwise spacing on y = shape(x), unit chord.
template <class F>
std::vector<Eigen::Vector2d> section_line(int n, F shape) {
  std::vector<Eigen::Vector2d> p;
  for (int k = 0; k <= n; ++k) {
    const double x = static_cast<double>(k) / n;
    p.emplace_back(x, shape(x));
  }
  return p;
}

}  // namespace telltale::aero::test
