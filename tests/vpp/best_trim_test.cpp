// SPDX-License-Identifier: GPL-3.0-or-later
// The best-trim table from the flying shape (vpp/best_trim.h) on the default sloop with a
// coarse aero grid (12 x 5 panels per sail), relaxation from step 20: the cheap checks of
// the machinery (a slack limit under the reef search, the boundary layer's drag in the
// table, the options' refusals). The two-AWA table's own properties (the convention, the
// optimum against the drawn trim, the table as a source and as a CSV, a binding limit) are
// checked on one table in best_trim_table_heavy_test.cpp (heavy). None of these depends on
// the panel count; the grid-converged table of the example's own grids is in docs/vpp.md §5
// (bench/vpp_bench.cpp times it).
#include "vpp/best_trim.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <regex>

#include "geometry/camber.h"
#include "vpp/detail/trim_evaluator.h"

#include "apparent_wind_convention.h"
#include "coarse_sloop.h"

namespace telltale::vpp {
namespace {

using test::coarse_sloop;
using test::small_options;

// The reef as a shorter luff searched by the optimiser (reef_search luff). With no limit
// that binds, the unreefed optimisation is the only one run: the row stays at reef 1,
// one reef tried, no more runs than the budget (plus the feasibility step's, none here:
// the limit is slack).
TEST(BestTrim, ReefSearchStaysUnreefedWhenTheLimitIsSlack) {
  BestTrimOptions o = small_options();
  o.awa_deg = {40.0};
  o.max_evaluations = 9;
  o.reef_search = ReefSearch::kLuff;
  const BestTrimTable t = best_trim_table(coarse_sloop(), o);
  ASSERT_EQ(t.rows.size(), 1u);
  const auto& r = t.rows[0];
  std::printf("reef search, slack limit: %s, reef %.3f, %d reefs, %d runs, %d steps, %.1f s wall\n",
              r.status.c_str(), r.reef, r.reef_evaluations, r.evaluations, r.steps, r.wall_s);
  EXPECT_EQ(r.reef, 1.0);
  EXPECT_EQ(r.reef_evaluations, 1);
  EXPECT_LE(r.evaluations, o.max_evaluations);
  EXPECT_LT(r.heeling_moment_Nm, o.heeling_moment_limit_Nm);
}

// The table's runs converge to vpp.run_force_tolerance_rel, not to the case's
// coupling.force_tolerance_rel (docs/vpp.md §5.1c: at 1e-3 a step, two paths to one trim
// left its drive 1-2 % apart): the evaluator's Runner carries the option, and a converged
// continued run's last convergence_window steps each changed the force by less than it.
TEST(BestTrim, TheTablesRunsConvergeToTheirOwnForceTolerance) {
  BestTrimOptions o = small_options();
  o.reef_sail = -1;
  o.run_force_tolerance_rel = 3e-4;
  coupling::Case c = coarse_sloop();
  c.coupling.force_tolerance_rel = 1e-3;  // the case's own, looser
  detail::Evaluator ev(c, o);
  (void)ev.evaluate({0, 0, 1, 0, 0, 1}, 8.0, 40.0);      // from the mould: may end at its step budget
  (void)ev.evaluate({2, 2, 0.9, 2, 2, 0.9}, 8.0, 40.0);  // continued, as the optimiser's runs
  EXPECT_EQ(ev.runner().current_case().coupling.force_tolerance_rel, 3e-4);
  const auto& s = ev.runner().summary();
  ASSERT_EQ(s.termination, Termination::kConverged) << s.message;
  EXPECT_TRUE(ev.carries_shape());  // converged: the next trim continues this flying shape
  const int window = c.coupling.convergence_window;
  ASSERT_GE(static_cast<int>(s.history.size()), window);
  for (int k = 1; k <= window; ++k) EXPECT_LT(s.history[s.history.size() - k].force_change_rel, 3e-4);
}

// A run that began from a converged flying shape and ended at its step budget is not
// carried into the next trim (docs/vpp.md §5.1d: at 10 m/s a backed main's luff crept to
// windward run after run, and every later trim of the AWA inherited the drift, its drive
// 20-60 % low): the next run's membranes restart from the mould, so its first step (aero
// only: relaxation resumes one step later) has no deflection at all, exactly (the nodes are
// the mould's). A run that continued an unconverged one (the relaxation from the mould cut
// short by a small budget) is carried on. Budget: 2 structural steps a run, 8 runs at most
// to converge the drawn trim (it converges in 4 here), then the fully eased trim. That run
// (from a converged shape, ended at its budget) is also a trim with no equilibrium within
// reach (docs/vpp.md §5.1f): counted as a run at its budget, infeasible to the optimiser
// (no drive, at least twice the limit: exact, the rule's own values), its row's forces its own.
TEST(BestTrim, ARunFromAConvergedShapeEndedAtItsBudgetIsNotCarried) {
  BestTrimOptions o = small_options();
  o.reef_sail = -1;
  coupling::Case c = coarse_sloop();
  c.coupling.max_steps = c.coupling.relaxation_start_step + 2;
  detail::Evaluator ev(c, o);
  (void)ev.evaluate({0, 0, 1, 0, 0, 1}, 8.0, 40.0);  // builds the Runner
  ASSERT_EQ(ev.runner().summary().termination, Termination::kStepLimit);
  EXPECT_TRUE(ev.carries_shape()) << "from the mould: carried on";
  for (int k = 1; k <= 8 && ev.runner().summary().termination != Termination::kConverged; ++k)
    (void)ev.evaluate({1e-3 * k, 0, 1, 0, 0, 1}, 8.0, 40.0);  // the same trim, a new cache key
  ASSERT_EQ(ev.runner().summary().termination, Termination::kConverged);
  const int at_budget = ev.runs_at_budget();
  const detail::Evaluation eased = ev.evaluate({8, 12, 0.5, 8, 12, 0.5}, 8.0, 40.0);
  ASSERT_EQ(ev.runner().summary().termination, Termination::kStepLimit);
  EXPECT_FALSE(ev.carries_shape());
  // No equilibrium within reach: the optimiser sees it as infeasible (no drive, at least
  // twice the limit), whatever its drifting forces were; the row keeps them.
  EXPECT_TRUE(eased.no_equilibrium);
  EXPECT_FALSE(eased.converged);
  EXPECT_STREQ(detail::run_end(eased), "step_limit");
  EXPECT_EQ(ev.runs_at_budget(), at_budget + 1);
  EXPECT_EQ(detail::optimiser_drive_N(eased), 0.0);
  EXPECT_GE(detail::optimiser_moment_Nm(eased, o.heeling_moment_limit_Nm), 2.0 * o.heeling_moment_limit_Nm);
  EXPECT_NE(eased.row.drive_N, 0.0) << "the row keeps the run's own forces";
  const size_t first = ev.runner().summary().history.size();  // the next run's first step
  EXPECT_GT(ev.runner().summary().history.back().max_deflection_m, 0.0);
  const detail::Evaluation next = ev.evaluate({2, 2, 0.9, 2, 2, 0.9}, 8.0, 40.0);
  const auto& h = ev.runner().summary().history;
  ASSERT_GT(h.size(), first);
  EXPECT_EQ(h[first].max_deflection_m, 0.0) << "restarted from the mould";
  // From the mould, the relaxation under way again: not a creep, whatever its end.
  EXPECT_FALSE(next.no_equilibrium);
  EXPECT_EQ(detail::optimiser_drive_N(next), next.row.drive_N);
}

// The joint reef search's evaluator (reef_search joint): the main's luff factor is the
// trim's last variable, and a run at a new factor continues the one Runner, the flying
// shape carried onto the reefed mould (coupling::Runner::apply_plans), instead of a new
// Runner from the mould. The continued run has the reefed plan (vpp/reef.h: head at
// tack + 0.8 (head - tack), to round-off), converges (not its step budget) in fewer steps
// than the run from the mould, and its row is the reefed sail's: reef 0.8 and the main's
// own area smaller (C_l on it), the table's reference area the unreefed one.
TEST(BestTrim, TheJointReefEvaluatorContinuesAcrossALuffChange) {
  BestTrimOptions o = small_options();
  o.reef_sail = -1;  // as best_trim_table passes it to the luff searches: no force-scaling reef
  coupling::Case c = coarse_sloop();
  // The options a temporary: the Evaluator keeps its own copy (a reference to this one was
  // gone before the first call: ASan's stack-use-after-scope).
  detail::Evaluator ev(c, test::at_the_cases_tolerance(o, c), nullptr, 0);
  ASSERT_TRUE(ev.has_reef_variable());
  const detail::Evaluation full = ev.evaluate({0, 0, 1, 0, 0, 1, 1.0}, 8.0, 40.0);  // from the mould
  const std::vector<double> main_area_full = ev.areas();
  const detail::Evaluation reefed = ev.evaluate({0, 0, 1, 0, 0, 1, 0.8}, 8.0, 40.0);
  const auto& plan = ev.runner().current_case().sails[0].plan;
  const auto& drawn = c.sails[0].plan;
  const Vec3 head = drawn.tack_gff_m + 0.8 * (drawn.head_point_gff_m() - drawn.tack_gff_m);
  EXPECT_LT((plan.head_point_gff_m() - head).norm(), 1e-9) << "the main's plan is the reefed one";
  const auto& s = ev.runner().summary();
  std::printf("joint evaluator: from the mould %d steps, reefed to 0.8 and continued %d steps (%s)\n",
              full.steps, reefed.steps, to_string(s.termination).c_str());
  EXPECT_EQ(s.termination, Termination::kConverged) << s.message;
  EXPECT_LT(reefed.steps, full.steps);
  EXPECT_EQ(reefed.row.reef, 0.8);
  const std::vector<double> main_area_reefed = ev.areas();
  EXPECT_LT(main_area_reefed[0],
            0.9 * main_area_full[0]);  // the top 80 % of the luff: 2/3 to 4/5 of the area
  EXPECT_NEAR(main_area_reefed[1], main_area_full[1], 1e-12 * main_area_full[1]);  // the genoa's as drawn
  EXPECT_EQ(ev.sail_areas_m2(), main_area_full);  // the table's reference: the unreefed areas
}

// With the boundary layer on (the project's boundary_layer.enabled) the optimiser's runs
// are viscous, the continued ones too (the second AWA is continued runs only): the
// table's C_D splits into the wall shear's part (cd_viscous > 0, each sail's parasitic
// C_d > 0) and the lattice's (cd_induced), and the convention's identities hold with
// their sum, to round-off (1e-9 of the force). Two runs per AWA: the split, not an optimum.
TEST(BestTrim, WithTheBoundaryLayerOnTheViscousDragIsInTheTable) {
  BestTrimOptions o = small_options();
  o.max_evaluations = 2;
  o.reef_sail = -1;
  coupling::Case c = coarse_sloop();
  c.boundary_layer.enabled = true;
  const BestTrimTable t = best_trim_table(c, o);
  ASSERT_EQ(t.rows.size(), 2u);
  for (const auto& r : t.rows) {
    std::printf(
        "boundary layer on, AWA %.0f: CL %.4f, CD induced %.4f, CD viscous %.5f, sails' parasitic %.5f "
        "%.5f\n",
        r.awa_deg, r.cl, r.cd_induced, r.cd_viscous, r.sail_cd_viscous[0], r.sail_cd_viscous[1]);
    EXPECT_GT(r.cd_viscous, 0.0) << r.awa_deg;
    EXPECT_GT(r.cd_induced, 0.0) << r.awa_deg;
    ASSERT_EQ(r.sail_cd_viscous.size(), 2u);
    for (double v : r.sail_cd_viscous) EXPECT_GT(v, 0.0) << r.awa_deg;
    test::expect_apparent_wind_convention(t, r);
  }
  const io::CsvTable orc = orc_coefficients_csv(t);
  EXPECT_EQ(std::get<double>(orc.rows[1][3]), t.rows[1].sail_cd_viscous[0]);  // main_cd_parasitic
}

// The reef search needs a sail to reef and excludes a fixed reef; the messages name the field.
TEST(BestTrim, ReefSearchRefusesAFixedReefOrNoReefedSail) {
  BestTrimOptions o = small_options();
  o.reef_search = ReefSearch::kLuff;
  o.reef_luff = 0.8;
  try {
    best_trim_table(coarse_sloop(), o);
    FAIL() << "accepted a searched and a fixed reef";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("vpp.reef_search"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("vpp.reef_luff = 0.8"), std::string::npos) << e.what();
  }
  o.reef_luff = 1.0;
  o.reef_sail = -1;
  EXPECT_FALSE(o.validate(2).ok());
  o.reef_sail = 0;
  o.reef_luff_tolerance = 0.0;
  EXPECT_FALSE(o.validate(2).ok());
  o.reef_luff_tolerance = 0.05;
  EXPECT_TRUE(o.validate(2).ok());
}

TEST(BestTrim, BadOptionsNameTheField) {
  BestTrimOptions o = small_options();
  o.awa_deg = {20.0, 95.0};
  try {
    best_trim_table(coarse_sloop(), o);
    FAIL() << "accepted an AWA of 95 deg";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("vpp.awa_deg[1]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("95"), std::string::npos) << e.what();
  }
}

// The highest camber scale the optimiser may try (vpp.flat_max) scales the deepest station
// too: over geometry::kMaxCamberRatio it is refused with the options, before any run, by
// the same check as a trim's camber scale (coupling::check_camber_scale). The main's
// deepest station at 25 % camber allows scales up to 0.30 / 0.25 = 1.2.
TEST(BestTrim, AFlatMaxOverTheCamberLimitIsRefusedBeforeAnyRun) {
  coupling::Case c = coarse_sloop();
  auto& stations = c.sails[0].plan.stations;
  size_t deepest = 0;
  for (size_t i = 1; i < stations.size(); ++i)
    if (stations[i].camber_ratio > stations[deepest].camber_ratio) deepest = i;
  stations[deepest].camber_ratio = 0.25;
  ASSERT_TRUE(c.validate().ok()) << c.validate().message();
  for (const auto& s : c.sails[1].plan.stations)  // the genoa stays within the limit at 1.3
    ASSERT_LE(1.3 * s.camber_ratio, geometry::kMaxCamberRatio);
  BestTrimOptions o = small_options();
  o.bounds.flat_max = 1.3;  // 1.3 x 25 % = 32.5 % of the chord, over the 30 % limit
  const Validator v = o.validate(c);
  ASSERT_EQ(v.problems().size(), 1u) << v.message();
  const std::string m = v.problems()[0];
  std::printf("%s\n", m.c_str());
  EXPECT_TRUE(std::regex_search(
      m,
      std::regex(
          "^vpp\\.flat_max = 1\\.3, violated constraint: vpp\\.flat_max <= 1\\.2 \\(sails\\[0\\]\\.plan\\."
          "stations\\[" +
          std::to_string(deepest) +
          "\\]\\.camber_ratio = 0\\.25; scaled it is 32\\.5 % of the chord, over the 30 % camber limit\\)$")))
      << m;
  int progress_calls = 0;
  try {
    best_trim_table(c, o, [&](int, int, const BestTrimRow&) { ++progress_calls; });
    ADD_FAILURE() << "best_trim_table accepted vpp.flat_max = 1.3";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("vpp.flat_max = 1.3"), std::string::npos) << e.what();
  }
  EXPECT_EQ(progress_calls, 0);  // refused before the first AWA's runs
  o.bounds.flat_max = 1.19;      // within the limit (1.19 x 25 % = 29.75 %)
  EXPECT_TRUE(o.validate(c).ok()) << o.validate(c).message();
  EXPECT_TRUE(small_options().validate(c).ok());  // the default, 1.0, never exceeds a valid station
}

}  // namespace
}  // namespace telltale::vpp
