// SPDX-License-Identifier: GPL-3.0-or-later
// The hull's lee topside separation in a run (docs/bodies.md "The lee topside's
// separation"; `hull.base_flow_lee_topside`): the example on coarse bodies, aero, the base
// flow with and without the lee topside. The region grows by the lee topside's separated
// aft panels (all on the lee side of the apparent wind), the criterion names the boundary
// layer, the edge band keeps none of the region's panels, and every force and Cp is finite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "coupling/runner.h"
#include "test_cases.h"

namespace telltale::coupling {
namespace {

struct LeeRun {
  bodies::SeparatedRegion region;
  double cp_min_stern = 0.0;  ///< the hull's lowest Cp over its last 0.5 m
  Vec3 hull_force_gff_N = Vec3::Zero();
  std::vector<Vec3> centre_gff_m;  ///< the hull's panels'
  bool finite = true;
};

LeeRun run(bool lee_topside) {
  Case c = testing::sloop_mast_hull_coarse_bodies();
  c.kind = AnalysisKind::kAero;
  c.hull->base_flow.enabled = true;
  c.hull->base_flow.lee_topside = lee_topside;
  c.coupling.max_steps = 6;
  Runner r(c);
  const RunSummary s = r.run();
  EXPECT_NE(s.termination, Termination::kDiverged) << s.message;
  LeeRun out;
  for (const auto& row : s.history) out.finite = out.finite && row.total.force_gff_N.allFinite();
  const Snapshot snap = r.snapshot();
  EXPECT_TRUE(snap.aero);
  if (!snap.aero) return out;
  for (const aero::BodySnapshot& b : snap.aero->bodies) {
    for (double cp : b.cp) out.finite = out.finite && std::isfinite(cp);
    if (b.name != "hull") continue;
    EXPECT_TRUE(b.separated.has_value());
    if (b.separated) out.region = *b.separated;
    out.hull_force_gff_N = b.loads.force_gff_N;
    out.centre_gff_m = b.panel_centre_gff_m;
    double x_aft = -1e300;
    for (const Vec3& p : b.panel_centre_gff_m) x_aft = std::max(x_aft, p.x());
    for (size_t p = 0; p < b.cp.size(); ++p)
      if (b.panel_centre_gff_m[p].x() > x_aft - 0.5) out.cp_min_stern = std::min(out.cp_min_stern, b.cp[p]);
  }
  return out;
}

TEST(HullLeeTopside, TheRegionGrowsOverTheLeeTopsideInARun) {
  const LeeRun base = run(false), lee = run(true);
  std::printf(
      "coarse sloop, 6 aero steps: base flow %zu panels, stern Cp min %.2f, hull force (%.1f, %.1f, %.1f) N\n"
      "  with the lee topside: %zu panels (%s), Cp_b %.3f, stern Cp min %.2f, hull force (%.1f, %.1f, %.1f) "
      "N\n",
      base.region.panels.size(), base.cp_min_stern, base.hull_force_gff_N.x(), base.hull_force_gff_N.y(),
      base.hull_force_gff_N.z(), lee.region.panels.size(), lee.region.criterion.c_str(), lee.region.cp,
      lee.cp_min_stern, lee.hull_force_gff_N.x(), lee.hull_force_gff_N.y(), lee.hull_force_gff_N.z());
  EXPECT_TRUE(base.finite);
  EXPECT_TRUE(lee.finite);
  EXPECT_GT(lee.region.panels.size(), base.region.panels.size());
  EXPECT_NE(lee.region.criterion.find("boundary layer on the lee topside"), std::string::npos);
  // The transom's panels first, as without the lee topside.
  ASSERT_GE(lee.region.panels.size(), base.region.panels.size());
  EXPECT_TRUE(std::equal(base.region.panels.begin(), base.region.panels.end(), lee.region.panels.begin()));
  EXPECT_EQ(lee.region.outflow_mps.size(), lee.region.panels.size());
  for (double v : lee.region.outflow_mps) EXPECT_TRUE(std::isfinite(v));
  // The added panels on the lee side: toward where the apparent wind at the transom blows.
  const double lee_y = std::sin(lee.region.stagnation_deg * M_PI / 180.0);
  for (size_t q = base.region.panels.size(); q < lee.region.panels.size(); ++q)
    EXPECT_GT(lee.centre_gff_m[size_t(lee.region.panels[q])].y() * lee_y, 0.0);
}

}  // namespace
}  // namespace telltale::coupling
