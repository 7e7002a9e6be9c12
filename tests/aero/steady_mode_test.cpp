// SPDX-License-Identifier: GPL-3.0-or-later
// The steady mode (Options::mode = kSteady, docs/theory.md §3) against the time-stepping
// mode on steady cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "aero/solver.h"
#include "bodies/shapes.h"
#include "core/validation.h"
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
// planar wake, 60 rows of 4 chords: the two are then the same straight wake along the wind,
// with the same cores growing with the distance travelled, except for the time-stepping
// wake's starting vortex 240 chords away, which leaves c b / (4 L^2) = 3.5e-5 of the lift,
// and the steady wake's geometric rows (its spanwise segments cancel, so they do not
// matter). So CL, the near-field drag and the Trefftz drag agree to 1e-4 (measured: 1.3e-5
// in CL). No core growth in either: both grow a segment's core with its middle's distance,
// and the time stepping's first 4-chord segment has grown over 2 chords where the steady
// wake's first 1-chord one has over 0.5 (with growth: CL 9.5e-5 and CD 3.0e-4 apart).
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
  st.wake_core_growth_per_chord = 0.0;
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

// A relaxed steady wake against the free-wake time stepping (default options but 2-chord
// rows, in both modes, on the mirror) of a cambered AR-3 sail-like wing at CL ~ 1.17. The
// time-stepped steady value is extrapolated in the starting vortex's c b / (4 L^2):
// Q_inf = (4 Q_60 - Q_30) / 3 (measured CL: 1.170476 / 1.170606 at 30 / 60 steps, 1.170646
// at 120; the extrapolation from 60 and 120 is 1.0e-5 higher than this one). The steady wake
// keeps the time step's near-wake row and its cores' growth with distance, so its relaxed
// lines are the free wake's streamlines: after three relaxations CL is 1.2e-5 from the
// extrapolated free wake, CD 6e-5 and the Trefftz CDi 4e-5 (measured; six relaxations move CL
// by 4e-6 more, kSteadyWakeRelaxationFactor). Tolerance 1e-4: the extrapolation's 1e-5 and
// the relaxation's 1e-5 left, with room for the two wakes' different point spacing along the
// lines (the time-stepped points sit |V| dt apart, the steady ones keep their straight
// spacing); the straight steady wake is 2.7e-4 away in CL and fails it. (With 1-chord rows:
// straight 6.7e-4 away, relaxed x3 2.1e-5; the relaxation before the near-wake row and the
// core growth were kept, with full steps, settled 8.2e-4 low.)
TEST(SteadyMode, RelaxedWakeAgreesWithTheTimeSteppedFreeWake) {
  const StructuredGrid sail = test::rectangular_wing(10, 10, 1.0, 3.0, 6.0, 0.0, 0.08);
  Options ts;
  ts.force_tolerance = 1e-12;  // all steps
  ts.wake_row_chords = 2.0;    // (the steady wake's near-wake row follows it too)
  StepResult t[2];
  for (int k = 0; k < 2; ++k) {
    UnsteadySolver a(test::surfaces({{"sail", sail}}), kWind, ts);
    t[k] = last_step(a, 30 << k);
  }
  const auto extrapolated = [&](double Loads::*q) { return (4.0 * (t[1].total.*q) - (t[0].total.*q)) / 3.0; };
  const double cl_free = extrapolated(&Loads::CL), cd_free = extrapolated(&Loads::CD),
               cdi_free = extrapolated(&Loads::CDi_trefftz);
  Options st;
  st.mode = AeroMode::kSteady;
  st.wake_row_chords = 2.0;
  UnsteadySolver b(test::surfaces({{"sail", sail}}), kWind, st);
  const double cl_straight = last_step(b, 10).total.CL;
  st.steady_wake_relaxations = 3;
  UnsteadySolver c(test::surfaces({{"sail", sail}}), kWind, st);
  RunSummary sum;
  const StepResult relaxed = last_step(c, 10, &sum);
  std::printf(
      "cambered AR-3 sail on the mirror: CL straight steady wake %.6f, relaxed x3 %.6f, free wake %.6f "
      "(30 / 60 steps %.6f / %.6f); CD relaxed %.6f free %.6f; CDi Trefftz relaxed %.6f free %.6f\n",
      cl_straight, relaxed.total.CL, cl_free, t[0].total.CL, t[1].total.CL, relaxed.total.CD, cd_free,
      relaxed.total.CDi_trefftz, cdi_free);
  EXPECT_EQ(sum.termination, Termination::kConverged);
  EXPECT_EQ(sum.steps, 4) << "one solve and three relaxations";
  EXPECT_NEAR(relaxed.total.CL, cl_free, 1e-4 * cl_free);
  EXPECT_NEAR(relaxed.total.CD, cd_free, 1e-4 * cd_free);
  EXPECT_NEAR(relaxed.total.CDi_trefftz, cdi_free, 1e-4 * cdi_free);
  EXPECT_GT(std::abs(cl_straight - cl_free), 1e-4 * cl_free) << "the wake's shape is resolved, not lost";
}

// The steady step solves the sails alone: with a body it is refused, naming the field, the
// value and the constraint, rather than leaving the body's doublets and loads out.
TEST(SteadyMode, ABodyIsRefusedNotLeftOut) {
  Configuration c = test::surfaces({{"sail", test::rectangular_wing(4, 4, 1.0, 3.0, 6.0)}});
  c.add_body("ball", bodies::sphere_mesh(0.3, 6, 12, Vec3(5, 0, 2)));
  Options st;
  st.mode = AeroMode::kSteady;
  try {
    UnsteadySolver s(c, kWind, st);
    ADD_FAILURE() << "no refusal";
  } catch (const ValidationError& e) {
    EXPECT_NE(
        std::string(e.what()).find("aero.mode = steady with 1 bodies (mast, hull), violated constraint: "
                                   "time_stepping when there are bodies"),
        std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(UnsteadySolver(c, kWind, Options{})) << "time stepping takes the body";
}

}  // namespace
}  // namespace telltale::aero
