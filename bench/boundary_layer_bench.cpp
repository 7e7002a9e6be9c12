// SPDX-License-Identifier: GPL-3.0-or-later
// Boundary-layer march benchmarks (boundary_layer/march.h): the cost of the viscous part
// of one step on a sail, where each aero step costs ~0.2 s.
//   BM_March60:     one march of 60 stations (one streamline of one face)
//   BM_Marches100:  100 such marches (e.g. 50 streamlines x 2 faces of a sail)
// Cases (range 0): 0 = attached lee face (free transition mid-chord, turbulent to the
// leech), 1 = off the ideal incidence (leading-edge bubble: inverse mode, transition in
// the shear layer, reattachment). Sail chord 3 m at 8 m/s: Re_c 1.6e6.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "boundary_layer/march.h"
#include "core/constants.h"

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

BENCHMARK(BM_March60)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Marches100)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
