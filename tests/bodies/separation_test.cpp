// SPDX-License-Identifier: GPL-3.0-or-later
// Stratford's laminar separation criterion (bodies/separation.h) on the circular cylinder's
// potential-flow speed u_e = 2 U sin(theta), whose exact laminar boundary layer separates at
// 104.5 deg (Terrill 1960).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "bodies/separation.h"

namespace telltale::bodies {
namespace {

// u_e at theta = pi (k + 1) / samples, k = 0 .. samples - 1: a fine sampling, or the side
// panels' centroids of a section with 2 x samples panels round, the stagnation line on one.
double separation_deg(int samples) {
  std::vector<double> s, u;
  for (int k = 0; k < samples; ++k) {
    const double t = M_PI * (k + 1) / samples;
    s.push_back(t);  // R = 1
    u.push_back(2.0 * std::sin(t));
  }
  const auto at = stratford_laminar_separation(s, u);
  EXPECT_TRUE(at.has_value());
  return at.value_or(0.0) * 180.0 / M_PI;
}

// Stratford's criterion approximates the boundary layer's solution: on the cylinder it
// separates 0.4 deg after the exact 104.5 deg at a fine sampling, so 1 deg is the bound
// there. At a mast's panel sampling the one-sided start of the differences and the
// straight lines between samples move it: 102.75 deg at 16 panels a side (32 round, bound
// 3 deg), 94.6 deg at 8 a side (16 round: printed, not asserted; docs/bodies.md).
TEST(Separation, StratfordOnTheCylinderAgreesWithTerrill) {
  EXPECT_NEAR(separation_deg(4000), 104.5, 1.0);
  EXPECT_NEAR(separation_deg(16), 104.5, 3.0);
  std::printf("Stratford on 2 U sin(theta): %.2f deg (fine), %.2f (16 a side), %.2f (8 a side)\n",
              separation_deg(4000), separation_deg(16), separation_deg(8));
}

// A speed that only rises never separates; a single sample cannot be judged.
TEST(Separation, StratfordWithoutAnAdversePressureGradient) {
  EXPECT_FALSE(stratford_laminar_separation({0.1, 0.2, 0.3, 0.4}, {1.0, 2.0, 3.0, 4.0}).has_value());
  EXPECT_FALSE(stratford_laminar_separation({0.1}, {1.0}).has_value());
}

}  // namespace
}  // namespace telltale::bodies
