// SPDX-License-Identifier: GPL-3.0-or-later
#include "run_command.h"

#include <omp.h>

#include <chrono>
#include <csignal>
#include <iostream>
#include <optional>

#include "coupling/runner.h"
#include "io/atomic_file.h"
#include "io/project.h"
#include "io/run_output.h"
#include "progress.h"

namespace telltale::cli {
namespace {

// SIGINT asks the runner to stop at the end of the current step; the token's flag is a
// lock-free atomic, so setting it is async-signal-safe.
CancellationToken* g_token = nullptr;
extern "C" void on_sigint(int) {
  if (g_token) g_token->request_cancel();
}

struct SigintGuard {
  explicit SigintGuard(CancellationToken& t) {
    g_token = &t;
    struct sigaction sa {};
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_);
  }
  ~SigintGuard() {
    sigaction(SIGINT, &old_, nullptr);
    g_token = nullptr;
  }
  struct sigaction old_ {};
};

int exit_status(Termination t) {
  switch (t) {
    case Termination::kConverged:
      return 0;
    case Termination::kStepLimit:
      return 3;  // ran to the end but did not converge
    case Termination::kCancelled:
      return 130;
    default:
      return 1;
  }
}

}  // namespace

int run_command(const RunArgs& args) {
  io::LoadedProject loaded;
  try {
    loaded = io::load_project(args.project);
  } catch (const std::exception& e) {
    std::cerr << "telltale-cli: " << e.what() << "\n";
    return 2;
  }
  for (const auto& w : loaded.warnings) std::cerr << "telltale-cli: warning: " << w << "\n";
  io::Project& p = loaded.project;
  if (args.steps > 0) {
    p.analysis.coupling.max_steps = args.steps;
    p.analysis.coupling.structure_iterations = args.steps;
  }
  if (args.threads > 0) {
    p.analysis.aero.threads = args.threads;
    omp_set_num_threads(args.threads);
  }
  if (!args.sections.empty()) p.outputs.section_heights = args.sections;
  const int threads = args.threads > 0 ? args.threads : omp_get_max_threads();
  const auto t0 = std::chrono::steady_clock::now();
  // The case is built before the output directory is touched: a refusal of the built case
  // leaves no folder behind.
  std::optional<coupling::Runner> built;
  try {
    built.emplace(p.analysis);
  } catch (const ValidationError& e) {
    // The checks that need the built case (the membrane on its grid, the sails above the
    // water after the trim): each problem names its JSON path, as the loader's do.
    std::cerr << "telltale-cli: cannot run project '" << args.project << "':";
    for (const auto& m : e.problems()) std::cerr << "\n  " << m;
    std::cerr << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "telltale-cli: " << e.what() << "\n";
    return 1;
  }
  coupling::Runner& runner = *built;
  std::optional<io::RunOutputWriter> writer;
  try {
    writer.emplace(args.out_dir, p.outputs);  // an unwritable directory fails here, before the run
  } catch (const std::exception& e) {
    std::cerr << "telltale-cli: " << e.what() << "\n";
    return 2;  // the output directory is input too (README: exit status)
  }
  io::RunOutputWriter& out = *writer;
  try {
    CancellationToken token;
    SigintGuard guard(token);
    Progress progress(args.quiet);
    const coupling::RunSummary summary = runner.run(
        [&](const coupling::StepRecord& r, const coupling::Runner& rn) {
          out.on_step(r, rn);
          progress.step(r, rn.max_steps());  // the Runner's budget
          return CallbackResult::kContinue;
        },
        &token);
    progress.done();
    io::RunContext ctx{args.project,
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), threads};
    out.finish(summary, runner, ctx);
    const int status = exit_status(summary.termination);
    if (status != 0) {
      std::cerr << "telltale-cli: run " << to_string(summary.termination) << ": " << summary.message << "\n";
    } else if (!args.quiet) {
      std::cerr << "telltale-cli: " << summary.message << " (" << ctx.wall_time_s << " s); results in "
                << args.out_dir << "\n";
    }
    return status;
  } catch (const std::exception& e) {
    std::cerr << "telltale-cli: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace telltale::cli
