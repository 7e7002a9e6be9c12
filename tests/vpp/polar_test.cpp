// SPDX-License-Identifier: GPL-3.0-or-later
// The ORC-table polar of the example boat (docs/vpp.md §4 tabulates this output).
#include "vpp/polar.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/constants.h"
#include "io/atomic_file.h"
#include "vpp/orc_sails.h"
#include "yd40.h"

namespace telltale::vpp {
namespace {

const Polar& yd40_polar() {
  static const Polar polar = [] {
    const Boat b = test::yd40();
    return compute_polar(b, OrcSailModel(b.rig));
  }();
  return polar;
}

TEST(Polar, EveryPointBalancedOrMarkedWithItsReason) {
  const Polar& p = yd40_polar();
  const Boat b = test::yd40();
  ASSERT_EQ(p.points.size(), 8u * 13u);
  int found = 0;
  for (const auto& pt : p.points) {
    if (!pt.point.found) {
      EXPECT_FALSE(pt.point.reason.empty()) << pt.tws_kn << " kn " << pt.twa_deg << " deg";
      continue;
    }
    ++found;
    const Equilibrium& e = pt.point.eq;
    // The brief's tolerance on both residuals, at every converged point.
    EXPECT_LT(std::abs(e.force_residual_N), 1e-6) << pt.tws_kn << " " << pt.twa_deg;
    EXPECT_LT(std::abs(e.moment_residual_Nm), 1e-6) << pt.tws_kn << " " << pt.twa_deg;
    // The crew's heel limit holds (plus the bisection's flat step, 1e-3 of flat).
    EXPECT_LE(e.heel_rad, b.stability.max_heel_deg * constants::kDegToRad + 1e-9);
  }
  // From 35 deg true upward every point of this boat has an equilibrium.
  EXPECT_GE(found, 8 * 12);
}

TEST(Polar, UpwindFiguresOfAFortyFootCruiserRacer) {
  // Sanity against known figures (not a reference): a 40-ft cruiser-racer sails upwind
  // at about 6-7 kn in 12-16 kn TWS, tacking through 80-100 deg; the bounds are wider
  // than that (5.5-7.8 kn, 35-50 deg) because the rig and GZ of the example are assumed.
  // VMG grows with TWS and saturates.
  const Polar& p = yd40_polar();
  std::printf(
      "| TWS (kn) | beat TWA (deg) | beat speed (kn) | VMG (kn) | heel (deg) |\n|---|---|---|---|---|\n");
  double previous_vmg = 0.0;
  for (const auto& v : p.vmg) {
    ASSERT_TRUE(v.found) << v.tws_kn;
    std::printf("| %.0f | %.1f | %.2f | %.2f | %.1f |\n", v.tws_kn, v.twa_deg, v.boat_speed_kn, v.vmg_kn,
                v.heel_deg);
    EXPECT_GE(v.vmg_kn, previous_vmg - 0.05);  // 0.05 kn: the TWA search's 0.1 deg bracket
    previous_vmg = v.vmg_kn;
    if (v.tws_kn >= 12.0 && v.tws_kn <= 16.0) {
      EXPECT_GT(v.boat_speed_kn, 5.5);
      EXPECT_LT(v.boat_speed_kn, 7.8);
      EXPECT_GT(v.twa_deg, 35.0);
      EXPECT_LT(v.twa_deg, 50.0);
    }
  }
}

TEST(Polar, WritesCsvAtomically) {
  const auto dir = std::filesystem::path(TELLTALE_BINARY_DIR) / ("vpp_polar_csv_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_polar(dir, yd40_polar());
  const std::string polar = io::read_file(dir / "polar.csv");
  const std::string vmg = io::read_file(dir / "vmg.csv");
  EXPECT_EQ(polar.rfind("tws_kn,twa_deg,status,boat_speed_kn", 0), 0u);
  EXPECT_EQ(vmg.rfind("tws_kn,status,twa_deg,boat_speed_kn,vmg_kn", 0), 0u);
  // header + one line per point
  EXPECT_EQ(std::count(polar.begin(), polar.end(), '\n'), 1 + 8 * 13);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace telltale::vpp
