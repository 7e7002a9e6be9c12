// SPDX-License-Identifier: GPL-3.0-or-later
// Quantities the validation cases are judged by (docs/validation.md A2, A3), computed from a
// run's history and shapes; shared by the tests and `telltale-cli verify`.
#pragma once
#include <functional>
#include <vector>

#include "core/types.h"
#include "coupling/runner.h"

namespace telltale::coupling {

/// Effect of the structural relaxation on the forces (validation A3, paper Figure 11).
struct RelaxationEffect {
  int reference_step = 0;  ///< the last rigid step (relaxation start - 1)
  int final_step = 0;
  double thrust_before_N = 0.0;  ///< -Fx at reference_step
  double thrust_after_N = 0.0;
  double side_before_N = 0.0;  ///< Fy at reference_step
  double side_after_N = 0.0;
  double thrust_change_percent = 0.0;
  double side_change_percent = 0.0;
  /// First step after which forces and shape stay within the run's tolerances; counted
  /// from the relaxation start (-1 if the run did not converge).
  int steps_to_converge_after_relaxation = -1;
  double strain_first_relaxation_step = 0.0;  ///< max strain after the first update
  double strain_peak = 0.0;                   ///< largest max strain in the relaxation phase
  double strain_final = 0.0;
  double strain_overshoot_percent = 0.0;  ///< 100 (peak - final) / final
};

/// Throws std::invalid_argument when the history does not reach the relaxation start.
RelaxationEffect relaxation_effect(const RunSummary& summary);

/// Least-squares circle through points lying near a plane (algebraic Kasa fit in the
/// plane of best fit, refined by Gauss-Newton on the geometric distance).
struct CircleFit {
  Vec3 centre_gff_m = Vec3::Zero();
  double radius_m = 0.0;
  double rms_residual_m = 0.0;
  double max_residual_m = 0.0;
};
CircleFit fit_circle(const std::vector<Vec3>& points);

/// Strip-theory reading of a shape change (docs/validation-a3.md): for every grid row j
/// (luff -> leech) of `before` and `after` (same sizes), the section's angle of attack
/// alpha_j to the local apparent wind (horizontal projections, positive towards the
/// camber side) and its thin-aerofoil zero-lift angle alpha_L0,j; each strip's lift
/// taken proportional to chord_j * (alpha_j - alpha_L0,j) * its height share (trapezoid
/// rule on the luff heights). Returns the relative lift change after / before - 1 that
/// linear section theory predicts, a check on the coupled loop's aerodynamic response to
/// the flying shape it computed. Valid for small changes (linear theory, no spanwise
/// redistribution of the downwash). Throws ValidationError on grids of different sizes
/// or a row whose angle of attack cannot be formed.
struct StripTheoryChange {
  double lift_change_rel = 0.0;
  std::vector<double> alpha_minus_alpha_l0_before_deg;  ///< per row j
  std::vector<double> alpha_minus_alpha_l0_after_deg;
};
StripTheoryChange strip_theory_lift_change(const StructuredGrid& before, const StructuredGrid& after,
                                           const std::function<Vec3(double z_m)>& apparent_velocity_gff_mps);

}  // namespace telltale::coupling
