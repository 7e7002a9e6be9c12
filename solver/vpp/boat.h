// SPDX-License-Identifier: GPL-3.0-or-later
// The VPP's description of a boat: canoe body, keel, rudder, rig and stability, SI.
// The hull inputs are those of the Delft Systematic Yacht Hull Series regressions
// (docs/vpp.md §2); the rig inputs are those of the ORC 2013 sail model (docs/vpp.md §1).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/validation.h"

namespace telltale::vpp {

/// Canoe body (hull without appendages), upright, at rest.
struct Hull {
  double lwl_m = 0.0;               ///< waterline length
  double bwl_m = 0.0;               ///< waterline beam
  double tc_m = 0.0;                ///< canoe-body draught
  double volume_m3 = 0.0;           ///< canoe-body displaced volume (nabla_c)
  double lcb_fraction = 0.0;        ///< LCB from the forward perpendicular / Lwl
  double lcf_fraction = 0.0;        ///< LCF from the forward perpendicular / Lwl
  double cp = 0.0;                  ///< prismatic coefficient
  double cm = 0.0;                  ///< midship-section coefficient
  double waterplane_area_m2 = 0.0;  ///< Aw
  double wetted_area_m2 = 0.0;      ///< Sc; 0 = the DSYHS formula (docs/vpp.md §2.3)
};

/// A trapezoidal foil below the canoe body (keel fin or rudder).
struct Foil {
  double span_m = 0.0;  ///< depth below the canoe body (keel) or the water (rudder)
  double root_chord_m = 0.0;
  double tip_chord_m = 0.0;
  double thickness_ratio = 0.12;       ///< t/c, for the friction form factor
  double volume_m3 = 0.0;              ///< displaced volume (keel only, nabla_k)
  double cb_depth_below_hull_m = 0.0;  ///< keel centre of buoyancy below the canoe bottom (Zcbk)
  double area_m2() const { return 0.5 * (root_chord_m + tip_chord_m) * span_m; }
  double mean_chord_m() const { return 0.5 * (root_chord_m + tip_chord_m); }
  double wetted_area_m2() const { return 2.0 * area_m2() * 1.02; }  // both sides, 2 % for curvature
};

/// Rig dimensions in the ORC's letters, heights above the sheer / the water.
struct Rig {
  double p_m = 0.0;          ///< mainsail luff
  double e_m = 0.0;          ///< mainsail foot
  double i_m = 0.0;          ///< fore-triangle height above the sheer
  double j_m = 0.0;          ///< fore-triangle base
  double bas_m = 0.0;        ///< boom above the sheer
  double freeboard_m = 0.0;  ///< sheer above the water at the mast
  double main_area_m2 = 0.0;
  double jib_area_m2 = 0.0;
  double roach = 0.2;           ///< main area / (P E / 2) - 1
  double fractionality = 1.0;   ///< I / (P + BAS); 1 = masthead
  double overlap = 1.0;         ///< LPG / J
  bool high_curves = true;      ///< ORC "high" (modern, tall) or "low" curves
  double windage_cda_m2 = 0.0;  ///< drag area of hull, mast, rigging and crew in the apparent wind
};

/// Righting moment: a GZ curve with the displacement, or a constant RM per degree.
struct Stability {
  std::vector<std::pair<double, double>> gz_deg_m;  ///< (heel, GZ); empty = linear
  double rm_per_deg_Nm = 0.0;                       ///< used when gz_deg_m is empty
  double max_heel_deg = 30.0;                       ///< the crew's heel limit for the polar
};

struct Boat {
  std::string name;
  Hull hull;
  Foil keel;
  Foil rudder;
  Rig rig;
  Stability stability;
  double clr_depth_m = 0.0;  ///< centre of lateral resistance below the water; 0 = 0.45 T
  double total_draught_m() const { return hull.tc_m + keel.span_m; }
  /// The lever of the heeling moment below the water: clr_depth_m, else 0.45 T.
  double clr_lever_m() const { return clr_depth_m > 0.0 ? clr_depth_m : 0.45 * total_draught_m(); }
  double displacement_kg(double rho_water) const { return rho_water * (hull.volume_m3 + keel.volume_m3); }
};

/// Every problem of `boat` (field, value, limit): missing or non-physical values.
Validator validate(const Boat& boat);

/// The DSYHS parameter ranges (docs/vpp.md §2) that `boat` leaves: the regressions are
/// then extrapolations. Warnings, not errors; same "field = value, limit" form.
std::vector<std::string> dsyhs_range_warnings(const Boat& boat);

}  // namespace telltale::vpp
