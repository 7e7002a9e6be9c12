// SPDX-License-Identifier: GPL-3.0-or-later
// The wake velocity evaluator (aero/detail/induced_velocity.h, aero.velocity_evaluator): the
// treecode behind the solver's one entry point gives the direct sum's forces on the default
// sloop over a run, and a cancel stops it inside a step as it stops the direct sum; "auto" is
// the direct sum bit for bit where it picks it and picks the treecode on a large wake; the
// treecode's run-time error estimate (sampled targets against the direct sum) is below the
// tree's tolerance where the tree is right and above it where it is not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

// The direct kernel (aero/biot_savart.cpp: on AVX-512 three reciprocal square roots with two
// Newton steps each, in place of three square roots and three divides) against the same
// formula in long double: Katz & Plotkin's segment with the Vatistas-2 core, its floor and
// its end guard. Segments of 1 cm to 1 m, points within a core of them, on their lines
// (inside, beyond their ends, at an end) and 1,000 lengths away; 37 segments, so the 8-wide
// passes end in a masked tail. Tolerance 1e-13 of the sum of |f| |r1| |r2| over the terms
// (v = f r1 x r2): r1 x r2 is exact to a few ulps (2e-16) of |r1| |r2| in double, whatever the
// kernel (on a segment's line it is all round-off), and the estimate's 2^-14 after two Newton
// steps is 1e-16.
TEST(VelocityEvaluator, DirectKernelIsTheFormulaToRoundOff) {
  using LD = long double;
  SegmentSet s;
  std::vector<Vec3> pts;
  unsigned x = 12345u;
  const auto uni = [&x] {
    x = x * 1664525u + 1013904223u;
    return double(x >> 8) / double(1u << 24);
  };
  for (int k = 0; k < 37; ++k) {
    const Vec3 a(uni() * 8.0, uni() * 2.0, 10.0 + uni() * 8.0);
    const double l = 0.01 * std::pow(100.0, uni());
    const Vec3 d = Vec3(uni() - 0.5, uni() - 0.5, uni() - 0.5).normalized();
    s.add(a, a + l * d, uni() - 0.5, 0.05 * l, CoreModel::kVatistas2);
    pts.push_back(a + 0.5 * l * d + 0.01 * l * d.unitOrthogonal());  // inside the core
    pts.push_back(a + 0.3 * l * d);                                  // on it
    pts.push_back(a + 2.0 * l * d);                                  // in line, beyond its end
    pts.push_back(a);                                                // at its end
    pts.push_back(a + 1000.0 * l * d.unitOrthogonal());              // far
  }
  for (const Vec3& p : pts) {
    LD v[3] = {0, 0, 0}, scale = 0;
    for (int k = 0; k < s.size(); ++k) {
      const auto u = size_t(k);
      const LD r1[3] = {LD(p.x()) - s.ax[u], LD(p.y()) - s.ay[u], LD(p.z()) - s.az[u]};
      const LD r2[3] = {LD(p.x()) - s.bx[u], LD(p.y()) - s.by[u], LD(p.z()) - s.bz[u]};
      const LD r0[3] = {r1[0] - r2[0], r1[1] - r2[1], r1[2] - r2[2]};
      const LD c[3] = {r1[1] * r2[2] - r1[2] * r2[1], r1[2] * r2[0] - r1[0] * r2[2],
                       r1[0] * r2[1] - r1[1] * r2[0]};
      const LD c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
      const LD n1 = std::sqrt(r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2] + LD(1e-30));
      const LD n2 = std::sqrt(r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2] + LD(1e-30));
      const LD kk = (r0[0] * r1[0] + r0[1] * r1[1] + r0[2] * r1[2]) / n1 -
                    (r0[0] * r2[0] + r0[1] * r2[1] + r0[2] * r2[2]) / n2;
      const LD r0sq = r0[0] * r0[0] + r0[1] * r0[1] + r0[2] * r0[2];
      const LD den = std::max(std::sqrt(c2 * c2 + LD(s.core_term[u])), LD(1e-12) * r0sq * r0sq);
      const LD f = LD(s.gamma[u]) * kk / den / (4 * LD(M_PI));
      for (int i = 0; i < 3; ++i) v[i] += f * c[i];
      scale += std::abs(f) * n1 * n2;  // |r1 x r2| <= |r1| |r2|: the cross product's round-off
    }
    const Vec3 got = induced_velocity(s, CoreModel::kVatistas2, p);
    for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(LD(got[i]) - v[i]), 1e-13 * scale) << "component " << i;
  }
}

}  // namespace
}  // namespace telltale::aero
