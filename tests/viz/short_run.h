// SPDX-License-Identifier: GPL-3.0-or-later
// A real short coupled run for the overlay tests: the Test 2 example (validation A3)
// with the structural relaxation brought forward to step 3 and 5 steps in all, so the
// last snapshot has a flying shape, loaded cords and aero results. Run once per process;
// its summary.json document is kept beside the snapshot (nothing is written to disk).
#pragma once
#include <nlohmann/json.hpp>

#include "coupling/runner.h"
#include "io/project.h"
#include "io/run_output.h"

namespace telltale::viz::test {

struct ShortRun {
  coupling::Snapshot snapshot;
  nlohmann::ordered_json summary;  ///< io::summary_json of the run, as summary.json holds it
};

inline const ShortRun& short_run() {
  static const ShortRun run = [] {
    coupling::Case c =
        io::load_project(std::string(TELLTALE_SOURCE_DIR) + "/resources/examples/test2-trapezoid.json")
            .project.analysis;
    c.coupling.relaxation_start_step = 3;
    c.coupling.max_steps = 5;
    coupling::Runner runner(c);
    const coupling::RunSummary summary = runner.run(
        [](const coupling::StepRecord&, const coupling::Runner&) { return CallbackResult::kContinue; });
    ShortRun r;
    r.snapshot = runner.snapshot();
    r.summary = io::summary_json(summary, runner, r.snapshot, io::OutputRequest{}, io::RunContext{});
    return r;
  }();
  return run;
}

inline const coupling::Snapshot& short_coupled_run() {
  return short_run().snapshot;
}

}  // namespace telltale::viz::test
