// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/detail/roots.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace telltale::vpp {

RootResult brent_root(const std::function<double(double)>& f, double a, double b, double fa, double fb,
                      double xtol, int max_evaluations) {
  RootResult r;
  if ((fa > 0.0) == (fb > 0.0) && fa != 0.0 && fb != 0.0) return r;
  r.bracketed = true;
  if (fa == 0.0) return {a, 0.0, 0, true};
  if (fb == 0.0) return {b, 0.0, 0, true};
  double c = a, fc = fa, d = b - a, e = d;
  for (r.evaluations = 0; r.evaluations < max_evaluations;) {
    if ((fb > 0.0) == (fc > 0.0)) {  // keep the root between b and c
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b, b = c, c = a;
      fa = fb, fb = fc, fc = fa;
    }
    const double tol = 2.0 * 2.2e-16 * std::abs(b) + 0.5 * xtol;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0.0) break;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {  // inverse quadratic / secant step
      const double s = fb / fa;
      double p, q;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qa = fa / fc, rr = fb / fc;
        p = s * (2.0 * m * qa * (qa - rr) - (b - a) * (rr - 1.0));
        q = (qa - 1.0) * (rr - 1.0) * (s - 1.0);
      }
      if (p > 0.0)
        q = -q;
      else
        p = -p;
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {  // bisection
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0.0 ? tol : -tol);
    fb = f(b);
    ++r.evaluations;
  }
  r.x = b;
  r.fx = fb;
  return r;
}

MaxResult golden_max(const std::function<double(double)>& f, double a, double b, double xtol) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1), f2 = f(x2);
  MaxResult r;
  r.evaluations = 2;
  while (b - a > xtol) {
    if (f1 >= f2) {
      b = x2, x2 = x1, f2 = f1;
      x1 = b - g * (b - a);
      f1 = f(x1);
    } else {
      a = x1, x1 = x2, f1 = f2;
      x2 = a + g * (b - a);
      f2 = f(x2);
    }
    ++r.evaluations;
  }
  if (f1 >= f2) {
    r.x = x1, r.fx = f1;
  } else {
    r.x = x2, r.fx = f2;
  }
  return r;
}

}  // namespace telltale::vpp
