// SPDX-License-Identifier: GPL-3.0-or-later
#include "run_command.h"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <iterator>
#include <optional>

#include "coupling/memory.h"
#include "coupling/runner.h"
#include "io/atomic_file.h"
#include "io/output_folder.h"
#include "io/project.h"
#include "io/run_output.h"
#include "progress.h"

namespace telltale::cli {
namespace {

// SIGINT, SIGTERM and SIGHUP ask the runner to stop (inside the current step: the token is
// checked in every long loop), and the files are then finished; the token's flag is a
// lock-free atomic, so setting it is async-signal-safe. A second signal stops at once: the
// temporaries being written are removed and the files already written stay complete (they
// were written to a temporary and renamed).
CancellationToken* g_token = nullptr;
volatile std::sig_atomic_t g_signal = 0;  // the first signal received (0: none)
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void on_stop_signal(int sig) {
  if (g_signal != 0) {
    io::remove_temporaries_now();
    static const char msg[] = "\ntelltale-cli: second signal: stopped at once\n";
    (void)!::write(STDERR_FILENO, msg, sizeof msg - 1);
    ::_exit(128 + sig);
  }
  g_signal = sig;
  if (g_token) g_token->request_cancel();
}

struct SignalGuard {
  explicit SignalGuard(CancellationToken& t) {
    g_token = &t;
    g_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    for (size_t k = 0; k < std::size(kStopSignals); ++k) sigaction(kStopSignals[k], &sa, &old_[k]);
  }
  ~SignalGuard() {
    for (size_t k = 0; k < std::size(kStopSignals); ++k) sigaction(kStopSignals[k], &old_[k], nullptr);
    g_token = nullptr;
  }
  struct sigaction old_[std::size(kStopSignals)]{};
};

int exit_status(Termination t) {
  switch (t) {
    case Termination::kConverged:
      return 0;
    case Termination::kStepLimit:
      return 3;  // ran to the end but did not converge
    case Termination::kCancelled:
      return 128 + (g_signal != 0 ? static_cast<int>(g_signal) : SIGINT);  // 130 for Ctrl-C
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
  const coupling::MemoryEstimate memory = coupling::estimate_memory(p.analysis);
  try {
    coupling::check_memory(p.analysis, args.memory_budget_gb * 1e9);  // before the first allocation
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
  std::optional<io::OutputFolder> folder;
  std::optional<io::RunOutputWriter> writer;
  try {
    folder.emplace(args.out_dir);             // locked for the run; the last run's listed files removed
    writer.emplace(args.out_dir, p.outputs);  // an unwritable directory fails here, before the run
  } catch (const std::exception& e) {
    std::cerr << "telltale-cli: " << e.what() << "\n";
    return 2;  // the output directory is input too (README: exit status)
  }
  io::RunOutputWriter& out = *writer;
  try {
    CancellationToken token;
    SignalGuard guard(token);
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
    ctx.memory_estimate_B = memory.total_B();
    const auto manifest = [&] { folder->write_manifest(out.files()); };
    try {
      out.finish(summary, runner, ctx);
    } catch (...) {
      manifest();  // what was written, also after an export failure
      throw;
    }
    manifest();
    const int status = exit_status(summary.termination);
    if (status != 0) {
      std::cerr << "telltale-cli: run " << to_string(summary.termination) << ": " << summary.message << "\n";
    } else if (!args.quiet) {
      std::cerr << "telltale-cli: " << summary.message << " (" << ctx.wall_time_s << " s); results in "
                << args.out_dir << "\n";
    }
    if (summary.termination == Termination::kCancelled) {
      // A structure factorisation left by the cancel may still run on its worker thread:
      // end here, the files written and flushed, without the static destructors it could race.
      std::cerr.flush();
      std::fflush(nullptr);
      ::_exit(status);
    }
    return status;
  } catch (const std::exception& e) {
    std::cerr << "telltale-cli: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace telltale::cli
