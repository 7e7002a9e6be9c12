// SPDX-License-Identifier: GPL-3.0-or-later
// The wake velocity evaluator (aero/detail/induced_velocity.h, aero.velocity_evaluator): the
// treecode behind the solver's one entry point gives the direct sum's forces on the default
// sloop over a run, and a cancel stops it inside a step as it stops the direct sum.
#include <gtest/gtest.h>

#include "aero/detail/induced_velocity.h"
#include "aero/solver.h"
#include "core/run.h"
#include "sloop_bodies.h"
#include "sloop_evaluator.h"
#include "wake_sheet.h"

namespace telltale::aero {
namespace {

// The default sloop on a coarser grid than the example's (15 x 6 per sail instead of 30 x 10)
// over 80 steps, so that the test takes about a second; sloop_evaluator_heavy_test.cpp runs the
// example's grid over 200 steps.
TEST(VelocityEvaluator, TreecodeGivesTheDirectForcesOnTheDefaultSloop) {
  const testing::EvaluatorComparison c = testing::compare_evaluators(15, 6, 80);
  EXPECT_GT(c.wake_points, 600u);  // about 2,900 wake segments with their images: many leaves
}

// A cancel requested while a step sums the wake: the treecode stops and throws as the direct
// sum does (core/cancel.h), and a run with the treecode stops at the step that saw it.
TEST(VelocityEvaluator, TreecodeHonoursTheCancellationToken) {
  const testing::WakeSheet s = testing::wake_sheet(60, 40);
  Options o;
  o.velocity_evaluator = VelocityEvaluator::kTreecode;
  const InducedVelocity tree(s.segments, o);
  ASSERT_TRUE(tree.uses_tree());
  CancellationToken token;
  token.request_cancel();
  {
    const ActiveCancelScope scope(&token);
    std::vector<Vec3> v(s.points.size(), Vec3::Zero());
    try {
      tree.add(s.points, v);
      ADD_FAILURE() << "no cancel";
    } catch (const RunError& e) {
      EXPECT_EQ(e.termination(), Termination::kCancelled);
    }
  }
  const std::unique_ptr<wind::OnsetFlow> flow = sloop::wind();
  UnsteadySolver solver(sloop::configuration({}, sloop::sail_grids(8, 4)), *flow, o);
  CancellationToken stop;
  const RunSummary r = solver.run(
      40,
      [&](const StepResult& x) {
        if (x.step == 12) stop.request_cancel();
        return CallbackResult::kContinue;
      },
      stop);
  EXPECT_EQ(r.termination, Termination::kCancelled) << r.message;
  EXPECT_EQ(r.steps, 12);
}

}  // namespace
}  // namespace telltale::aero
