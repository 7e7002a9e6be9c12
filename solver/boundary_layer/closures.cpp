// SPDX-License-Identifier: GPL-3.0-or-later
#include "boundary_layer/closures.h"

#include "boundary_layer/detail/closure_fits.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace telltale::boundary_layer {
namespace {

Closure to_closure(const detail::ClosureT<double>& c) {
  return {c.h_star, c.cf, c.cd, c.sqrt_ctau_eq, c.delta_m};
}

}  // namespace

// The fits themselves: boundary_layer/detail/closure_fits.h (one definition for the values
// and, with detail::Dual, their derivatives).
Closure laminar_closure(double h, double re_theta) {
  return to_closure(detail::laminar_closure_t(h, re_theta));
}

Closure turbulent_closure(double h, double re_theta, double theta_m, double sqrt_ctau) {
  return to_closure(detail::turbulent_closure_t(h, re_theta, theta_m, sqrt_ctau));
}

double turbulent_h0(double re_theta) {
  return detail::turbulent_h0_t(re_theta);
}

double log10_re_theta_critical(double h_in) {
  const double h = detail::clamp_h(h_in);
  const double r = 1.0 / (h - 1.0);  // Drela & Giles 1987 eq. (20)
  return (1.415 * r - 0.489) * std::tanh(20.0 * r - 12.9) + 3.295 * r + 0.44;
}

double amplification_rate_per_m(double h_in, double re_theta, double theta_m) {
  const double h = detail::clamp_h(h_in);
  if (re_theta <= 0.0 || std::log10(re_theta) < log10_re_theta_critical(h)) return 0.0;
  // Drela & Giles 1987 eqs. (18)-(19): dN/dRe_theta(H) of the Falkner-Skan envelope and
  // dRe_theta/ds = (m + 1)/2 l / theta for a locally similar layer.
  const double a = 2.4 * h - 3.7 + 2.5 * std::tanh(1.5 * h - 4.65);
  const double dn_dre = 0.01 * std::sqrt(a * a + 0.25);
  const double l = (6.54 * h - 14.07) / (h * h);
  const double m = (0.058 * (h - 4.0) * (h - 4.0) / (h - 1.0) - 0.068) / l;
  return std::max(dn_dre * 0.5 * (m + 1.0) * l / theta_m, 0.0);
}

double michel_re_theta(double re_x) {
  return 2.9 * std::pow(std::max(re_x, 0.0), 0.4);
}

double transition_sqrt_ctau(double h_in, double re_theta, double theta_m) {
  const double h = detail::clamp_h(h_in);
  const Closure c = turbulent_closure(h, re_theta, theta_m, 0.0);
  return 1.8 * std::exp(-3.3 / (h - 1.0)) * c.sqrt_ctau_eq;
}

}  // namespace telltale::boundary_layer
