// SPDX-License-Identifier: GPL-3.0-or-later
// What the VPP asks of a sail model: lift and drag coefficients (induced and viscous
// drag apart), the centre-of-effort height and the reference area, at an operating
// point and a trim. Two implementations: the ORC 2013 model (orc_sails.h) and a
// best-trim table per wind speed (sail_table.h), the form Telltale's own coupled runs
// will fill (docs/theory.md §7).
#pragma once

namespace telltale::vpp {

/// Boat-fixed operating point; angles in rad. The true wind angle follows
/// docs/theory.md §1: gamma from the course (-X), 0 = head wind.
struct OperatingPoint {
  double tws_mps = 0.0;
  double twa_rad = 0.0;
  double boat_speed_mps = 0.0;
  double heel_rad = 0.0;
};

/// Apparent wind in the plane normal to the (heeled) mast: the athwartships component
/// is foreshortened by cos(heel), docs/theory.md §1 with the ORC's heeled-plane rule.
struct ApparentWind {
  double angle_rad = 0.0;  ///< from the bow, 0 = head wind
  double speed_mps = 0.0;
};
ApparentWind apparent_wind(double tws_mps, double twa_rad, double boat_speed_mps, double heel_rad);

/// De-powering controls (the optimiser's variables). The ORC model uses flat and reef;
/// sheeting and twist are for Telltale's coupled runs (docs/theory.md §7).
struct SailTrim {
  double flat = 1.0;          ///< 0 < flat <= 1: CL = flat CL_max
  double reef = 1.0;          ///< 0 < reef <= 1: mainsail luff factor (area ~ reef^2)
  double sheeting_deg = 0.0;  ///< unused by the ORC model
  double twist = 0.0;         ///< unused by the ORC model
};

/// Whole-rig coefficients on area_m2 at the apparent wind of the operating point.
struct SailCoefficients {
  double cl = 0.0;
  double cd_viscous = 0.0;  ///< profile (parasitic) drag
  double cd_induced = 0.0;
  double ce_height_m = 0.0;  ///< along the mast, above the water
  double area_m2 = 0.0;
  double cd() const { return cd_viscous + cd_induced; }
};

class SailForceSource {
 public:
  virtual ~SailForceSource() = default;
  virtual SailCoefficients coefficients(const OperatingPoint& op, const SailTrim& trim) const = 0;
};

/// Drive (along the course) and heeling force (normal to the mast) in N from the
/// coefficients: lift normal and drag along the heeled-plane apparent wind, plus the
/// windage drag q CdA along the same wind (acting at the sails' CE height).
struct SailForces {
  double drive_N = 0.0;
  double heeling_N = 0.0;
  double heeling_moment_Nm = 0.0;  ///< about the centre of lateral resistance
  SailCoefficients coefficients;
  ApparentWind wind;
};
SailForces sail_forces(const SailForceSource& source, const OperatingPoint& op, const SailTrim& trim,
                       double clr_depth_m, double rho_air_kgm3, double windage_cda_m2 = 0.0);

}  // namespace telltale::vpp
