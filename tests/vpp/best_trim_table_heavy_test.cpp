// SPDX-License-Identifier: GPL-3.0-or-later
// The best-trim table from the flying shape (vpp/best_trim.h) on the default sloop with a
// coarse aero grid (12 x 5 panels per sail), relaxation from step 20 and two AWAs, and what
// is checked on it: the machinery (the coefficient convention, the optimiser improving on
// the drawn trim, the table as a sail-force source and as a CSV file, the heeling-moment
// limit that binds). None of these depends on the panel count; the grid-converged table of
// the example's own grids is in docs/vpp.md §5 (bench/vpp_bench.cpp times it).
//
// One table, computed once, for all of them: ctest runs each TEST as its own process, so
// five tests of this one table computed it five times (2.5 minutes of the release suite).
// Each property is checked by its own function, under a SCOPED_TRACE that names it, with
// its own messages. Half a minute or more: heavy (tests/vpp/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "apparent_wind_convention.h"
#include "coarse_sloop.h"
#include "core/constants.h"
#include "coupling/runner.h"
#include "io/project.h"
#include "vpp/best_trim.h"
#include "vpp/detail/trim_evaluator.h"

namespace telltale::vpp {
namespace {

using test::coarse_sloop;
using test::small_options;

void expect_coefficients_follow_the_apparent_wind_convention(const BestTrimTable& t) {
  ASSERT_EQ(t.rows.size(), 2u);
  for (const auto& r : t.rows) {
    test::expect_apparent_wind_convention(t, r);
    // The sloop runs with the boundary layer on: its wall shear is a drag of its own, a few
    // per cent of the induced one (docs/boundary-layer.md).
    EXPECT_GT(r.cd_viscous, 0.0) << r.awa_deg;
    EXPECT_LT(r.cd_viscous, r.cd_induced) << r.awa_deg;
    EXPECT_GT(r.drive_N, 0.0) << r.awa_deg;
    // CE between the boom and the masthead of the 14 m main tacked at 1.8 m.
    EXPECT_GT(r.ce_height_m, 1.8) << r.awa_deg;
    EXPECT_LT(r.ce_height_m, 1.8 + 14.0) << r.awa_deg;
    EXPECT_GT(r.evaluations, 7) << r.awa_deg;  // at least COBYLA's first simplex (n + 1 = 8 runs)
  }
}

// The optimum drives at least as hard as the trim the plans were drawn with, run the
// same way (a fresh Runner at the first AWA, 25 deg, at the case's own run convergence as
// the table's runs here: the optimiser's first evaluation is that very run, and COBYLA
// returns its best feasible point). No margin: the fresh run repeats the first evaluation
// step for step, so the same drive to the last bit (printed).
void expect_optimum_drives_at_least_as_hard_as_the_drawn_trim(const BestTrimTable& t) {
  coupling::Case c = coarse_sloop();
  c.wind.mode = wind::WindMode::kApparentDirect;
  c.wind.apparent_speed_mps = 8.0;
  c.wind.apparent_angle_deg = 25.0;
  coupling::Runner r(c);
  const auto s = r.run();
  const double drawn = s.history.back().total.thrust_N;
  const double best = t.rows[0].drive_N;
  std::printf("25 deg AWA, 8 m/s: drawn trim %.1f N, best trim %.1f N (%+.3e N; %d evaluations, %d steps)\n",
              drawn, best, best - drawn, t.rows[0].evaluations, t.rows[0].steps);
  EXPECT_GE(best, drawn);
}

// As a sail-force source the table returns its own rows at their apparent wind (the
// monotone cubic passes through its nodes; heel 0, so the heeled-plane AWA is the AWA).
void expect_table_as_sail_force_source_returns_its_rows(const BestTrimTable& t) {
  const SailTable st = to_sail_table(t);
  for (const auto& r : t.rows) {
    // A boat at rest in a true wind equal to the apparent one.
    const OperatingPoint op{r.aws_mps, r.awa_deg * constants::kDegToRad, 0.0, 0.0};
    const SailCoefficients c = st.coefficients(op, SailTrim{});
    EXPECT_NEAR(c.cl, r.cl, 1e-12) << r.awa_deg;
    EXPECT_NEAR(c.cd_induced, r.cd_induced, 1e-12) << r.awa_deg;
    EXPECT_NEAR(c.ce_height_m, r.ce_height_m, 1e-12) << r.awa_deg;
    EXPECT_DOUBLE_EQ(c.area_m2, t.reference_area_m2) << r.awa_deg;
  }
  const io::CsvTable orc = orc_coefficients_csv(t);
  EXPECT_EQ(orc.header.size(), 2u + 3u * 2u + 4u);  // aws, awa, per sail cl, cd parasitic, cd induced; ORC
  EXPECT_EQ(orc.rows.size(), 2u);
}

// Written and read back (best_trim.csv, 10 significant digits: 1e-9 relative), the table
// gives the same coefficients; two files merge by wind speed.
void expect_the_csv_reads_back_as_the_same_sail_force_source(const BestTrimTable& t) {
  const auto dir = std::filesystem::path(TELLTALE_BINARY_DIR) / "scratch" / "best_trim_csv";
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  write_best_trim(dir / "a", t);
  BestTrimTable faster = t;
  for (auto& r : faster.rows) r.aws_mps = 12.0;
  write_best_trim(dir / "b", faster);
  const SailTable st = read_best_trim_tables({dir / "b" / "best_trim.csv", dir / "a" / "best_trim.csv"});
  for (const auto& r : t.rows) {
    const OperatingPoint op{r.aws_mps, r.awa_deg * constants::kDegToRad, 0.0, 0.0};
    const SailCoefficients c = st.coefficients(op, SailTrim{});
    EXPECT_NEAR(c.cl, r.cl, 1e-9 * std::abs(r.cl)) << r.awa_deg;
    EXPECT_NEAR(c.cd_induced, r.cd_induced, 1e-9 * std::abs(r.cd_induced)) << r.awa_deg;
    EXPECT_NEAR(c.area_m2, t.reference_area_m2, 1e-9 * t.reference_area_m2) << r.awa_deg;
  }
  EXPECT_THROW(read_best_trim_tables({dir / "a" / "orc_coefficients.csv"}), ValidationError);
}

// A limit at 70 % of the unlimited optimum's heeling moment (the table's 40 deg row) binds:
// the row never exceeds it (exactly: the row is the run the feasibility step checked), sits
// on it within the feasibility step's band (0.5 % of the limit, five times the runs' 1e-3
// force convergence) when the step ran, drives less than the unlimited optimum, and has
// de-powered (flatter, more twist or reefed). 30 runs: the first simplex (8) leaves the
// start far over the limit; COBYLA needs about as many again to walk back towards it, and
// may end a hair over it (1 % here), which the feasibility step then removes; as COBYLA
// may as well end within the limit, the step is then also run on its own, from the
// unlimited optimum's trim.
void expect_heeling_moment_limit_binds_and_depowers(const BestTrimTable& unlimited) {
  BestTrimOptions o =
      test::at_the_cases_tolerance(small_options(), coarse_sloop());  // as the unlimited table
  o.awa_deg = {40.0};
  o.max_evaluations = 30;
  o.heeling_moment_limit_Nm = 0.7 * unlimited.rows[1].heeling_moment_Nm;
  const BestTrimTable t = best_trim_table(coarse_sloop(), o);
  ASSERT_EQ(t.rows.size(), 1u);
  const auto& r = t.rows[0];
  const auto& u = unlimited.rows[1];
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
  // The feasibility step itself, on every run (COBYLA's row above may end within the limit,
  // and then the step does not run): from the unlimited optimum's trim, 1 / 0.7 = 1.43 x
  // over the limit, it de-powers to a run within the limit and within its band below it.
  detail::Evaluator ev(coarse_sloop(), o);
  TrimOptimizerResult over;
  for (const auto& tr : u.trims)
    over.x.insert(over.x.end(), {tr.sheeting_delta_deg, tr.twist_delta_deg, tr.camber_scale});
  over.x.push_back(u.reef);  // o.reef_sail 0: the force-scaling reef, the last variable
  over.status = TrimOptimizerStatus::kInfeasible;
  const detail::AwaOptimum f = detail::feasible_optimum(ev, over, o, 8.0, 40.0);
  std::printf("feasibility step from the unlimited optimum: %s, %d runs, M_h / limit %.4f\n",
              f.row.status.c_str(), f.row.evaluations, f.row.heeling_moment_Nm / o.heeling_moment_limit_Nm);
  EXPECT_EQ(f.row.status, "infeasible+depowered");
  EXPECT_LE(f.row.heeling_moment_Nm, o.heeling_moment_limit_Nm);
  EXPECT_GE(f.row.heeling_moment_Nm, o.heeling_moment_limit_Nm * (1.0 - detail::kFeasibilityBand));
}

// The table's runs at the case's own convergence, 1e-3 (test::at_the_cases_tolerance, 1.6 x
// fewer steps than vpp.run_force_tolerance_rel's 2e-4): the convention's identities, the
// source and the CSV hold for any row to round-off; the drawn trim's fresh run (at the
// case's own) is then the first evaluation itself; and the limit's row is the run the
// feasibility step checked, its band 0.5 % five times 1e-3, the limit 30 % below the
// unlimited moment and the drive's fall far above the 1-2 % path noise of 1e-3 (printed).
TEST(BestTrim, TheTwoAwaTableAsASourceAsACsvAndUnderAHeelLimit) {
  const BestTrimTable t =
      best_trim_table(coarse_sloop(), test::at_the_cases_tolerance(small_options(), coarse_sloop()));
  ASSERT_EQ(t.rows.size(), 2u);
  {
    SCOPED_TRACE("the coefficients follow the apparent-wind convention");
    expect_coefficients_follow_the_apparent_wind_convention(t);
  }
  {
    SCOPED_TRACE("the optimum drives at least as hard as the drawn trim");
    expect_optimum_drives_at_least_as_hard_as_the_drawn_trim(t);
  }
  {
    SCOPED_TRACE("the table as a sail-force source returns its rows");
    expect_table_as_sail_force_source_returns_its_rows(t);
  }
  {
    SCOPED_TRACE("the CSV reads back as the same sail-force source");
    expect_the_csv_reads_back_as_the_same_sail_force_source(t);
  }
  {
    SCOPED_TRACE("a heeling-moment limit at 70 % of the 40 deg row's binds and de-powers");
    expect_heeling_moment_limit_binds_and_depowers(t);
  }
}

}  // namespace
}  // namespace telltale::vpp
