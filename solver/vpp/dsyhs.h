// SPDX-License-Identifier: GPL-3.0-or-later
// Delft Systematic Yacht Hull Series regressions and the ITTC-57 friction line, one
// function per term (docs/vpp.md §2 gives each formula, its coefficient table, its
// source and the second-source check). Forces in N, positive = resisting the motion.
#pragma once
#include <array>

#include "geometry/interp.h"
#include "vpp/boat.h"
#include "vpp/water.h"

namespace telltale::vpp {

/// ITTC-57 model-ship correlation line: Cf = 0.075 / (log10 Re - 2)^2. Re > 100 required.
double ittc57_cf(double reynolds);

/// DSYHS canoe-body wetted surface (Keuning & Sonnenberg), docs/vpp.md §2.3.
double dsyhs_wetted_area_m2(const Hull& hull);

/// The canoe body's wetted area: the user's Sc, else the DSYHS formula.
double canoe_wetted_area_m2(const Hull& hull);

/// Keuning & Katgert (2008) bare-hull residuary resistance at rest-upright trim, at
/// Froude number fn (docs/vpp.md §2.1). Tabulated at Fn 0.15 ... 0.75 with a zero node at
/// Fn = 0, monotone-cubic in Fn between nodes; clamped at >= 0. fn must be <= 0.75.
class HullResiduary {
 public:
  static constexpr std::array<double, 14> kFn = {0.0,  0.15, 0.20, 0.25, 0.30, 0.35, 0.40,
                                                 0.45, 0.50, 0.55, 0.60, 0.65, 0.70, 0.75};
  static constexpr double kFnMax = 0.75;
  explicit HullResiduary(const Hull& hull, const Water& water = {});
  /// Rrh [N]; 0 <= fn <= kFnMax.
  double resistance_N(double fn) const;
  /// Rrh / (rho g nabla_c) at table node k (the regression itself, not clamped).
  double node_ratio(size_t k) const { return ratio_[k]; }

 private:
  std::array<double, 14> ratio_{};
  double weight_N_ = 0.0;
  geometry::MonotoneCubic curve_;  // ratio_ against kFn
};

/// Keuning & Sonnenberg (1998) change of the canoe body's residuary resistance with heel,
/// given at 20 deg and scaled by 6 phi^1.7 (docs/vpp.md §2.3). 0 below Fn 0.25 (the
/// table's first node), the Fn 0.55 value held above.
double hull_residuary_heel_delta_N(const Hull& hull, double fn, double heel_rad, const Water& water = {});

/// Keuning & Sonnenberg (1998) keel residuary resistance (docs/vpp.md §2.3); 0 at Fn 0,
/// linear from Fn 0 to the first node (0.20), the Fn 0.60 value held above.
double keel_residuary_N(const Boat& boat, double fn, const Water& water = {});

/// Keuning & Sonnenberg (1998) change of keel residuary resistance with heel.
double keel_residuary_heel_delta_N(const Boat& boat, double fn, double heel_rad, const Water& water = {});

/// Larsson & Eliasson's viscous drag increment of the heeled canoe body.
double hull_viscous_heel_delta_N(const Boat& boat, double speed_mps, double heel_rad,
                                 const Water& water = {});

/// Effective draught Te (Keuning & Sonnenberg 1998): Te / T from the geometry at heel
/// 0, 10, 20, 30 deg times (B0 + B1 Fn), monotone-cubic in heel, held beyond 30 deg.
double effective_draught_m(const Boat& boat, double fn, double heel_rad);

/// Induced resistance Ri = Fh^2 / (pi Te^2 0.5 rho V^2), Fh the heeling force in the
/// heeled plane. speed_mps > 0.
double induced_resistance_N(const Boat& boat, double heeling_force_N, double speed_mps, double heel_rad,
                            const Water& water = {});

}  // namespace telltale::vpp
