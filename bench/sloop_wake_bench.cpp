// SPDX-License-Identifier: GPL-3.0-or-later
// The default sloop (resources/examples/default-sloop.json) stepped N times with the direct
// or the treecode wake velocities (aero.velocity_evaluator), one thread: for every step its
// wall and process CPU time, the wake points and the total force. Run by
// bench/sloop_wake_bench.sh (both evaluators, peak memory, the force difference).
//   sloop_wake_bench <direct|treecode> <steps> <coupled|aero> [merge chords, default the example's]
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "coupling/runner.h"
#include "io/project.h"

#ifndef TELLTALE_EXAMPLES_DIR
#define TELLTALE_EXAMPLES_DIR "resources/examples"
#endif

namespace {

double cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace telltale;
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: %s <direct|treecode> <steps> <coupled|aero> [merge chords]\n", argv[0]);
    return 2;
  }
  io::Project p = io::load_project(std::string(TELLTALE_EXAMPLES_DIR) + "/default-sloop.json").project;
  coupling::Case c = p.analysis;
  c.kind = std::string(argv[3]) == "aero" ? coupling::AnalysisKind::kAero : coupling::AnalysisKind::kCoupled;
  c.aero.threads = 1;
  c.aero.velocity_evaluator = std::string(argv[1]) == "treecode" ? aero::VelocityEvaluator::kTreecode
                                                                 : aero::VelocityEvaluator::kDirect;
  if (argc == 5) c.aero.wake_merge_after_chords = std::atof(argv[4]);  // 0: no far-wake merging
  const int steps = std::atoi(argv[2]);
  c.coupling.max_steps = steps;
  coupling::Runner r(std::move(c));
  std::printf("step wall_s cpu_s wake_points Fx_N Fy_N Fz_N\n");
  for (int n = 1; n <= steps; ++n) {
    const double c0 = cpu_s();
    const auto t0 = std::chrono::steady_clock::now();
    const coupling::StepRecord rec = r.advance();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = cpu_s() - c0;
    size_t points = 0;
    const coupling::Snapshot s = r.snapshot();
    if (s.aero)
      for (const aero::WakeSnapshot& w : s.aero->wakes) points += w.points_gff_m.size();
    const Vec3 F = rec.total.force_gff_N;
    std::printf("%d %.4f %.4f %zu %.10e %.10e %.10e\n", n, wall, cpu, points, F.x(), F.y(), F.z());
  }
  return 0;
}
