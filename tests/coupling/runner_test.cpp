// SPDX-License-Identifier: GPL-3.0-or-later
#include "coupling/runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "coupling/metrics.h"
#include "geometry/stripes.h"
#include "io/run_output.h"
#include "test_cases.h"

namespace telltale::coupling {
namespace {

using testing::example_project;
using testing::small_test2;

// validation A2 from resources/examples/test1-membrane.json (30 intervals).
TEST(StructureOnly, Test1MembraneTakesTheSemicircle) {
  Runner r(example_project("test1-membrane.json").analysis);
  const RunSummary s = r.run();
  ASSERT_EQ(s.termination, Termination::kConverged) << s.message;
  const Snapshot snap = r.snapshot();
  const CircleFit fit = fit_circle(geometry::cut_section(snap.sails[0].flying_aero, 0.5));
  // Radius within 0.2% of 0.5 (validation A2: exact semicircle target).
  EXPECT_NEAR(fit.radius_m, 0.5, 0.002 * 0.5);
  // A polygon of equal cords under P: the nodes lie on one circle (validation A2 note).
  EXPECT_LT(fit.max_residual_m, 1e-3);
  EXPECT_NEAR(snap.record.max_strain, M_PI / 2 - 1.0,
              0.01);       // strain pi/2 - 1 = 0.5708, 30 chords: ~0.1% chord error
  EXPECT_LE(s.steps, 30);  // the paper converged in 12; a Newton budget of 30 shows no stall
}

// A lifting sail must bulge to LEEWARD (+Y on port tack): the node pressure sign.
TEST(Coupled, LiftingSailBulgesToLeeward) {
  Runner r(small_test2(3, 5));
  const RunSummary s = r.run();
  ASSERT_NE(s.termination, Termination::kDiverged) << s.message;
  ASSERT_EQ(s.steps, 5);
  const Snapshot snap = r.snapshot();
  double mean_dy = 0, mean_p = 0;
  const auto& st = snap.sails[0];
  for (size_t k = 0; k < st.structure.displacement_gff_m.size(); ++k) {
    mean_dy += st.structure.displacement_gff_m[k].y();
    mean_p += st.node_pressure_Pa[k];
  }
  EXPECT_GT(mean_dy, 0.0) << "the sail moved to windward";
  EXPECT_LT(mean_p, 0.0) << "node pressure along the windward normal must be negative on a lifting sail";
  EXPECT_EQ(s.history[1].phase, Phase::kAero);
  EXPECT_EQ(s.history[2].phase, Phase::kCoupled);
  EXPECT_EQ(s.history[1].max_deflection_m, 0.0);  // rigid before relaxation
  EXPECT_GT(s.history[4].max_deflection_m, 0.0);
  for (const auto& h : s.history) EXPECT_TRUE(h.total.force_gff_N.allFinite());
}

// An aero-only (rigid mould) run needs no structure: a sail given without supports,
// fibres or material runs, and gives the forces of the same sail with its structure.
TEST(AeroOnly, ASailWithoutAStructureRuns) {
  Case with = small_test2(3, 200);  // the aero-only stop: remaining change < 1e-4
  with.kind = AnalysisKind::kAero;
  Case without = with;
  without.sails[0].membrane = structure::MembraneSpec{};
  without.sails[0].fibre_layouts.clear();
  without.sails[0].battens.clear();
  Runner a(with), b(without);
  const RunSummary sa = a.run(), sb = b.run();
  ASSERT_EQ(sb.termination, Termination::kConverged) << sb.message;
  ASSERT_EQ(sa.steps, sb.steps);
  EXPECT_EQ(a.snapshot().record.total.CL, b.snapshot().record.total.CL) << "the structure plays no part";
}

// The steady mode through the Runner: converged after its one solve.
TEST(AeroOnly, SteadyModeConvergesInOneStep) {
  Case c = small_test2(3, 40);
  c.kind = AnalysisKind::kAero;
  c.aero.mode = aero::AeroMode::kSteady;
  Runner r(c);
  const RunSummary s = r.run();
  EXPECT_EQ(s.termination, Termination::kConverged) << s.message;
  EXPECT_EQ(s.steps, 1);
  EXPECT_GT(r.snapshot().record.total.CL, 0.5);
}

TEST(Coupled, CancelAndAbortStopAtAStepBoundary) {
  CancellationToken token;
  token.request_cancel();
  Runner a(small_test2(3, 5));
  EXPECT_EQ(a.run({}, &token).termination, Termination::kCancelled);
  EXPECT_EQ(a.steps_taken(), 0);
  Runner b(small_test2(3, 5));
  const RunSummary s = b.run([](const StepRecord& r, const Runner&) {
    return r.step == 2 ? CallbackResult::kAbort : CallbackResult::kContinue;
  });
  EXPECT_EQ(s.termination, Termination::kAborted);
  EXPECT_EQ(s.steps, 2);
}

// "More cases": new sheeting and wind, continuing with the wake.
TEST(Coupled, ApplyTrimContinuesFromTheCurrentState) {
  Runner r(small_test2(3, 4));
  r.run();
  const size_t rows_before = static_cast<size_t>(r.snapshot().aero->wakes[0].rows);
  Case c = r.current_case();
  std::vector<SailTrim> trims{SailTrim{2.0, 0.0, 1.0}};
  wind::WindSpec w = c.wind;
  w.apparent_speed_mps = 12.0;
  r.apply_trim(trims, c.attitude, w, 2);
  EXPECT_EQ(r.summary().relaxation_start_step, 4 + 1 + 2);
  const RunSummary s = r.run();
  EXPECT_GT(s.steps, 4);
  EXPECT_GE(static_cast<size_t>(r.snapshot().aero->wakes[0].rows), rows_before);  // the wake was kept
  // More wind and more sheeting: the force grows (q up by 44%).
  EXPECT_GT(s.history.back().total.force_gff_N.norm(), 1.2 * s.history[3].total.force_gff_N.norm());
}

// The step budget is the Runner's: structure_iterations for structure-only, max_steps
// otherwise, and a fresh budget from the current step after every apply_trim (not
// compounded over several trims).
TEST(Budget, TheRunnerOwnsTheStepBudget) {
  Case structure = example_project("test1-membrane.json").analysis;
  structure.coupling.structure_iterations = 3;
  structure.coupling.max_steps = 50;
  // The semicircle is far from the flat mould: 3 Newton updates cannot bring the update
  // below 1e-9 x luff (the paper needed 12 at 1e-7), so the budget ends the run.
  structure.coupling.shape_tolerance_rel = 1e-9;
  Runner limited(structure);
  EXPECT_EQ(limited.max_steps(), 3);
  const RunSummary ls = limited.run();
  EXPECT_EQ(ls.termination, Termination::kStepLimit) << ls.message;
  EXPECT_EQ(ls.steps, 3);

  Runner r(small_test2(3, 4));
  EXPECT_EQ(r.max_steps(), 4);
  r.run();
  const Case c = r.current_case();
  r.apply_trim({SailTrim{}}, c.attitude, c.wind);
  EXPECT_EQ(r.max_steps(), 4 + 4);
  r.run();
  const int taken = r.steps_taken();
  r.apply_trim({SailTrim{}}, c.attitude, c.wind);
  EXPECT_EQ(r.max_steps(), taken + 4);
  EXPECT_EQ(r.current_case().coupling.max_steps, 4);  // the case keeps the project's value
}

// A divergence is reported as data (step, quantity), and summary.json writes it as fields.
TEST(Divergence, StepAndQuantityAreDataInTheSummary) {
  Case c = small_test2(3, 5);
  c.aero.reference_speed_mps = 0.1;  // wake moves at ~80 V_R > the divergence limit 50 V_R
  Runner r(c);
  const RunSummary s = r.run();
  ASSERT_EQ(s.termination, Termination::kDiverged) << s.message;
  EXPECT_EQ(s.divergence.step, 1);
  EXPECT_EQ(s.divergence.quantity, DivergedQuantity::kWakeSpeed);
  const auto doc = io::summary_json(s, r, r.snapshot(), io::OutputRequest{}, io::RunContext{});
  EXPECT_EQ(doc.at("termination"), "diverged");
  EXPECT_EQ(doc.at("diverged_step"), 1);
  EXPECT_EQ(doc.at("diverged_quantity"), "wake_speed_mps");
}

TEST(Case, InvalidCaseNamesTheField) {
  Case c = small_test2(3, 5);
  c.coupling.damping = 2.0;
  try {
    Runner r(c);
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("coupling.damping = 2"), std::string::npos) << e.what();
  }
}

// A trim's camber scale multiplies every station's camber: test2's stations are at 0.125, so
// the scale may reach 0.3 / 0.125 = 2.4 (exact in binary: 0.125 is a power of two) and no
// further; past it the run is refused at its start, and a trim applied mid-run likewise,
// naming the field, its value, the limit and the station that sets it.
TEST(Case, ACamberScaleOverTheCamberLimitIsRefused) {
  Case c = small_test2(3, 5);
  c.trims = {SailTrim{0.0, 0.0, 2.4}};
  EXPECT_TRUE(c.validate().ok()) << c.validate().message();
  c.trims[0].camber_scale = 2.5;
  const std::string expected =
      "trim.sails[0].camber_scale = 2.5, violated constraint: trim.sails[0].camber_scale <= 2.4 "
      "(sails[0].plan.stations[0].camber_ratio = 0.125; scaled it is 31.25 % of the chord, over the 30 % "
      "camber "
      "limit)";
  try {
    Runner r(c);
    FAIL() << "a run with 31.25 % camber started";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
  c.trims[0].camber_scale = 1.0;
  Runner r(c);
  try {
    r.apply_trim({SailTrim{0.0, 0.0, 2.5}}, c.attitude, c.wind);
    FAIL() << "a trim to 31.25 % camber was applied";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

// The off-body flow survey (aero.flow_survey_every_steps, aero/flow_survey.h) in a run:
// taken at every N-th step and at the step that ends the budget, handed on in the
// snapshot, none when off; on the default sloop (aero-only, its own grids) the slot between
// the genoa's leech and the main gives lines seeded there as well as the upstream rake's.
TEST(AeroOnly, FlowSurveyAtEveryNthStepAndTheLastInTheSnapshot) {
  Case c = example_project("default-sloop.json").analysis;
  c.kind = AnalysisKind::kAero;
  c.coupling.max_steps = 7;
  c.aero.force_tolerance = 1e-12;  // the whole budget
  c.aero.flow_survey_every_steps = 3;
  c.aero.flow_survey_seeds_per_height = 4;
  Runner r(c);
  std::vector<int> surveyed;  // the survey's step after each step (0: none yet)
  r.run([&](const StepRecord&, const Runner& run) {
    const Snapshot s = run.snapshot();
    surveyed.push_back(s.flow_survey ? s.flow_survey->step : 0);
    return CallbackResult::kContinue;
  });
  EXPECT_EQ(surveyed, (std::vector<int>{0, 0, 3, 3, 3, 6, 7}));
  const Snapshot last = r.snapshot();
  ASSERT_TRUE(last.flow_survey);
  int slot = 0, upstream = 0;
  for (const aero::FlowLine& l : last.flow_survey->lines) (l.seed == "slot" ? slot : upstream) += 1;
  std::printf(
      "default sloop survey at step 7: %d upstream + %d slot lines, %lld points evaluated in %.3f s\n",
      upstream, slot, last.flow_survey->points_evaluated, last.flow_survey->wall_time_s);
  EXPECT_EQ(upstream, 12) << "4 seeds at each of 3 heights";
  EXPECT_GE(slot, 1) << "the genoa's leech lies within a chord of the main";
  c.aero.flow_survey_every_steps = 0;
  c.coupling.max_steps = 2;
  Runner off(c);
  off.run();
  EXPECT_FALSE(off.snapshot().flow_survey);
}

}  // namespace
}  // namespace telltale::coupling
