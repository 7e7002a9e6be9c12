// SPDX-License-Identifier: GPL-3.0-or-later
// Boundary-layer march benchmarks (boundary_layer/march.h): the cost of the viscous part
// of one step on a sail, against the aero step (about 18 ms of CPU on the default sloop, one thread).
//   BM_March60:     one march of 60 stations (one streamline of one face)
//   BM_Marches100:  100 such marches (e.g. 50 streamlines x 2 faces of a sail)
//   BM_ViscousStageTest2 / BM_AeroStepTest2: the viscous stage's work on the Test 2 sail
//     (validation A3, 30 x 10 panels, one streamline per row and face: trace, attachment,
//     march, wall shear; boundary_layer/sail_streamlines.h) against one lattice step of
//     the same sail after 15 steps (1 thread each), so that the ratio is the stage's cost
//     per step.
//   BM_ViscousStageSloop / BM_AeroStepSloop / BM_RunnerStepSloop: the same on the default
//     sloop (resources/examples/default-sloop.json, main and genoa, 2 x 300 panels, as an
//     aero-only run after 15 steps, 1 thread): the layer on both sails against one Runner
//     step without it, and one Runner step with it (arg 1) or without (arg 0), the second
//     arg the re-march tolerance x 1000 (boundary_layer.remarch_tolerance). The issue's
//     target: the layer under 20 % of the aero step. The layer's arg is its thread count
//     (the streamlines in parallel; wall time, since CPU time counts every thread).
// Cases (range 0): 0 = attached lee face (free transition mid-chord, turbulent to the
// leech), 1 = off the ideal incidence (leading-edge bubble: inverse mode, transition in
// the shear layer, reattachment). Sail chord 3 m at 8 m/s: Re_c 1.6e6.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <chrono>

#include "aero/solver.h"
#include "boundary_layer/march.h"
#include "boundary_layer/sail_streamlines.h"
#include "core/constants.h"
#include "coupling/runner.h"
#include "geometry/mesh.h"
#include "geometry/sail.h"
#include "io/project.h"

