// SPDX-License-Identifier: GPL-3.0-or-later
// The ORC VPP 2013 sail model (docs/vpp.md §1): mainsail + jib/genoa lift and parasitic
// drag curves against the apparent wind angle ("high" or "low" set), interpolated by a
// monotone cubic (PCHIP; the ORC uses splines, PCHIP keeps the tables' maxima and never
// overshoots them), the heel correction phi_up, the induced drag through the effective
// rig height, the CE twist factor and the flat / reef de-powering.
#pragma once
#include "geometry/interp.h"
#include "vpp/boat.h"
#include "vpp/sail_force_source.h"

namespace telltale::vpp {

class OrcSailModel final : public SailForceSource {
 public:
  explicit OrcSailModel(const Rig& rig);
  SailCoefficients coefficients(const OperatingPoint& op, const SailTrim& trim) const override;

  /// ORC 2013: heel used for the curve look-up, phi_up = 10 (phi / 30)^2 deg.
  static double phi_up_rad(double heel_rad);
  /// ORC 2013 effective-span factor, docs/vpp.md §1.
  static double effective_span_factor(double roach, double fractionality, double overlap);
  /// ORC 2013 CE-height twist factor, docs/vpp.md §1.
  static double twist_factor(double flat, double fractionality);

  double main_cl(double awa_deg) const { return main_cl_(awa_deg); }
  double main_cd(double awa_deg) const { return main_cd_(awa_deg); }
  double jib_cl(double awa_deg) const { return jib_cl_(awa_deg); }
  double jib_cd(double awa_deg) const { return jib_cd_(awa_deg); }

 private:
  Rig rig_;
  geometry::MonotoneCubic main_cl_, main_cd_, jib_cl_, jib_cd_;
};

}  // namespace telltale::vpp
