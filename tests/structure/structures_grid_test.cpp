// SPDX-License-Identifier: GPL-3.0-or-later
// The structures grid on a mould surface (paper: equally spaced rows and columns, generated
// in vertical regions whose edges coincide with the battens).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "structure/membrane.h"
#include "structure/structures_grid.h"

namespace telltale::structure {
namespace {

Vec3 trapezoid_sail(double u, double v) {  // foot 5 m, head 2 m, luff 10 m, 12% arc camber
  const double chord = 5.0 - 3.0 * v;
  return Vec3(chord * u, 0.48 * chord * u * (1.0 - u), 1.0 + 10.0 * v);
}

TEST(StructuresGrid, BattenHeightsFallOnGridRows) {
  StructuresGridSpec spec;
  spec.intervals_u = 10;
  spec.intervals_v = 12;
  spec.batten_heights_v = {0.25, 0.5, 0.8};
  const StructuresGrid sg = build_structures_grid(trapezoid_sail, spec);
  ASSERT_EQ(sg.grid.ni, 11);
  ASSERT_EQ(sg.grid.nj, 13);
  ASSERT_EQ(sg.batten_rows.size(), 3u);
  for (size_t b = 0; b < 3; ++b)  // exact: the region edges are the batten heights
    EXPECT_DOUBLE_EQ(sg.params.v[static_cast<size_t>(sg.batten_rows[b])], spec.batten_heights_v[b]);
  for (int i = 0; i < 11; ++i) EXPECT_DOUBLE_EQ(sg.params.u[static_cast<size_t>(i)], i / 10.0);
  // Equal spacing inside each region: 0.25 / 3, 0.25 / 3, 0.3 / 4, 0.2 / 2 here.
  EXPECT_NEAR(sg.params.v[1] - sg.params.v[0], 0.25 / 3, 1e-15);
  EXPECT_NEAR(sg.params.v[12] - sg.params.v[11], 0.1, 1e-15);
  EXPECT_EQ(sg.grid.at(3, 5), trapezoid_sail(0.3, sg.params.v[5]));
}

TEST(StructuresGrid, BattenedSailSolves) {
  // End to end on a cambered sail: grid with battens, cross-cut cloth, luff, foot and head
  // (a 2 m head board) fixed, leech tape, battens on their rows, leeward pressure: converges.
  // With the head free as well this case does NOT converge (the unsupported head-leech
  // corner region collapses forward, u-cords at -30% strain): reported in the issue note.
  StructuresGridSpec gs;
  gs.intervals_u = 10;
  gs.intervals_v = 10;
  gs.batten_heights_v = {0.3, 0.6};
  const StructuresGrid sg = build_structures_grid(trapezoid_sail, gs);
  MembraneSpec s;
  s.material = {1e5, 1e4, 1e4};  // validation A3 strengths per metre of material
  s.edge_reinforcements = {{SailEdge::kLeech, 2e4}};
  s.constraints.fixed_edges = {SailEdge::kLuff, SailEdge::kFoot, SailEdge::kHead};
  s.grid = sg.params;
  for (int row : sg.batten_rows) s.battens.push_back({row, 200.0, 50.0, 0, -1});
  Membrane m(sg.grid, s);
  // The concave (windward) side is -y here; dP/du x dP/dv points to -y at mid-chord, so a
  // leeward push (+y) is a negative pressure in the membrane's convention.
  const Vec3 n = (trapezoid_sail(0.51, 0.5) - trapezoid_sail(0.49, 0.5))
                     .cross(trapezoid_sail(0.5, 0.51) - trapezoid_sail(0.5, 0.49));
  ASSERT_LT(n.y(), 0.0);
  const Result r = m.solve_equilibrium(NodeLoads::uniform(sg.grid, -60.0));
  ASSERT_EQ(r.termination, SolveStatus::kConverged) << r.message;
  EXPECT_GT(r.displacement_gff_m[static_cast<size_t>(5 * 11 + 5)].y(), 0.0);  // pushed to leeward
}

}  // namespace
}  // namespace telltale::structure
