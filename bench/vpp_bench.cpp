// SPDX-License-Identifier: GPL-3.0-or-later
// VPP benchmarks on the example boat (resources/examples/yd40-boat.json), ORC sails:
//   BM_Equilibrium: one equilibrium (speed + heel) at fixed trim, 12 kn / 45 deg
//   BM_PolarPoint:  one polar point with its de-powering search, 12 kn / 45 deg
//   BM_Polar:       the whole polar (8 TWS x 13 TWA + 8 VMG searches)
#include <benchmark/benchmark.h>

#include "core/constants.h"
#include "vpp/boat_reader.h"
#include "vpp/orc_sails.h"
#include "vpp/polar.h"
#include "wind/wind.h"

namespace {

using namespace telltale;

const vpp::Boat& boat() {
  static const vpp::Boat b = vpp::read_boat(TELLTALE_VPP_EXAMPLE_BOAT).boat;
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

}  // namespace

BENCHMARK_MAIN();
