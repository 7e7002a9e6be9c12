// SPDX-License-Identifier: GPL-3.0-or-later
// Hot paths of the coupled loop: ΔCp transfer (k-d tree + inverse-squared-distance
// weights), flying aero-grid interpolation, whole coupled steps of the Test 2 sail, and the
// off-body flow survey of the default sloop.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

#include "aero/flow_survey.h"
#include "coupling/detail/transfer.h"
#include "coupling/runner.h"
#include "io/project.h"

namespace {

using telltale::StructuredGrid;
using telltale::Vec3;

StructuredGrid arc_grid(int ni, int nj) {
  StructuredGrid g(ni, nj);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const double u = double(i) / (ni - 1);
      g.at(i, j) = Vec3(5.0 * u, 0.5 * std::sin(M_PI * u), 1.0 + 10.0 * j / (nj - 1));
    }
  return g;
}

void BM_PanelToNodeTransfer(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const StructuredGrid aero = arc_grid(n + 1, n / 3 + 1);
  std::vector<Vec3> c, nrm;
  for (int j = 0; j + 1 < aero.nj; ++j)
    for (int i = 0; i + 1 < aero.ni; ++i) {
      c.push_back(0.25 * (aero.at(i, j) + aero.at(i + 1, j) + aero.at(i, j + 1) + aero.at(i + 1, j + 1)));
      nrm.push_back(Vec3(0, -1, 0));
    }
  const StructuredGrid nodes = arc_grid(11, 11);
  std::vector<double> values(c.size(), 1.0);
  for (auto _ : state) {
    const telltale::coupling::PanelToNodeTransfer t(c, nrm, nodes.points_gff_m);
    benchmark::DoNotOptimize(t.apply(values));
  }
}
BENCHMARK(BM_PanelToNodeTransfer)->Arg(30)->Arg(60)->Arg(120);

void BM_FlyingAeroGrid(benchmark::State& state) {
  const StructuredGrid mould = arc_grid(31, 11);
  std::vector<double> au, av, su, sv;
  for (int i = 0; i < 31; ++i) au.push_back(i / 30.0);
  for (int j = 0; j < 11; ++j) av.push_back(j / 10.0);
  for (int i = 0; i < 11; ++i) su.push_back(i / 10.0);
  sv = su;
  const std::vector<Vec3> d(121, Vec3(0, 0.01, 0));
  for (auto _ : state)
    benchmark::DoNotOptimize(telltale::coupling::interpolate_flying_aero_grid(mould, {au, av}, {su, sv}, d));
}
BENCHMARK(BM_FlyingAeroGrid);

// One coupled step of the Test 2 case (aero solve + transfer + damped update + rebuild).
// One coupled step of Test 2 with a state.range(0) x state.range(0) structures grid (the
// project's own is 10 x 10; 40 x 40 is the fine grid whose sparse tangent factorisation
// dominated a coupled step before the symbolic analysis was kept per pattern).
void BM_Test2CoupledStep(benchmark::State& state) {
  auto p = telltale::io::load_project(std::filesystem::path(__FILE__).parent_path().parent_path() /
                                      "resources" / "examples" / "test2-trapezoid.json");
  auto c = p.project.analysis;
  for (auto& s : c.sails) {
    s.structure_grid.intervals_u = static_cast<int>(state.range(0));
    s.structure_grid.intervals_v = static_cast<int>(state.range(0));
  }
  c.coupling.relaxation_start_step = 2;
  c.coupling.max_steps = 100000;
  telltale::coupling::Runner r(c);
  r.advance();  // the first (aero-only) step: factorisation
  for (auto _ : state) benchmark::DoNotOptimize(r.advance());
}
BENCHMARK(BM_Test2CoupledStep)->Arg(10)->Arg(40)->Unit(benchmark::kMillisecond)->Iterations(20);

// The off-body flow survey (aero/flow_survey.h) of the default sloop's solution after
// state.range(0) aero steps (its wake that long), against one aero step of the same run:
// the cost of one survey frame in the views (summary.json's flow_survey.wall_time_s);
// state.range(1): its velocity volume's layers (flow_survey_volume_levels; 0 = none), so that
// the volume's share is measured in one binary, interleaved.
void BM_FlowSurveySloop(benchmark::State& state) {
  auto p = telltale::io::load_project(std::filesystem::path(__FILE__).parent_path().parent_path() /
                                      "resources" / "examples" / "default-sloop.json");
  auto c = p.project.analysis;
  c.kind = telltale::coupling::AnalysisKind::kAero;
  c.coupling.max_steps = 100000;
  c.aero.force_tolerance = 1e-12;
  telltale::coupling::Runner r(c);
  for (int k = 0; k < state.range(0); ++k) r.advance();
  auto settings = telltale::aero::FlowSurveySettings::from(c.aero);
  settings.volume_levels = static_cast<int>(state.range(1));
  long long points = 0;
  std::size_t lines = 0;
  for (auto _ : state) {
    const telltale::aero::FlowSurvey f =
        telltale::aero::survey_flow(*r.aero_solver(), settings, r.steps_taken());
    points = f.points_evaluated;
    lines = f.lines.size();
    benchmark::DoNotOptimize(f.lines.data());
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["lines"] = static_cast<double>(lines);
}
BENCHMARK(BM_FlowSurveySloop)
    ->Args({20, 0})
    ->Args({20, 12})
    ->Args({80, 0})
    ->Args({80, 12})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
