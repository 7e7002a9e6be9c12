// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>

#include "core/validation.h"
#include "geometry/camber.h"

namespace tg = telltale::geometry;

namespace {
// Max of z over a fine sample: location and value (resolution 1e-5 of chord).
std::pair<double, double> sampled_max(const tg::CamberLine& c) {
  double xb = 0, zb = -1;
  for (int k = 0; k <= 100000; ++k) {
    const double x = k / 100000.0;
    if (c.z(x) > zb) {
      zb = c.z(x);
      xb = x;
    }
  }
  return {xb, zb};
}
// Central-difference slope to compare with the analytic one.
double fd_slope(const tg::CamberLine& c, double x) {
  return (c.z(x + 1e-6) - c.z(x - 1e-6)) / 2e-6;
}
}  // namespace

TEST(NacaA08, UnitLineMaxCamberMatchesValidationB1) {
  // validation B1: max camber 0.06794 c at x/c 0.515 per unit Cl_i (rounded to 4-5
  // figures in the source, hence 5e-6 and 5e-4 tolerances).
  EXPECT_NEAR(tg::NacaA08MeanLine::max_camber_per_unit_cl(), 0.06794, 5e-6);
  EXPECT_NEAR(tg::NacaA08MeanLine::max_camber_location(), 0.515, 5e-4);
}

TEST(NacaA08, ScaledToCamberRatioGivesPaperIdealCl) {
  const tg::NacaA08MeanLine line(0.125);
  const auto [x, z] = sampled_max(line);
  EXPECT_NEAR(z, 0.125, 1e-9);   // scaled so that max camber = f/c (sampled at the peak)
  EXPECT_NEAR(x, 0.5153, 1e-4);  // peak location, sampling resolution 1e-5
  // Paper Test 2 / validation A3: f/c 0.125 -> Cl_i 1.841. The paper divides by the
  // rounded 0.0679; the exact 0.067943 gives 1.8398, so 0.1% covers the rounding.
  EXPECT_NEAR(line.ideal_cl(), 1.841, 1.841e-3);
  EXPECT_NEAR(line.z(0.0), 0.0, 1e-15);  // closes at luff and leech exactly
  EXPECT_NEAR(line.z(1.0), 0.0, 1e-15);
}

TEST(NacaA08, SlopeIsDerivativeOfOrdinate) {
  const tg::NacaA08MeanLine line(0.1);
  for (double x : {0.05, 0.3, 0.515, 0.79, 0.81, 0.95})  // both sides of the kink region at a = 0.8
    EXPECT_NEAR(line.slope(x), fd_slope(line, x), 1e-6)
        << "x = " << x;                         // FD error ~h^2 f''' ~1e-9, round-off 1e-10
  EXPECT_TRUE(std::isfinite(line.slope(0.0)));  // log singularity evaluated at 1e-9
  EXPECT_GT(line.slope(0.0), 1.0);
}

TEST(CircularArc, GeometryIsExact) {
  const double f = 0.1;
  const tg::CircularArcCamber arc(f);
  const double R = (0.25 + f * f) / (2 * f);  // sagitta relation, chord 1
  EXPECT_DOUBLE_EQ(arc.radius(), R);
  EXPECT_NEAR(arc.z(0.5), f, 1e-15);  // round-off of sqrt(R^2) - (R - f)
  EXPECT_NEAR(arc.z(0.0), 0.0, 1e-15);
  EXPECT_NEAR(arc.z(1.0), 0.0, 1e-15);
  // Every point lies on the circle centred (0.5, f - R): distance R to 1e-15 (round-off).
  for (double x = 0.0; x <= 1.0; x += 0.05) EXPECT_NEAR(std::hypot(x - 0.5, arc.z(x) - (f - R)), R, 1e-14);
  // End tangent angle = 2 atan(2f) (tangent-chord angle = twice the inscribed angle).
  EXPECT_NEAR(std::atan(arc.slope(0.0)), 2 * std::atan(2 * f), 1e-14);
  EXPECT_NEAR(std::atan(-arc.slope(1.0)), 2 * std::atan(2 * f), 1e-14);
  EXPECT_DOUBLE_EQ(tg::CircularArcCamber(0.0).z(0.3), 0.0);  // flat plate limit
}

TEST(Parabolic, DraftPositionIsHonoured) {
  for (double d : {0.3, 0.4, 0.5, 0.65}) {
    const tg::ParabolicCamber p(0.1, d);
    const auto [x, z] = sampled_max(p);
    EXPECT_NEAR(x, d, 1e-5) << "draft " << d;  // sampling resolution 1e-5
    EXPECT_NEAR(z, 0.1, 1e-12);
    EXPECT_NEAR(p.slope(d), 0.0, 1e-15);                   // C1 join at the draft
    EXPECT_NEAR(p.slope(0.0), 2 * 0.1 / d, 1e-14);         // entry 2f/d
    EXPECT_NEAR(p.slope(1.0), -2 * 0.1 / (1 - d), 1e-14);  // exit -2f/(1-d)
  }
  const tg::ParabolicCamber single(0.1, 0.5);  // d = 0.5 is 4 f x (1 - x)
  EXPECT_NEAR(single.z(0.2), 4 * 0.1 * 0.2 * 0.8, 1e-15);
}

TEST(CamberFactory, RejectsOutOfRangeWithFieldName) {
  try {
    (void)tg::make_camber_line(tg::CamberFamily::kParabolic, 0.1, 0.99);
    FAIL() << "expected ValidationError";
  } catch (const telltale::ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("draft_fraction = 0.99"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)tg::make_camber_line(tg::CamberFamily::kCircularArc, -0.1), telltale::ValidationError);
  EXPECT_THROW((void)tg::make_camber_line(tg::CamberFamily::kNacaA08, NAN), telltale::ValidationError);
  EXPECT_EQ(tg::camber_family_from_string("circular_arc"), tg::CamberFamily::kCircularArc);
  EXPECT_THROW((void)tg::camber_family_from_string("naca"), telltale::ValidationError);
}
