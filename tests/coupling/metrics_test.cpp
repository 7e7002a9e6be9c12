// SPDX-License-Identifier: GPL-3.0-or-later
#include "coupling/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace telltale::coupling {
namespace {

TEST(FitCircle, RecoversATiltedArc) {
  // Semicircle of radius 0.5 about (1, 2, 3) in a tilted plane.
  const Vec3 c(1, 2, 3), e1 = Vec3(1, 1, 0).normalized(), e2 = Vec3(0, 0, 1);
  std::vector<Vec3> pts;
  for (int k = 0; k <= 30; ++k) {
    const double t = M_PI * k / 30.0;
    pts.push_back(c + 0.5 * std::cos(t) * e1 + 0.5 * std::sin(t) * e2);
  }
  const CircleFit f = fit_circle(pts);
  EXPECT_NEAR(f.radius_m, 0.5, 1e-12);  // exact data: round-off only
  EXPECT_NEAR((f.centre_gff_m - c).norm(), 0.0, 1e-12);
  EXPECT_LT(f.max_residual_m, 1e-12);
}

TEST(FitCircle, TooFewPointsIsAnError) {
  EXPECT_THROW(fit_circle({Vec3::Zero(), Vec3::UnitX()}), std::invalid_argument);
}

RunSummary synthetic_history() {
  RunSummary s;
  s.relaxation_start_step = 4;
  s.converged_step = 7;
  for (int k = 1; k <= 8; ++k) {
    StepRecord r;
    r.step = k;
    r.total.thrust_N = k < 4 ? 100.0 : 103.0;
    r.total.side_force_N = k < 4 ? 200.0 : 220.0;
    r.max_strain = k < 4 ? 0.0 : (k == 4 ? 0.02 : (k == 5 ? 0.015 : 0.01));
    s.history.push_back(r);
  }
  return s;
}

TEST(RelaxationEffect, ComparesTheLastRigidStepWithTheFinalStep) {
  const RelaxationEffect e = relaxation_effect(synthetic_history());
  EXPECT_EQ(e.reference_step, 3);
  EXPECT_NEAR(e.thrust_change_percent, 3.0, 1e-12);
  EXPECT_NEAR(e.side_change_percent, 10.0, 1e-12);
  EXPECT_EQ(e.steps_to_converge_after_relaxation, 4);     // steps 4..7
  EXPECT_NEAR(e.strain_overshoot_percent, 100.0, 1e-12);  // peak 0.02 against final 0.01
}

TEST(RelaxationEffect, ShortHistoryIsAnError) {
  RunSummary s = synthetic_history();
  s.history.resize(2);
  EXPECT_THROW(relaxation_effect(s), std::invalid_argument);
}

}  // namespace
}  // namespace telltale::coupling
