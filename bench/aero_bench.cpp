// SPDX-License-Identifier: GPL-3.0-or-later
// Sail lattice benchmarks: the paper's Test 2 sail (validation A3) meshed at
// 30x10 = 300, 60x20 = 1,200 and 120x40 = 4,800 panels, 1 and 2 threads.
//   BM_Run60:     a whole 60-step run from the impulsive start (wall time per run)
//   BM_FirstStep: step 1 alone (influence assembly + LU factorisation); cpu_s: process CPU
//   BM_LaterStep: mean of steps 11-15 (LU reused, 10-14 wake rows, free wake)
//   BM_FlatWingAR8: the flat rectangular wing of aspect ratio 8, 32 chordwise x 80 spanwise
//     uniform panels (2,560 rings), 5 deg, no mirror, run until CL is converged to 1e-4
//     (force_tolerance 1e-4), in the steady mode (arg 0) and time stepping (arg 1); the third
//     arg: the steady mode's wake relaxations (each one more assembly, factorisation and
//     wake velocity evaluation); counters: CL, steps, cpu_s (process CPU, all threads).
//   BM_Treecode: wake-on-wake velocities of a rolled-up wake sheet of 5k, 20k and 50k vortex
//     segments (the sheet of tests/aero/treecode_test.cpp) at its 5k, 20k, 50k points and as
//     many off the sheet, direct sum (arg 1 = 0) and treecode at its defaults (arg 1 = 1);
//     counters: cpu_s (process CPU, all threads), rel_error (treecode: the largest point
//     error / the rms speed, against the direct sum at every 13th point).
// Counters: peak_rss_MB = getrusage ru_maxrss of the process so far.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>

#include "../tests/aero/wake_sheet.h"
#include "aero/detail/lattice.h"
#include "aero/detail/treecode.h"
#include "aero/solver.h"
#include "core/thread_policy.h"
#include "geometry/mesh.h"
#include "geometry/sail.h"

namespace {

using namespace telltale;

StructuredGrid grid_for(int panels) {
  const int n_span = panels == 300 ? 10 : panels == 1200 ? 20 : 40;
  return geometry::mesh(geometry::MouldSurface(geometry::paper_test2_sail()), panels / n_span, n_span);
}

aero::UnsteadySolver make_solver(int panels, int threads) {
  static const wind::UniformApparentWind flow(25.0, 10.0);  // validation A3
  aero::Options o;
  o.threads = threads;
  o.force_tolerance = 1e-12;  // never "converged": always 60 steps
  aero::Configuration config;
  config.add_lifting_surface("main", grid_for(panels));
  return aero::UnsteadySolver(std::move(config), flow, o);
}

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double peak_rss_MB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

void BM_Run60(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    aero::UnsteadySolver s = make_solver(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    state.ResumeTiming();
    benchmark::DoNotOptimize(s.run(60));
  }
  state.counters["peak_rss_MB"] = peak_rss_MB();
}

void BM_FirstStep(benchmark::State& state) {
  double cpu = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    aero::UnsteadySolver s = make_solver(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    state.ResumeTiming();
    const double c0 = process_cpu_s();
    benchmark::DoNotOptimize(s.step());
    cpu = process_cpu_s() - c0;
  }
  state.counters["peak_rss_MB"] = peak_rss_MB();
  state.counters["cpu_s"] = cpu;
}

void BM_LaterStep(benchmark::State& state) {
  for (auto _ : state) {
    aero::UnsteadySolver s = make_solver(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    for (int k = 0; k < 10; ++k) s.step();
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 5; ++k) benchmark::DoNotOptimize(s.step());
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                           5.0);
  }
  state.counters["peak_rss_MB"] = peak_rss_MB();
}

/// Chord 1 m along (cos a, -sin a, 0), span 8 m up from z = 10 m, uniform panels; wind +X.
StructuredGrid flat_wing_ar8(int n_chord, int n_span) {
  const double a = 5.0 * M_PI / 180.0;
  const Vec3 d(std::cos(a), -std::sin(a), 0.0);
  StructuredGrid g(n_chord + 1, n_span + 1);
  for (int j = 0; j <= n_span; ++j)
    for (int i = 0; i <= n_chord; ++i)
      g.at(i, j) = Vec3(0.0, 0.0, 10.0 + 8.0 * j / n_span) + (static_cast<double>(i) / n_chord) * d;
  return g;
}

