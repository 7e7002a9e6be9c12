// SPDX-License-Identifier: GPL-3.0-or-later
// Divergence is caught at the step where it appears, before that step's result is handed
// out: every step the callback sees is sane, the divergence names the quantity, the step and
// the likely cause (docs/bad-input.md: coincident sails).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "aero/solver.h"
#include "test_grids.h"

namespace telltale::aero {
namespace {

StructuredGrid small_sail(double y_offset_m = 0.0) {
  test::SailShape s;
  s.n_chord = 8;
  s.n_span = 6;
  s.z_foot_m = 0.5;
  s.span_m = 4.0;
  s.tack_gff_m = Vec3(0.0, y_offset_m, 0.0);
  s.chord_m = [](double v) { return 2.0 - v; };
  s.camber = [](double x) { return test::circular_arc_y(x, 0.08); };
  return make_sail(s);
}

const wind::UniformApparentWind kWind(10.0, 8.0);  // beta 10 deg: 10 deg incidence

// The largest force coefficient |F| / (q S) of any one sail in a step. A sail's lift
// coefficient is at most ~2 (a flat plate's 2 pi alpha at 10 deg is 1.1): 10 is far beyond
// any flow the lattice can represent, and far below the 1e10 a singular system gives.
double largest_sail_force_coefficient(const StepResult& r) {
  double c = 0.0;
  for (const auto& s : r.surfaces) {
    double area = 0.0;
    for (double a : s.panel_area_m2) area += a;
    c = std::max(c, s.loads.force_gff_N.norm() / (r.reference_dynamic_pressure_Pa * area));
  }
  return c;
}

// Two copies of one sail, a copy on the other or 0.1 mm beside it: the system is singular
// (or nearly so). The run must end diverged at the first step, with no step result handed
// out, and say the likely cause by the two sails' names.
TEST(Divergence, CoincidentSailsStopAtTheFirstStepWithTheCause) {
  for (const double offset_m : {0.0, 1e-4}) {
    UnsteadySolver s(test::surfaces({{"main", small_sail()}, {"copy", small_sail(offset_m)}}), kWind,
                     Options{});
    int seen = 0;
    double worst = 0.0;
    const RunSummary r = s.run(10, [&](const StepResult& x) {
      ++seen;
      worst = std::max(worst, largest_sail_force_coefficient(x));
      return CallbackResult::kContinue;
    });
    ASSERT_EQ(r.termination, Termination::kDiverged) << "offset " << offset_m << ": " << r.message;
    EXPECT_EQ(seen, r.steps);
    EXPECT_EQ(r.divergence.step, r.steps + 1);  // the diverged step is not among the steps taken
    EXPECT_LT(worst, 10.0) << "a step with a runaway sail force was handed out as sane";
    EXPECT_EQ(r.divergence.step, 1) << r.message;
    EXPECT_NE(r.message.find("(main)"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("(copy)"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("coincident"), std::string::npos) << r.message;
    if (offset_m > 0.0) std::printf("%s\n", r.message.c_str());
  }
}

// A slow drift to absurd but finite loads: a transpiration through the sail that grows by
// 0.05 V each step (as a flying shape or a boundary layer's outflow that never settles would
// push the loads) raises its force coefficient by ~0.4 a step. The ring strengths stay far
// below their bound (C_L ~ 100) and the wake far below 50 V_R, so only the force bound
// (aero.divergence_force_coefficient, 10) catches it: at the step where it crosses 10,
// before that step is handed out, naming the sail, the quantity, the step and the cause.
TEST(Divergence, ASlowDriftToAbsurdForcesStopsAtTheStepThatCrossesTheBound) {
  const Configuration c = test::surfaces({{"main", small_sail()}});
  const ComponentId main = c.components()[0].id;
  UnsteadySolver s(c, kWind, Options{});
  int seen = 0;
  double worst = 0.0, first = 0.0;
  const RunSummary r = s.run(400, [&](const StepResult& x) {
    ++seen;
    const double cf = largest_sail_force_coefficient(x);
    if (x.step == 5) first = cf;
    worst = std::max(worst, cf);
    s.set_transpiration(main, std::vector<double>(x.surfaces[0].panel_area_m2.size(),
                                                  0.05 * 8.0 * x.step));  // 0.05 V more each step
    return CallbackResult::kContinue;
  });
  std::printf("%s\n(steps handed out %d, force coefficient %.2f at step 5, largest %.2f)\n",
              r.message.c_str(), seen, first, worst);
  ASSERT_EQ(r.termination, Termination::kDiverged) << r.message;
  EXPECT_EQ(r.divergence.quantity, DivergedQuantity::kForce) << r.message;
  EXPECT_EQ(seen, r.steps);
  EXPECT_EQ(r.divergence.step, r.steps + 1);  // the diverged step is not among the steps taken
  EXPECT_GT(r.steps, 10);                     // a drift over many steps, not a jump
  EXPECT_LT(first, 3.0);                      // sane at the start
  EXPECT_LE(worst, 10.0);                     // every step handed out is within the bound
  EXPECT_NE(r.message.find("(main)"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("divergence_force_coefficient = 10"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("at step " + std::to_string(r.divergence.step)), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("likely cause: loads drifting"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace telltale::aero
