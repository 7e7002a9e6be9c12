// SPDX-License-Identifier: GPL-3.0-or-later
// Stratford's laminar separation criterion (bodies/separation.h) on the circular cylinder's
// potential-flow speed u_e = 2 U sin(theta), whose exact laminar boundary layer separates at
// 104.5 deg (Terrill 1960).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bodies/separation.h"

namespace telltale::bodies {
namespace {

// u_e at theta = pi (k + 1) / samples, k = 0 .. samples - 1: a fine sampling, or the side
// panels' centroids of a section with 2 x samples panels round, the stagnation line on one.
double separation_deg(int samples) {
  std::vector<double> s, u;
  for (int k = 0; k < samples; ++k) {
    const double t = M_PI * (k + 1) / samples;
    s.push_back(t);  // R = 1
    u.push_back(2.0 * std::sin(t));
  }
  const auto at = stratford_laminar_separation(s, u);
  EXPECT_TRUE(at.has_value());
  return at.value_or(0.0) * 180.0 / M_PI;
}

// Stratford's criterion approximates the boundary layer's solution: on the cylinder it
// separates 0.4 deg after the exact 104.5 deg at a fine sampling, so 1 deg is the bound
// there. At a mast's panel sampling the one-sided start of the differences and the
// straight lines between samples move it: 102.75 deg at 16 panels a side (32 round, bound
// 3 deg), 94.6 deg at 8 a side (16 round: printed, not asserted; docs/bodies.md).
TEST(Separation, StratfordOnTheCylinderAgreesWithTerrill) {
  EXPECT_NEAR(separation_deg(4000), 104.5, 1.0);
  EXPECT_NEAR(separation_deg(16), 104.5, 3.0);
  std::printf("Stratford on 2 U sin(theta): %.2f deg (fine), %.2f (16 a side), %.2f (8 a side)\n",
              separation_deg(4000), separation_deg(16), separation_deg(8));
}

// The integral boundary layer (boundary_layer/march.h) marched on a sampled u_e(theta) of a
// cylinder of radius R = 0.1 m (a mast's), the stagnation point implied; the separation
// angle in degrees, its kind in `kind`.
double layer_separation_deg(int samples, double (*ue)(double), std::string* kind = nullptr) {
  constexpr double kR = 0.1;
  std::vector<double> s, u;
  for (int k = 0; k < samples; ++k) {
    const double t = M_PI * (k + 1) / samples;
    s.push_back(kR * t);
    u.push_back(ue(t));
  }
  const LayerSeparation at = boundary_layer_separation(s, u);
  EXPECT_TRUE(at.first_s_m.has_value());
  if (kind != nullptr) *kind = at.first_kind;
  return at.first_s_m.value_or(0.0) / kR * 180.0 / M_PI;
}

constexpr double kU = 8.0;  // m/s: D 0.2 m, Re_D 1.1e5 (subcritical: the layer is laminar)
double potential_ue(double t) {
  return 2.0 * kU * std::sin(t);
}

// Terrill (1960)'s exact laminar separation on u_e = 2 U sin(theta) is 104.5 deg. That is the
// potential-flow speed's: a real subcritical cylinder separates at 80-82 deg (Achenbach 1968:
// 78-80 deg) because its wake lowers the pressure behind it and the measured u_e peaks
// earlier and lower (Hiemenz 1911's measured distribution gives about 80.5 deg, Schlichting,
// Boundary-Layer Theory, the circular cylinder); a layer marched on a panel method's u_e can
// only give the first. Bound: 1.5 deg at 2000 samples, the integral method's closure error
// (Thwaites' method, separating at lambda = -0.09, gives 103.1 deg, 1.4 deg early, as
// docs/bodies.md tabulates; the march's laminar closures are
// Drela's, docs/boundary-layer.md); at 16 samples a side (32 round) the straight lines
// between samples, 5 deg (printed).
TEST(Separation, BoundaryLayerOnTheCylinderAgreesWithTerrill) {
  std::string kind;
  const double fine = layer_separation_deg(2000, potential_ue, &kind);
  EXPECT_EQ(kind, "laminar");
  EXPECT_NEAR(fine, 104.5, 1.5);
  const double s16 = layer_separation_deg(16, potential_ue), s8 = layer_separation_deg(8, potential_ue);
  EXPECT_NEAR(s16, 104.5, 5.0);
  std::printf("boundary layer on 2 U sin(theta): %.2f deg (fine, %s), %.2f (16 a side), %.2f (8 a side)\n",
              fine, kind.c_str(), s16, s8);
}

// Hiemenz (1911)'s measured speed round his cylinder (R 4.875 cm in water at U 19.2 cm/s),
// as Schlichting (Boundary-Layer Theory, the circular cylinder) fits it: u_e = 7.151 x -
// 0.04497 x^3 - 0.000330 x^5 (cm/s, x the arc length in cm), peaking at 71 deg. The laminar
// layer computed on it separates at about 80.5-82 deg (the figures quoted for the methods
// applied to it; the experiment's 81 deg): the separation of a real subcritical cylinder,
// which a panel method's potential-flow speed (the test above) cannot give. Bound 2 deg: the
// spread of those figures and the integral method's closure error.
double hiemenz_ue(double t) {
  const double x_cm = 4.875 * t;  // the arc length; layer_separation_deg's R only scales it
  return std::max(0.0, (7.151 * x_cm - 0.04497 * std::pow(x_cm, 3) - 0.000330 * std::pow(x_cm, 5)) * 1e-2);
}

TEST(Separation, BoundaryLayerOnHiemenzsMeasuredSpeed) {
  std::string kind;
  const double at = layer_separation_deg(2000, hiemenz_ue, &kind);
  std::printf("boundary layer on Hiemenz's measured u_e: %.2f deg (%s)\n", at, kind.c_str());
  EXPECT_EQ(kind, "laminar");
  EXPECT_NEAR(at, 80.5, 1.5);
}

// A speed that only rises never separates; a single sample cannot be judged.
TEST(Separation, StratfordWithoutAnAdversePressureGradient) {
  EXPECT_FALSE(stratford_laminar_separation({0.1, 0.2, 0.3, 0.4}, {1.0, 2.0, 3.0, 4.0}).has_value());
  EXPECT_FALSE(stratford_laminar_separation({0.1}, {1.0}).has_value());
}

}  // namespace
}  // namespace telltale::bodies
