// SPDX-License-Identifier: GPL-3.0-or-later
// The boundary layer's lines in the 3-D view (viz/boundary_layer_lines.h): the solver's
// points joined in seed order, broken where a streamline has none, a lone point drawn as a
// dash one row tall, lifted off the face the point lies on.
#include <gtest/gtest.h>

#include "tests/common/flat_plate.h"
#include "viz/boundary_layer_lines.h"

namespace telltale::viz {
namespace {

using boundary_layer::LinePoint;
using boundary_layer::SailLine;
using geometry::Face;

// A leeward line of row j with a transition point at u (none when u < 0).
SailLine line(int j, int rows, double u) {
  SailLine l;
  l.face = Face::kLeeward;
  l.row = j;
  l.seed_v = (j + 0.5) / rows;
  if (u >= 0.0) l.transition = LinePoint{Face::kLeeward, u, l.seed_v, Vec3::Zero(), 0.0};
  return l;
}

TEST(BoundaryLayerLines, JoinedInSeedOrderBrokenAtAGapALonePointADash) {
  const StructuredGrid g = test::flat_plate();  // 25 x 10 panels in Y = 0, windward normal -Y
  coupling::Snapshot snap;
  boundary_layer::SailBoundaryLayer b;
  b.panels_i = g.ni - 1;
  b.panels_j = g.nj - 1;
  // Rows 3, 2, 1 (out of order) with points, row 4 without, row 6 alone.
  for (int j : {3, 1, 2}) b.lines.push_back(line(j, b.panels_j, 0.5));
  b.lines.push_back(line(4, b.panels_j, -1.0));
  b.lines.push_back(line(6, b.panels_j, 0.25));
  snap.boundary_layers.push_back(b);
  PolylineSet transition, separation;
  add_boundary_layer_lines(snap, 0, g, 0.02, transition, separation);
  EXPECT_TRUE(separation.empty());
  ASSERT_EQ(transition.line_count(), 2);
  ASSERT_EQ(transition.points_gff_m.size(), 5u);  // rows 1-3 joined; the dash's two ends
  // Seed order: Z rises along the first line (span 10 m over 10 rows: v = 0.15 -> 1.5 m).
  EXPECT_NEAR(transition.points_gff_m[0].z(), 1.5, 1e-9);
  EXPECT_NEAR(transition.points_gff_m[2].z(), 3.5, 1e-9);
  for (const Vec3& p : transition.points_gff_m) EXPECT_NEAR(p.y(), 0.02, 1e-12);  // leeward = +Y, lifted
  // The lone point at row 6 (v = 0.65): a dash from v 0.6 to 0.7 at u = 0.25 (x = 1.25 m).
  EXPECT_NEAR(transition.points_gff_m[3].z(), 6.0, 1e-9);
  EXPECT_NEAR(transition.points_gff_m[4].z(), 7.0, 1e-9);
  EXPECT_NEAR(transition.points_gff_m[3].x(), 1.25, 1e-9);
}

TEST(BoundaryLayerLines, NothingWhenTheLayerDidNotRunOrTheGridDiffers) {
  const StructuredGrid g = test::flat_plate();
  coupling::Snapshot snap;
  PolylineSet t, s;
  add_boundary_layer_lines(snap, 0, g, 0.02, t, s);
  EXPECT_TRUE(t.empty());
  boundary_layer::SailBoundaryLayer b;
  b.panels_i = 3;  // not this grid's
  b.panels_j = 3;
  b.lines.push_back(line(1, 3, 0.5));
  snap.boundary_layers.push_back(b);
  add_boundary_layer_lines(snap, 0, g, 0.02, t, s);
  EXPECT_TRUE(t.empty());
}

}  // namespace
}  // namespace telltale::viz
