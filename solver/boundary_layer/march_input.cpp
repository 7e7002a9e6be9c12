// SPDX-License-Identifier: GPL-3.0-or-later
// Input checks of the march and the small free functions of march.h.
#include <cmath>
#include <sstream>
#include <string>

#include "boundary_layer/detail/march_impl.h"
#include "boundary_layer/march.h"

namespace telltale::boundary_layer {

const char* to_string(FlowState s) {
  switch (s) {
    case FlowState::kLaminar:
      return "laminar";
    case FlowState::kBubble:
      return "bubble";
    case FlowState::kTurbulent:
      return "turbulent";
    case FlowState::kSeparated:
      return "separated";
  }
  return "?";
}

double squire_young_cd(double theta_te_m, double h_te, double ue_te_over_uinf, double chord_m) {
  return 2.0 * theta_te_m / chord_m * std::pow(ue_te_over_uinf, 0.5 * (h_te + 5.0));
}

void validate_input(std::span<const double> s_m, std::span<const double> ue_mps, const Options& o) {
  Validator v = o.validate();
  std::ostringstream os;
  if (s_m.size() != ue_mps.size()) {
    os << "ue_mps has " << ue_mps.size() << " values, violated constraint: as many as s_m (" << s_m.size()
       << ")";
    v.require(false, os.str());
  }
  v.require(s_m.size() >= 2,
            "s_m has " + std::to_string(s_m.size()) + " stations, violated constraint: at least 2 stations");
  const std::size_t n = std::min(s_m.size(), ue_mps.size());
  // Validator::in_range's own test, so that the field names (two strings a station, a few
  // per cent of a sail's layer update) are built only for a station that fails it.
  const auto outside = [](double x, double lo, double hi) { return !std::isfinite(x) || x < lo || x > hi; };
  for (std::size_t i = 0; i < n && v.ok(); ++i) {
    const double s_lo = i == 0 ? -1e6 : s_m[i - 1] + 1e-12;
    // ue may be 0 only at the start (a stagnation point): the march divides by it.
    const double ue_lo = i == 0 ? 0.0 : 1e-9;
    if (!outside(s_m[i], s_lo, 1e6) && !outside(ue_mps[i], ue_lo, 1e4)) continue;
    const std::string at = "[" + std::to_string(i) + "]";
    v.in_range("s_m" + at, s_m[i], s_lo, 1e6, " m");
    v.in_range("ue_mps" + at, ue_mps[i], ue_lo, 1e4, " m/s");
  }
  v.throw_if_any();
}

}  // namespace telltale::boundary_layer
