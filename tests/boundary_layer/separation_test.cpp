// SPDX-License-Identifier: GPL-3.0-or-later
// Separation: docs/validation.md C2 (Howarth's retarded flow), a leading-edge laminar
// bubble behind a sharp edge (docs/theory.md §4), and a turbulent trailing-edge
// separation; the march carries on through each in inverse mode and reports no NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "boundary_layer/march.h"
#include "plates.h"

namespace telltale::boundary_layer {
namespace {

void expect_finite(const Result& r) {
  for (const Station& st : r.stations) {
    for (double v :
         {st.ue_bl_mps, st.theta_m, st.delta_star_m, st.h, st.cf, st.re_theta, st.n_amp, st.sqrt_ctau})
      ASSERT_TRUE(std::isfinite(v)) << "s = " << st.s_m;
    EXPECT_GT(st.theta_m + (st.s_m == r.stations.front().s_m ? 1.0 : 0.0), 0.0);
  }
  EXPECT_EQ(r.termination, Termination::kCompleted) << r.message;
}

// docs/validation.md C2: Ue = U0 (1 - x/L), exact separation (Cf = 0) at x/L = 0.120;
// Thwaites gives 0.1231 (+2.6 %). The two-equation method's closures put Cf = 0 at H = 4.03
// (the Falkner-Skan separation profile), so its error is that of a one-parameter profile
// family in a non-similar flow, like Thwaites'. Acceptance: within Thwaites' error of the
// exact value, 0.120 +- 0.003; measured 0.1212 (+1.0 %).
TEST(SeparationC2, HowarthLinearlyRetardedFlow) {
  const double l_m = 1.0;
  const test::Line l = test::line(401, 0.3 * l_m, [&](double s) { return test::kU_mps * (1.0 - s / l_m); });
  Options o;
  o.n_crit = 20.0;  // Howarth's flow is laminar: separation, not transition, is the question
  const Result r = march(l.s_m, l.ue_mps, o);
  ASSERT_TRUE(r.laminar_separation_s_m.has_value()) << r.message;
  std::printf("C2 Howarth: x_sep / L = %.4f (exact 0.120, Thwaites 0.1231)\n",
              *r.laminar_separation_s_m / l_m);
  EXPECT_NEAR(*r.laminar_separation_s_m / l_m, 0.120, 0.003);
  expect_finite(r);
  // Upstream attached and direct; downstream separated with reversed wall shear.
  for (const Station& st : r.stations) {
    if (st.s_m < 0.11) {
      EXPECT_EQ(st.state, FlowState::kLaminar);
      EXPECT_FALSE(st.inverse);
      EXPECT_DOUBLE_EQ(st.ue_bl_mps, st.ue_mps);
    }
    if (st.s_m > 0.13) {
      EXPECT_NE(st.state, FlowState::kLaminar);
      EXPECT_NE(st.state, FlowState::kTurbulent);
      EXPECT_TRUE(st.inverse);
    }
  }
}

// Thin-aerofoil edge velocity over a sharp leading edge off the ideal incidence:
// ue / U = 1 + a sqrt((c - x) / x) (a ~ the incidence off ideal in radians, here about
// 3 deg), regularised over the first 0.1 % of chord (a panel method's first station),
// plus a mild recovery; stations clustered at the edge as a panel method's are.
test::Line leading_edge_peak(double a, int n) {
  const double c = 1.5;
  test::Line l;
  for (int i = 0; i < n; ++i) {
    const double x = c * (1.0 - std::cos(0.5 * constants::kPi * i / (n - 1)));
    l.s_m.push_back(x);
    l.ue_mps.push_back(test::kU_mps * (1.05 + a * std::sqrt((c - x) / (x + 1e-3 * c)) - 0.15 * x / c));
  }
  return l;
}

// docs/theory.md §4, laminar bubble: the layer separates at once behind the edge, the
// separated shear layer transitions (e^N), the turbulent layer reattaches and stays
// attached to the trailing edge (the recovery is mild).
TEST(SeparationBubble, SharpLeadingEdgeBubbleReattaches) {
  const test::Line l = leading_edge_peak(0.05, 121);  // Re_c 1e6
  const Result r = march(l.s_m, l.ue_mps);
  std::printf("bubble: %s\n", r.message.c_str());
  expect_finite(r);
  ASSERT_TRUE(r.laminar_separation_s_m && r.transition_s_m && r.reattachment_s_m) << r.message;
  const double c = l.s_m.back();
  EXPECT_LT(*r.laminar_separation_s_m, 0.005 * c);          // "separates at once"
  EXPECT_GT(*r.transition_s_m, *r.laminar_separation_s_m);  // transition in the shear layer
  EXPECT_GE(*r.reattachment_s_m, *r.transition_s_m);
  EXPECT_LT(*r.reattachment_s_m, 0.05 * c);  // a short bubble (measured 1.2 % of chord)
  EXPECT_FALSE(r.bubble_burst);
  EXPECT_FALSE(r.turbulent_separation_s_m) << r.message;
  bool seen_bubble = false;
  for (const Station& st : r.stations) {
    seen_bubble |= st.state == FlowState::kBubble;
    if (st.s_m > *r.reattachment_s_m) {
      EXPECT_EQ(st.state, FlowState::kTurbulent) << st.s_m;
    }
  }
  EXPECT_TRUE(seen_bubble);
  EXPECT_EQ(r.stations.back().state, FlowState::kTurbulent);
}

// A turbulent layer under a steep adverse gradient near the trailing edge (U_e falls by
// 45 % over the last 30 % of chord) separates; the march reports the separated region and
// finite values to the end.
TEST(SeparationTrailingEdge, TurbulentSeparationIsReportedWithoutNaN) {
  const double c = 1.5;
  const test::Line l = test::line(61, c, [&](double x) {
    const double t = std::max(0.0, x / c - 0.7) / 0.3;
    return test::kU_mps * (1.0 - 0.45 * t);
  });
  Options o;
  o.forced_transition_s_m = 0.05 * c;
  const Result r = march(l.s_m, l.ue_mps, o);
  std::printf("TE separation: %s\n", r.message.c_str());
  expect_finite(r);
  ASSERT_TRUE(r.turbulent_separation_s_m.has_value()) << r.message;
  EXPECT_GT(*r.turbulent_separation_s_m, 0.7 * c);
  EXPECT_EQ(r.stations.back().state, FlowState::kSeparated);
  EXPECT_EQ(r.stations[30].state, FlowState::kTurbulent);
}

// docs/theory.md §4: whatever the edge velocity, the march reports the separated region and
// finite values. A sweep over leading-edge suction (0 to ~11 deg off the ideal incidence),
// recovery, Reynolds number (1e5 to 5e6) and start (sharp edge or stagnation point).
TEST(SeparationSweep, EveryMarchCompletesWithFiniteValues) {
  for (double a : {0.0, 0.03, 0.2})
    for (double recovery : {0.0, 0.4})
      for (double re_c : {1e5, 5e6})
        for (bool stagnation : {false, true}) {
          const double c = 1.0, u = re_c * test::kNu_m2s / c;
          test::Line l;
          for (int i = 0; i < 60; ++i) {
            const double x = c * (1.0 - std::cos(0.5 * constants::kPi * i / 59));
            double v = u * (1.0 + a * std::sqrt((c - x) / (x + 1e-3 * c)) - recovery * x / c);
            if (stagnation) v *= std::min(1.0, x / (0.005 * c));  // ue ~ s near the attachment line
            l.s_m.push_back(x);
            l.ue_mps.push_back(i == 0 && stagnation ? 0.0 : v);
          }
          SCOPED_TRACE(testing::Message() << "a " << a << " recovery " << recovery << " Re_c " << re_c
                                          << " stagnation " << stagnation);
          const Result r = march(l.s_m, l.ue_mps);
          expect_finite(r);
          // The states and the reported locations agree: a separated station has a
          // reported separation upstream of it; a burst bubble separates to the end.
          for (const Station& st : r.stations) {
            if (st.state != FlowState::kSeparated) continue;
            const double first = std::min(r.turbulent_separation_s_m.value_or(1e300),
                                          r.bubble_burst ? r.laminar_separation_s_m.value_or(1e300) : 1e300);
            EXPECT_LE(first, st.s_m) << r.message;
          }
          if (r.bubble_burst) {
            EXPECT_EQ(r.stations.back().state, FlowState::kSeparated) << r.message;
          }
        }
}

TEST(SeparationInput, BadInputNamesTheField) {
  std::vector<double> s{0.0, 0.1, 0.1}, ue{10.0, 10.0, 10.0};
  try {
    march(s, ue);
    FAIL() << "no exception";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("s_m[2] = 0.1"), std::string::npos) << e.what();
  }
  std::vector<double> s2{0.0, 0.1}, ue2{10.0, -1.0};
  EXPECT_THROW(march(s2, ue2), ValidationError);
  Options o;
  o.n_crit = -1.0;
  EXPECT_NE(o.validate().message().find("boundary_layer.n_crit = -1"), std::string::npos);
  EXPECT_TRUE(Options{}.validate().ok());
}

}  // namespace
}  // namespace telltale::boundary_layer
