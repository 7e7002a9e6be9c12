// SPDX-License-Identifier: GPL-3.0-or-later
// The best-trim table from the flying shape (vpp/best_trim.h) on the default sloop with a
// coarse aero grid (12 x 5 panels per sail), relaxation from step 20 and two AWAs. What
// is checked is the machinery: the coefficient convention, the heeling-moment limit,
// the optimiser improving on the drawn trim, the continuation, the table as a sail-force
// source. None of these depends on the panel count; the grid-converged table of the
// example's own grids is in docs/vpp.md §5 (bench/vpp_bench.cpp times it).
#include "vpp/best_trim.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "coarse_sloop.h"
#include "core/constants.h"
#include "coupling/runner.h"
#include "io/project.h"

namespace telltale::vpp {
namespace {

using test::coarse_sloop;
using test::small_options;

const BestTrimTable& loose() {
  static const BestTrimTable t = best_trim_table(coarse_sloop(), small_options());
  return t;
}

// Lift is normal to the apparent wind and drag along it, in the horizontal plane (heel 0):
// drive = q S (CL sin b - CD cos b), side = q S (CL cos b + CD sin b). Identities of the
// convention, so to round-off (1e-9 of the force) plus the force's vertical part, none.
void expect_apparent_wind_convention(const BestTrimTable& t, const BestTrimRow& r) {
  const double q = 0.5 * constants::kRhoAir_kgm3 * r.aws_mps * r.aws_mps;
  const double b = r.awa_deg * constants::kDegToRad;
  const double qs = q * t.reference_area_m2;
  const double cd = r.cd_induced + r.cd_viscous;  // the whole drag: the lattice's and the wall shear's
  EXPECT_NEAR(r.drive_N, qs * (r.cl * std::sin(b) - cd * std::cos(b)), 1e-9 * qs) << r.awa_deg;
  EXPECT_NEAR(r.side_N, qs * (r.cl * std::cos(b) + cd * std::sin(b)), 1e-9 * qs) << r.awa_deg;
}

TEST(BestTrim, CoefficientsFollowTheApparentWindConvention) {
  const auto& t = loose();
  ASSERT_EQ(t.rows.size(), 2u);
  for (const auto& r : t.rows) {
    expect_apparent_wind_convention(t, r);
    // The sloop runs with the boundary layer on: its wall shear is a drag of its own, a few
    // per cent of the induced one (docs/boundary-layer.md).
    EXPECT_GT(r.cd_viscous, 0.0);
    EXPECT_LT(r.cd_viscous, r.cd_induced);
    EXPECT_GT(r.drive_N, 0.0);
    // CE between the boom and the masthead of the 14 m main tacked at 1.8 m.
    EXPECT_GT(r.ce_height_m, 1.8);
    EXPECT_LT(r.ce_height_m, 1.8 + 14.0);
    EXPECT_GT(r.evaluations, 7);  // at least COBYLA's first simplex (n + 1 = 8 runs)
  }
}

// The optimum drives at least as hard as the trim the plans were drawn with, run the
// same way (a fresh Runner at the first AWA, 25 deg: the optimiser's first evaluation is
// that same run, and COBYLA returns its best feasible point). Margin: the coupled run's
// convergence, 1e-3 of the force (the fresh run repeats the first evaluation exactly).
TEST(BestTrim, OptimumDrivesAtLeastAsHardAsTheDrawnTrim) {
  coupling::Case c = coarse_sloop();
  c.wind.mode = wind::WindMode::kApparentDirect;
  c.wind.apparent_speed_mps = 8.0;
  c.wind.apparent_angle_deg = 25.0;
  coupling::Runner r(c);
  const auto s = r.run();
  const double drawn = s.history.back().total.thrust_N;
  const double best = loose().rows[0].drive_N;
  std::printf("25 deg AWA, 8 m/s: drawn trim %.1f N, best trim %.1f N (%d evaluations, %d steps)\n", drawn,
              best, loose().rows[0].evaluations, loose().rows[0].steps);
  EXPECT_GT(best, drawn - 1e-3 * std::abs(drawn));
}

// A limit at 70 % of the unlimited optimum's heeling moment binds: the row never exceeds
// it (exactly: the row is the run the feasibility step checked), sits on it within the
// feasibility step's band (0.5 % of the limit, five times the runs' 1e-3 force
// convergence) when the step ran, drives less than the unlimited optimum, and has
// de-powered (flatter, more twist or reefed). 30 runs: the first simplex (8) leaves the
// start far over the limit; COBYLA needs about as many again to walk back towards it, and
// may end a hair over it (1 % here), which the feasibility step then removes.
TEST(BestTrim, HeelingMomentLimitBindsAndDepowers) {
  BestTrimOptions o = small_options();
  o.awa_deg = {40.0};
  o.max_evaluations = 30;
  o.heeling_moment_limit_Nm = 0.7 * loose().rows[1].heeling_moment_Nm;
  const BestTrimTable t = best_trim_table(coarse_sloop(), o);
  ASSERT_EQ(t.rows.size(), 1u);
  const auto& r = t.rows[0];
  const auto& u = loose().rows[1];
  EXPECT_NE(r.status, "infeasible");
  EXPECT_LE(r.heeling_moment_Nm, o.heeling_moment_limit_Nm);
  if (r.status.find("+depowered") != std::string::npos) {
    EXPECT_GE(r.heeling_moment_Nm, o.heeling_moment_limit_Nm * (1.0 - 5e-3)) << r.status;
  }
  EXPECT_LT(r.drive_N, u.drive_N);
  double depower = 0.0, power = 0.0;  // flat and reef down, twist up: de-powering
  for (size_t k = 0; k < r.trims.size(); ++k) {
    depower += (u.trims[k].camber_scale - r.trims[k].camber_scale) +
               (r.trims[k].twist_delta_deg - u.trims[k].twist_delta_deg) / 10.0;
    power += 1.0;
  }
  depower += u.reef - r.reef;
  std::printf(
      "limit %.0f N m (%s, %d runs): M_h %.0f N m, drive %.1f N (unlimited %.1f), reef %.3f, flats %.3f "
      "%.3f, twists %.2f %.2f\n",
      o.heeling_moment_limit_Nm, r.status.c_str(), r.evaluations, r.heeling_moment_Nm, r.drive_N, u.drive_N,
      r.reef, r.trims[0].camber_scale, r.trims[1].camber_scale, r.trims[0].twist_delta_deg,
      r.trims[1].twist_delta_deg);
  EXPECT_GT(depower, 0.0) << "over " << power << " sails";
}

// As a sail-force source the table returns its own rows at their apparent wind (the
// monotone cubic passes through its nodes; heel 0, so the heeled-plane AWA is the AWA).
TEST(BestTrim, TableAsSailForceSourceReturnsItsRows) {
  const SailTable st = to_sail_table(loose());
  for (const auto& r : loose().rows) {
    // A boat at rest in a true wind equal to the apparent one.
    const OperatingPoint op{r.aws_mps, r.awa_deg * constants::kDegToRad, 0.0, 0.0};
    const SailCoefficients c = st.coefficients(op, SailTrim{});
    EXPECT_NEAR(c.cl, r.cl, 1e-12);
    EXPECT_NEAR(c.cd_induced, r.cd_induced, 1e-12);
    EXPECT_NEAR(c.ce_height_m, r.ce_height_m, 1e-12);
    EXPECT_DOUBLE_EQ(c.area_m2, loose().reference_area_m2);
  }
  const io::CsvTable orc = orc_coefficients_csv(loose());
  EXPECT_EQ(orc.header.size(), 2u + 3u * 2u + 4u);  // aws, awa, per sail cl, cd parasitic, cd induced; ORC
  EXPECT_EQ(orc.rows.size(), 2u);
}

// Written and read back (best_trim.csv, 10 significant digits: 1e-9 relative), the table
// gives the same coefficients; two files merge by wind speed.
TEST(BestTrim, TheCsvReadsBackAsTheSameSailForceSource) {
  const auto dir = std::filesystem::path(TELLTALE_BINARY_DIR) / "scratch" / "best_trim_csv";
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  write_best_trim(dir / "a", loose());
  BestTrimTable faster = loose();
  for (auto& r : faster.rows) r.aws_mps = 12.0;
  write_best_trim(dir / "b", faster);
  const SailTable st = read_best_trim_tables({dir / "b" / "best_trim.csv", dir / "a" / "best_trim.csv"});
  for (const auto& r : loose().rows) {
    const OperatingPoint op{r.aws_mps, r.awa_deg * constants::kDegToRad, 0.0, 0.0};
    const SailCoefficients c = st.coefficients(op, SailTrim{});
    EXPECT_NEAR(c.cl, r.cl, 1e-9 * std::abs(r.cl));
    EXPECT_NEAR(c.cd_induced, r.cd_induced, 1e-9 * std::abs(r.cd_induced));
    EXPECT_NEAR(c.area_m2, loose().reference_area_m2, 1e-9 * loose().reference_area_m2);
  }
  EXPECT_THROW(read_best_trim_tables({dir / "a" / "orc_coefficients.csv"}), ValidationError);
}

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
    expect_apparent_wind_convention(t, r);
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

}  // namespace
}  // namespace telltale::vpp
