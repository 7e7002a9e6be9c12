// SPDX-License-Identifier: GPL-3.0-or-later
// Smoothness of the best trims across AWA (vpp/best_trim.h): each AWA starts from its
// neighbour's optimum, with a first simplex a tenth of each range wide, so that the
// table's trims move little from one AWA to the next unless the drive gains by it. The
// default sloop on the coarse grid of coarse_sloop.h (12 x 5 panels per sail), four
// AWAs 30..60 deg at 8 m/s, with a heeling-moment limit that binds from 40 deg. Minutes:
// labelled heavy (tests/vpp/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "coarse_sloop.h"
#include "coupling/runner.h"
#include "io/project.h"
#include "vpp/best_trim.h"

namespace telltale::vpp {
namespace {

using test::coarse_sloop;

// The limit: 40 kN m, below the unlimited optimum's heeling moment from 30 deg AWA at 8 m/s
// on this grid (best_trim_table_heavy_test.cpp: 71 kN m at 40 deg unlimited), so it binds over most
// of the range and the trims must move towards de-powering as the AWA rises.
TEST(BestTrimSmooth, TrimsMoveSmoothlyAndDepowerAsTheHeelLimitIsReached) {
  BestTrimOptions o;
  o.awa_deg = {30.0, 40.0, 50.0, 60.0};
  o.aws_mps = {8.0};
  o.heeling_moment_limit_Nm = 4.0e4;
  o.max_evaluations = 20;
  const BestTrimTable t = best_trim_table(coarse_sloop(), o);
  ASSERT_EQ(t.rows.size(), 4u);
  const BestTrimBounds& b = o.bounds;
  for (const auto& r : t.rows) {
    std::printf("AWA %2.0f: %-24s %2d runs  M_h/limit %.4f  drive %6.1f N  reef %.3f", r.awa_deg,
                r.status.c_str(), r.evaluations, r.heeling_moment_Nm / o.heeling_moment_limit_Nm, r.drive_N,
                r.reef);
    for (size_t k = 0; k < r.trims.size(); ++k)
      std::printf("  %s %.2f/%.2f/%.3f", t.sail_names[k].c_str(), r.trims[k].sheeting_delta_deg,
                  r.trims[k].twist_delta_deg, r.trims[k].camber_scale);
    std::printf("\n");
    // Never over the limit (the feasibility step's guarantee; the row is the run it
    // checked) unless no trim within the bounds reaches it: then "infeasible".
    if (r.status != "infeasible") {
      EXPECT_LE(r.heeling_moment_Nm, o.heeling_moment_limit_Nm) << r.awa_deg;
    }
  }
  // 30..50 deg can be trimmed within the limit (de-powered as far as the bounds allow,
  // the rig heels less than 40 kN m there).
  for (size_t i = 0; i < 3; ++i) EXPECT_NE(t.rows[i].status, "infeasible") << t.rows[i].awa_deg;
  // Physically sensible and smooth: as the AWA rises and the limit binds, every sail is
  // eased (sheeting up), twisted (twist up) and flattened (flat down), and the reef does
  // not shake out. Monotone within a tenth of each range: the first simplex at a
  // warm-started AWA, below which 20 runs do not resolve the optimum.
  for (size_t i = 1; i < t.rows.size(); ++i) {
    const auto &a = t.rows[i - 1], &c = t.rows[i];
    for (size_t k = 0; k < c.trims.size(); ++k) {
      EXPECT_GE(c.trims[k].sheeting_delta_deg,
                a.trims[k].sheeting_delta_deg - 0.1 * (b.sheeting_max_deg - b.sheeting_min_deg))
          << t.sail_names[k] << " sheeting, AWA " << c.awa_deg;
      EXPECT_GE(c.trims[k].twist_delta_deg,
                a.trims[k].twist_delta_deg - 0.1 * (b.twist_max_deg - b.twist_min_deg))
          << t.sail_names[k] << " twist, AWA " << c.awa_deg;
      EXPECT_LE(c.trims[k].camber_scale, a.trims[k].camber_scale + 0.1 * (b.flat_max - b.flat_min))
          << t.sail_names[k] << " flat, AWA " << c.awa_deg;
    }
    EXPECT_LE(c.reef, a.reef + 0.1 * (b.reef_max - b.reef_min)) << "reef, AWA " << c.awa_deg;
  }
  // The limit binds at 40 and 50 deg: the rows sit on it, within the feasibility step's
  // band (0.5 %) or COBYLA's own constraint tolerance (0.1 %) below it.
  for (size_t i = 1; i < 3; ++i)
    EXPECT_GT(t.rows[i].heeling_moment_Nm, (1.0 - 5e-3) * o.heeling_moment_limit_Nm) << t.rows[i].awa_deg;
}

}  // namespace
}  // namespace telltale::vpp
