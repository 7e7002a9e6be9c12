// SPDX-License-Identifier: GPL-3.0-or-later
// Monotone cubic Hermite interpolation (Fritsch & Carlson 1980): interior slopes by the
// weighted harmonic mean of Fritsch & Butland 1984 (the PCHIP rule), zero at a local
// extremum of the data; end slopes are the end secants.
#pragma once
#include <vector>

namespace telltale::geometry {

/// Interpolates (x_k, y_k), x strictly increasing. C1 and shape-preserving: between
/// two knots the value stays within their range. One knot: constant; two: linear.
/// Outside [x_0, x_last] the end value is held.
class MonotoneCubic {
 public:
  MonotoneCubic() = default;
  MonotoneCubic(std::vector<double> x, std::vector<double> y);
  double operator()(double x) const;
  bool empty() const { return x_.empty(); }

 private:
  std::vector<double> x_, y_, m_;  // knots and end-point slopes
};

}  // namespace telltale::geometry
