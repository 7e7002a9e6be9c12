// SPDX-License-Identifier: GPL-3.0-or-later
// Stratford's laminar separation criterion (bodies/separation.h).
#include "bodies/separation.h"

#include <algorithm>
#include <cmath>

namespace telltale::bodies {

std::optional<double> stratford_laminar_separation(const std::vector<double>& s,
                                                   const std::vector<double>& u) {
  const size_t n = std::min(s.size(), u.size());
  if (n < 3) return std::nullopt;
  const size_t m = size_t(std::max_element(u.begin(), u.begin() + std::ptrdiff_t(n)) - u.begin());
  const double um = u[m];
  if (!(um > 0.0)) return std::nullopt;
  // The equivalent flat plate's length at the peak (Thwaites' theta^2 u_e^6 = 0.45 nu int u_e^5
  // ds against the plate's theta^2 U^6 = 0.45 nu x), the stagnation point (0, 0) first.
  double x0 = 0.0, s_prev = 0.0, f_prev = 0.0;
  for (size_t k = 0; k <= m; ++k) {
    const double f = std::pow(u[k] / um, 5);
    x0 += 0.5 * (f + f_prev) * (s[k] - s_prev);
    s_prev = s[k];
    f_prev = f;
  }
  constexpr double kStratford = 0.0104;  // Stratford 1954, laminar: Cp' (x dCp'/dx)^2 at separation
  auto cp = [&](size_t k) { return 1.0 - (u[k] / um) * (u[k] / um); };
  double F_prev = 0.0;
  for (size_t k = m + 1; k < n; ++k) {
    const size_t a = k - 1, b = std::min(k + 1, n - 1);
    const double slope = (cp(b) - cp(a)) / (s[b] - s[a]);
    const double x = x0 + s[k] - s[m];
    const double F = slope > 0.0 ? cp(k) * (x * slope) * (x * slope) : 0.0;
    if (F >= kStratford) {
      const double t = (kStratford - F_prev) / (F - F_prev);
      return s[k - 1] + t * (s[k] - s[k - 1]);
    }
    F_prev = F;
  }
  return std::nullopt;
}

}  // namespace telltale::bodies
