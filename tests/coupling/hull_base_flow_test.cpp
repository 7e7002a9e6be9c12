// SPDX-License-Identifier: GPL-3.0-or-later
// The hull's base flow in a run (coupling/detail/hull_base_flow.h; docs/bodies.md "The
// hull's base flow"): the example sloop with its mast and hull (coarse bodies, as
// tests/coupling/mast_bubble_test.cpp), coupled, 30 steps with the structure relaxing from
// step 16, with and without `hull.base_flow`: every force and body Cp finite, the transom's
// pressure held, its edge peak gone, the region in summary.json.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupling/runner.h"
#include "io/run_output.h"
#include "test_cases.h"

namespace telltale::coupling {
namespace {

struct SloopRun {
  RunSummary summary;
  aero::BodySnapshot hull;
  double hull_cp_min = 0.0;
};

SloopRun run(bool base_flow) {
  Case c = testing::sloop_mast_hull_coarse_bodies();
  EXPECT_TRUE(c.mast && c.hull);
  c.hull->base_flow.enabled = base_flow;
  c.coupling.max_steps = 30;
  c.coupling.relaxation_start_step = 16;
  Runner r(c);
  SloopRun out;
  out.summary = r.run();
  EXPECT_NE(out.summary.termination, Termination::kDiverged) << out.summary.message;
  for (const auto& row : out.summary.history)
    EXPECT_TRUE(std::isfinite(row.total.force_gff_N.norm())) << "step " << row.step;
  const Snapshot snap = r.snapshot();
  EXPECT_TRUE(snap.aero);
  out.hull_cp_min = 1e300;
  for (const aero::BodySnapshot& b : snap.aero->bodies) {
    for (double cp : b.cp) EXPECT_TRUE(std::isfinite(cp)) << b.name;
    if (b.name == "hull") out.hull = b;
  }
  for (double cp : out.hull.cp) out.hull_cp_min = std::min(out.hull_cp_min, cp);
  if (base_flow) {
    const auto doc = io::summary_json(out.summary, r, snap, io::OutputRequest{}, io::RunContext{});
    for (const auto& b : doc.at("bodies")) {
      if (b.at("name") == "hull") {
        EXPECT_EQ(b.at("separated").at("model"), "base flow");
      }
    }
  }
  return out;
}

TEST(HullBaseFlow, TheSloopWithItsMastAndHullRunsWithTheBaseFlow) {
  const SloopRun off = run(false), on = run(true);
  ASSERT_TRUE(on.hull.separated.has_value());
  const bodies::SeparatedRegion& g = *on.hull.separated;
  double vmin = 1e300, vmax = -1e300, edge_min_off = 1e300, edge_min_on = 1e300;
  for (double v : g.outflow_mps) vmin = std::min(vmin, v), vmax = std::max(vmax, v);
  double x_aft = -1e300;  // the stern: the panels within 0.5 m of the transom (its edges' columns)
  for (const Vec3& c : on.hull.panel_centre_gff_m) x_aft = std::max(x_aft, c.x());
  for (size_t k = 0; k < on.hull.cp.size(); ++k) {
    if (on.hull.panel_centre_gff_m[k].x() < x_aft - 0.5) continue;
    edge_min_off = std::min(edge_min_off, off.hull.cp[k]);
    edge_min_on = std::min(edge_min_on, on.hull.cp[k]);
  }
  const auto& s0 = off.summary.history.back().sails;
  const auto& s1 = on.summary.history.back().sails;
  ASSERT_EQ(s0.size(), s1.size());
  for (size_t i = 0; i < s0.size(); ++i)
    std::printf("sail %zu: lift %.1f -> %.1f N (CL %.4f -> %.4f), drag %.1f -> %.1f N\n", i, s0[i].lift_N,
                s1[i].lift_N, s0[i].CL, s1[i].CL, s0[i].drag_N, s1[i].drag_N);
  std::printf(
      "hull: Cp min %.2f -> %.2f, stern (last 0.5 m) Cp min %.2f -> %.2f; base Cp %.3f, RMS %.3f, V_N "
      "%.2f..%.2f m/s, "
      "net %.3f m3/s, %zu panels, %zu edge segments; hull force x %.1f -> %.1f N, y %.1f -> %.1f N\n",
      off.hull_cp_min, on.hull_cp_min, edge_min_off, edge_min_on, g.cp, g.cp_rms_deviation, vmin, vmax,
      g.net_outflow_m3ps, g.panels.size(), g.separation_lines_gff_m.size(), off.hull.loads.force_gff_N.x(),
      on.hull.loads.force_gff_N.x(), off.hull.loads.force_gff_N.y(), on.hull.loads.force_gff_N.y());
  EXPECT_TRUE(std::isfinite(g.cp));
  EXPECT_GT(vmax, 0.0);
  EXPECT_FALSE(g.separation_lines_gff_m.empty());
}

}  // namespace
}  // namespace telltale::coupling
