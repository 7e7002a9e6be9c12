// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/interp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace telltale::geometry {

MonotoneCubic::MonotoneCubic(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)), m_(x_.size(), 0.0) {
  if (x_.size() != y_.size()) throw std::invalid_argument("MonotoneCubic: x and y sizes differ");
  const size_t n = x_.size();
  if (n < 2) return;
  std::vector<double> delta(n - 1);
  for (size_t k = 0; k + 1 < n; ++k) delta[k] = (y_[k + 1] - y_[k]) / (x_[k + 1] - x_[k]);
  m_[0] = delta[0];
  m_[n - 1] = delta[n - 2];
  // Interior slopes: weighted harmonic mean (Fritsch & Butland), zero at an extremum.
  for (size_t k = 1; k + 1 < n; ++k) {
    if (delta[k - 1] * delta[k] <= 0.0) continue;
    const double h0 = x_[k] - x_[k - 1], h1 = x_[k + 1] - x_[k];
    const double w0 = 2.0 * h1 + h0, w1 = h1 + 2.0 * h0;
    m_[k] = (w0 + w1) / (w0 / delta[k - 1] + w1 / delta[k]);
  }
}

double MonotoneCubic::operator()(double x) const {
  const size_t n = x_.size();
  if (n == 0) return 0.0;
  if (n == 1 || x <= x_.front()) return y_.front();
  if (x >= x_.back()) return y_.back();
  const size_t k = static_cast<size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
  const double h = x_[k + 1] - x_[k];
  const double t = (x - x_[k]) / h;
  const double t2 = t * t, t3 = t2 * t;
  // Cubic Hermite basis.
  return (2 * t3 - 3 * t2 + 1) * y_[k] + (t3 - 2 * t2 + t) * h * m_[k] + (-2 * t3 + 3 * t2) * y_[k + 1] +
         (t3 - t2) * h * m_[k + 1];
}

}  // namespace telltale::geometry
