// SPDX-License-Identifier: GPL-3.0-or-later
// Steady equilibrium of the example boat with the ORC sails.
#include "vpp/equilibrium.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.h"
#include "vpp/detail/roots.h"
#include "vpp/orc_sails.h"
#include "wind/wind.h"
#include "yd40.h"

namespace telltale::vpp {
namespace {

constexpr double kDeg = constants::kDegToRad;

struct Yd40Solver {
  Boat boat = test::yd40();
  Resistance hull{boat};
  RightingMoment righting{boat};
  OrcSailModel sails{boat.rig};
  EquilibriumSolver solver{hull, righting, sails};
};

TEST(Roots, BrentAndGoldenOnAnalyticFunctions) {
  // cos x = x has its root at 0.7390851332151607 (Dottie number); x (2 - x) peaks at 1.
  auto f = [](double x) { return std::cos(x) - x; };
  const RootResult r = brent_root(f, 0.0, 1.0, f(0.0), f(1.0), 1e-14);
  EXPECT_TRUE(r.bracketed);
  EXPECT_NEAR(r.x, 0.7390851332151607, 1e-13);
  EXPECT_LT(r.evaluations, 20);  // superlinear: bisection alone would need 47
  EXPECT_FALSE(brent_root(f, 0.0, 0.5, f(0.0), f(0.5), 1e-12).bracketed);
  // A maximum is located to ~sqrt(machine epsilon) only (f = 1 - (x-1)^2 is flat there):
  // bracket 1e-6, tolerance 1e-6.
  const MaxResult m = golden_max([](double x) { return x * (2.0 - x); }, 0.0, 3.0, 1e-6);
  EXPECT_NEAR(m.x, 1.0, 1e-6);
}

TEST(Equilibrium, UpwindPointBalancesForceAndMoment) {
  const Yd40Solver s;
  const Equilibrium e = s.solver.solve(wind::knots_to_mps(12.0), 45.0 * kDeg, SailTrim{});
  ASSERT_TRUE(e.converged()) << e.reason;
  // The brief's tolerance: residuals below 1e-6 N and 1e-6 N m (Brent to 1e-12 m/s and
  // 1e-13 rad leaves ~1e-9 of either).
  EXPECT_LT(std::abs(e.force_residual_N), 1e-6);
  EXPECT_LT(std::abs(e.moment_residual_Nm), 1e-6);
  // Independent re-evaluation of both balances at the returned state.
  const SailForces f =
      sail_forces(s.sails, {wind::knots_to_mps(12.0), 45.0 * kDeg, e.boat_speed_mps, e.heel_rad}, SailTrim{},
                  0.45 * s.boat.total_draught_m(), 1.225, s.boat.rig.windage_cda_m2);
  const double r = s.hull.at(e.boat_speed_mps, e.heel_rad, f.heeling_N).total_N();
  EXPECT_LT(std::abs(f.drive_N - r), 1e-6);
  EXPECT_LT(std::abs(f.heeling_moment_Nm - s.righting.at_Nm(e.heel_rad)), 1e-6);
  // Plausibility (not a tolerance on a reference): a 40-ft cruiser-racer makes 5-8 kn
  // at 45 deg in 12 kn with 5-35 deg heel and 2-8 deg leeway.
  EXPECT_GT(wind::mps_to_knots(e.boat_speed_mps), 5.0);
  EXPECT_LT(wind::mps_to_knots(e.boat_speed_mps), 8.0);
  EXPECT_GT(e.heel_rad / kDeg, 5.0);
  EXPECT_LT(e.heel_rad / kDeg, 35.0);
  EXPECT_GT(e.leeway_rad / kDeg, 2.0);
  EXPECT_LT(e.leeway_rad / kDeg, 8.0);
}

TEST(Equilibrium, HeadToWindHasNoDrive) {
  const Yd40Solver s;
  const Equilibrium e = s.solver.solve(wind::knots_to_mps(12.0), 5.0 * kDeg, SailTrim{});
  EXPECT_EQ(e.status, EquilibriumStatus::kNoDrive);
  EXPECT_NE(e.reason.find("drive below resistance"), std::string::npos) << e.reason;
}

TEST(Equilibrium, TenderBoatIsOverpowered) {
  Yd40Solver s;
  Boat tender = s.boat;
  tender.stability.gz_deg_m.clear();
  tender.stability.rm_per_deg_Nm = 20.0;  // a dinghy's stability under a 40-ft rig
  const Resistance hull(tender);
  const RightingMoment rm(tender);
  const EquilibriumSolver solver(hull, rm, s.sails);
  const Equilibrium e = solver.solve(wind::knots_to_mps(20.0), 50.0 * kDeg, SailTrim{});
  EXPECT_EQ(e.status, EquilibriumStatus::kOverpowered);
  EXPECT_NE(e.reason.find("righting moment"), std::string::npos) << e.reason;
}

}  // namespace
}  // namespace telltale::vpp
