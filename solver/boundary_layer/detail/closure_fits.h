// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the closure fits of boundary_layer/closures.h written once for a scalar T:
// double (the values, closures.cpp) and detail::Dual (the values with their exact
// derivatives, for the Newton Jacobian of boundary_layer/step.cpp). The equations and
// their sources are in closures.h and docs/boundary-layer.md "Equations".
#pragma once
#include <cmath>
#include <numbers>

#include "boundary_layer/detail/dual.h"

namespace telltale::boundary_layer::detail {

template <class T>
struct ClosureT {
  T h_star, cf, cd, sqrt_ctau_eq, delta_m;
};

// std::clamp, std::max and std::min with a constant bound: the bound where it binds (no
// derivative), else the argument.
template <class T>
T clamp_t(const T& a, double lo, double hi) {
  return a < lo ? T(lo) : (hi < value(a) ? T(hi) : a);
}
template <class T>
T max_t(const T& a, double b) {
  return a < b ? T(b) : a;
}
template <class T>
T min_t(const T& a, double b) {
  return b < value(a) ? T(b) : a;
}

// The fits are singular at H = 1 and Re_theta -> 0; keep their arguments in the range
// where they were fitted (attached and separated profiles, Re_theta above ~ 1).
template <class T>
T clamp_h(const T& h) {
  return clamp_t(h, 1.05, 20.0);
}

template <class T>
T turbulent_h0_t(const T& re_theta) {
  return re_theta > 400.0 ? 3.0 + 400.0 / re_theta : T(4.0);
}

// The laminar fits' functions of H alone (H*, Re_theta Cf / 2, 2 Re_theta CD / H*): an
// inverse solve, where H is prescribed, forms them once for all its iterations.
template <class T>
struct LaminarShapeT {
  T h_star, f, d;
};

template <class T>
[[gnu::always_inline]] inline LaminarShapeT<T> laminar_shape_t(const T& h_in) {
  using std::sqrt;
  const T h = clamp_h(h_in);
  LaminarShapeT<T> s{};
  // Drela & Giles 1987 eq. (13): H* with its minimum at H = 4 (the Goldstein singularity
  // of the direct march).
  s.h_star = h < 4.0 ? 1.515 + 0.076 * (4.0 - h) * (4.0 - h) / h : 1.515 + 0.040 * (h - 4.0) * (h - 4.0) / h;
  // Drela & Giles 1987 eq. (14): Re_theta Cf / 2; zero (separation) at H = 4.03-4.1.
  s.f = h < 7.4 ? -0.067 + 0.01977 * (7.4 - h) * (7.4 - h) / (h - 1.0)
                : -0.067 + 0.022 * (1.0 - 1.4 / (h - 6.0)) * (1.0 - 1.4 / (h - 6.0));
  // Drela & Giles 1987 eq. (15): 2 Re_theta CD / H*.
  const T b = 4.0 - h;  // (4 - H)^5.5 without pow
  s.d = h < 4.0 ? 0.207 + 0.00205 * (b * b) * (b * b) * b * sqrt(b)
                : 0.207 - 0.003 * (h - 4.0) * (h - 4.0) / (1.0 + 0.02 * (h - 4.0) * (h - 4.0));
  return s;
}

// The laminar closure from its shape functions at Re_theta.
template <class T, class S>
[[gnu::always_inline]] inline ClosureT<T> laminar_closure_of_shape_t(const LaminarShapeT<S>& s,
                                                                     const T& re_theta_in) {
  const T re_theta = max_t(re_theta_in, 1e-3);
  ClosureT<T> c{};
  c.h_star = T(s.h_star);
  c.cf = 2.0 * T(s.f) / re_theta;
  c.cd = T(s.d) * c.h_star / (2.0 * re_theta);
  return c;
}

template <class T>
[[gnu::always_inline]] inline ClosureT<T> laminar_closure_t(const T& h_in, const T& re_theta_in) {
  return laminar_closure_of_shape_t(laminar_shape_t(h_in), re_theta_in);
}

// ln_re_theta_in: ln(re_theta_in), given by a caller that has it without a log (the
// march's Newton unknowns are logarithms: ln theta + ln ue - ln nu, equal to round-off).
template <class T>
[[gnu::always_inline]] inline ClosureT<T> turbulent_closure_ln_t(const T& h_in, const T& re_theta_in,
                                                                 const T& ln_re_theta_in, const T& theta_m,
                                                                 const T& sqrt_ctau) {
  using std::exp;
  using std::log;
  using std::sqrt;
  const T h = clamp_h(h_in);
  // The fits use log(Re_theta): keep it above the low-Re limit of the data (~ 200 is where
  // a turbulent layer exists at all; lower values occur just after a forced transition).
  const T re_theta = max_t(re_theta_in, 200.0);
  ClosureT<T> c{};
  // The powers below are written as exp / log of one ln Re_theta (the closures are the
  // march's inner loop).
  const T ln_re = re_theta_in < 200.0 ? T(std::log(200.0)) : ln_re_theta_in;
  // Drela & Giles 1987 eq. (16): turbulent H*, its minimum at H0.
  const T h0 = turbulent_h0_t(re_theta);
  const T base = 1.505 + 4.0 / re_theta;
  if (value(h) < value(h0)) {
    c.h_star = base + (0.165 - 1.6 / sqrt(re_theta)) * exp(1.6 * log(h0 - h)) / h;
  } else {
    const T g = h - h0 + 4.0 / ln_re;
    c.h_star = base + (h - h0) * (h - h0) * (0.04 / h + 0.007 * ln_re / (g * g));
  }
  // Swafford 1983 profile fit (Drela & Giles 1987 eq. 17), incompressible:
  // 0.3 e^(-1.33 H) / log10(Re_theta)^(1.74 + 0.31 H) + 0.00011 (tanh(4 - H / 0.875) - 1).
  // tanh(z) - 1 = -2 / (e^(2z) + 1): one exp instead of tanh (an expm1 and more), and no
  // cancellation (the values agree to round-off; docs/boundary-layer.md "Cost").
  const T ln_log_re = log(ln_re / std::numbers::ln10);
  c.cf =
      0.3 * exp(-1.33 * h - (1.74 + 0.31 * h) * ln_log_re) - 0.00022 / (exp(2.0 * (4.0 - h / 0.875)) + 1.0);
  // Drela 1989: wall slip velocity Us, equilibrium Ctau (G-beta locus, A = 6.7, B = 0.75),
  // dissipation CD = Cf/2 Us + Ctau (1 - Us).
  const T us = min_t(0.5 * c.h_star * (1.0 - 4.0 * (h - 1.0) / (3.0 * h)), 0.98);
  const T hm1 = (h - 1.0) / h;
  const T ctau_eq = c.h_star * 0.015 / (1.0 - us) * hm1 * hm1 * hm1;
  c.sqrt_ctau_eq = value(ctau_eq) > 0.0 ? sqrt(ctau_eq) : T(0.0);
  c.cd = 0.5 * c.cf * us + sqrt_ctau * sqrt_ctau * (1.0 - us);
  // Green's shear-layer thickness: delta = theta (3.15 + 1.72 / (H - 1)) + delta*.
  c.delta_m = theta_m * (3.15 + 1.72 / (h - 1.0) + h);
  return c;
}

template <class T>
ClosureT<T> turbulent_closure_t(const T& h_in, const T& re_theta_in, const T& theta_m, const T& sqrt_ctau) {
  using std::log;
  return turbulent_closure_ln_t(h_in, re_theta_in, log(max_t(re_theta_in, 200.0)), theta_m, sqrt_ctau);
}

}  // namespace telltale::boundary_layer::detail
