// SPDX-License-Identifier: GPL-3.0-or-later
// Thick-body benchmarks (docs/bodies.md): the sphere and the mast on the mirror, each at
// three panel counts, 1 and 2 threads.
//   BM_SphereAssemble / BM_MastAssemble: influence blocks + preconditioner (constructor)
//   BM_SphereSolve / BM_MastSolve:       one solve (right-hand side, GMRES, surface velocity)
//   BM_SloopStep/<bodies>: the default sloop (main + genoa, 30 x 10 panels each) alone (0),
//     with a coarse mast and hull (1: 512 + 360 panels) or the example's (2: 1056 + 848):
//     first_step_s (assembly, preconditioner, solve) and step_s (mean of steps 2-21, wall),
//     cpu_step_s (process CPU per step), gmres (mean iterations), panels (sails + bodies).
//   BM_MastSeparationFixedPoint/<round>: the mast's boundary-layer lines iterated with its lee
//     bubble to their fixed point (bodies/mast_separation.h) on the long mast of
//     tests/bodies MastSeparation (4 m, 24 up), the assembly outside the timing; counters
//     iterations, per_iteration_s (CPU), separation_deg.
// Counters: gmres = iterations of the solve, panels, peak_rss_MB = ru_maxrss so far.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <ctime>

#include "../tests/aero/sloop_bodies.h"
#include "aero/solver.h"
#include "bodies/body_solver.h"
#include "bodies/mast_separation.h"
#include "bodies/shapes.h"

namespace {

using namespace telltale;
using namespace telltale::bodies;

double peak_rss_MB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// n_lat = 12, 24, 36: 288, 1152, 2592 panels
BodyMesh sphere(int n_lat) {
  return sphere_mesh(1.0, n_lat, 2 * n_lat);
}

// 16 x 20, 32 x 40, 48 x 60 round x up (plus the cap): 384, 1408, 3072 panels
BodyMesh mast(int n_around) {
  MastSpec s;
  s.height_m = 4.0;
  s.n_around = n_around;
  s.n_height = n_around * 5 / 4;
  return mast_mesh(s);
}

BodySolverOptions options(int threads, bool mirror) {
  BodySolverOptions o;
  o.threads = threads;
  o.mirror_z0 = mirror;
  return o;
}

void report(benchmark::State& state, const BodySolver& s, int iterations) {
  state.counters["panels"] = s.mesh(0).panel_count();
  state.counters["gmres"] = iterations;
  state.counters["peak_rss_MB"] = peak_rss_MB();
}

template <bool kMast>
void BM_Assemble(benchmark::State& state) {
  const int n = int(state.range(0)), threads = int(state.range(1));
  const BodyMesh m = kMast ? mast(n) : sphere(n);
  for (auto _ : state) {
    BodySolver s({m}, options(threads, kMast));
    benchmark::DoNotOptimize(s.doublet_operator().size());
    state.PauseTiming();
    report(state, s, 0);
    state.ResumeTiming();
  }
}

template <bool kMast>
void BM_Solve(benchmark::State& state) {
  const int n = int(state.range(0)), threads = int(state.range(1));
  const BodySolver s({kMast ? mast(n) : sphere(n)}, options(threads, kMast));
  int iterations = 0;
  for (auto _ : state) {
    const BodySolution sol = s.solve(Vec3(1.0, 0.0, 0.0));
    iterations = sol.gmres.iterations;
    benchmark::DoNotOptimize(sol.bodies[0].cp.data());
  }
  report(state, s, iterations);
}

void SphereArgs(benchmark::internal::Benchmark* b) {
  for (int n : {12, 24, 36})
    for (int t : {1, 2}) b->Args({n, t});
  b->Unit(benchmark::kMillisecond)->Iterations(1);
}

void MastArgs(benchmark::internal::Benchmark* b) {
  for (int n : {16, 32, 48})
    for (int t : {1, 2}) b->Args({n, t});
  b->Unit(benchmark::kMillisecond)->Iterations(1);
}

void BM_SloopStep(benchmark::State& state) {
  aero::sloop::BodyChoice c;
  c.mast = c.hull = state.range(0) > 0;
  if (state.range(0) == 1) {
    c.mast_around = 16;
    c.mast_height = 24;
    c.hull_length = 24;
    c.hull_side = 4;
    c.hull_deck = 6;
  }
  const auto flow = aero::sloop::wind();
  for (auto _ : state) {
    aero::UnsteadySolver s(aero::sloop::configuration(c, aero::sloop::sail_grids()), *flow, aero::Options{});
    auto t0 = std::chrono::steady_clock::now();
    aero::StepResult r = s.step();
    state.counters["first_step_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    int panels = 0;
    for (const auto& sn : r.surfaces) panels += sn.panels_i * sn.panels_j;
    for (const auto& b : r.bodies) panels += int(b.cp.size());
    double gmres = 0.0;
    t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    for (int k = 0; k < 20; ++k) gmres += s.step().linear_iterations / 20.0;
    state.counters["step_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 20;
    state.counters["cpu_step_s"] = double(std::clock() - c0) / CLOCKS_PER_SEC / 20;
    state.counters["gmres"] = gmres;
    state.counters["panels"] = panels;
  }
}

}  // namespace

void BM_MastSeparationFixedPoint(benchmark::State& state) {
  MastSpec m;
  m.height_m = 4.0;
  m.n_around = int(state.range(0));
  m.n_height = 24;
  const BodySolver s({mast_mesh(m)}, options(1, true));
  SeparationFixedPoint f;
  for (auto _ : state) {
    f = mast_separation_fixed_point(s, 0, Vec3(8.0, 0.0, 0.0), m.foot_gff_m, 2.0, 3.6);
    benchmark::DoNotOptimize(f.separation_rad.data());
  }
  state.counters["iterations"] = f.iterations;
  state.counters["per_iteration_s"] =
      benchmark::Counter(double(std::max(f.iterations, 1)),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["separation_deg"] = f.separation_rad[1] * 180.0 / M_PI;
  state.counters["panels"] = s.mesh(0).panel_count();
}

BENCHMARK(BM_MastSeparationFixedPoint)->Arg(24)->Arg(32)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_SloopStep)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Assemble<false>)->Name("BM_SphereAssemble")->Apply(SphereArgs);
BENCHMARK(BM_Solve<false>)->Name("BM_SphereSolve")->Apply(SphereArgs);
BENCHMARK(BM_Assemble<true>)->Name("BM_MastAssemble")->Apply(MastArgs);
BENCHMARK(BM_Solve<true>)->Name("BM_MastSolve")->Apply(MastArgs);
BENCHMARK_MAIN();
