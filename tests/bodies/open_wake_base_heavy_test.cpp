// SPDX-License-Identifier: GPL-3.0-or-later
// The open wake's base pressure against its line on the long cylinder (docs/bodies.md "The
// open wake's base pressure"): heavy, about 20 s of CPU (three lines, each one solve per
// mode and the secant's solves for q_b).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>

#include "long_mast.h"

namespace telltale::bodies {
namespace {

using namespace test;

// The open wake's own free-streamline relation between its line and its base (docs/bodies.md
// "The open wake's base pressure"): on set lines, q_b such that the speed at the lines in the
// wake's flow is q_b (Roshko's continuity at separation). Observed at 32 round, 9 x 3 modes:
// Cp_b -0.49 / -0.60 / -0.66 / -0.69 / -0.65 / -0.54 / -0.38 at 50 / 55 / 60 / 70 / 79.15 /
// 90 / 100 deg: the deepest, -0.69 near 70 deg, is 0.31 above the measured band's top
// (-1.0), so no line holds the measured base; the model takes it as an input
// (Parkinson & Jandali 1970's one input), below.
TEST(MastSeparation, OpenWakesOwnBaseIsAboveTheMeasuredAtEveryLine) {
  const LongMast mast;
  for (double deg : {60.0, 70.0, 90.0}) {
    SeparationIteration it;
    it.region = LeeRegion::kOpenWake;
    it.set_lines_rad = std::array<double, 2>{deg / kDeg, deg / kDeg};
    const SeparationFixedPoint f = mast.run(it);
    const double k = std::sqrt(1.0 - f.bubble.cp_bubble);
    std::printf(
        "open wake on lines at %.1f deg: Cp_b %.4f (k %.4f, RMS %.3f), line speed / U %.4f, ring Cp min "
        "%.3f\n",
        deg, f.bubble.cp_bubble, k, f.bubble.cp_rms_deviation, f.line_speed_mps / 8.0, mast.ring_cp_min(f));
    EXPECT_TRUE(f.converged) << f.message;
    EXPECT_NEAR(f.separation_rad[1] * kDeg, deg, 1e-9);  // set, not the layer's
    // Continuous at the lines: the secant stops at a residual of 1e-8 U (or at its cap of
    // 20 solves, observed 10-12); 1e-6 U leaves room for a stop at the cap.
    EXPECT_NEAR(f.line_speed_mps, k * 8.0, 1e-6 * 8.0);
    // Above the measured band by more than 0.25 (observed 0.31-0.46 at these lines; 0.35 at the
    // layer's 79.15 deg in mast_separation_test.cpp).
    EXPECT_GT(f.bubble.cp_bubble, kMeasuredBaseCpHigh + 0.25);
  }
}

}  // namespace
}  // namespace telltale::bodies