void BM_FlatWingAR8(benchmark::State& state) {
  static const wind::UniformApparentWind flow(0.0, 1.0);
  double cl = 0.0, cpu = 0.0;
  int steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    aero::Options o;
    o.mirror = false;
    o.threads = static_cast<int>(state.range(1));
    o.mode = state.range(0) == 0 ? aero::AeroMode::kSteady : aero::AeroMode::kTimeStepping;
    o.steady_wake_relaxations = static_cast<int>(state.range(2));
    aero::Configuration config;
    config.add_lifting_surface("wing", flat_wing_ar8(32, 80));
    aero::UnsteadySolver s(std::move(config), flow, o);
    state.ResumeTiming();
    const double c0 = process_cpu_s();
    const RunSummary r = s.run(1000, [&](const aero::StepResult& x) {
      cl = x.total.CL;
      return CallbackResult::kContinue;
    });
    cpu = process_cpu_s() - c0;
    steps = r.steps;
  }
  state.counters["CL"] = cl;
  state.counters["steps"] = steps;
  state.counters["cpu_s"] = cpu;
}

void BM_Treecode(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int side = n == 5000 ? 50 : n == 20000 ? 100 : 158;  // 4,900 / 19,800 / 49,612 segments
  aero::testing::WakeSheet sheet = aero::testing::wake_sheet(side, side);
  aero::SegmentSet& segs = sheet.segments;
  std::vector<Vec3>& pts = sheet.points;
  const int threads = static_cast<int>(state.range(2));
  std::vector<Vec3> v;
  double cpu = 0.0;
  for (auto _ : state) {
    v.assign(pts.size(), Vec3::Zero());
    const double c0 = process_cpu_s();
    if (state.range(1) == 0) {
      aero::add_induced_velocity(segs, aero::CoreModel::kVatistas2, pts, v, threads);
    } else {
      const aero::SegmentTree tree(segs, aero::CoreModel::kVatistas2, aero::TreeSettings{});
      tree.add_velocity(pts, v, threads);
    }
    cpu = process_cpu_s() - c0;
  }
  if (state.range(1) == 1) {
    std::vector<Vec3> sample, direct;
    for (size_t k = 0; k < pts.size(); k += 13) sample.push_back(pts[k]);
    direct.assign(sample.size(), Vec3::Zero());
    aero::add_induced_velocity(segs, aero::CoreModel::kVatistas2, sample, direct, threads);
    double rms = 0.0, worst = 0.0;
    for (size_t k = 0; k < direct.size(); ++k) {
      rms += direct[k].squaredNorm();
      worst = std::max(worst, (v[13 * k] - direct[k]).norm());
    }
    state.counters["rel_error"] = worst / std::sqrt(rms / static_cast<double>(direct.size()));
  }
  state.counters["segments"] = segs.size();
  state.counters["cpu_s"] = cpu;
}

void Args(benchmark::internal::Benchmark* b, bool big) {
  for (int panels : {300, 1200, 4800}) {
    if (panels == 4800 && !big) continue;
    for (int threads : {1, 2}) b->Args({panels, threads});
  }
  b->Unit(benchmark::kMillisecond)->Iterations(1);
}

}  // namespace

BENCHMARK(BM_FirstStep)->Apply([](benchmark::internal::Benchmark* b) { Args(b, true); });
BENCHMARK(BM_LaterStep)->UseManualTime()->Apply([](benchmark::internal::Benchmark* b) { Args(b, true); });
BENCHMARK(BM_Run60)->Apply([](benchmark::internal::Benchmark* b) { Args(b, true); });
BENCHMARK(BM_FlatWingAR8)
    ->Args({0, 1, 0})
    ->Args({0, 2, 0})
    ->Args({0, 1, 3})
    ->Args({0, 2, 3})
    ->Args({1, 1, 0})
    ->Args({1, 2, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_Treecode)
    ->ArgsProduct({{5000, 20000, 50000}, {0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
TELLTALE_PASSIVE_OMP_WAIT_POLICY();  // as the programs (core/thread_policy.h)
BENCHMARK_MAIN();
