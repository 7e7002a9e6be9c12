// SPDX-License-Identifier: GPL-3.0-or-later
// Structure solver benchmarks: solve time and Newton iterations for 10x10, 40x32
// and 80x64 grids, on two cases: the validation-A4 membrane (sealed on all edges, two Mylar
// films, 412 Pa) and a cambered trapezoidal sail (luff, foot and head fixed, leech tape,
// validation A3 strengths, 60 Pa to leeward).
#include <benchmark/benchmark.h>

#include "structure/membrane.h"
#include "structure/structures_grid.h"

namespace ts = telltale::structure;
using telltale::StructuredGrid;
using telltale::Vec3;

namespace {

StructuredGrid flat(int nu, int nv, double w, double h) {
  StructuredGrid g(nu + 1, nv + 1);
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) g.at(i, j) = Vec3(w * i / nu, h * j / nv, 0.0);
  return g;
}

void report(benchmark::State& state, const ts::Result& r) {
  state.counters["iterations"] = r.iterations;
  state.counters["converged"] = r.termination == ts::SolveStatus::kConverged ? 1 : 0;
  state.counters["nodes"] = static_cast<double>(r.positions.points_gff_m.size());
}

// Validation A4's membrane: two 1 mil Mylar films, every edge on the rigid base panel.
ts::MembraneSpec a4_spec() {
  ts::MembraneSpec s;
  s.material = ts::BaseMaterial::isotropic_film(4.8e9, 25.4e-6, 2);
  s.constraints.fixed_edges = {ts::SailEdge::kLuff, ts::SailEdge::kLeech, ts::SailEdge::kFoot,
                               ts::SailEdge::kHead};
  return s;
}

void BM_A4Membrane(benchmark::State& state) {
  const int nu = static_cast<int>(state.range(0)), nv = static_cast<int>(state.range(1));
  const StructuredGrid g = flat(nu, nv, 1.5, 1.2);
  const ts::MembraneSpec s = a4_spec();
  const ts::NodeLoads loads = ts::NodeLoads::uniform(g, 411.9);
  ts::Result r;
  for (auto _ : state) {
    ts::Membrane m(g, s);
    r = m.solve_equilibrium(loads);
    benchmark::DoNotOptimize(r.positions.points_gff_m.data());
  }
  report(state, r);
}

Vec3 trapezoid_sail(double u, double v) {
  const double chord = 5.0 - 3.0 * v;
  return Vec3(chord * u, 0.48 * chord * u * (1.0 - u), 1.0 + 10.0 * v);
}

void BM_Sail(benchmark::State& state) {
  ts::StructuresGridSpec gs;
  gs.intervals_u = static_cast<int>(state.range(0));
  gs.intervals_v = static_cast<int>(state.range(1));
  const ts::StructuresGrid sg = ts::build_structures_grid(trapezoid_sail, gs);
  ts::MembraneSpec s;
  s.material = {1e5, 1e4, 1e4};
  s.edge_reinforcements = {{ts::SailEdge::kLeech, 2e4}};
  s.constraints.fixed_edges = {ts::SailEdge::kLuff, ts::SailEdge::kFoot, ts::SailEdge::kHead};
  s.grid = sg.params;
  const ts::NodeLoads loads = ts::NodeLoads::uniform(sg.grid, -60.0);
  ts::SolveOptions o;
  o.max_iterations = 60;
  ts::Result r;
  for (auto _ : state) {
    ts::Membrane m(sg.grid, s);
    r = m.solve_equilibrium(loads, o);
    benchmark::DoNotOptimize(r.positions.points_gff_m.data());
  }
  report(state, r);
}

// One coupled-loop update (relax_step) on a settled A4 membrane: the per-time-step cost.
void BM_RelaxStep(benchmark::State& state) {
  const int nu = static_cast<int>(state.range(0)), nv = static_cast<int>(state.range(1));
  const StructuredGrid g = flat(nu, nv, 1.5, 1.2);
  const ts::MembraneSpec s = a4_spec();
  const ts::NodeLoads loads = ts::NodeLoads::uniform(g, 411.9);
  ts::Membrane m(g, s);
  m.solve_equilibrium(loads);
  for (auto _ : state) benchmark::DoNotOptimize(m.relax_step(loads, 0.7));
}

}  // namespace

BENCHMARK(BM_A4Membrane)->Args({10, 10})->Args({40, 32})->Args({80, 64})->Unit(benchmark::kMillisecond);
// The sail converges slowly on fine grids (slack leech region, see the issue note): 80x64 is
// left out to keep the run short.
BENCHMARK(BM_Sail)->Args({10, 10})->Args({20, 16})->Args({40, 32})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RelaxStep)->Args({10, 10})->Args({40, 32})->Args({80, 64})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
