// SPDX-License-Identifier: GPL-3.0-or-later
// The wake velocity evaluator (aero/detail/induced_velocity.h, aero.velocity_evaluator): the
// treecode behind the solver's one entry point gives the direct sum's forces on the default
// sloop over a run, and a cancel stops it inside a step as it stops the direct sum; "auto" is
// the direct sum bit for bit where it picks it and picks the treecode on a large wake; the
// treecode's run-time error estimate (sampled targets against the direct sum) is below the
// tree's tolerance where the tree is right and above it where it is not.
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

// Auto on the default sloop (15 x 6 per sail, 80 steps, about 600 wake points): the wake is
// small and its grown cores keep nearly every pair near, so the treecode's own estimate is
// above N x M at every evaluation; auto then IS the direct sum: every force bit-identical.
TEST(VelocityEvaluator, AutoIsTheDirectSumBitForBitWhereItPicksIt) {
  const std::unique_ptr<wind::OnsetFlow> flow = sloop::wind();
  const Configuration config = sloop::configuration({}, sloop::sail_grids(15, 6));
  Options direct;
  direct.threads = 1;
  direct.velocity_evaluator = VelocityEvaluator::kDirect;
  Options automatic = direct;
  automatic.velocity_evaluator = VelocityEvaluator::kAuto;
  UnsteadySolver a(config, *flow, direct), b(config, *flow, automatic);
  for (int n = 1; n <= 80; ++n) {
    const StepResult ra = a.step(), rb = b.step();
    ASSERT_EQ(rb.wake_evaluator.tree_evaluations, 0) << "step " << n << ": auto picked the tree";
    EXPECT_GT(rb.wake_evaluator.direct_evaluations, 0);
    ASSERT_EQ(ra.total.force_gff_N, rb.total.force_gff_N) << "step " << n;  // bit for bit
    ASSERT_EQ(ra.total.moment_gff_Nm, rb.total.moment_gff_Nm) << "step " << n;
  }
  EXPECT_EQ(b.wake_evaluator_totals().evaluators(), "direct");
  EXPECT_EQ(a.wake_evaluator_totals().evaluators(), "direct");
}

// The wake sheet of tests/aero/treecode_test.cpp at 19,800 segments and 20,000 points (the
// treecode 3.7x faster there, docs/theory.md §3): auto picks the tree (the choice reported,
// not the time); on a 20 x 20 sheet (722 segments, far below a useful tree) it picks the
// direct sum, bit for bit.
TEST(VelocityEvaluator, AutoPicksTheTreecodeOnALargeWakeAndTheDirectSumOnASmallOne) {
  Options o;
  o.velocity_evaluator = VelocityEvaluator::kAuto;
  o.threads = 1;
  const testing::WakeSheet big = testing::wake_sheet(100, 100);
  WakeEvaluatorStats st;
  std::vector<Vec3> v(big.points.size(), Vec3::Zero());
  add_induced_velocity(big.segments, o, big.points, v, &st);
  EXPECT_EQ(st.tree_evaluations, 1);
  EXPECT_EQ(st.direct_evaluations, 0);
  EXPECT_TRUE(st.largest_by_tree);
  EXPECT_LT(st.largest_tree_cost_pairs, st.largest_pairs);  // the reason it chose the tree
  std::printf("auto, 19,800-segment sheet: %.3e pairs, treecode estimate %.3e direct pairs (%.1fx)\n",
              st.largest_pairs, st.largest_tree_cost_pairs, st.largest_pairs / st.largest_tree_cost_pairs);
  const testing::WakeSheet small = testing::wake_sheet(20, 20);
  WakeEvaluatorStats ss;
  std::vector<Vec3> va(small.points.size(), Vec3::Zero()), vd = va;
  add_induced_velocity(small.segments, o, small.points, va, &ss);
  add_induced_velocity(small.segments, o.core_model, small.points, vd, 1);
  EXPECT_EQ(ss.direct_evaluations, 1);
  EXPECT_EQ(ss.tree_evaluations, 0);
  for (size_t k = 0; k < va.size(); ++k) ASSERT_EQ(va[k], vd[k]) << "point " << k;
}

// The run-time error estimate: at kTreeErrorSamples targets of each tree evaluation the
// direct sum. On the 20k sheet at the default settings it is below the tree's tolerance
// (1e-4 of the rms speed, the requirement the full comparison of treecode_test.cpp holds
// with 4.0e-5) and not zero (the far field differs at least in the last digits); with a
// crude tree (opening angle 0.9, order 1: errors of ~1e-2) the estimate says so, above the
// tolerance: it measures, it is not a constant.
TEST(VelocityEvaluator, TheTreecodesSampledErrorIsBelowItsToleranceAndCatchesACrudeTree) {
  const testing::WakeSheet s = testing::wake_sheet(100, 100);
  Options o;
  o.velocity_evaluator = VelocityEvaluator::kTreecode;
  o.threads = 1;
  WakeEvaluatorStats good;
  std::vector<Vec3> v(s.points.size(), Vec3::Zero());
  add_induced_velocity(s.segments, o, s.points, v, &good);
  ASSERT_EQ(good.tree_evaluations, 1);
  EXPECT_LT(good.tree_sampled_error, kTreeErrorTolerance);
  EXPECT_GT(good.tree_sampled_error, 0.0);
  o.tree_opening_angle = 0.9;
  o.tree_order = 1;
  WakeEvaluatorStats crude;
  std::fill(v.begin(), v.end(), Vec3(1.0, 2.0, 3.0));  // the estimate takes the tree's share alone
  add_induced_velocity(s.segments, o, s.points, v, &crude);
  std::printf("sampled treecode error / rms speed: %.2e at the defaults, %.2e at angle 0.9 order 1\n",
              good.tree_sampled_error, crude.tree_sampled_error);
  EXPECT_GT(crude.tree_sampled_error, kTreeErrorTolerance);
}

}  // namespace
}  // namespace telltale::aero
