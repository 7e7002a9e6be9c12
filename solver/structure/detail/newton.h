// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: one damped Newton update of the free-node equilibrium, and the initial shape.
#pragma once
#include <string>
#include <vector>

#include "structure/detail/assembly.h"

namespace telltale::structure {

struct NewtonUpdate {
  SolveStatus status = SolveStatus::kConverged;  ///< kConverged: update applied
  std::string message;
  double residual_before_N = 0.0;  ///< |R|_inf
  double residual_after_N = 0.0;
  double external_scale_N = 0.0;  ///< largest applied node load (for relative tolerances)
  double max_update_m = 0.0;
  double step_scale = 0.0;
  double max_strain = 0.0;
  bool singular = false;  ///< the plain Newton tangent was singular / unbounded
};

/// Solves K dx = R and applies s dx, s = damping x step limit x backtracking on |R|_2.
NewtonUpdate newton_update(const Model& m, std::vector<Vec3>& x, const NodeLoads& loads,
                           const SolveOptions& opt, double load_factor, double damping);

/// Residual |R|_inf, largest node load and max cord strain at x (no tangent).
NewtonUpdate evaluate(const Model& m, const std::vector<Vec3>& x, const NodeLoads& loads, double load_factor);

/// Mould + amplitude x the discrete-Poisson bump (zero on supported nodes) along the mould
/// normal, signed by the net normal load. Prescribed nodes are moved to their displacement.
void apply_initial_shape(const Model& m, const NodeLoads& loads, std::vector<Vec3>& x);

/// Puts the prescribed ("bent mast") and fixed nodes at mould + prescribed displacement.
void place_fixed_nodes(const Model& m, std::vector<Vec3>& x);

}  // namespace telltale::structure
