// SPDX-License-Identifier: GPL-3.0-or-later
// Stratford's laminar separation criterion (bodies/separation.h).
#include "bodies/separation.h"

#include <algorithm>
#include <cmath>

#include "boundary_layer/march.h"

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

LayerSeparation boundary_layer_separation(const std::vector<double>& s_m,
                                          const std::vector<double>& speed_mps,
                                          const boundary_layer::Options& options) {
  const size_t n = std::min(s_m.size(), speed_mps.size());
  std::vector<double> s, u;
  if (n == 0 || s_m[0] > 0.0) {  // the stagnation point first
    s.push_back(0.0);
    u.push_back(0.0);
  }
  for (size_t k = 0; k < n; ++k) {
    if (!s.empty() && !(s_m[k] > s.back())) continue;  // the march wants s increasing
    if (!(speed_mps[k] > 1e-6)) break;                 // a rear stagnation: the layer ends there
    s.push_back(s_m[k]);
    u.push_back(speed_mps[k]);
  }
  LayerSeparation out;
  if (s.size() < 3) return out;
  const boundary_layer::Result r = boundary_layer::march(s, u, options);
  const auto& st = r.stations;
  for (size_t k = 1; k < st.size(); ++k) {
    if (!st[k].inverse || st[k - 1].inverse) continue;  // the start of an inverse stretch
    const bool laminar = st[k - 1].state == boundary_layer::FlowState::kLaminar;
    const double h_limit = laminar ? options.laminar_direct_max_h : options.turbulent_direct_max_h;
    const double dh = st[k].h - st[k - 1].h;
    const double f = dh > 0.0 ? std::clamp((h_limit - st[k - 1].h) / dh, 0.0, 1.0) : 1.0;
    const double at = st[k - 1].s_m + f * (st[k].s_m - st[k - 1].s_m);
    const std::string kind = laminar ? "laminar" : "turbulent";
    if (!out.first_s_m) out.first_s_m = at, out.first_kind = kind;
    out.final_s_m = at, out.final_kind = kind;
  }
  if (out.final_s_m && !st.back().inverse) out.final_s_m.reset(), out.final_kind.clear();  // reattached
  return out;
}

}  // namespace telltale::bodies
