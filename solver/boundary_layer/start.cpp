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
// F and D depend on H alone (laminar closures), so the shape equation is one equation in H;
// both come from one closure evaluation.
struct FandD {
  double f, d;
};
FandD f_and_d(double h) {
  const Closure c = laminar_closure(h, 1.0);
  return {0.5 * c.cf, 2.0 * c.cd / c.h_star};
}
double q_of(double h, double m, double f) {
  return f / (0.5 * (1.0 - m) + (h + 2.0) * m);
}
double shape_residual(double h, double m) {
  const FandD fd = f_and_d(h);
  return fd.d - fd.f + (h - 1.0) * m * q_of(h, m, fd.f);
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
    const bool at_end = mid == lo || mid == hi;
    if ((shape_residual(mid, m) > 0.0) == (r_lo > 0.0)) {
      lo = mid;
    } else {
      hi = mid;
    }
    // lo and hi adjacent doubles: every further step repeats this one (the same mid, the
    // same side), so stopping here gives the 60 steps' answer.
    if (at_end) break;
  }
  const double h = 0.5 * (lo + hi);
  return {h, q_of(h, m, f_and_d(h).f), m};
}

}  // namespace telltale::boundary_layer
