// SPDX-License-Identifier: GPL-3.0-or-later
// The mast's lee bubble in a whole run of the sloop with its mast and hull (coupling/detail/
// mast_bubble.h; docs/bodies.md "The mast's lee bubble in a run"). Heavy: 30 coupled steps
// with bodies take 15-20 s, over the ~10 s of the sanitizer pass (CONTRIBUTING.md); the
// bubble's own cases in a cross flow stay in mast_bubble_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "aero/solver.h"
#include "coupling/runner.h"
#include "io/run_output.h"
#include "test_cases.h"

namespace telltale::coupling {
namespace {

// resources/examples/sloop-mast-hull.json with the mast's bubble on, through the Runner (the
// coupled policy lists the bubble's stage after the aero stage) on coarse bodies (mast
// 16 x 24, hull 24 x (4 + 6 + 4), as tests/aero/sloop_bodies_test.cpp's 200-step run),
// 30 steps with the structure relaxing from step 16: every force and body Cp finite, the
// bubble's net source zero (the constraint), its region in summary.json.
TEST(MastBubble, TheSloopWithItsMastAndHullRunsWithTheBubble) {
  Case c = testing::sloop_mast_hull_coarse_bodies();
  ASSERT_TRUE(c.mast && c.hull);
  c.mast->bubble.enabled = true;
  c.coupling.max_steps = 30;
  c.coupling.relaxation_start_step = 16;
  Runner r(c);
  const RunSummary s = r.run();
  EXPECT_NE(s.termination, Termination::kDiverged) << s.message;
  const Snapshot snap = r.snapshot();
  ASSERT_TRUE(snap.aero);
  for (const auto& row : s.history) {
    EXPECT_TRUE(std::isfinite(row.total.force_gff_N.norm())) << "step " << row.step;
  }
  const aero::BodySnapshot* mast = nullptr;
  for (const aero::BodySnapshot& b : snap.aero->bodies) {
    for (double cp : b.cp) ASSERT_TRUE(std::isfinite(cp)) << b.name;
    if (b.name == "mast") mast = &b;
  }
  ASSERT_NE(mast, nullptr);
  ASSERT_TRUE(mast->separated.has_value());
  const bodies::SeparatedRegion& g = *mast->separated;
  double area = 0.0, vmax = 0.0;
  for (size_t q = 0; q < g.panels.size(); ++q) {
    area += mast->panel_area_m2[size_t(g.panels[q])];
    vmax = std::max(vmax, std::abs(g.outflow_mps[q]));
  }
  EXPECT_TRUE(std::isfinite(g.cp));
  EXPECT_GT(vmax, 0.0);
  EXPECT_LT(std::abs(g.net_outflow_m3ps), 1e-6 * vmax * area);
  const auto doc = io::summary_json(s, r, snap, io::OutputRequest{}, io::RunContext{});
  const auto& sep = doc.at("bodies").at(0).at("separated");
  EXPECT_EQ(sep.at("model"), "lee bubble");
  EXPECT_EQ(sep.at("panels"), g.panels.size());
  std::printf(
      "sloop + mast bubble, 30 steps: %s; bubble %zu panels, z %.2f..%.2f m, separation %.1f / %.1f deg "
      "from %.1f deg, Cp_b %.3f, RMS(Cp - Cp_b) %.3f, V_N up to %.2f m/s, net %.1e m3/s\n",
      s.message.c_str(), g.panels.size(), g.z_min_m, g.z_max_m, g.separation_deg[0], g.separation_deg[1],
      g.stagnation_deg, g.cp, g.cp_rms_deviation, vmax, g.net_outflow_m3ps);
}

}  // namespace
}  // namespace telltale::coupling
