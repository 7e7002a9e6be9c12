// SPDX-License-Identifier: GPL-3.0-or-later
// The march's start and closures: the method's own similar solutions against the exact
// Falkner-Skan values (docs/validation.md C1, C2) and a stagnation-point start.
#include "boundary_layer/start.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "boundary_layer/closures.h"
#include "boundary_layer/march.h"
#include "plates.h"

namespace telltale::boundary_layer {
namespace {

// Blasius (m = 0): docs/validation.md C1, H = 2.5911, Re_theta^2 / Re_x = 0.664115^2.
// Hiemenz (m = 1): H = 2.216, theta sqrt(a / nu) = 0.2923 (Schlichting, Boundary-Layer
// Theory, ch. 5). The closures are fits of the Falkner-Skan family, best at Blasius (0.05 %)
// and within about 1 % at the stagnation end: acceptance 0.3 % and 1.5 %; measured 0.03 %
// and 1.1 % (H), 0.65 % (theta).
TEST(StartSimilar, BlasiusAndHiemenz) {
  const SimilarStart b = similar_start(0.0);
  EXPECT_NEAR(b.h, 2.5911, 3e-3 * 2.5911);
  EXPECT_NEAR(std::sqrt(b.q), 0.664115, 3e-3 * 0.664115);
  const SimilarStart h = similar_start(1.0);
  std::printf("Hiemenz: H %.4f (2.216), theta sqrt(a/nu) %.4f (0.2923)\n", h.h, std::sqrt(h.q));
  EXPECT_NEAR(h.h, 2.216, 0.015 * 2.216);
  EXPECT_NEAR(std::sqrt(h.q), 0.2923, 0.015 * 0.2923);
}

// docs/validation.md C2, beta = -0.1 (m = -0.0476): H = 2.8011. The fits are close to
// exact on the attached Falkner-Skan profiles near Blasius: 0.5 %; measured 0.09 %.
TEST(StartSimilar, AdverseFalknerSkan) {
  const SimilarStart s = similar_start(-0.1 / (2.0 + 0.1));
  std::printf("FS beta -0.1: H %.4f (2.8011)\n", s.h);
  EXPECT_NEAR(s.h, 2.8011, 0.005 * 2.8011);
}

// A march that starts at a stagnation point (ue(0) = 0, ue = a s): theta and H stay on the
// Hiemenz solution along the stagnation flow (it is similar), to the 1.5 % above.
TEST(StartSimilar, StagnationPointMarch) {
  const double a = 100.0;  // 1/s
  const test::Line l = test::line(41, 0.05, [&](double s) { return a * s; });
  const Result r = march(l.s_m, l.ue_mps);
  const double scale = std::sqrt(a / test::kNu_m2s);
  for (const Station& st : r.stations) {
    EXPECT_NEAR(st.theta_m * scale, 0.2923, 0.015 * 0.2923) << st.s_m;
    EXPECT_NEAR(st.h, 2.216, 0.015 * 2.216) << st.s_m;
    EXPECT_TRUE(std::isfinite(st.cf));
  }
  EXPECT_EQ(r.stations.front().state, FlowState::kLaminar);
}

// The laminar H* has its minimum at H = 4 (the singular point of the direct march) and
// the laminar Cf vanishes just above it (Falkner-Skan separation at H = 4.03, C2).
TEST(Closures, LaminarSingularPointAndSeparation) {
  EXPECT_LT(laminar_closure(4.0, 500.0).h_star, laminar_closure(3.9, 500.0).h_star);
  EXPECT_LT(laminar_closure(4.0, 500.0).h_star, laminar_closure(4.1, 500.0).h_star);
  EXPECT_GT(laminar_closure(4.0, 500.0).cf, 0.0);
  EXPECT_LT(laminar_closure(4.2, 500.0).cf, 0.0);
  // Blasius H* = 1.5726 (exact profile integral); the fit gives it to 0.1 %.
  EXPECT_NEAR(laminar_closure(2.5911, 500.0).h_star, 1.5726, 1e-3 * 1.5726);
}

}  // namespace
}  // namespace telltale::boundary_layer
