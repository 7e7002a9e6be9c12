// SPDX-License-Identifier: GPL-3.0-or-later
// Battens (paper: a beam with end load per batten, from its displacement from the initial
// shape; its loads join the node equilibrium). Requirement: a batten reduces the deflection along
// its line, a stiffer batten more.
#include <gtest/gtest.h>

#include "structure/membrane.h"
#include "structure_test_util.h"

namespace telltale::structure {
namespace {

// Square 1 m membrane, luff and leech fixed, foot and head free, uniform 200 Pa; batten on
// the middle row, pinned at its ends on the luff and leech.
double deflection_on_batten(double ei, double end_load, SolveStatus* term = nullptr) {
  const int n = 12;
  const StructuredGrid mould = testing::flat_mould(n, n, 1.0, 1.0);
  MembraneSpec spec;
  spec.material = BaseMaterial::isotropic_film(4.8e9, 25.4e-6);
  spec.constraints.fixed_edges = {SailEdge::kLuff, SailEdge::kLeech};
  if (ei > 0.0 || end_load > 0.0) spec.battens.push_back({n / 2, ei, end_load, 0, -1});
  Membrane m(mould, spec);
  const Result r = m.solve_equilibrium(NodeLoads::uniform(mould, 200.0));
  if (term) *term = r.termination;
  double w = 0.0;
  for (int i = 0; i <= n; ++i) w = std::max(w, r.positions.at(i, n / 2).z());
  return w;
}

TEST(Batten, StifferBattenReducesDeflectionMore) {
  SolveStatus t0, t1, t2;
  const double none = deflection_on_batten(0.0, 0.0, &t0);
  const double soft = deflection_on_batten(5.0, 0.0, &t1);
  const double stiff = deflection_on_batten(50.0, 0.0, &t2);
  ASSERT_EQ(t0, SolveStatus::kConverged);
  ASSERT_EQ(t1, SolveStatus::kConverged);
  ASSERT_EQ(t2, SolveStatus::kConverged);
  std::printf("batten row peak deflection: none %.2f mm, EI 5: %.2f mm, EI 50: %.2f mm\n", 1e3 * none,
              1e3 * soft, 1e3 * stiff);
  EXPECT_LT(soft, none);
  EXPECT_LT(stiff, soft);
}

TEST(Batten, EndLoadIncreasesTheBattenCurvature) {
  // A compressed beam is less stiff laterally (P-delta): with the same EI, an end load lets
  // the row bulge more.
  SolveStatus t;
  const double no_load = deflection_on_batten(50.0, 0.0);
  const double loaded = deflection_on_batten(50.0, 40.0, &t);
  ASSERT_EQ(t, SolveStatus::kConverged);
  EXPECT_GT(loaded, no_load);
}

}  // namespace
}  // namespace telltale::structure
