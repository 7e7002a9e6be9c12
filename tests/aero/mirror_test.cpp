// SPDX-License-Identifier: GPL-3.0-or-later
// Validation B3 (reflection plane identity) and the impulsive start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "aero/solver.h"
#include "test_grids.h"

namespace telltale::aero {
namespace {

const wind::UniformApparentWind kWind(0.0, 10.0);

/// The sail and its image in Z = 0 as one grid (j from the image's head to the head),
/// with the same orientation (windward normal) on both halves.
StructuredGrid doubled(const StructuredGrid& g) {
  StructuredGrid d(g.ni, 2 * g.nj - 1);
  for (int j = 0; j < d.nj; ++j)
    for (int i = 0; i < g.ni; ++i) {
      const int src = j - (g.nj - 1);
      Vec3 p = g.at(i, std::abs(src));
      if (src < 0) p.z() = -p.z();
      d.at(i, j) = p;
    }
  return d;
}

TEST(MirrorB3, FootOnThePlaneEqualsTheDoubledWing) {
  const StructuredGrid half = test::rectangular_wing(8, 6, 1.0, 2.0, 6.0, 0.0, 0.05);
  Options with, without;
  without.mirror = false;
  UnsteadySolver m(test::surfaces({{"sail", half}}), kWind, with),
      w(test::surfaces({{"wing", doubled(half)}}), kWind, without);
  ASSERT_NEAR(m.time_step_s(), w.time_step_s(), 1e-15);  // same mean chord and V_R
  for (int k = 0; k < 12; ++k) {
    const StepResult a = m.step(), b = w.step();
    // Validation B3: identical to 1e-6 relative on the same grid (the two are the same
    // discrete problem; only summation order differs, so ~1e-12 is expected).
    EXPECT_NEAR(a.total.CL, b.total.CL, 1e-6 * std::abs(b.total.CL)) << "step " << a.step;
    EXPECT_NEAR(a.total.CD, b.total.CD, 1e-6 * std::abs(b.total.CD)) << "step " << a.step;
    if (k == 11) {
      std::printf("B3 step 12: mirror CL %.8f CD %.8f, doubled wing CL %.8f CD %.8f\n", a.total.CL,
                  a.total.CD, b.total.CL, b.total.CD);
      const auto& sa = a.surfaces[0].strip_force_gff_N;
      const auto& sb = b.surfaces[0].strip_force_gff_N;
      for (size_t j = 0; j < sa.size(); ++j)  // span loading of the upper half of the doubled wing
        EXPECT_NEAR(sa[j].y(), sb[j + sa.size()].y(), 1e-6 * std::abs(sb[j + sa.size()].y()))
            << "strip " << j;
    }
  }
}

double steady_CL(bool mirror, double gap_m) {
  Options o;
  o.mirror = mirror;
  UnsteadySolver s(test::surfaces({{"sail", test::rectangular_wing(8, 6, 1.0, 2.0, 6.0, gap_m, 0.05)}}),
                   kWind, o);
  double cl = 0.0;
  s.run(30, [&](const StepResult& r) {
    cl = r.total.CL;
    return CallbackResult::kContinue;
  });
  return cl;
}

TEST(MirrorB3, MirrorAndFootGapChangeLiftTheRightWay) {
  const double on = steady_CL(true, 0.0), gap = steady_CL(true, 0.25), off = steady_CL(false, 0.0);
  std::printf("B3 AR 2 sail: CL foot on mirror %.4f, foot gap 0.25 c %.4f, no mirror %.4f\n", on, gap, off);
  EXPECT_GT(on, gap);   // the plane doubles the effective aspect ratio ...
  EXPECT_GT(gap, off);  // ... and a gap loses part of that benefit (validation B3)
  EXPECT_GT(on - gap, 0.5 * (on - off)) << "validation B3: a foot gap loses most of the benefit";
}

/// Lift history of the impulsive start for a time step of `row_chords` chords.
std::vector<double> lift_history(double row_chords, int steps) {
  Options o;
  o.wake_row_chords = row_chords;
  o.force_tolerance = 1e-12;  // run all steps
  const wind::UniformApparentWind wind(25.0, 10.0);
  UnsteadySolver s(test::surfaces({{"main", test::paper_test2_grid(16, 6)}}), wind, o);
  std::vector<double> cl;
  s.run(steps, [&](const StepResult& r) {
    cl.push_back(r.total.CL);
    return CallbackResult::kContinue;
  });
  return cl;
}

TEST(ImpulsiveStart, NoOvershootAfterTheAddedMassSpike) {
  const std::vector<double> cl = lift_history(1.0, 40);
  const double final_cl = cl.back();
  std::printf("impulsive start: CL step 1 %.4f (spike), 2 %.4f, 5 %.4f, 10 %.4f, 40 %.4f\n", cl[0], cl[1],
              cl[4], cl[9], final_cl);
  EXPECT_GT(cl[0], final_cl) << "dGamma/dt term: the first step carries the added-mass spike";
  for (size_t k = 1; k < cl.size(); ++k)
    EXPECT_LT(cl[k], 1.01 * final_cl)
        << "step " << k + 1;  // the impulsive start overshoots the final CL by under 1%
  EXPECT_LT(std::abs(cl[38] - final_cl), 1e-4 * final_cl) << "settled";
}

TEST(ImpulsiveStart, SteadyLiftChangesLessThanOnePercentOverFourTimesTheTimeStep) {
  // 0.5, 1 (default) and 2 chords per step, each run 40 chords of wake.
  const double a = lift_history(0.5, 80).back(), b = lift_history(1.0, 40).back(),
               c = lift_history(2.0, 20).back();
  std::printf("steady CL vs time step: 0.5 c %.5f, 1 c %.5f, 2 c %.5f\n", a, b, c);
  const double lo = std::min({a, b, c}), hi = std::max({a, b, c});
  EXPECT_LT((hi - lo) / b, 0.01);  // the time step must not matter: < 1% over a 4x range
}

}  // namespace
}  // namespace telltale::aero
