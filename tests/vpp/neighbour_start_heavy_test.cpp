// SPDX-License-Identifier: GPL-3.0-or-later
// The neighbour start (vpp.awa_start "neighbour", the default) with the heel limit binding
// (docs/vpp.md §5.1c): the VPP example on the coarse grid, AWS 8 m/s, the boat's own limit,
// no reef, 24 runs per AWA, 20-30 deg. Its COBYLA once eased the main and sheeted the genoa
// in until the genoa's leech lay on the main (0.0055 panels off it) and the continued run
// diverged at 30 deg (step 819); the table now refuses such a trim unrun (the sails within
// aero.wake_standoff_fraction of a panel of each other) and completes, and each sail's
// sheeting and twist rise with the AWA. 28 s of CPU (12 s with the runs at 1e-3): heavy
// (tests/vpp/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "coarse_sloop.h"
#include "vpp/best_trim.h"
#include "vpp/project_vpp.h"

namespace telltale::vpp {
namespace {

TEST(BestTrimNeighbourStart, TheHeelLimitedTableFrom20To30DegCompletes) {
  io::LoadedProject lp = test::coarse_sloop_vpp();
  lp.project.analysis.aero.threads = 1;  // as bench/vpp_best_trim_table.sh (--threads 1): its numbers
  const auto v = read_project_vpp(lp.project);
  ASSERT_TRUE(v.has_value());
  BestTrimOptions o = best_trim_options(*v);
  o.awa_deg = {20.0, 25.0, 30.0};
  o.aws_mps = {8.0};
  o.reef_sail = -1;
  o.max_evaluations = 24;
  ASSERT_EQ(o.awa_start, AwaStart::kNeighbour);
  BestTrimTable t;
  ASSERT_NO_THROW(t = best_trim_table(lp.project.analysis, o));
  ASSERT_EQ(t.rows.size(), 3u);
  for (const auto& r : t.rows) {
    std::printf("AWA %.0f: %s, drive %.1f N, M_h %.0f N m (limit %.0f)\n", r.awa_deg, r.status.c_str(),
                r.drive_N, r.heeling_moment_Nm, o.heeling_moment_limit_Nm);
    // Every row is a trim that ran (none refused) and is within the limit: the row is the
    // very run the feasibility step checked, so no tolerance (docs/vpp.md §5).
    EXPECT_NE(r.status, "infeasible");
    EXPECT_NE(r.status, "infeasible:sails_touch");
    EXPECT_LE(r.heeling_moment_Nm, o.heeling_moment_limit_Nm);
  }
  // At the limit the drive grows with the AWA (the force turns forward): 1173, 1613 and
  // 2066 N measured; each step of 5 deg adds over 25 %, far above the runs' path noise
  // (0.05 % at vpp.run_force_tolerance_rel 2e-4, 1-2 % at 1e-3: docs/vpp.md §5.1c).
  EXPECT_GT(t.rows[1].drive_N, 1.2 * t.rows[0].drive_N);
  EXPECT_GT(t.rows[2].drive_N, 1.2 * t.rows[1].drive_N);
  // As the limit is reached each sail is eased and twisted more with the AWA, never less:
  // the genoa's twist stepped back at 30 deg (-2.8 -> -3.9 deg) while the runs stopped at a
  // force change of 1e-3, whose path noise hid the drive's dependence on it (docs/vpp.md
  // §5.1c). Allowed back: COBYLA's final trust radius, xtol_rel of the range (0.24 deg of
  // sheeting, 0.32 deg of twist), below which it does not place a trim.
  const auto& b = o.bounds;
  for (size_t i = 1; i < t.rows.size(); ++i)
    for (size_t k = 0; k < t.sail_names.size(); ++k) {
      const auto &a = t.rows[i - 1].trims[k], &c = t.rows[i].trims[k];
      const std::string at = t.sail_names[k] + ", AWA " + std::to_string(t.rows[i].awa_deg);
      EXPECT_GE(c.sheeting_delta_deg,
                a.sheeting_delta_deg - o.xtol_rel * (b.sheeting_max_deg - b.sheeting_min_deg))
          << "sheeting, " << at;
      EXPECT_GE(c.twist_delta_deg, a.twist_delta_deg - o.xtol_rel * (b.twist_max_deg - b.twist_min_deg))
          << "twist, " << at;
    }
}

}  // namespace
}  // namespace telltale::vpp
