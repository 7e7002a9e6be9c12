// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.h"
#include "wind/wind.h"

namespace tw = telltale::wind;
using telltale::Vec3;
constexpr double kDeg = telltale::constants::kDegToRad;

namespace {
tw::WindSpec true_wind(double vt, double gamma, double vb) {
  tw::WindSpec w;
  w.mode = tw::WindMode::kTrueWind;
  w.true_wind_speed_mps = vt;
  w.true_wind_angle_deg = gamma;
  w.boat_speed_mps = vb;
  return w;
}
}  // namespace

TEST(Wind, ZeroBoatSpeedGivesBetaEqualGamma) {
  // docs/theory.md §1 with V_B = 0: V_A = V_W, so beta = gamma at every height.
  const auto f = tw::make_onset_flow(true_wind(6, 35, 0));
  for (double z : {0.5, 5.0, 10.0, 30.0}) EXPECT_NEAR(f->apparent_angle_deg(z), 35.0, 1e-12);
}

TEST(Wind, HeadWindAndPortTackDirections) {
  // gamma = 0: a head wind blows along +X (from ahead); the boat speed adds along +X.
  const auto head = tw::make_onset_flow(true_wind(5, 0, 2));
  EXPECT_NEAR((head->apparent_velocity_gff_mps(10) - Vec3(7, 0, 0)).norm(), 0.0, 1e-12);
  const auto port = tw::make_onset_flow(true_wind(5, 90, 0));  // beam wind, port tack
  EXPECT_NEAR((port->apparent_velocity_gff_mps(10) - Vec3(0, 5, 0)).norm(), 0.0, 1e-12);
}

TEST(Wind, TwistedFlowBetaGrowsWithHeight) {
  tw::WindSpec w = true_wind(6, 40, 3);  // power law 1/7 by default
  const auto f = tw::make_onset_flow(w);
  double prev = -1;
  for (double z : {0.5, 2.0, 5.0, 10.0, 20.0}) {
    EXPECT_GT(f->apparent_angle_deg(z), prev) << "z = " << z;
    prev = f->apparent_angle_deg(z);
  }
  // At H_W: tan beta = V_T sin g / (V_T cos g + V_B) (vector sum, docs/theory.md §1).
  const double beta = std::atan2(6 * std::sin(40 * kDeg), 6 * std::cos(40 * kDeg) + 3) / kDeg;
  EXPECT_NEAR(f->apparent_angle_deg(10), beta, 1e-12);
  EXPECT_NEAR(beta, 26.92, 0.005);  // by hand: atan(3.8567 / (4.5963 + 3)) = 26.92 deg, 4 figures
}

TEST(Wind, GradientLaws) {
  tw::WindGradient g;  // power 1/7
  EXPECT_NEAR(g.factor(10, 10), 1.0, 1e-15);
  EXPECT_NEAR(g.factor(20, 10), std::pow(2.0, 1.0 / 7.0), 1e-15);
  EXPECT_TRUE(std::isfinite(g.factor(0.0, 10)));  // z <= 0 clamped to 1 mm
  EXPECT_GT(g.factor(-3.0, 10), 0.0);
  g.kind = tw::GradientKind::kLogLaw;
  g.roughness_z0_m = 1e-3;
  EXPECT_NEAR(g.factor(1.0, 10), std::log(1e3) / std::log(1e4), 1e-15);  // ln(z/z0)/ln(H/z0)
  EXPECT_EQ(g.factor(0.0, 10), 0.0);  // at and below z0 held at zero, never negative
  g.kind = tw::GradientKind::kTable;
  g.table = {{2.0, 0.5}, {10.0, 1.0}, {20.0, 1.2}};
  EXPECT_NEAR(g.factor(6.0, 10), 0.75, 1e-15);  // linear between 2 and 10 m
  EXPECT_EQ(g.factor(0.5, 10), 0.5);            // held below the table
  EXPECT_EQ(g.factor(50.0, 10), 1.2);           // held above
  g.kind = tw::GradientKind::kUniform;
  EXPECT_EQ(g.factor(0.0, 10), 1.0);
}

TEST(Wind, TotalHeadMakesUndisturbedCpZeroAtEveryHeight) {
  const auto f = tw::make_onset_flow(true_wind(8, 30, 3));
  const double vr = tw::reference_speed_mps(*f, 8.0);  // e.g. centre-of-effort height
  for (double z : {0.2, 4.0, 8.0, 16.0}) {
    const double va = f->apparent_speed_mps(z);
    // docs/theory.md §1: Cp = 1 - (V/V_R)^2 - H(z) with V = V_A(z) in undisturbed flow.
    EXPECT_NEAR(1 - va * va / (vr * vr) - tw::total_head_H(*f, z, vr), 0.0, 1e-14);
  }
  EXPECT_NEAR(tw::total_head_H(*f, 8.0, vr), 0.0, 1e-14);
  EXPECT_LT(tw::total_head_H(*f, 16.0, vr), 0.0);  // faster aloft than at the reference
  EXPECT_THROW((void)tw::total_head_H(*f, 1.0, 0.0), telltale::ValidationError);
}

TEST(Wind, ApparentDirectIsUniform) {
  tw::WindSpec w;
  w.mode = tw::WindMode::kApparentDirect;
  w.apparent_angle_deg = 25;  // validation A3
  w.apparent_speed_mps = 10;
  const auto f = tw::make_onset_flow(w);
  for (double z : {1.0, 11.0}) {
    EXPECT_NEAR(f->apparent_angle_deg(z), 25.0, 1e-12);
    EXPECT_NEAR(f->apparent_speed_mps(z), 10.0, 1e-12);
  }
}

TEST(Wind, UnitsAndValidation) {
  EXPECT_NEAR(tw::knots_to_mps(10), 5.144444444, 1e-9);  // 1 kn = 1852 m / 3600 s
  EXPECT_NEAR(tw::mps_to_knots(tw::knots_to_mps(7.3)), 7.3, 1e-12);
  tw::WindSpec w = true_wind(-1, 40, 3);
  w.gradient.kind = tw::GradientKind::kTable;
  w.gradient.table = {{5, 1.0}, {3, 1.1}};
  const std::string m = w.validate().message();
  EXPECT_NE(m.find("wind.true_wind_speed_mps = -1 m/s, violated constraint: 0 m/s <="), std::string::npos)
      << m;
  EXPECT_NE(m.find("wind.gradient.table[1].z_m"), std::string::npos) << m;
  EXPECT_THROW((void)tw::make_onset_flow(w), telltale::ValidationError);
  EXPECT_THROW((void)tw::gradient_kind_from_string("cubic"), telltale::ValidationError);
  EXPECT_NE(true_wind(0, 40, 0).validate().message().find("no apparent wind"), std::string::npos);
}
