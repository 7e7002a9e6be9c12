// SPDX-License-Identifier: GPL-3.0-or-later
// The reef search (vpp.reef_search "luff") under a heeling-moment limit that binds: a
// golden section over whole trim optimisations, 60-90 coupled runs, a minute or more of
// CPU. Heavy (tests/aero/CMakeLists.txt gives the label's reasoning): the release suite runs
// it, the sanitizer pass does not; the slack-limit case and the refusals stay in test_vpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coarse_sloop.h"
#include "coupling/runner.h"
#include "vpp/best_trim.h"

namespace telltale::vpp {
namespace {

using test::coarse_sloop;
using test::small_options;

// A limit below what the unreefed sail can reach fully de-powered (85 % of the moment of
// every sail eased to its sheeting and twist bounds and flattened to flat_min, run from the
// mould at 40 deg): no trim of the unreefed rig is feasible, so the search must reef
// (luff factor < 1, within its bounds), and the row respects the limit exactly (it is the
// run that was checked). 9 runs per reef and a bracket of 0.25: the test checks the
// search's logic, not a converged optimum. Over the luff factors' range of 0.4 that is the
// unreefed point, the golden section's two first points and one narrowing step (4 reefs,
// each a trim optimisation of its own Runner; a bracket of 0.15 took 6, 70 runs, 7 minutes
// at load 11); the narrowing itself is golden_max's, to 1e-6 (equilibrium_test.cpp). The
// table's runs at the case's own convergence, 1e-3 (test::at_the_cases_tolerance; 1.6 x
// fewer steps than 2e-4), as the fully de-powered run that sets the limit: the limit is
// 15 % below what the unreefed rig can reach, far beyond the 1-2 % by which two paths to a
// trim differ at 1e-3, and the row within it is the very run that was checked.
TEST(BestTrim, ReefSearchReefsUnderALowLimitAndRespectsIt) {
  BestTrimOptions o = test::at_the_cases_tolerance(small_options(), coarse_sloop());
  o.awa_deg = {40.0};
  o.max_evaluations = 9;
  o.reef_search = ReefSearch::kLuff;
  o.reef_luff_tolerance = 0.25;
  coupling::Case c = coarse_sloop();
  c.wind.mode = wind::WindMode::kApparentDirect;
  c.wind.apparent_speed_mps = 8.0;
  c.wind.apparent_angle_deg = 40.0;
  c.trims.assign(c.sails.size(),
                 coupling::SailTrim{o.bounds.sheeting_max_deg, o.bounds.twist_max_deg, o.bounds.flat_min});
  coupling::Runner depowered(c);
  const coupling::RunSummary depowered_run = depowered.run();  // kept: history is its member
  const auto& rec = depowered_run.history.back();
  const double m_depowered =
      std::abs(rec.total.moment_gff_Nm.x()) + std::abs(rec.total.force_gff_N.y()) * o.clr_depth_m;
  o.heeling_moment_limit_Nm = 0.85 * m_depowered;
  const BestTrimTable t = best_trim_table(coarse_sloop(), o);
  ASSERT_EQ(t.rows.size(), 1u);
  const auto& r = t.rows[0];
  std::printf(
      "reef search, limit %.0f N m (fully de-powered unreefed: %.0f): %s, reef %.3f, M_h %.0f, drive %.1f N, "
      "%d reefs, %d runs, %d steps, %.1f s wall\n",
      o.heeling_moment_limit_Nm, m_depowered, r.status.c_str(), r.reef, r.heeling_moment_Nm, r.drive_N,
      r.reef_evaluations, r.evaluations, r.steps, r.wall_s);
  EXPECT_NE(r.status, "infeasible");
  EXPECT_LT(r.reef, 1.0);
  EXPECT_GE(r.reef, o.bounds.reef_min);
  EXPECT_LE(r.heeling_moment_Nm, o.heeling_moment_limit_Nm);
  EXPECT_GE(r.reef_evaluations, 3);  // the unreefed point and the golden section's two (and its step)
}

}  // namespace
}  // namespace telltale::vpp
