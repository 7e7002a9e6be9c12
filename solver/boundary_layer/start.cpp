// SPDX-License-Identifier: GPL-3.0-or-later
#include "boundary_layer/start.h"

#include <algorithm>

#include "boundary_layer/closures.h"

namespace telltale::boundary_layer {
namespace {

// With theta ~ x^((1-m)/2) and H constant, the momentum integral gives
//   q [(1 - m)/2 + (H + 2) m] = F,  F = Re_theta Cf / 2,
// and the shape equation (dH*/dx = 0)
//   D - F + (H - 1) m q = 0,  D = 2 Re_theta CD / H*.
// F and D depend on H alone (laminar closures), so the shape equation is one equation in H.
double f_of(double h) {
  return 0.5 * laminar_closure(h, 1.0).cf;
}
double d_of(double h) {
  const Closure c = laminar_closure(h, 1.0);
  return 2.0 * c.cd / c.h_star;
}
double q_of(double h, double m) {
  return f_of(h) / (0.5 * (1.0 - m) + (h + 2.0) * m);
}
double shape_residual(double h, double m) {
  return d_of(h) - f_of(h) + (h - 1.0) * m * q_of(h, m);
}

}  // namespace

SimilarStart similar_start(double m_in) {
  const double m = std::clamp(m_in, -0.085, 2.0);
  // Attached similar profiles lie between H = 2 (strong acceleration) and 4 (separation);
  // the residual changes sign once on that branch: bisection.
  double lo = 2.0, hi = 3.99;
  const double r_lo = shape_residual(lo, m);
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((shape_residual(mid, m) > 0.0) == (r_lo > 0.0)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  const double h = 0.5 * (lo + hi);
  return {h, q_of(h, m), m};
}

}  // namespace telltale::boundary_layer
