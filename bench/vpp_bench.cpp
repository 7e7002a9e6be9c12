// SPDX-License-Identifier: GPL-3.0-or-later
// VPP benchmarks on the example boat (resources/examples/yd40-boat.json), ORC sails:
//   BM_Equilibrium: one equilibrium (speed + heel) at fixed trim, 12 kn / 45 deg
//   BM_PolarPoint:  one polar point with its de-powering search, 12 kn / 45 deg
//   BM_Polar:       the whole polar (8 TWS x 13 TWA + 8 VMG searches)
//   BM_BestTrimAwa:   one AWA's best-trim optimisation of the default sloop (continued
//                     coupled runs; 15 x 6 panels per sail and 16 runs per AWA, the
//                     settings of docs/vpp.md §5), 10 m/s apparent, 40 deg
//   BM_BestTrimTable: the whole table, 20..60 deg in 5 deg steps at 10 m/s
// The best-trim cases take minutes: run them alone with
//   --benchmark_filter=BestTrim
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

#include "io/project.h"
#include "vpp/best_trim.h"

#include "core/constants.h"
#include "vpp/boat_reader.h"
#include "vpp/orc_sails.h"
#include "vpp/polar.h"
#include "wind/wind.h"

namespace {

using namespace telltale;

const vpp::Boat& boat() {
  static const vpp::Boat b =
      vpp::read_boat(std::filesystem::path(TELLTALE_EXAMPLES_DIR) / "yd40-boat.json").boat;
  return b;
}

void BM_Equilibrium(benchmark::State& state) {
  const vpp::Resistance hull(boat());
  const vpp::RightingMoment rm(boat());
  const vpp::OrcSailModel sails(boat().rig);
  const vpp::EquilibriumSolver solver(hull, rm, sails);
  int evaluations = 0;
  for (auto _ : state) {
    const auto e = solver.solve(wind::knots_to_mps(12.0), 45.0 * constants::kDegToRad, vpp::SailTrim{});
    evaluations = e.evaluations;
    benchmark::DoNotOptimize(e.boat_speed_mps);
  }
  state.counters["model_evaluations"] = evaluations;
}
BENCHMARK(BM_Equilibrium)->Unit(benchmark::kMicrosecond);

void BM_PolarPoint(benchmark::State& state) {
  const vpp::Resistance hull(boat());
  const vpp::RightingMoment rm(boat());
  const vpp::OrcSailModel sails(boat().rig);
  const vpp::EquilibriumSolver solver(hull, rm, sails);
  int equilibria = 0;
  for (auto _ : state) {
    const auto p = vpp::polar_point(solver, boat(), 12.0, 45.0, vpp::DepowerOptions{});
    equilibria = p.equilibria;
    benchmark::DoNotOptimize(p.eq.boat_speed_mps);
  }
  state.counters["equilibria"] = equilibria;
}
BENCHMARK(BM_PolarPoint)->Unit(benchmark::kMillisecond);

void BM_Polar(benchmark::State& state) {
  const vpp::OrcSailModel sails(boat().rig);
  for (auto _ : state) {
    const auto polar = vpp::compute_polar(boat(), sails);
    benchmark::DoNotOptimize(polar.points.data());
  }
}
BENCHMARK(BM_Polar)->Unit(benchmark::kMillisecond)->Iterations(3);

// The default sloop at the docs/vpp.md §5.1 settings: 15 x 6 aero panels per sail.
coupling::Case sloop() {
  coupling::Case c =
      io::load_project(std::filesystem::path(TELLTALE_EXAMPLES_DIR) / "default-sloop.json").project.analysis;
  for (auto& s : c.sails) {
    s.aero_chord_panels = 15;
    s.aero_span_panels = 6;
  }
  return c;
}

void best_trim(benchmark::State& state, std::vector<double> awa) {
  vpp::BestTrimOptions o;
  o.awa_deg = std::move(awa);
  o.aws_mps = {10.0};
  o.max_evaluations = 16;
  o.heeling_moment_limit_Nm =
      vpp::RightingMoment(boat()).at_Nm(boat().stability.max_heel_deg * constants::kDegToRad);
  o.clr_depth_m = boat().clr_lever_m();
  const coupling::Case c = sloop();
  vpp::BestTrimTable t;
  for (auto _ : state) t = vpp::best_trim_table(c, o);
  int evaluations = 0, steps = 0;
  for (const auto& r : t.rows) {
    evaluations += r.evaluations;
    steps += r.steps;
  }
  state.counters["evaluations"] = evaluations;
  state.counters["coupled_steps"] = steps;
  state.counters["awa"] = static_cast<double>(t.rows.size());
  for (const auto& r : t.rows)  // per AWA: its own wall time, runs and status
    std::fprintf(stderr, "  AWA %2.0f: %6.1f s wall, %2d runs, %3d steps, %s, M_h/limit %.4f\n", r.awa_deg,
                 r.wall_s, r.evaluations, r.steps, r.status.c_str(),
                 r.heeling_moment_Nm / o.heeling_moment_limit_Nm);
}

void BM_BestTrimAwa(benchmark::State& state) {
  best_trim(state, {40.0});
}
BENCHMARK(BM_BestTrimAwa)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_BestTrimTable(benchmark::State& state) {
  best_trim(state, {20, 25, 30, 35, 40, 45, 50, 55, 60});
}
BENCHMARK(BM_BestTrimTable)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
