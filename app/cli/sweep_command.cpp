// SPDX-License-Identifier: GPL-3.0-or-later
#include "sweep_command.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "io/atomic_file.h"
#include "sweep/case_pool.h"
#include "sweep/case_store.h"
#include "sweep/slurm_script.h"
#include "sweep/sweep_file.h"

namespace telltale::cli {
namespace {

namespace fs = std::filesystem;

// SIGINT / SIGTERM: launch no more cases; the running ones get the signal too (same
// process group on a terminal; Slurm signals the whole job step) and stay incomplete.
std::atomic<bool> g_stop{false};
extern "C" void on_stop(int) {
  g_stop.store(true);
}

std::string duration(double s) {
  if (s < 0) return "?";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  return buf;
}

fs::path self_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path("telltale-cli") : p;
}

int table_status(const sweep::Table& t) {
  if (t.incomplete > 0) return 4;
  return t.failed > 0 ? 1 : 0;
}

int gather_and_report(const sweep::SweepSpec& spec, const fs::path& out, bool quiet) {
  const sweep::Table t = sweep::gather(spec, out);
  sweep::write_table(spec, out, t);
  if (!quiet)
    std::cerr << "sweep: " << t.rows.size() << " cases, " << t.complete << " complete (" << t.failed
              << " failed), " << t.incomplete << " incomplete; table in " << (out / "sweep.csv").string()
              << " and sweep.json\n";
  return table_status(t);
}

}  // namespace

int sweep_command(const SweepArgs& args) {
  sweep::SweepSpec spec;
  try {
    spec = sweep::read_sweep(args.sweep);
  } catch (const std::exception& e) {  // SweepError: every problem with its path and limit
    std::cerr << "telltale-cli sweep: " << e.what() << "\n";
    return 2;
  }
  const fs::path out = args.out_dir;
  try {
    io::ensure_writable_directory(out);
  } catch (const std::exception& e) {
    std::cerr << "telltale-cli sweep: " << e.what() << "\n";
    return 2;
  }
  const size_t n = spec.case_count();
  try {
    if (args.gather_only) return gather_and_report(spec, out, args.quiet);

    if (args.slurm) {
      const fs::path exe = !args.telltale.empty()         ? fs::path(args.telltale)
                           : !spec.slurm.telltale.empty() ? fs::path(spec.slurm.telltale)
                                                          : self_executable();
      const sweep::SlurmPlan plan = sweep::write_slurm_scripts(spec, out, exe);
      std::cerr << "sweep: " << n << " cases in " << plan.chunk_total << " chunks of "
                << spec.slurm.cases_per_task << "; " << plan.chunks.size()
                << " chunks hold incomplete cases: --array=" << plan.array_spec << "\n"
                << "sweep: wrote " << plan.array_script.string() << ", " << plan.gather_script.string()
                << " and " << plan.submit_script.string() << "\n";
      if (args.dry_run) return 0;
      if (plan.chunks.empty()) {
        std::cerr << "sweep: every case is complete; nothing submitted\n";
        return gather_and_report(spec, out, args.quiet);
      }
      const std::string ids = sweep::submit_slurm(plan);
      std::cout << ids << "\n";
      std::cerr << "sweep: submitted (array job, gather job): " << ids << "\n";
      return 0;
    }

    // One local sweep per output folder: a second one would empty the first one's running
    // case folders. Slurm array tasks (--chunk) run disjoint chunks side by side and skip it.
    if (args.chunk < 0) {
      const fs::path lock = out / "sweep.lock";
      const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (fd < 0 || ::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        std::cerr << "telltale-cli sweep: another sweep is running in " << out.string() << " ("
                  << lock.string() << " is locked)\n";
        return 2;
      }
      // The lock is held until the process exits (the descriptor stays open).
    }
    sweep::PoolOptions opt;
    opt.telltale_cli = self_executable();
    opt.jobs = args.jobs > 0 ? args.jobs : sweep::default_jobs();
    opt.threads_per_case = args.threads;
    opt.retry_failed = args.retry_failed;
    if (args.chunk >= 0) {
      opt.selection = sweep::chunk_cases(n, static_cast<size_t>(spec.slurm.cases_per_task),
                                         static_cast<size_t>(args.chunk));
      if (opt.selection.empty()) {
        std::cerr << "telltale-cli sweep: --chunk " << args.chunk << " holds no case (the sweep has "
                  << sweep::chunk_count(n, static_cast<size_t>(spec.slurm.cases_per_task)) << " chunks)\n";
        return 2;
      }
    }
    opt.stop = &g_stop;
    const bool tty = ::isatty(STDERR_FILENO) != 0;
    size_t last_finished = static_cast<size_t>(-1);
    opt.on_progress = [&](const sweep::PoolProgress& p) {
      if (args.quiet) return;
      if (!tty && p.finished == last_finished) return;
      last_finished = p.finished;
      const double rate = p.elapsed_s > 0 ? 60.0 * static_cast<double>(p.finished) / p.elapsed_s : 0.0;
      char line[256];
      std::snprintf(
          line, sizeof line,
          "sweep: %zu/%zu done (%zu skipped, %zu failed), %zu running, %.1f cases/min, elapsed %s, ETA %s",
          p.skipped + p.finished, p.total, p.skipped, p.failed, p.running, rate,
          duration(p.elapsed_s).c_str(), duration(p.eta_s).c_str());
      std::fprintf(stderr, tty ? "\r\033[K%s" : "%s\n", line);
      std::fflush(stderr);
    };
    if (!args.quiet)
      std::cerr << "sweep: " << n << " cases, " << opt.jobs << " at once, "
                << sweep::threads_per_case(opt.jobs, opt.threads_per_case) << " solver thread(s) each\n";
    struct sigaction sa {};
    sa.sa_handler = on_stop;
    sigemptyset(&sa.sa_mask);
    struct sigaction old_int {
    }, old_term{};
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
    const sweep::PoolResult res = sweep::run_cases(spec, out, opt);
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
    if (!args.quiet && tty) std::fputc('\n', stderr);
    if (g_stop.load()) {
      std::cerr << "sweep: stopped; " << res.progress.skipped + res.progress.finished << " of "
                << res.progress.total << " cases complete. Rerun the same command to finish.\n";
      if (!args.no_gather) gather_and_report(spec, out, args.quiet);
      return 130;
    }
    if (args.no_gather) {
      if (res.stopped) return 4;
      return res.progress.failed > 0 ? 1 : 0;
    }
    return gather_and_report(spec, out, args.quiet);
  } catch (const std::exception& e) {  // io::IoError: the output folder; sbatch's refusal
    std::cerr << "telltale-cli sweep: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace telltale::cli
