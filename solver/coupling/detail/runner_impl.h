// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the Runner's state (runner.cpp, runner_snapshot.cpp).
#pragma once
#include <memory>
#include <vector>

#include "coupling/detail/stage.h"
#include "coupling/runner.h"

namespace telltale::coupling {

struct Runner::Impl {
  RunState run;
  std::unique_ptr<ConvergencePolicy> policy;
  std::vector<std::unique_ptr<Stage>> stages;
  RunSummary summary;
  ConvergenceWindow window;
  int step_limit = 0;  ///< run() stops when run.step reaches it
  bool converged = false;

  StepRecord advance();
  void reset_convergence();
  void check_sails_gap() const;  ///< throws SailsTouchError (coupling/runner.h)
  double shape_tolerance_m() const;
  void fill_structure_stats(StepRecord& r) const;
};

}  // namespace telltale::coupling
