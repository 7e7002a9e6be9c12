// SPDX-License-Identifier: GPL-3.0-or-later
// The default sloop on the example's grid (30 x 10 panels per sail) over 200 steps with the
// treecode and with the direct wake velocities: the forces within 1e-4 at every step
// (sloop_evaluator.h; label heavy: about a minute).
#include "sloop_evaluator.h"

namespace telltale::aero {
namespace {

TEST(VelocityEvaluatorHeavy, TreecodeGivesTheDirectForcesOnTheDefaultSloopOver200Steps) {
  const testing::EvaluatorComparison c = testing::compare_evaluators(30, 10, 200);
  EXPECT_GT(c.wake_points, 1500u);  // 1,584 with the far-wake merging (4,444 without)
}

}  // namespace
}  // namespace telltale::aero
