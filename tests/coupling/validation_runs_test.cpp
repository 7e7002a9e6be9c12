// SPDX-License-Identifier: GPL-3.0-or-later
// Full-length runs of the example projects (label "heavy"): validation A3 and the default sloop.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupling/metrics.h"
#include "coupling/runner.h"
#include "geometry/stripes.h"
#include "test_cases.h"

namespace telltale::coupling {
namespace {

using testing::example_project;

// validation A3 (paper Test 2) from resources/examples/test2-trapezoid.json.
TEST(Test2, RelaxationRaisesThrustAndSideForceAsThePaperReports) {
  Runner r(example_project("test2-trapezoid.json").analysis);
  const RunSummary s = r.run();
  EXPECT_EQ(s.termination, Termination::kConverged) << s.message;
  ASSERT_GE(s.steps, s.relaxation_start_step);
  ASSERT_GE(static_cast<int>(s.history.size()), s.relaxation_start_step) << s.history.size();
  const RelaxationEffect e = relaxation_effect(s);
  std::printf("Test 2: thrust %.2f -> %.2f N (%+.2f%%), side %.2f -> %.2f N (%+.2f%%), converged %d steps after "
              "relaxation; max strain first relaxation step %.5f, peak %.5f, final %.5f (overshoot %.1f%%)\n",
              e.thrust_before_N, e.thrust_after_N, e.thrust_change_percent, e.side_before_N, e.side_after_N,
              e.side_change_percent, e.steps_to_converge_after_relaxation, e.strain_first_relaxation_step,
              e.strain_peak, e.strain_final, e.strain_overshoot_percent);
  // validation A3 / issue 5: thrust up about 3% (1.5-4.5%), side force about 10% (6-14%).
  EXPECT_GE(e.thrust_change_percent, 1.5);
  EXPECT_LE(e.thrust_change_percent, 4.5);
  EXPECT_GE(e.side_change_percent, 6.0);
  EXPECT_LE(e.side_change_percent, 14.0);
  // Issue 5: shape and forces converge within 15 steps after relaxation starts.
  EXPECT_GE(e.steps_to_converge_after_relaxation, 1);
  EXPECT_LE(e.steps_to_converge_after_relaxation, 15);
  // The mid-height stripe: camber grows and the draft moves forward (paper Figure 10).
  const Snapshot snap = r.snapshot();
  const auto mould = geometry::analyse_stripe(snap.sails[0].mould_aero, 0.5);
  const auto flying = geometry::analyse_stripe(snap.sails[0].flying_aero, 0.5);
  std::printf("Test 2 mid-height stripe: camber %.2f%% -> %.2f%%, draft %.1f%% -> %.1f%%\n", mould.camber_percent,
              flying.camber_percent, mould.draft_percent, flying.draft_percent);
  EXPECT_GT(flying.camber_percent, mould.camber_percent);
  EXPECT_LT(flying.draft_percent, mould.draft_percent);
}

// The default example: two sails, twisted flow, fibres and battens.
TEST(DefaultSloop, ConvergesWithoutNanAndTheGenoaWakePassesTheMain) {
  Runner r(example_project("default-sloop.json").analysis);
  bool wake_checked = false;
  const RunSummary s = r.run([&](const StepRecord& rec, const Runner& run) {
    if (rec.step + 1 == run.current_case().coupling.relaxation_start_step) {
      // At the last rigid step the genoa's wake must reach past the main's leech (paper:
      // that is why relaxation waits 40 steps).
      const Snapshot snap = run.snapshot();
      double main_leech_x = -1e9, genoa_wake_x = -1e9;
      for (int j = 0; j < snap.sails[0].flying_aero.nj; ++j)
        main_leech_x = std::max(main_leech_x, snap.sails[0].flying_aero.at(snap.sails[0].flying_aero.ni - 1, j).x());
      for (const auto& p : snap.aero->wakes[1].points_gff_m) genoa_wake_x = std::max(genoa_wake_x, p.x());
      EXPECT_GT(genoa_wake_x, main_leech_x + 1.0);
      wake_checked = true;
    }
    return CallbackResult::kContinue;
  });
  EXPECT_TRUE(wake_checked);
  EXPECT_EQ(s.termination, Termination::kConverged) << s.message;
  for (const auto& h : s.history) {
    ASSERT_TRUE(h.total.force_gff_N.allFinite()) << "step " << h.step;
    ASSERT_TRUE(std::isfinite(h.max_deflection_m) && std::isfinite(h.max_strain)) << "step " << h.step;
  }
  const Snapshot snap = r.snapshot();
  for (const auto& st : snap.sails)
    for (const auto& p : st.flying_aero.points_gff_m) ASSERT_TRUE(p.allFinite()) << st.name;
  EXPECT_GT(s.history.back().total.thrust_N, 0.0);  // close-hauled: the rig drives forward
  std::printf("default sloop: %d steps, %s; thrust %.1f N, side %.1f N, max deflection %.3f m\n", s.steps,
              s.message.c_str(), s.history.back().total.thrust_N, s.history.back().total.side_force_N,
              s.history.back().max_deflection_m);
}

}  // namespace
}  // namespace telltale::coupling
