// SPDX-License-Identifier: GPL-3.0-or-later
// DSYHS regressions and the ITTC-57 line on the YD-40 hull (docs/vpp.md §2-3).
#include "vpp/dsyhs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/constants.h"
#include "vpp/resistance.h"
#include "yd40.h"

namespace telltale::vpp {
namespace {

constexpr double kG = constants::kGravity_ms2;

TEST(Ittc57, LineValues) {
  // Cf = 0.075 / (log10 Re - 2)^2 at round Reynolds numbers: exact in the formula, so
  // the tolerance is a few ulps of the result.
  EXPECT_NEAR(ittc57_cf(1e6), 0.075 / 16.0, 1e-17);
  EXPECT_NEAR(ittc57_cf(1e7), 0.003, 1e-17);
  EXPECT_NEAR(ittc57_cf(1e8), 0.075 / 36.0, 1e-17);
  EXPECT_NEAR(ittc57_cf(1e9), 0.075 / 49.0, 1e-17);
  // The YD-40 hull at 3.47 m/s (Re on 0.7 Lwl, nu 1.19e-6): 2.05e7 -> Cf 2.61e-3.
  const double re = 3.47 * 0.7 * 10.02 / 1.19e-6;
  EXPECT_NEAR(ittc57_cf(re), 0.075 / std::pow(std::log10(re) - 2.0, 2), 1e-17);
  EXPECT_THROW(ittc57_cf(0.0), std::invalid_argument);
}

TEST(Dsyhs2008, Yd40NodeValuesMatchTheSecondSourceAt347mps) {
  // ydeos_hydrodynamics (tests/test_delft.py) gives Rrh = 521.8152569777417 N for the
  // YD-40 at 3.47 m/s with rho 1025 kg/m^3, g 9.80665, linear interpolation in Fn
  // between the same coefficient nodes. Interpolating our node values linearly must
  // reproduce it to rounding (1e-6 N, 2e-9 relative: cbrt / pow and the order of the
  // sums differ): this checks every coefficient used there and the formula. Our own
  // curve is monotone-cubic between nodes: 3.47 m/s is Fn 0.350054, so the two
  // interpolants differ by at most (Fn - 0.35) x the larger secant slope of the two
  // intervals at the node (the PCHIP slope there lies between 0 and it): 1.1 N.
  const Hull h = test::yd40().hull;
  const Water w{1025.0, 1.19e-6};
  const HullResiduary rr(h, w);
  const double fn = 3.47 / std::sqrt(kG * h.lwl_m);
  const double t = (fn - 0.35) / 0.05;
  const double weight = w.rho_kgm3 * kG * h.volume_m3;
  const double linear = weight * ((1 - t) * rr.node_ratio(5) + t * rr.node_ratio(6));
  EXPECT_NEAR(linear, 521.8152569777417, 1e-6);
  const double slope =
      weight *
      std::max(std::abs(rr.node_ratio(6) - rr.node_ratio(5)), std::abs(rr.node_ratio(5) - rr.node_ratio(4))) /
      0.05;
  EXPECT_NEAR(rr.resistance_N(fn), 521.8152569777417, (fn - 0.35) * slope);
}

TEST(Dsyhs2008, Yd40TableForTheDocs) {
  // Rrh of the YD-40 at the table's Froude numbers (docs/vpp.md §3 tabulates this
  // output). Checks: the curve passes through the nodes (PCHIP interpolates, so to
  // rounding, 1e-9 of the weight), and Rrh grows with Fn over 0.15-0.6 (a displacement
  // hull's residuary resistance does below Fn 0.7).
  const Hull h = test::yd40().hull;
  const Water w{1025.0, 1.19e-6};
  const HullResiduary rr(h, w);
  const double weight = w.rho_kgm3 * kG * h.volume_m3;
  double previous = 0.0;
  std::printf("| Fn | V (m/s) | Rrh (N) | Rrh / (rho g nabla_c) |\n|---|---|---|---|\n");
  for (size_t k = 1; k <= 10; ++k) {
    const double fn = HullResiduary::kFn[k];
    const double r = rr.resistance_N(fn);
    std::printf("| %.2f | %.3f | %.1f | %.5f |\n", fn, fn * std::sqrt(kG * h.lwl_m), r, r / weight);
    EXPECT_NEAR(r, std::max(0.0, weight * rr.node_ratio(k)), 1e-9 * weight);
    EXPECT_GE(r, previous);
    previous = r;
  }
  EXPECT_THROW(rr.resistance_N(0.76), std::out_of_range);
}

TEST(Dsyhs, ViscousHeelDragMatchesTheSecondSource) {
  // ydeos_hydrodynamics due_to_heel for the YD-40 at 3.5 m/s and 13.6 deg: 100.8296221334219 N
  // (Larsson & Eliasson p. 83 give 99 N, rounded by hand). Same formula: rounding only.
  const Boat b = test::yd40();
  EXPECT_NEAR(hull_viscous_heel_delta_N(b, 3.5, 13.6 * constants::kDegToRad, Water{1025.0, 1.19e-6}),
              100.8296221334219, 1e-8);
}

TEST(Dsyhs, WettedSurfaceFormulaAgainstTheBooksSc) {
  // The DSYHS formula gives 24.35 m^2 for the YD-40; the book's measured Sc is 25.2 m^2.
  // 5 %: a regression evaluated on one hull whose Cm (0.75) is assumed, not published.
  Hull h = test::yd40().hull;
  EXPECT_NEAR(dsyhs_wetted_area_m2(h), 25.2, 0.05 * 25.2);
  h.wetted_area_m2 = 0.0;
  EXPECT_DOUBLE_EQ(canoe_wetted_area_m2(h), dsyhs_wetted_area_m2(h));
}

TEST(Dsyhs, HeelTermsVanishUprightAndScaleAsPhiToThe17) {
  // The heeled-hull delta is tabulated at 20 deg and scaled by 6 phi^1.7; the keel delta
  // is linear in phi. Ratios of the same function: rounding only.
  const Boat b = test::yd40();
  const double d20 = hull_residuary_heel_delta_N(b.hull, 0.35, 20.0 * constants::kDegToRad);
  const double d10 = hull_residuary_heel_delta_N(b.hull, 0.35, 10.0 * constants::kDegToRad);
  EXPECT_EQ(hull_residuary_heel_delta_N(b.hull, 0.35, 0.0), 0.0);
  EXPECT_NEAR(d10 / d20, std::pow(0.5, 1.7), 1e-12);
  EXPECT_EQ(keel_residuary_heel_delta_N(b, 0.35, 0.0), 0.0);
  EXPECT_NEAR(keel_residuary_heel_delta_N(b, 0.35, 0.2) / keel_residuary_heel_delta_N(b, 0.35, 0.1), 2.0,
              1e-12);
}

TEST(Dsyhs, EffectiveDraughtNearTheGeometricDraught) {
  // A sanity bound, not a validation: the effective span of a fin keel under a hull is of
  // the order of its geometric draught (1.08 T here), and it falls with heel.
  const Boat b = test::yd40();
  const double te0 = effective_draught_m(b, 0.3, 0.0), te20 = effective_draught_m(b, 0.3, 0.35);
  EXPECT_GT(te0 / b.total_draught_m(), 0.9);
  EXPECT_LT(te0 / b.total_draught_m(), 1.2);
  EXPECT_LT(te20, te0);
}

TEST(Resistance, TotalIsTheSumOfItsTerms) {
  const Resistance r(test::yd40());
  const ResistanceBreakdown b = r.at(3.0, 0.2, 3000.0);
  const double sum = b.friction_hull_N + b.friction_keel_N + b.friction_rudder_N + b.residuary_hull_N +
                     b.residuary_hull_heel_N + b.viscous_heel_N + b.residuary_keel_N +
                     b.residuary_keel_heel_N + b.induced_N;
  EXPECT_DOUBLE_EQ(b.total_N(), sum);
  EXPECT_GT(b.induced_N, 0.0);
  EXPECT_THROW(r.at(r.max_speed_mps() * 1.01, 0.0, 0.0), std::out_of_range);
}

}  // namespace
}  // namespace telltale::vpp
