// SPDX-License-Identifier: GPL-3.0-or-later
// The memory estimate made before a run (coupling/memory.h) follows the solver's own choice of
// a dense or a matrix-free system (aero::uses_matrix_free): a grid the matrix-free solve holds
// in a few hundred MB is not refused for the 25.6 GB a dense matrix and its LU would take.
#include <gtest/gtest.h>

#include <string>

#include "core/validation.h"
#include "coupling/memory.h"
#include "test_cases.h"

namespace telltale::coupling {
namespace {

using testing::example_project;

Case test2_at(int chord, int span) {
  Case c = example_project("test2-trapezoid.json").analysis;
  c.sails[0].aero_chord_panels = chord;
  c.sails[0].aero_span_panels = span;
  return c;
}

std::string refusal(const Case& c, double budget_B) {
  try {
    check_memory(c, budget_B);
  } catch (const ValidationError& e) {
    return e.what();
  }
  return {};
}

TEST(MemoryEstimate, AboveTheSwitchTheBlocksLuIsCountedNotTheDenseMatrix) {
  const Case c = test2_at(200, 200);
  ASSERT_EQ(c.aero.matrix_free_above_unknowns, 8000);  // the default this test's numbers assume
  const MemoryEstimate e = estimate_memory(c);
  EXPECT_EQ(e.aero_unknowns, 40000);
  EXPECT_TRUE(e.matrix_free);
  EXPECT_EQ(e.influence_matrix_B, 0.0);
  // Blocks of 600 / 200 = 3 whole strips: 66 blocks of 600 unknowns and one of 2 strips (400),
  // each 8 size^2 bytes of LU and 4 size of pivots (aero/matrix_free.cpp). Exact integers in a
  // double: compared exactly.
  const double blocks = 66.0 * (8.0 * 600 * 600 + 4.0 * 600) + (8.0 * 400 * 400 + 4.0 * 400);
  EXPECT_EQ(e.factorisation_B, blocks);
  EXPECT_EQ(blocks, 191520000.0);
  // 8 GB holds it: no refusal (the dense estimate was 25.6 GB and refused).
  EXPECT_EQ(refusal(c, 8e9), "");
}

TEST(MemoryEstimate, AtTheSwitchAndWithBodiesTheMatrixIsDense) {
  // 80 x 100 = 8000 unknowns: not above the switch, dense: 8 n^2 for the matrix, as much for
  // its LU.
  const MemoryEstimate at = estimate_memory(test2_at(80, 100));
  EXPECT_FALSE(at.matrix_free);
  EXPECT_EQ(at.influence_matrix_B, 8.0 * 8000.0 * 8000.0);
  EXPECT_EQ(at.factorisation_B, 8.0 * 8000.0 * 8000.0);
  EXPECT_TRUE(estimate_memory(test2_at(80, 101)).matrix_free);
  // A mast or a hull keeps the mixed system's matrix (the bodies' GMRES needs it).
  Case with_mast = test2_at(200, 200);
  with_mast.mast = example_project("sloop-mast-hull.json").analysis.mast;
  ASSERT_TRUE(with_mast.mast.has_value());
  EXPECT_FALSE(estimate_memory(with_mast).matrix_free);
}

// The steady mode switches over by the same rule as the time stepping (aero::uses_matrix_free):
// above the switch its estimate is the same blocks', not the dense 25.6 GB.
TEST(MemoryEstimate, TheSteadyModeIsMatrixFreeAboveTheSameSwitch) {
  Case steady = test2_at(200, 200);
  steady.aero.mode = aero::AeroMode::kSteady;
  const MemoryEstimate e = estimate_memory(steady), t = estimate_memory(test2_at(200, 200));
  EXPECT_TRUE(e.matrix_free);
  EXPECT_EQ(e.influence_matrix_B, 0.0);
  EXPECT_EQ(e.factorisation_B, t.factorisation_B);
  EXPECT_EQ(e.factorisation_B, 191520000.0);  // the blocks of the test above
  EXPECT_EQ(refusal(steady, 8e9), "");
  Case at = test2_at(80, 100);  // 8000 unknowns: not above the switch, dense
  at.aero.mode = aero::AeroMode::kSteady;
  EXPECT_FALSE(estimate_memory(at).matrix_free);
  EXPECT_EQ(estimate_memory(at).influence_matrix_B, 8.0 * 8000.0 * 8000.0);
}

TEST(MemoryEstimate, ARefusalNamesTheMatrixFreeSystemAndTheLargestGridThatFits) {
  // 100 MB: the 200 x 200 matrix-free blocks (192 MB) do not fit.
  const std::string text = refusal(test2_at(200, 200), 1e8);
  EXPECT_NE(text.find("aero matrix-free, above aero.matrix_free_above_unknowns = 8000: its block "
                      "preconditioner's LU 192 MB for 40000 panels"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("violated constraint: estimate <= 100 MB (--memory-budget)"), std::string::npos)
      << text;
  // The largest grid is found by the same estimate as the refusal: it fits, the next does not.
  const auto at = text.find("the largest grid that fits: ");
  ASSERT_NE(at, std::string::npos) << text;
  const int k = std::stoi(text.substr(at + 28));
  ASSERT_GT(k, 0);
  EXPECT_LE(estimate_memory(test2_at(k, k)).total_B(), 1e8);
  if (k < 200) {
    EXPECT_GT(estimate_memory(test2_at(k + 1, k + 1)).total_B(), 1e8);
  }
}

}  // namespace
}  // namespace telltale::coupling
