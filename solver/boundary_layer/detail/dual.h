// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: a forward-mode dual number with three tangents, so that one evaluation of the
// march's residuals gives their exact Jacobian with respect to the three Newton unknowns
// (boundary_layer/step.cpp; docs/boundary-layer.md "Cost"). Only the operations the
// closures and residuals use; comparisons look at the value (a branch of a piecewise fit
// is differentiated as that branch, as a one-sided difference would).
#pragma once
#include <cmath>

namespace telltale::boundary_layer::detail {

template <int N>
struct DualN {
  double v = 0.0;
  double d[N] = {};

  DualN() = default;
  DualN(double value) : v(value) {}  // NOLINT(google-explicit-constructor): a constant
  /// The unknown number k (its tangent the k-th unit vector).
  static DualN variable(double value, int k) {
    DualN r(value);
    r.d[k] = 1.0;
    return r;
  }
};
/// Three tangents (the turbulent unknowns theta, H or ue, sqrt_ctau); two for a laminar layer.
using Dual = DualN<3>;

/// r = a' * s for the tangents (value set by the caller).
template <int N>
inline DualN<N> chain(double value, const DualN<N>& a, double s) {
  DualN<N> r(value);
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * s;
  return r;
}

template <int N>
inline DualN<N> operator-(const DualN<N>& a) {
  return chain(-a.v, a, -1.0);
}
template <int N>
inline DualN<N> operator+(const DualN<N>& a, const DualN<N>& b) {
  DualN<N> r(a.v + b.v);
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] + b.d[k];
  return r;
}
template <int N>
inline DualN<N> operator-(const DualN<N>& a, const DualN<N>& b) {
  DualN<N> r(a.v - b.v);
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] - b.d[k];
  return r;
}
template <int N>
inline DualN<N> operator*(const DualN<N>& a, const DualN<N>& b) {
  DualN<N> r(a.v * b.v);
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
  return r;
}
// The value of every operation is the double operation itself (a.v / b.v, not a.v times
// 1 / b.v), so a Dual evaluation's values are bitwise those of the double one.
template <int N>
inline DualN<N> operator/(const DualN<N>& a, const DualN<N>& b) {
  const double q = a.v / b.v;
  DualN<N> r(q);
  for (int k = 0; k < N; ++k) r.d[k] = (a.d[k] - q * b.d[k]) / b.v;
  return r;
}
template <int N>
inline DualN<N> operator+(const DualN<N>& a, double b) {
  DualN<N> r = a;
  r.v += b;
  return r;
}
template <int N>
inline DualN<N> operator+(double a, const DualN<N>& b) {
  return b + a;
}
template <int N>
inline DualN<N> operator-(const DualN<N>& a, double b) {
  return a + (-b);
}
template <int N>
inline DualN<N> operator-(double a, const DualN<N>& b) {
  return chain(a - b.v, b, -1.0);
}
template <int N>
inline DualN<N> operator*(const DualN<N>& a, double b) {
  return chain(a.v * b, a, b);
}
template <int N>
inline DualN<N> operator*(double a, const DualN<N>& b) {
  return chain(a * b.v, b, a);
}
template <int N>
inline DualN<N> operator/(const DualN<N>& a, double b) {
  return chain(a.v / b, a, 1.0 / b);
}
template <int N>
inline DualN<N> operator/(double a, const DualN<N>& b) {
  const double q = a / b.v;
  return chain(q, b, -q / b.v);
}
template <int N>
inline bool operator<(const DualN<N>& a, double b) {
  return a.v < b;
}
template <int N>
inline bool operator>(const DualN<N>& a, double b) {
  return a.v > b;
}

template <int N>
inline DualN<N> exp(const DualN<N>& a) {
  const double e = std::exp(a.v);
  return chain(e, a, e);
}
template <int N>
inline DualN<N> log(const DualN<N>& a) {
  return chain(std::log(a.v), a, 1.0 / a.v);
}
template <int N>
inline DualN<N> sqrt(const DualN<N>& a) {
  const double s = std::sqrt(a.v);
  return chain(s, a, 0.5 / s);
}
template <int N>
inline DualN<N> tanh(const DualN<N>& a) {
  const double t = std::tanh(a.v);
  return chain(t, a, 1.0 - t * t);
}

/// The value of a double or a Dual.
inline double value(double a) {
  return a;
}
template <int N>
inline double value(const DualN<N>& a) {
  return a.v;
}

}  // namespace telltale::boundary_layer::detail
