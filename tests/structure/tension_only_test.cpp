// SPDX-License-Identifier: GPL-3.0-or-later
// Tension-only cords (paper eq. 10: T = AE (1 - PR eps) eps for eps > 0, 0 when slack).
#include <gtest/gtest.h>

#include "structure/detail/assembly.h"
#include "structure/membrane.h"
#include "structure_test_util.h"

namespace telltale::structure {
namespace {

TEST(TensionOnly, Equation10AndItsPeak) {
  // paper eq. 10, evaluated by hand: 1e3 (1 - 0.3 * 0.1) 0.1 = 97 N
  EXPECT_DOUBLE_EQ(cord_tension_N(1e3, 0.3, 0.1), 97.0);
  EXPECT_EQ(cord_tension_N(1e3, 0.3, -0.05), 0.0);  // compressed: carries nothing
  double dt = 1.0;
  EXPECT_EQ(cord_tension_N(1e3, 0.3, 0.0, &dt), 0.0);
  EXPECT_EQ(dt, 0.0);
  // dT/deps = AE (1 - 2 PR eps) vanishes at eps = 1/(2 PR), where T = AE / (4 PR)
  const double peak = 1.0 / (2.0 * 0.3);
  cord_tension_N(1e3, 0.3, peak, &dt);
  EXPECT_NEAR(dt, 0.0, 1e-9);
  EXPECT_NEAR(cord_tension_N(1e3, 0.3, peak), 1e3 / (4.0 * 0.3), 1e-9);
}

TEST(TensionOnly, CompressedMembraneCarriesNothing) {
  // Leech pushed 10% towards the luff, no load: every u-cord is compressed, so all tensions
  // and all reactions are zero, and the solver reports equilibrium rather than a mechanism.
  const StructuredGrid mould = testing::flat_mould(8, 4, 1.0, 1.0);
  MembraneSpec spec;
  spec.material = {1e3, 1e3, 1e3};
  spec.initial_normal_displacement_m = 0.0;
  spec.constraints.fixed_edges = {SailEdge::kLuff};
  for (int j = 0; j <= 4; ++j) spec.constraints.prescribed.push_back({{8, j}, Vec3(-0.1, 0.0, 0.0)});
  Membrane m(mould, spec);
  const Result r = m.solve_equilibrium(NodeLoads{});
  EXPECT_EQ(r.termination, SolveStatus::kConverged) << r.message;
  int compressed = 0;
  for (const auto& c : r.cords) {
    EXPECT_GE(c.tension_N, 0.0);
    if (c.strain < 0.0) {
      ++compressed;
      EXPECT_EQ(c.tension_N, 0.0);
    }
  }
  EXPECT_GT(compressed, 0);
  for (const auto& f : r.reactions_gff_N) EXPECT_EQ(f.norm(), 0.0);
}

TEST(TensionOnly, MembraneWithASlackRegionConverges) {
  // Luff and leech fixed, the leech moved 5% inwards; pressure only on the lower half of the
  // span. The loaded half bulges taut; the unloaded upper rows, shortened, go slack except
  // for wrinkle-like chains of taut diagonals. That region is nearly a mechanism (a chain node
  // is held sideways only by T/l), so Newton's rate there is linear, not quadratic: this grid
  // takes 57 iterations (12 x 8 takes 262), hence the larger iteration budget.
  const int nu = 8, nv = 6;
  const StructuredGrid mould = testing::flat_mould(nu, nv, 1.0, 1.0);
  MembraneSpec spec;
  spec.material = {1e4, 1e4, 1e3};
  spec.constraints.fixed_edges = {SailEdge::kLuff};
  for (int j = 0; j <= nv; ++j) spec.constraints.prescribed.push_back({{nu, j}, Vec3(-0.05, 0.0, 0.0)});
  NodeLoads loads = NodeLoads::uniform(mould, 0.0);
  for (int j = 0; j <= nv / 2; ++j)
    for (int i = 0; i <= nu; ++i) loads.pressure_Pa[static_cast<size_t>(j * (nu + 1) + i)] = 200.0;
  Membrane m(mould, spec);
  SolveOptions opt;
  opt.max_iterations = 200;
  const Result r = m.solve_equilibrium(loads, opt);
  ASSERT_EQ(r.termination, SolveStatus::kConverged) << r.message;
  int slack = 0, taut = 0;
  for (const auto& c : r.cords) {
    ASSERT_TRUE(std::isfinite(c.strain));
    if (c.strain < 0.0) {
      ++slack;
      EXPECT_EQ(c.tension_N, 0.0);
    } else if (c.tension_N > 0.0) {
      ++taut;
    }
  }
  EXPECT_GT(slack, 0);
  EXPECT_GT(taut, 0);
}

}  // namespace
}  // namespace telltale::structure
