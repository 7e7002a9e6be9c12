// SPDX-License-Identifier: GPL-3.0-or-later
// The hull's lee topside separation (bodies/lee_topside.h; docs/bodies.md "The lee topside's
// separation"): the rows of the lee topside's panels, stem to transom, and the boundary
// layer marched along each on the hull alone's surface speed in a yawed flow. The
// criterion itself is tested on the circular cylinder (separation_test.cpp: Terrill's
// 104.5 deg on the potential-flow speed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "bodies/base_flow.h"
#include "bodies/body_solver.h"
#include "bodies/hull.h"
#include "bodies/lee_topside.h"

namespace telltale::bodies {
namespace {

// The 848-panel hull of base_flow_test.cpp (41 stations, 6 panels up each topside, 8 across
// the deck) in the sloop's flow at its transom: 8 m/s, 24.5 deg off the bow (docs/bodies.md
// "The hull's base flow in a run"), the cross flow toward +y: the lee is starboard.
TEST(LeeTopside, RowsRunStemToTransomAndSeparateAftOfTheSpeedPeak) {
  HullSpec h;
  h.n_length = 40;
  h.n_side = 6;
  h.n_deck = 8;
  BodySolverOptions o;
  o.mirror_z0 = true;
  const BodySolver s({parametric_hull_mesh(h)}, o);
  const double yaw = 24.5 * M_PI / 180.0;
  const BodySolution wall = s.solve(8.0 * Vec3(std::cos(yaw), std::sin(yaw), 0.0));
  const auto& panels = s.panels(0);
  const std::vector<int> transom = transom_panels(panels);
  const auto rows = lee_topside_rows(s.mesh(0), panels, transom, +1);
  // One row per panel up the topside, each from the stem's first column to the transom's
  // (every panel of the lee topside in exactly one row).
  ASSERT_EQ(int(rows.size()), h.n_side);
  double x_aft = -1e300;
  for (int k = 0; k < int(panels.size()); ++k)
    if (!std::count(transom.begin(), transom.end(), k))
      x_aft = std::max(x_aft, panels[size_t(k)].centroid_gff_m.x());
  std::set<int> seen;
  for (const auto& row : rows) {
    EXPECT_NEAR(panels[size_t(row.back())].centroid_gff_m.x(), x_aft, 0.05);  // the last column: 2-3 cm wide
    for (size_t q = 1; q < row.size(); ++q)
      EXPECT_GT(panels[size_t(row[q])].centroid_gff_m.x(), panels[size_t(row[q - 1])].centroid_gff_m.x());
    for (int k : row) EXPECT_TRUE(seen.insert(k).second);
  }
  const LeeSeparation sep = lee_topside_separation(rows, panels, wall.bodies[0].velocity_gff_mps,
                                                   SeparationCriterion::kBoundaryLayer);
  const LeeSeparation strat =
      lee_topside_separation(rows, panels, wall.bodies[0].velocity_gff_mps, SeparationCriterion::kStratford);
  ASSERT_EQ(sep.separation_x.size(), rows.size());
  int separated_rows = 0;
  for (size_t r = 0; r < rows.size(); ++r) {
    // A layer separates only in an adverse gradient: the speed at the line's last attached
    // panel is below a peak ahead of it (the row's own maximum is the transom edge's singular
    // suction, behind the line).
    double u_ahead = 0.0, u_last = 0.0;
    for (int k : rows[r]) {
      if (panels[size_t(k)].centroid_gff_m.x() >= sep.separation_x[r]) break;
      const Vec3& v = wall.bodies[0].velocity_gff_mps[size_t(k)];
      const Vec3& n = panels[size_t(k)].normal;
      u_last = (v - v.dot(n) * n).norm();
      u_ahead = std::max(u_ahead, u_last);
    }
    std::printf(
        "lee row %zu (z %.2f m at the transom, %zu panels): boundary layer: %s at x %.2f m (u %.2f, peak "
        "ahead %.2f m/s); Stratford: %s at x %.2f m\n",
        r, panels[size_t(rows[r].back())].centroid_gff_m.z(), rows[r].size(), sep.kind[r].c_str(),
        sep.separation_x[r], u_last, u_ahead, strat.kind[r].c_str(), strat.separation_x[r]);
    if (sep.kind[r] == "attached") continue;
    ++separated_rows;
    EXPECT_LT(u_last, u_ahead);
    EXPECT_TRUE(sep.kind[r] == "turbulent" || sep.kind[r] == "laminar");
  }
  std::printf("lee topside: %d of %zu rows separate, %zu panels\n", separated_rows, rows.size(),
              sep.panels.size());
  // The separated panels are lee topside panels, none of the transom's.
  for (int k : sep.panels) {
    EXPECT_TRUE(seen.count(k));
    EXPECT_FALSE(std::count(transom.begin(), transom.end(), k));
  }
}

}  // namespace
}  // namespace telltale::bodies
