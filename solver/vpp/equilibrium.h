// SPDX-License-Identifier: GPL-3.0-or-later
// Steady sailing equilibrium at one true wind speed and angle (docs/theory.md §1
// convention): unknowns boat speed V and heel phi with
//   drive(V, phi) = resistance(V, phi, Fh)        (force along the course)
//   heeling moment(V, phi) = righting moment(phi) (moment about the course)
// solved by a bracketing solve on V (a scan of the DSYHS range, then Brent in the fastest
// interval where drive - resistance falls through zero) with an inner bracketing solve
// on phi at each V (docs/vpp.md §4). Leeway follows from the side-force balance of the
// keel and rudder (reported, it does not feed back). A point without a solution carries
// its reason.
#pragma once
#include <string>

#include "vpp/resistance.h"
#include "vpp/righting.h"
#include "vpp/sail_force_source.h"

namespace telltale::vpp {

struct EquilibriumOptions {
  double force_tolerance_N = 1e-6;    ///< |drive - resistance| at a converged point
  double moment_tolerance_Nm = 1e-6;  ///< |heeling - righting moment|
  double rho_air_kgm3 = 1.225;        ///< docs/theory.md §1
  double min_froude = 0.02;           ///< the speed scan starts here
  int speed_scan_steps = 30;          ///< scan of [min_froude, 0.75] for the first bracket
};

enum class EquilibriumStatus {
  kConverged,
  kNoDrive,       ///< drive below resistance at every speed (pinching / no wind)
  kTooFast,       ///< drive above resistance at Fn 0.75: beyond the DSYHS range
  kOverpowered,   ///< heeling moment above the righting moment at every heel
  kNotConverged,  ///< bracketed but the residuals stayed above tolerance
};
const char* to_string(EquilibriumStatus s);

struct Equilibrium {
  EquilibriumStatus status = EquilibriumStatus::kNotConverged;
  std::string reason;  ///< empty when converged
  double boat_speed_mps = 0.0;
  double heel_rad = 0.0;
  double leeway_rad = 0.0;
  SailForces sails;
  ResistanceBreakdown resistance;
  double righting_moment_Nm = 0.0;
  double force_residual_N = 0.0;    ///< drive - resistance
  double moment_residual_Nm = 0.0;  ///< heeling - righting moment
  int evaluations = 0;              ///< sail + resistance evaluations
  bool converged() const { return status == EquilibriumStatus::kConverged; }
};

class EquilibriumSolver {
 public:
  EquilibriumSolver(const Resistance& hull, const RightingMoment& righting, const SailForceSource& sails,
                    EquilibriumOptions options = {});
  Equilibrium solve(double tws_mps, double twa_rad, const SailTrim& trim) const;

 private:
  struct HeelSolve {
    bool ok = false;
    double heel_rad = 0.0;
    SailForces sails;
    int evaluations = 0;
  };
  HeelSolve heel_at(double tws, double twa, double v, const SailTrim& trim) const;
  double leeway_rad(double side_force_N, double v) const;
  double clr_depth_m() const;
  const Resistance& hull_;
  const RightingMoment& righting_;
  const SailForceSource& sails_;
  EquilibriumOptions opt_;
};

}  // namespace telltale::vpp