namespace {

using namespace telltale;

struct Line {
  std::vector<double> s_m, ue_mps;
};

// Thin-aerofoil lee-face edge velocity: ue / U = 1.1 + a sqrt((c - x) / x) - 0.2 x / c,
// the sqrt term regularised over the first 0.1 % of chord; half-cosine stations.
Line lee_face(int n, double a, double variation) {
  const double c = 3.0, u = 8.0 * (1.0 + variation);
  Line l;
  for (int i = 0; i < n; ++i) {
    const double x = c * (1.0 - std::cos(0.5 * constants::kPi * i / (n - 1)));
    l.s_m.push_back(x);
    l.ue_mps.push_back(u * (1.1 + a * std::sqrt((c - x) / (x + 1e-3 * c)) - 0.2 * x / c));
  }
  return l;
}

double incidence_term(int which) {
  return which == 0 ? 0.0 : 0.05;
}

void BM_March60(benchmark::State& state) {
  const Line l = lee_face(60, incidence_term(static_cast<int>(state.range(0))), 0.0);
  for (auto _ : state) benchmark::DoNotOptimize(boundary_layer::march(l.s_m, l.ue_mps));
}

void BM_Marches100(benchmark::State& state) {
  std::vector<Line> lines;
  for (int k = 0; k < 100; ++k)  // streamlines differ (speed up the sail: +-20 %)
    lines.push_back(lee_face(60, incidence_term(static_cast<int>(state.range(0))), 0.2 * (k / 50.0 - 1.0)));
  for (auto _ : state)
    for (const Line& l : lines) benchmark::DoNotOptimize(boundary_layer::march(l.s_m, l.ue_mps));
}

// The Test 2 sail after 15 lattice steps (the wake shed, the faces settled).
struct Test2 {
  StructuredGrid grid = geometry::mesh(geometry::MouldSurface(geometry::paper_test2_sail()), 30, 10);
  wind::UniformApparentWind flow{25.0, 10.0};  // validation A3
  aero::UnsteadySolver solver = make();
  aero::StepResult last;
  aero::UnsteadySolver make() {
    aero::Options o;
    o.threads = 1;
    aero::Configuration config;
    config.add_lifting_surface("main", grid);
    return aero::UnsteadySolver(std::move(config), flow, o);
  }
  Test2() {
    for (int k = 0; k < 15; ++k) last = solver.step();
  }
};

void BM_ViscousStageTest2(benchmark::State& state) {
  Test2 t;
  const aero::SurfaceSnapshot& s = t.last.surfaces.front();
  boundary_layer::SailSurface surf;
  surf.grid = &t.grid;
  surf.panel_centre_gff_m = s.panel_centre_gff_m;
  surf.normal_gff = s.normal_gff;
  surf.panel_area_m2 = s.panel_area_m2;
  surf.windward_velocity_gff_mps = s.windward_velocity_gff_mps;
  surf.leeward_velocity_gff_mps = s.leeward_velocity_gff_mps;
  boundary_layer::SailOptions o;
  o.enabled = true;
  for (auto _ : state) benchmark::DoNotOptimize(boundary_layer::sail_boundary_layer(surf, o));
}

void BM_AeroStepTest2(benchmark::State& state) {
  Test2 t;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(t.solver.step());
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
}

#ifndef TELLTALE_EXAMPLES_DIR
#define TELLTALE_EXAMPLES_DIR "resources/examples"
#endif

// The default sloop as an aero-only run (rigid moulds), one thread, after 15 steps.
coupling::Runner sloop_runner(bool layer, double remarch_tolerance = 0.0) {
  io::Project p = io::load_project(std::string(TELLTALE_EXAMPLES_DIR) + "/default-sloop.json").project;
  coupling::Case c = p.analysis;
  c.kind = coupling::AnalysisKind::kAero;
  c.aero.threads = 1;
  c.boundary_layer.enabled = layer;
  c.boundary_layer.remarch_tolerance = remarch_tolerance;
  c.coupling.max_steps = 100000;
  coupling::Runner r(std::move(c));
  for (int k = 0; k < 15; ++k) r.advance();
  return r;
}

void BM_ViscousStageSloop(benchmark::State& state) {
  coupling::Runner r = sloop_runner(false);
  const coupling::Snapshot snap = r.snapshot();
  std::vector<boundary_layer::SailSurface> surfs;
  for (std::size_t k = 0; k < snap.sails.size(); ++k) {
    const aero::SurfaceSnapshot& s = snap.aero->surfaces[k];
    boundary_layer::SailSurface surf;
    surf.grid = &snap.sails[k].flying_aero;
    surf.panel_centre_gff_m = s.panel_centre_gff_m;
    surf.normal_gff = s.normal_gff;
    surf.panel_area_m2 = s.panel_area_m2;
    surf.windward_velocity_gff_mps = s.windward_velocity_gff_mps;
    surf.leeward_velocity_gff_mps = s.leeward_velocity_gff_mps;
    surfs.push_back(surf);
  }
  boundary_layer::SailOptions o = r.current_case().boundary_layer;
  o.enabled = true;
  for (auto _ : state)
    for (const auto& surf : surfs)
      benchmark::DoNotOptimize(
          boundary_layer::sail_boundary_layer(surf, o, static_cast<int>(state.range(0))));
  // The result, so that a faster layer can be seen to be the same layer.
  Vec3 F = Vec3::Zero();
  for (const auto& surf : surfs) F += boundary_layer::sail_boundary_layer(surf, o).friction_force_gff_N;
  char label[128];
  std::snprintf(label, sizeof label, "friction (%.17g, %.17g, %.17g) N", F.x(), F.y(), F.z());
  state.SetLabel(label);
}

// Args: layer on (1) or off (0); remarch_tolerance x 1000. Counters: the fraction of
// lines kept from the last update over the measured steps, and the viscous drag (the
// friction force's component along the apparent wind) at the last one.
void BM_RunnerStepSloop(benchmark::State& state) {
  coupling::Runner r = sloop_runner(state.range(0) != 0, 1e-3 * static_cast<double>(state.range(1)));
  double kept = 0.0, lines = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r.advance());
    state.PauseTiming();  // the snapshot is a copy of the whole state
    for (const auto& l : r.snapshot().boundary_layers) {
      kept += l.kept_lines;
      lines += static_cast<double>(l.lines.size());
    }
    state.ResumeTiming();
  }
  state.counters["kept"] = lines > 0.0 ? kept / lines : 0.0;
  Vec3 F = Vec3::Zero();
  for (const auto& l : r.snapshot().boundary_layers) F += l.friction_force_gff_N;
  char label[128];
  std::snprintf(label, sizeof label, "friction (%.17g, %.17g, %.17g) N", F.x(), F.y(), F.z());
  state.SetLabel(label);
}

BENCHMARK(BM_ViscousStageSloop)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RunnerStepSloop)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({1, 2})
    ->Args({1, 5})
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ViscousStageTest2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AeroStepTest2)->UseManualTime()->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_March60)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Marches100)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
