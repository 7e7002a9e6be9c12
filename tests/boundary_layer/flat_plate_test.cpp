// SPDX-License-Identifier: GPL-3.0-or-later
// Flat plates: docs/validation.md C1 (Blasius), C3 (transition), C4 (turbulent) and the
// plate drag, with the two-equation method of boundary_layer/march.h.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "boundary_layer/march.h"
#include "plates.h"

namespace telltale::boundary_layer {
namespace {

using test::re_x;

Options laminar_only() {
  Options o;
  o.n_crit = 20.0;  // no transition below Re_x ~ 1e7: the plate stays laminar
  return o;
}

// docs/validation.md C1. The laminar closures (Drela & Giles 1987) are fits of the
// Falkner-Skan family: at the Blasius profile they give H = 2.5904 (exact 2.5911), so the
// method's similar solution is within 0.05 % of Blasius, and the march is second order
// (trapezoidal). 0.3 % is the acceptance: three times tighter than the ~1 % published for
// the method, with room for the fits; measured 0.004-0.03 %.
TEST(FlatPlateC1, BlasiusThicknessesShapeAndFriction) {
  const test::Line l = test::flat_plate(201, 3e5);
  const Result r = march(l.s_m, l.ue_mps, laminar_only());
  for (int i : {20, 100, 200}) {
    const Station& st = r.stations[i];
    const double root = std::sqrt(re_x(st.s_m));
    std::printf(
        "C1 Re_x %.3g: theta %.5f (0.664115) delta* %.5f (1.72079) H %.4f (2.5911) Cf %.5f (0.66412)\n",
        re_x(st.s_m), st.theta_m * root / st.s_m, st.delta_star_m * root / st.s_m, st.h, st.cf * root);
    EXPECT_NEAR(st.theta_m * root / st.s_m, 0.664115, 3e-3 * 0.664115);
    EXPECT_NEAR(st.delta_star_m * root / st.s_m, 1.72079, 3e-3 * 1.72079);
    EXPECT_NEAR(st.h, 2.5911, 3e-3 * 2.5911);
    EXPECT_NEAR(st.cf * root, 0.66412, 3e-3 * 0.66412);
    EXPECT_EQ(st.state, FlowState::kLaminar);
  }
}

// docs/validation.md C1: one-side plate drag C_F = 2 theta_L / L = 1.32823 / sqrt(Re_L),
// on a coarse 61-station plate (a sail's chordwise resolution). Same 0.3 % reason as above;
// measured 0.01 %.
TEST(FlatPlateC1, LaminarPlateDrag) {
  const double re_l = 1e5;
  const test::Line l = test::flat_plate(61, re_l);
  const Result r = march(l.s_m, l.ue_mps, laminar_only());
  const double cf_total = 2.0 * r.stations.back().theta_m / l.s_m.back();
  std::printf("C1 laminar C_F sqrt(Re_L) %.5f (1.32823)\n", cf_total * std::sqrt(re_l));
  EXPECT_NEAR(cf_total * std::sqrt(re_l), 1.32823, 3e-3 * 1.32823);
}

// docs/validation.md C3, e^N envelope with N_crit = 9: the band Re_x,tr 2.8e6-3.0e6 is the
// reference itself (XFoil's envelope on a flat plate); Re_theta,tr must be the Blasius
// value there, 0.664 sqrt(Re_x,tr), to 0.3 % (C1's reason). Measured Re_x,tr 2.90e6.
TEST(FlatPlateC3, EnvelopeTransitionAtNcrit9) {
  const test::Line l = test::flat_plate(401, 5e6);
  const Result r = march(l.s_m, l.ue_mps);
  ASSERT_TRUE(r.transition_s_m.has_value()) << r.message;
  EXPECT_FALSE(r.transition_forced);
  const double re_tr = re_x(*r.transition_s_m);
  std::printf("C3 e^N: Re_x,tr %.4g (2.8e6-3.0e6), Re_theta,tr %.1f (~1108)\n", re_tr,
              0.664115 * std::sqrt(re_tr));
  EXPECT_GE(re_tr, 2.8e6);
  EXPECT_LE(re_tr, 3.0e6);
  for (const Station& st : r.stations) {
    if (st.s_m < *r.transition_s_m) {
      EXPECT_EQ(st.state, FlowState::kLaminar);
      EXPECT_LT(st.n_amp, 9.0);
    } else {
      EXPECT_EQ(st.state, FlowState::kTurbulent);
    }
  }
}

// docs/validation.md C3, Michel: Re_x,tr = 2.52e6 where 0.664 sqrt(Re_x) = 2.9 Re_x^0.4
// (exact for the Blasius layer). The march's Re_theta is within 0.03 % of Blasius, which
// moves Re_x,tr by 0.3 %; 1 % is the acceptance. Measured 2.520e6.
TEST(FlatPlateC3, MichelTransition) {
  Options o;
  o.transition = TransitionModel::kMichel;
  const test::Line l = test::flat_plate(401, 5e6);
  const Result r = march(l.s_m, l.ue_mps, o);
  ASSERT_TRUE(r.transition_s_m.has_value()) << r.message;
  std::printf("C3 Michel: Re_x,tr %.4g (2.52e6)\n", re_x(*r.transition_s_m));
  EXPECT_NEAR(re_x(*r.transition_s_m), 2.52e6, 0.01 * 2.52e6);
}

// Forced transition (a trip) lands where it is put, ahead of free transition.
TEST(FlatPlateC3, ForcedTransitionAtTheTrip) {
  Options o;
  const test::Line l = test::flat_plate(101, 5e6);
  o.forced_transition_s_m = 0.3 * l.s_m.back();  // Re_x 1.5e6, ahead of the free 2.9e6
  const Result r = march(l.s_m, l.ue_mps, o);
  ASSERT_TRUE(r.transition_s_m.has_value());
  EXPECT_TRUE(r.transition_forced);
  EXPECT_DOUBLE_EQ(*r.transition_s_m, *o.forced_transition_s_m);
}

// docs/validation.md C4: local cf of a layer tripped at the leading edge. The reference
// formulas differ among themselves by 0.5 % at Re_x 1e6 and 9 % at 1e7 (the 1/5 power law
// is at the end of its range there); the Swafford profile fit used for cf (Drela & Giles
// 1987) is 2 % below Karman-Schoenherr at the same Re_theta. Acceptance 7 % from each
// formula; measured -5.6 % / -6.1 % at 1e6 and +4.7 % / -3.9 % at 1e7.
TEST(FlatPlateC4, TurbulentLocalFriction) {
  Options o;
  o.forced_transition_s_m = 0.0;
  const test::Line l = test::flat_plate(301, 1e7);
  const Result r = march(l.s_m, l.ue_mps, o);
  for (int i : {30, 300}) {
    const Station& st = r.stations[i];
    const double rx = re_x(st.s_m);
    const double power = 0.0592 * std::pow(rx, -0.2), white = 0.455 / std::pow(std::log(0.06 * rx), 2);
    std::printf("C4 Re_x %.3g: cf %.5f (0.0592 Re^-0.2 %.5f, White %.5f) H %.3f\n", rx, st.cf, power, white,
                st.h);
    EXPECT_NEAR(st.cf, power, 0.07 * power);
    EXPECT_NEAR(st.cf, white, 0.07 * white);
    EXPECT_EQ(st.state, FlowState::kTurbulent);
  }
}

// Turbulent plate drag, one side, C_F = 2 theta_L / L against White's
// C_F = 0.523 / ln^2(0.06 Re_L) (the integral of C4's local law). 3 % is the acceptance
// asked of the method for drag; measured -1.0 % (1e6) and -1.2 % (1e7). For the record:
// Prandtl's 0.074 Re_L^-0.2 is 8 % above this method at 1e6, 1 % at 1e7.
TEST(FlatPlateC4, TurbulentPlateDrag) {
  for (double re_l : {1e6, 1e7}) {
    Options o;
    o.forced_transition_s_m = 0.0;
    const test::Line l = test::flat_plate(301, re_l);
    const Result r = march(l.s_m, l.ue_mps, o);
    const double cf_total = 2.0 * r.stations.back().theta_m / l.s_m.back();
    const double white = 0.523 / std::pow(std::log(0.06 * re_l), 2);
    std::printf("C4 drag Re_L %.0e: C_F %.5f (White %.5f, 0.074 Re^-0.2 %.5f)\n", re_l, cf_total, white,
                0.074 * std::pow(re_l, -0.2));
    EXPECT_NEAR(cf_total, white, 0.03 * white);
  }
}

}  // namespace
}  // namespace telltale::boundary_layer
