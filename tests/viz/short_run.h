// SPDX-License-Identifier: GPL-3.0-or-later
// A real short coupled run for the overlay tests: the Test 2 example (validation A3)
// with the structural relaxation brought forward to step 3 and 5 steps in all, so the
// last snapshot has a flying shape, loaded cords and aero results. Run once per process.
#pragma once
#include "coupling/runner.h"
#include "io/project.h"

namespace telltale::viz::test {

inline const coupling::Snapshot& short_coupled_run() {
  static const coupling::Snapshot snap = [] {
    coupling::Case c =
        io::load_project(TELLTALE_SOURCE_DIR "/resources/examples/test2-trapezoid.json").project.analysis;
    c.coupling.relaxation_start_step = 3;
    c.coupling.max_steps = 5;
    coupling::Runner runner(c);
    runner.run(
        [](const coupling::StepRecord&, const coupling::Runner&) { return CallbackResult::kContinue; });
    return runner.snapshot();
  }();
  return snap;
}

}  // namespace telltale::viz::test
