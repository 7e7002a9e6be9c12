// SPDX-License-Identifier: GPL-3.0-or-later
// Thin-aerofoil zero-lift angle of a section against the closed forms (docs/validation.md B1).
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.h"
#include "core/validation.h"
#include "geometry/camber.h"
#include "geometry/section_theory.h"

namespace tg = telltale::geometry;
using telltale::Vec3;
constexpr double kDeg = telltale::constants::kDegToRad;
constexpr double kPi = telltale::constants::kPi;

namespace {
// n + 1 points of z(x) at full-cosine x (dense at both ends, where the weight and the
// a=0.8 line's log slope sit), placed in a tilted plane: chord along `e`, offset along `n`.
std::vector<Vec3> section(const tg::CamberLine& line, int n, double chord, const Vec3& e, const Vec3& nrm) {
  std::vector<Vec3> pts;
  const Vec3 origin(1.0, -2.0, 3.0);
  for (int k = 0; k <= n; ++k) {
    const double x = 0.5 * (1.0 - std::cos(kPi * k / n));
    pts.push_back(origin + chord * (x * e + line.z(x) * nrm));
  }
  return pts;
}
const Vec3 kE = Vec3(std::cos(0.3), std::sin(0.3), 0.0);
const Vec3 kN = Vec3(-std::sin(0.3), std::cos(0.3), 0.0);
}  // namespace

TEST(ThinAerofoil, ParabolicArcZeroLiftAngleIsMinusTwoF) {
  // 4 f x (1 - x) has dz/dx = 4 f cos(theta): alpha_L0 = -(4f/pi) * pi/2 = -2f exactly.
  // Piecewise-linear segments err by O(1/n^2): 1e-5 relative at n = 2000 (measured 4e-7).
  for (double f : {0.05, 0.1, 0.125}) {
    const tg::ParabolicCamber line(f, 0.5);
    const double a = tg::thin_aerofoil_zero_lift_angle_deg(section(line, 2000, 3.5, kE, kN));
    EXPECT_NEAR(a, -2.0 * f / kDeg, 1e-5 * 2.0 * f / kDeg) << "f/c = " << f;
  }
}

TEST(ThinAerofoil, NacaA08MeanLineMatchesTheTabulatedZeroLiftAngle) {
  // docs/validation.md B1: alpha_L0 = -7.5793 deg per unit design Cl, quoted to 5 digits.
  // The log-singular slope at the luff converges slowest; 4000 cosine points give
  // 5e-6 relative, inside the 1e-4 rounding of the quoted value.
  const tg::NacaA08MeanLine line(0.125);
  const double a = tg::thin_aerofoil_zero_lift_angle_deg(section(line, 4000, 3.5, kE, kN));
  EXPECT_NEAR(a, -7.5793 * line.ideal_cl(), 1e-4 * 7.5793 * line.ideal_cl());
}

TEST(ThinAerofoil, EqualPanelGridRowsConvergeToTheTabulatedValue) {
  // The Test 2 aero grid has 30 equal chordwise panels; docs/validation-a3.md applies the
  // formula to its rows. Equal panels leave the log-singular luff slope unresolved: the
  // bias must fall as the panels are refined (measured 1.05 % at 30 panels), and it is
  // the same for a mould row and a flying row, so it cancels in the changes the note reads.
  const tg::NacaA08MeanLine line(0.125);
  const double exact = -7.5793 * line.ideal_cl();
  double previous = 1.0;
  for (int n : {30, 60, 120, 240}) {
    std::vector<Vec3> pts;
    for (int k = 0; k <= n; ++k)
      pts.push_back(Vec3(static_cast<double>(k) / n, line.z(static_cast<double>(k) / n), 0.0));
    const double err = std::abs(tg::thin_aerofoil_zero_lift_angle_deg(pts) / exact - 1.0);
    EXPECT_LT(err, previous) << n << " panels";
    if (n == 30) {
      EXPECT_LT(err, 0.015);  // the figure docs/validation-a3.md quotes (1 %)
    }
    previous = err;
  }
}

TEST(ThinAerofoil, SignFollowsTheCamberNotTheTack) {
  const tg::ParabolicCamber line(0.1, 0.5);
  const double port = tg::thin_aerofoil_zero_lift_angle_deg(section(line, 200, 2.0, kE, kN));
  const double starboard = tg::thin_aerofoil_zero_lift_angle_deg(section(line, 200, 2.0, kE, -kN));
  EXPECT_LT(port, 0.0);
  EXPECT_NEAR(port, starboard, 1e-12);
  // A flat plate has no zero-lift angle.
  std::vector<Vec3> flat{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  EXPECT_EQ(tg::thin_aerofoil_zero_lift_angle_deg(flat), 0.0);
}

TEST(ThinAerofoil, BadSectionsNameTheProblem) {
  try {
    tg::thin_aerofoil_zero_lift_angle_deg({Vec3(0, 0, 0), Vec3(1, 0, 0)});
    FAIL() << "two points accepted";
  } catch (const telltale::ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 points"), std::string::npos) << e.what();
  }
  try {
    tg::thin_aerofoil_zero_lift_angle_deg(
        {Vec3(0, 0, 0), Vec3(0.6, 0.1, 0), Vec3(0.4, 0.1, 0), Vec3(1, 0, 0)});
    FAIL() << "backwards point accepted";
  } catch (const telltale::ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("section point 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(tg::thin_aerofoil_zero_lift_angle_deg({Vec3(1, 0, 0), Vec3(1.5, 0.1, 0), Vec3(1, 0, 0)}),
               telltale::ValidationError);
}
