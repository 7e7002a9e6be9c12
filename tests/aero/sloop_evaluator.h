// SPDX-License-Identifier: GPL-3.0-or-later
// The default sloop run twice, with the direct and the treecode wake velocities
// (aero.velocity_evaluator), and the forces of the two compared at every step. Public
// headers only (the heavy tests have no access to the aero internals).
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "aero/solver.h"
#include "sloop_bodies.h"

namespace telltale::aero::testing {

struct EvaluatorComparison {
  double worst_force = 0.0;    ///< largest |F_tree - F_direct| / |F_direct| over the steps
  double worst_cl = 0.0;       ///< largest |CL_tree - CL_direct| / |CL_direct|
  size_t wake_points = 0;      ///< in the direct run's wakes after the last step
  double worst_sampled = 0.0;  ///< largest run-time sampled error of the treecode run
};

// The default sloop (main and genoa, its wind, mirror on, the default cores and wake merging),
// aero only, n_chord x n_span panels per sail, one thread. The forces of the treecode run are
// held to 1e-4 of the direct run's at every step, the requirement of docs/theory.md §3: the
// treecode's point velocity error is below 1e-4 of the rms speed (treecode_test.cpp) and the
// wake's share of the velocity at the sails is a fraction of the whole, so a force error of
// 1e-4 would be the expansions' error at its worst, not a margin.
inline EvaluatorComparison compare_evaluators(int n_chord, int n_span, int steps) {
  const std::unique_ptr<wind::OnsetFlow> flow = sloop::wind();
  const Configuration config = sloop::configuration({}, sloop::sail_grids(n_chord, n_span));
  Options direct;
  direct.threads = 1;
  direct.velocity_evaluator = VelocityEvaluator::kDirect;
  Options tree = direct;
  tree.velocity_evaluator = VelocityEvaluator::kTreecode;
  UnsteadySolver a(config, *flow, direct), b(config, *flow, tree);
  EvaluatorComparison c;
  int worst_step = 0;
  for (int n = 1; n <= steps; ++n) {
    const StepResult ra = a.step(), rb = b.step();
    const Vec3 Fa = ra.total.force_gff_N, Fb = rb.total.force_gff_N;
    const double e = (Fb - Fa).norm() / Fa.norm();
    if (e > c.worst_force) {
      c.worst_force = e;
      worst_step = n;
    }
    c.worst_cl = std::max(c.worst_cl, std::abs(rb.total.CL - ra.total.CL) / std::abs(ra.total.CL));
    EXPECT_LT(e, 1e-4) << "step " << n;
    // The treecode's run-time estimate (16 targets per evaluation against the direct sum) is
    // held to the tree's own requirement, 1e-4 of the rms speed (treecode_test.cpp).
    EXPECT_GT(rb.wake_evaluator.tree_evaluations, 0) << "step " << n;
    EXPECT_LT(rb.wake_evaluator.tree_sampled_error, kTreeErrorTolerance) << "step " << n;
    c.worst_sampled = std::max(c.worst_sampled, rb.wake_evaluator.tree_sampled_error);
    if (n == steps)
      for (const WakeSnapshot& w : ra.wakes) c.wake_points += w.points_gff_m.size();
  }
  std::printf(
      "default sloop %d x %d, %d steps, %zu wake points: largest |F_tree - F_direct| / |F| %.2e "
      "(step %d), CL %.2e; treecode's sampled point error / rms speed at most %.2e\n",
      n_chord, n_span, steps, c.wake_points, c.worst_force, worst_step, c.worst_cl, c.worst_sampled);
  EXPECT_LT(c.worst_cl, 1e-4);
  EXPECT_GT(c.worst_force, 0.0);  // the treecode ran: its far field differs in the last digits at least
  return c;
}

}  // namespace telltale::aero::testing
