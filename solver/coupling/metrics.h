// SPDX-License-Identifier: GPL-3.0-or-later
// Quantities the validation cases are judged by (validation.md A2, A3), computed from a
// run's history and shapes; shared by the tests and `telltale-cli verify`.
#pragma once
#include <vector>

#include "core/types.h"
#include "coupling/runner.h"

namespace telltale::coupling {

/// Effect of the structural relaxation on the forces (validation A3, paper Figure 11).
struct RelaxationEffect {
  int reference_step = 0;        ///< the last rigid step (relaxation start - 1)
  int final_step = 0;
  double thrust_before_N = 0.0;  ///< -Fx at reference_step
  double thrust_after_N = 0.0;
  double side_before_N = 0.0;    ///< Fy at reference_step
  double side_after_N = 0.0;
  double thrust_change_percent = 0.0;
  double side_change_percent = 0.0;
  /// First step after which forces and shape stay within the run's tolerances; counted
  /// from the relaxation start (-1 if the run did not converge).
  int steps_to_converge_after_relaxation = -1;
  double strain_first_relaxation_step = 0.0;  ///< max strain after the first update
  double strain_peak = 0.0;                   ///< largest max strain in the relaxation phase
  double strain_final = 0.0;
  double strain_overshoot_percent = 0.0;      ///< 100 (peak - final) / final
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

}  // namespace telltale::coupling
