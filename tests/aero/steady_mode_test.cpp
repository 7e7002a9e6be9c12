// SPDX-License-Identifier: GPL-3.0-or-later
// The steady mode (Options::mode = kSteady, docs/theory.md §3) against the time-stepping
// mode on steady cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "aero/solver.h"
#include "test_grids.h"

namespace telltale::aero {
namespace {

const wind::UniformApparentWind kWind(0.0, 1.0);

StepResult last_step(UnsteadySolver& s, int max_steps, RunSummary* sum = nullptr) {
  StepResult last;
  const RunSummary r = s.run(max_steps, [&](const StepResult& x) {
    last = x;
    return CallbackResult::kContinue;
  });
  if (sum) *sum = r;
  return last;
}

// A flat AR-8 wing (8 x 20, cosine span, 5 deg, no mirror). Time stepping with a frozen
// planar wake, 60 rows of 4 chords and no core growth (the steady wake's cores do not grow
// with age): the two are then the same straight wake along the wind, except for the
// time-stepping wake's starting vortex 240 chords away, which leaves c b / (4 L^2) =
// 3.5e-5 of the lift, and the steady wake's geometric rows (its spanwise segments cancel,
// so they do not matter). So CL, the near-field drag and the Trefftz drag agree to 1e-4
// (measured: 1.3e-5 in CL; with the default core growth the time-stepping lift is 2.5e-4
// higher: its far-wake cores grow to several chords).
TEST(SteadyMode, FlatWingAgreesWithTheTimeSteppedSteadyValue) {
  const StructuredGrid wing = test::rectangular_wing(8, 20, 1.0, 8.0, 5.0, 10.0);
  Options ts;
  ts.mirror = false;
  ts.wake_row_chords = 4.0;
  ts.freeze_wake_after_steps = 0;
  ts.force_tolerance = 1e-12;  // all 60 steps
  ts.wake_core_growth_per_chord = 0.0;
  UnsteadySolver a(test::surfaces({{"wing", wing}}), kWind, ts);
  const StepResult t = last_step(a, 60);
  Options st;
  st.mirror = false;
  st.mode = AeroMode::kSteady;
  UnsteadySolver b(test::surfaces({{"wing", wing}}), kWind, st);
  RunSummary sum;
  const StepResult s = last_step(b, 50, &sum);
  std::printf(
      "steady vs time stepping, AR-8 flat wing 8x20: CL %.6f / %.6f, CD %.6f / %.6f, CDi Trefftz %.6f / %.6f "
      "(steady steps %d)\n",
      s.total.CL, t.total.CL, s.total.CD, t.total.CD, s.total.CDi_trefftz, t.total.CDi_trefftz, sum.steps);
  EXPECT_EQ(sum.termination, Termination::kConverged);
  EXPECT_EQ(sum.steps, 1) << "one solve";
  EXPECT_NEAR(s.total.CL, t.total.CL, 1e-4 * t.total.CL);
  EXPECT_NEAR(s.total.CD, t.total.CD, 1e-4 * t.total.CD);
  EXPECT_NEAR(s.total.CDi_trefftz, t.total.CDi_trefftz, 1e-4 * t.total.CDi_trefftz);
}

// A relaxed steady wake against the free-wake time stepping (default options, on the
// mirror) of a cambered AR-3 sail-like wing at CL ~ 1.14. Measured: straight steady wake
// 1.13802, relaxed 1.13756 / 1.13528 / 1.13570 (1 to 3 relaxations), free wake (60 steps)
// 1.13680: the wake shape is worth about 0.2 % here, and both steady variants stay within
// it. (Relaxation on 24 geometric rows is not monotone; it does not yet reproduce the
// free wake more closely than the straight wake does.)
TEST(SteadyMode, RelaxedWakeStaysWithinTheFreeWakeSpread) {
  const StructuredGrid sail = test::rectangular_wing(10, 10, 1.0, 3.0, 6.0, 0.0, 0.08);
  Options ts;
  ts.force_tolerance = 1e-12;
  UnsteadySolver a(test::surfaces({{"sail", sail}}), kWind, ts);
  const double cl_free = last_step(a, 60).total.CL;
  Options st;
  st.mode = AeroMode::kSteady;
  UnsteadySolver b(test::surfaces({{"sail", sail}}), kWind, st);
  const double cl_straight = last_step(b, 10).total.CL;
  st.steady_wake_relaxations = 3;
  UnsteadySolver c(test::surfaces({{"sail", sail}}), kWind, st);
  RunSummary sum;
  const double cl_relaxed = last_step(c, 10, &sum).total.CL;
  std::printf(
      "cambered AR-3 sail on the mirror: CL straight steady wake %.5f, relaxed x3 %.5f, free wake %.5f\n",
      cl_straight, cl_relaxed, cl_free);
  EXPECT_EQ(sum.termination, Termination::kConverged);
  EXPECT_EQ(sum.steps, 4) << "one solve and three relaxations";
  EXPECT_NEAR(cl_straight, cl_free, 0.003 * cl_free);
  EXPECT_NEAR(cl_relaxed, cl_free, 0.003 * cl_free);
}

}  // namespace
}  // namespace telltale::aero
