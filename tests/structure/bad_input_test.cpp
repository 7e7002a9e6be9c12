// SPDX-License-Identifier: GPL-3.0-or-later
// Bad input gets a clear message (field, value, limit), never NaN or a hang.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "structure/membrane.h"
#include "structure/structures_grid.h"
#include "structure_test_util.h"

namespace telltale::structure {
namespace {

MembraneSpec good_spec() {
  MembraneSpec s;
  s.material = {1e3, 1e3, 1e3};
  s.constraints.fixed_edges = {SailEdge::kLuff, SailEdge::kLeech};
  return s;
}

std::string error_of(const StructuredGrid& g, const MembraneSpec& s) {
  try {
    Membrane m(g, s);
  } catch (const ValidationError& e) {
    return e.what();
  }
  return {};
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(BadInput, NegativeStrengthNamesFieldValueAndLimit) {
  MembraneSpec s = good_spec();
  s.material.strength_v_N_per_m = -5.0;
  const std::string e = error_of(testing::flat_mould(4, 4, 1, 1), s);
  EXPECT_TRUE(has(e, "material.strength_v_N_per_m = -5 N/m")) << e;
  EXPECT_TRUE(has(e, "violated constraint: 0 N/m <= material.strength_v_N_per_m")) << e;
  s = good_spec();
  s.fibres.push_back({{Vec2(0, 0.5), Vec2(1, 0.5)}, {}, -10.0});
  EXPECT_TRUE(has(error_of(testing::flat_mould(4, 4, 1, 1), s), "fibres[0].strength_N = -10 N"));
}

TEST(BadInput, ZeroAreaCellIsRejected) {
  StructuredGrid g = testing::flat_mould(4, 4, 1, 1);
  g.at(2, 2) = g.at(1, 1);  // folds cell (1,1) onto a line
  g.at(2, 1) = g.at(1, 1);
  const std::string e = error_of(g, good_spec());
  EXPECT_TRUE(has(e, "zero-area cell")) << e;
  EXPECT_TRUE(has(e, "mould cell (1, 1) area = 0 m^2")) << e;
}

TEST(BadInput, FibreOffTheSailIsRejected) {
  MembraneSpec s = good_spec();
  s.fibres.push_back({{Vec2(0.2, 0.5), Vec2(1.4, 0.5)}, {}, 100.0});
  std::string e = error_of(testing::flat_mould(4, 4, 1, 1), s);
  EXPECT_TRUE(has(e, "fibres[0].points_uv[1] = (1.4, 0.5)")) << e;
  EXPECT_TRUE(has(e, "fibre off the sail")) << e;
  s = good_spec();
  s.fibres.push_back({{}, {Vec3(0.5, 0.5, 0.0), Vec3(0.5, 0.5, 0.3)}, 100.0});  // 0.3 m above
  e = error_of(testing::flat_mould(4, 4, 1, 1), s);
  EXPECT_TRUE(has(e, "fibres[0].points_gff_m[1] is 0.3 m from the mould")) << e;
}

TEST(BadInput, UnconstrainedSailIsRejected) {
  MembraneSpec s = good_spec();
  s.constraints = {};
  const std::string e = error_of(testing::flat_mould(4, 4, 1, 1), s);
  EXPECT_TRUE(has(e, "the sail is unconstrained")) << e;
}

TEST(BadInput, OtherFieldsNameThemselves) {
  MembraneSpec s = good_spec();
  s.poisson_ratio = 0.7;
  s.constraints.fixed_nodes.push_back({9, 0});
  s.battens.push_back({2, -1.0, 0.0, 0, -1});
  const std::string e = error_of(testing::flat_mould(4, 4, 1, 1), s);
  EXPECT_TRUE(has(e, "poisson_ratio = 0.7, violated constraint: 0 <= poisson_ratio <= 0.49")) << e;
  EXPECT_TRUE(has(e, "constraints.fixed_nodes[0] = (9, 0)")) << e;
  EXPECT_TRUE(has(e, "battens[0].bending_stiffness_Nm2 = -1 N m^2")) << e;
  StructuresGridSpec gs;
  gs.batten_heights_v = {0.6, 0.3};
  EXPECT_THROW(build_structures_grid([](double u, double v) { return Vec3(u, v, 0); }, gs), ValidationError);
}

TEST(BadInput, NanLoadIsRejected) {
  const StructuredGrid g = testing::flat_mould(4, 4, 1, 1);
  Membrane m(g, good_spec());
  NodeLoads l = NodeLoads::uniform(g, 100.0);
  l.pressure_Pa[7] = std::numeric_limits<double>::quiet_NaN();
  try {
    m.solve_equilibrium(l);
    FAIL() << "expected ValidationError";
  } catch (const ValidationError& e) {
    EXPECT_TRUE(has(e.what(), "loads.pressure_Pa[7] is not finite")) << e.what();
  }
  l.pressure_Pa.resize(3);
  EXPECT_THROW(m.solve_equilibrium(l), ValidationError);
}

TEST(BadInput, LoadBeyondTheStrengthReportsNoEquilibrium) {
  // Validation A2 set-up at three times its pressure: a semicircle would need T = 1419 N but
  // eq. 10 peaks at AE / (4 PR) = 833 N per unit width, so no equilibrium exists.
  const StructuredGrid g = testing::flat_mould(10, 4, 1.0, 1.0);
  MembraneSpec s = good_spec();
  s.material = {1e3, 1e3, 0.0};
  Membrane m(g, s);
  const Result r = m.solve_equilibrium(NodeLoads::uniform(g, 3.0 * 946.12));
  EXPECT_EQ(r.termination, SolveStatus::kStrengthExceeded) << to_string(r.termination) << ": " << r.message;
  EXPECT_TRUE(has(r.message, "load is too high for the strength")) << r.message;
  for (const auto& p : r.positions.points_gff_m) EXPECT_TRUE(p.allFinite());
}

TEST(BadInput, PartlyUnsupportedSailEndsWithAReason) {
  // Only the luff fixed and only u-cords: every row is a flag free at the leech; pressure
  // swings it round without limit. Must end with a reason, finite numbers, within the budget.
  const StructuredGrid g = testing::flat_mould(6, 4, 1.0, 1.0);
  MembraneSpec s;
  s.material = {1e3, 0.0, 0.0};
  s.constraints.fixed_edges = {SailEdge::kLuff};
  Membrane m(g, s);
  SolveOptions o;
  o.max_iterations = 30;
  const Result r = m.solve_equilibrium(NodeLoads::uniform(g, 100.0), o);
  EXPECT_NE(r.termination, SolveStatus::kConverged);
  EXPECT_FALSE(r.message.empty());
  EXPECT_LE(r.iterations, 30);
  for (const auto& p : r.positions.points_gff_m) EXPECT_TRUE(p.allFinite());
  std::printf("unsupported flag: %s: %s\n", to_string(r.termination), r.message.c_str());
}

}  // namespace
}  // namespace telltale::structure
