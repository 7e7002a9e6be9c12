// SPDX-License-Identifier: GPL-3.0-or-later
// ORC 2013 sail model and the best-trim table source (docs/vpp.md §1).
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.h"
#include "vpp/orc_sails.h"
#include "vpp/sail_table.h"
#include "yd40.h"

namespace telltale::vpp {
namespace {

constexpr double kDeg = constants::kDegToRad;

TEST(ApparentWind, FollowsTheTheoryConvention) {
  // docs/theory.md §1: V_A = V_T (cos g, sin g) + V_B (1, 0). Beam reach, TWS 10, V 5:
  // AWA atan2(10, 5), AWS sqrt(125); with 30 deg heel the athwartships part is 10 cos 30.
  const ApparentWind a = apparent_wind(10.0, 90.0 * kDeg, 5.0, 0.0);
  EXPECT_NEAR(a.angle_rad, std::atan2(10.0, 5.0), 1e-15);
  EXPECT_NEAR(a.speed_mps, std::sqrt(125.0), 1e-14);
  const ApparentWind h = apparent_wind(10.0, 90.0 * kDeg, 5.0, 30.0 * kDeg);
  EXPECT_NEAR(h.angle_rad, std::atan2(10.0 * std::cos(30.0 * kDeg), 5.0), 1e-15);
  // Head wind: AWA 0, AWS = TWS + V.
  EXPECT_NEAR(apparent_wind(6.0, 0.0, 3.0, 0.0).speed_mps, 9.0, 1e-15);
}

TEST(OrcSails, TablesAreReproducedAtTheirNodes) {
  // PCHIP interpolates: at each tabulated AWA the table value comes back to rounding.
  Rig rig = test::yd40().rig;
  const OrcSailModel high(rig);
  EXPECT_NEAR(high.main_cl(28.0), 1.427, 1e-15);
  EXPECT_NEAR(high.main_cd(90.0), 0.383, 1e-15);
  EXPECT_NEAR(high.jib_cl(27.0), 1.500, 1e-15);
  EXPECT_NEAR(high.jib_cd(50.0), 0.250, 1e-15);
  rig.high_curves = false;
  const OrcSailModel low(rig);
  EXPECT_NEAR(low.main_cl(12.0), 1.164, 1e-15);
  EXPECT_NEAR(low.main_cd(0.0), 0.043, 1e-15);
  EXPECT_NEAR(low.jib_cl(15.0), 1.000, 1e-15);
  // Shape-preserving: between the main's 12 and 28 deg nodes CL stays in [1.250, 1.427].
  for (double a = 12.0; a <= 28.0; a += 0.5) {
    EXPECT_GE(high.main_cl(a), 1.250 - 1e-15);
    EXPECT_LE(high.main_cl(a), 1.427 + 1e-15);
  }
}

TEST(OrcSails, Formulas) {
  // docs/vpp.md §1, evaluated by hand: exact arithmetic, so rounding tolerances.
  EXPECT_NEAR(OrcSailModel::effective_span_factor(0.2, 1.0, 1.35), 1.095625, 1e-15);
  EXPECT_NEAR(OrcSailModel::twist_factor(1.0, 0.8), 1.0, 1e-15);
  EXPECT_NEAR(OrcSailModel::twist_factor(0.5, 0.8), 1.0 - 0.1015 - 0.0451, 1e-15);
  EXPECT_NEAR(OrcSailModel::phi_up_rad(30.0 * kDeg), 10.0 * kDeg, 1e-15);
  EXPECT_NEAR(OrcSailModel::phi_up_rad(15.0 * kDeg), 2.5 * kDeg, 1e-15);
}

TEST(OrcSails, InducedDragAndDepowering) {
  const Boat b = test::yd40();
  const OrcSailModel orc(b.rig);
  const OperatingPoint op{6.0, 40.0 * kDeg, 3.0, 0.0};
  const SailCoefficients full = orc.coefficients(op, SailTrim{1.0, 1.0});
  const SailCoefficients flat = orc.coefficients(op, SailTrim{0.7, 1.0});
  // Induced term CL^2 A / (pi heff^2), heff = rig height x span factor (masthead: the
  // main head, 1.2 + 1.5 + 14.5 m).
  const double heff = (1.2 + 1.5 + 14.5) * OrcSailModel::effective_span_factor(0.2, 1.0, 1.35);
  EXPECT_NEAR(full.cd_induced, full.cl * full.cl * full.area_m2 / (constants::kPi * heff * heff), 1e-15);
  EXPECT_NEAR(full.area_m2, 42.6 + 46.8, 1e-12);
  // Flat scales CL and the induced drag by flat^2; the parasitic drag is unchanged.
  EXPECT_NEAR(flat.cl, 0.7 * full.cl, 1e-15);
  EXPECT_NEAR(flat.cd_induced, 0.49 * full.cd_induced, 1e-15);
  EXPECT_NEAR(flat.cd_viscous, full.cd_viscous, 1e-15);
  EXPECT_LT(flat.ce_height_m, full.ce_height_m);
  // Reef: the main's area by reef^2.
  EXPECT_NEAR(orc.coefficients(op, SailTrim{1.0, 0.8}).area_m2, 42.6 * 0.64 + 46.8, 1e-12);
}

TEST(OrcSails, DriveAndHeelingForceResolveLiftAndDrag) {
  // Drive = q A (CL sin b - CD cos b), heel = q A (CL cos b + CD sin b); their vector
  // sum must equal q A sqrt(CL^2 + CD^2). Rounding tolerance.
  const Boat b = test::yd40();
  const OrcSailModel orc(b.rig);
  const OperatingPoint op{7.0, 45.0 * kDeg, 3.2, 15.0 * kDeg};
  const SailForces f = sail_forces(orc, op, SailTrim{}, 0.9, 1.225);
  const SailCoefficients& c = f.coefficients;
  const double qa = 0.5 * 1.225 * f.wind.speed_mps * f.wind.speed_mps * c.area_m2;
  EXPECT_NEAR(std::hypot(f.drive_N, f.heeling_N), qa * std::hypot(c.cl, c.cd()), 1e-9);
  EXPECT_NEAR(f.heeling_moment_Nm, f.heeling_N * (c.ce_height_m + 0.9), 1e-9);
  EXPECT_GT(f.drive_N, 0.0);
}

TEST(SailTable, InterpolatesInAngleAndWindSpeed) {
  std::vector<SailTableSlice> slices = {
      {4.0, {{20, 1.0, 0.02, 0.05, 6.0}, {40, 1.4, 0.04, 0.10, 6.5}, {60, 1.2, 0.10, 0.08, 6.2}}},
      {8.0, {{20, 0.8, 0.02, 0.04, 5.5}, {40, 1.2, 0.04, 0.08, 6.0}, {60, 1.0, 0.10, 0.06, 5.8}}}};
  const SailTable table(slices, 80.0);
  // At a node of a slice: the slice's value; half-way between slices: the mean (linear).
  const double twa = std::atan2(1.0, 0.0);  // set V_B so that AWA = 40 deg exactly
  const double v = 4.0 / std::tan(40.0 * kDeg) - 4.0 * std::cos(twa);
  const SailCoefficients at4 = table.coefficients({4.0, twa, v, 0.0}, SailTrim{});
  EXPECT_NEAR(at4.cl, 1.4, 1e-12);
  EXPECT_NEAR(at4.ce_height_m, 6.5, 1e-12);
  const double v6 = 6.0 / std::tan(40.0 * kDeg);
  const SailCoefficients at6 = table.coefficients({6.0, twa, v6, 0.0}, SailTrim{0.5, 1.0});
  EXPECT_NEAR(at6.cl, 0.5 * 1.3, 1e-12);
  EXPECT_NEAR(at6.cd_induced, 0.25 * 0.09, 1e-12);
  EXPECT_NEAR(at6.cd_viscous, 0.04, 1e-12);
  EXPECT_DOUBLE_EQ(at6.area_m2, 80.0);
  slices[1].rows[1].awa_deg = 10.0;  // not increasing
  EXPECT_THROW(SailTable(slices, 80.0), ValidationError);
}

}  // namespace
}  // namespace telltale::vpp
