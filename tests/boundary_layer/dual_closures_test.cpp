// SPDX-License-Identifier: GPL-3.0-or-later
// The closures in dual numbers (boundary_layer/detail/closure_fits.h, detail/dual.h), which
// give the march's Newton Jacobian (docs/boundary-layer.md "Cost"): the values are bitwise
// those of the double closures, and the derivatives agree with central differences.
#include <gtest/gtest.h>

#include <cmath>

#include "boundary_layer/closures.h"
#include "boundary_layer/detail/closure_fits.h"

namespace telltale::boundary_layer {
namespace {

using detail::Dual;

// Central difference of f at x with step h x 1e-5: truncation ~ (1e-5)^2 f''' / 6 relative,
// round-off ~ 1e-16 / 1e-5: about 1e-10 of the derivative's scale; the tolerance 1e-6 of
// the largest derivative leaves room for the fits' curvature (H* near H = 4, tanh of H).
template <class F>
double central(F f, double x) {
  const double h = 1e-5 * std::abs(x);
  return (f(x + h) - f(x - h)) / (2.0 * h);
}

TEST(DualClosures, LaminarValuesAreBitwiseAndDerivativesMatchDifferences) {
  for (double h : {1.8, 2.59, 3.5, 4.6, 6.0, 8.0})
    for (double re : {50.0, 400.0, 3000.0}) {
      const Closure c = laminar_closure(h, re);
      const auto d = detail::laminar_closure_t(Dual::variable(h, 0), Dual::variable(re, 1));
      EXPECT_EQ(d.h_star.v, c.h_star);
      EXPECT_EQ(d.cf.v, c.cf);
      EXPECT_EQ(d.cd.v, c.cd);
      const auto cf_h = [&](double x) { return laminar_closure(x, re).cf; };
      const auto cf_re = [&](double x) { return laminar_closure(h, x).cf; };
      const auto hs_h = [&](double x) { return laminar_closure(x, re).h_star; };
      const auto cd_h = [&](double x) { return laminar_closure(x, re).cd; };
      EXPECT_NEAR(d.cf.d[0], central(cf_h, h), 1e-6 * std::abs(c.cf) + 1e-12) << h << " " << re;
      EXPECT_NEAR(d.cf.d[1], central(cf_re, re), 1e-6 * std::abs(c.cf / re)) << h << " " << re;
      EXPECT_NEAR(d.h_star.d[0], central(hs_h, h), 1e-6) << h << " " << re;
      EXPECT_NEAR(d.cd.d[0], central(cd_h, h), 1e-6 * std::abs(c.cd) + 1e-12) << h << " " << re;
    }
}

TEST(DualClosures, TurbulentValuesAreBitwiseAndDerivativesMatchDifferences) {
  const double theta = 2e-3;
  for (double h : {1.3, 1.5, 2.0, 2.8})
    for (double re : {500.0, 3000.0, 2e4}) {
      const double s = 0.03;
      const Closure c = turbulent_closure(h, re, theta, s);
      const auto d = detail::turbulent_closure_t(Dual::variable(h, 0), Dual::variable(re, 1), Dual(theta),
                                                 Dual::variable(s, 2));
      EXPECT_EQ(d.h_star.v, c.h_star);
      EXPECT_EQ(d.cf.v, c.cf);
      EXPECT_EQ(d.cd.v, c.cd);
      EXPECT_EQ(d.sqrt_ctau_eq.v, c.sqrt_ctau_eq);
      EXPECT_EQ(d.delta_m.v, c.delta_m);
      const auto cf_h = [&](double x) { return turbulent_closure(x, re, theta, s).cf; };
      const auto hs_re = [&](double x) { return turbulent_closure(h, x, theta, s).h_star; };
      const auto cd_s = [&](double x) { return turbulent_closure(h, re, theta, x).cd; };
      const auto eq_h = [&](double x) { return turbulent_closure(x, re, theta, s).sqrt_ctau_eq; };
      EXPECT_NEAR(d.cf.d[0], central(cf_h, h), 1e-6 * std::abs(c.cf)) << h << " " << re;
      EXPECT_NEAR(d.h_star.d[1], central(hs_re, re), 1e-6 * c.h_star / re) << h << " " << re;
      EXPECT_NEAR(d.cd.d[2], central(cd_s, s), 1e-6 * std::abs(c.cd / s)) << h << " " << re;
      EXPECT_NEAR(d.sqrt_ctau_eq.d[0], central(eq_h, h), 1e-6 * c.sqrt_ctau_eq) << h << " " << re;
    }
}

}  // namespace
}  // namespace telltale::boundary_layer
