// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/constants.h"
#include "geometry/mesh.h"
#include "geometry/stripes.h"

namespace tg = telltale::geometry;
using telltale::Vec3;
constexpr double kDeg = telltale::constants::kDegToRad;

namespace {
// Test 2 planform (validation A3) with a chosen uniform mould.
tg::SailPlan uniform_sail(tg::CamberFamily fam, double f, double draft = 0.5) {
  tg::SailPlan p = tg::paper_test2_sail();
  p.camber_family = fam;
  p.stations = {{0.0, f, draft, 0.0}, {1.0, f, draft, 0.0}};
  return p;
}
telltale::StructuredGrid grid(const tg::SailPlan& p, int nc, int ns,
                              telltale::Spacing span = telltale::Spacing::kEqual) {
  return tg::mesh(tg::MouldSurface(p), nc, ns, telltale::Spacing::kEqual, span);
}
}  // namespace

TEST(Stripes, CircularArcGivesExactCamberDraftAndEndAngles) {
  const double f = 0.125;
  const auto s = tg::analyse_stripe(grid(uniform_sail(tg::CamberFamily::kCircularArc, f), 40, 10), 0.5);
  ASSERT_EQ(s.status, tg::StripeStatus::kOk);
  EXPECT_NEAR(s.chord_m, 3.5, 1e-12);  // Test 2 planform: (5 + 2) / 2 at mid-luff
  // Even panel count: a vertex at mid-chord, the arc's top; the symmetric refinement
  // parabola keeps it, so camber 12.5% and draft 50% hold to round-off.
  EXPECT_NEAR(s.camber_percent, 12.5, 1e-10);
  EXPECT_NEAR(s.draft_percent, 50.0, 1e-10);
  // End tangent of a circular arc: 2 atan(2f) = 28.072 deg (tangent-chord angle equals
  // twice the inscribed angle atan(f / (c/2))). The 3-point end slope errs by
  // h^2 |z'''| / 3 = (1/40)^2 * 2.338 / 3 = 4.9e-4 (z''' = 3 R^2 |t| / z^5 at the end,
  // R = 1.0625, t = -1/2, z = 0.9375), i.e. 4.9e-4 / (1 + z'^2) rad = 0.022 deg.
  const double exact = 2 * std::atan(2 * f) / kDeg;
  EXPECT_NEAR(s.entry_angle_deg, exact, 0.025);
  EXPECT_NEAR(s.exit_angle_deg, exact, 0.025);
  EXPECT_NEAR(s.twist_deg, 0.0, 1e-12);
  EXPECT_NEAR(s.chord_angle_deg, 13.5, 1e-10);  // sheeting angle, validation A3
  EXPECT_EQ(s.points_gff_m.size(), 41u);
}

TEST(Stripes, ParabolaEndAnglesAreAtan4f) {
  const double f = 0.1;  // d = 0.5: the single parabola z = 4 f x (1 - x), z'(0) = 4f
  const auto s = tg::analyse_stripe(grid(uniform_sail(tg::CamberFamily::kParabolic, f), 30, 10), 0.3);
  EXPECT_NEAR(s.entry_angle_deg, std::atan(4 * f) / kDeg, 1e-9);  // 3-point fit of a parabola is exact
  EXPECT_NEAR(s.exit_angle_deg, std::atan(4 * f) / kDeg, 1e-9);
  EXPECT_NEAR(s.camber_percent, 10.0, 1e-9);
  EXPECT_NEAR(s.draft_percent, 50.0, 1e-9);
}

TEST(Stripes, ParabolicDraftIsRecovered) {
  // Draft 40% on a vertex (40 panels). The refinement parabola straddles the curvature
  // jump at the draft (two-piece parabola): curvatures 2f/d^2 = 1.25 and 2f/(1-d)^2 = 0.556
  // pull its vertex towards the flatter side by h (z+ - z-) / (2 (2f - z- - z+)) = 0.48% of
  // chord for h = 1/40, hence 0.6%.
  const auto s = tg::analyse_stripe(grid(uniform_sail(tg::CamberFamily::kParabolic, 0.1, 0.4), 40, 10), 0.5);
  EXPECT_NEAR(s.draft_percent, 40.0, 0.6);
  // The same straddling fit overshoots the peak value by (z+ - z-)^2 / (8 (2f - z- - z+))
  // = (2.17e-4)^2 / (8 * 5.65e-4) = 1.04e-5 chord = 1.04e-3 %.
  EXPECT_NEAR(s.camber_percent, 10.0, 1.2e-3);
  EXPECT_NEAR(s.entry_angle_deg, std::atan(2 * 0.1 / 0.4) / kDeg, 1e-9);  // entry slope 2f/d, exact fit
  EXPECT_NEAR(s.exit_angle_deg, std::atan(2 * 0.1 / 0.6) / kDeg, 1e-9);   // exit slope 2f/(1-d)
}

TEST(Stripes, NacaA08DraftIs515Percent) {
  // validation B1: the a=0.8 line peaks at x/c 0.515 (0.5153 exact). 30 panels
  // (validation A3 grid): the 3-point vertex fit gives 51.528%, 1e-4 from the peak.
  const auto s = tg::analyse_stripe(grid(uniform_sail(tg::CamberFamily::kNacaA08, 0.125), 30, 10), 0.5);
  EXPECT_NEAR(s.draft_percent, 51.5, 0.05);        // B1 quotes 3 figures
  EXPECT_NEAR(s.camber_percent, 12.5, 1e-3);       // vertex fit error 1e-5 relative at 30 panels
  EXPECT_GT(s.entry_angle_deg, s.exit_angle_deg);  // log-singular entry, finite exit
}

TEST(Stripes, TwistOfATwistedMouldIsRecovered) {
  // Circular arcs: the peak is at mid-chord, a vertex of the even grid, so the camber
  // is exact too while it varies with height.
  tg::SailPlan p = uniform_sail(tg::CamberFamily::kCircularArc, 0.1);
  p.stations = {
      {0.0, 0.1, 0.5, 0.0}, {0.4, 0.12, 0.45, 5.0}, {0.8, 0.11, 0.45, 11.0}, {1.0, 0.09, 0.5, 16.0}};
  const tg::MouldSurface m(p);
  const auto g = tg::mesh(m, 30, 20, telltale::Spacing::kEqual, telltale::Spacing::kEqual);
  for (double h : {0.25, 0.5, 0.75, 0.8}) {  // all on j-lines of the 20-panel equal grid
    const auto s = tg::analyse_stripe(g, h);
    EXPECT_NEAR(s.twist_deg, m.twist_deg(h), 1e-9) << "h = " << h;  // a grid line: exact
    EXPECT_NEAR(s.chord_angle_deg, 13.5 + m.twist_deg(h), 1e-9);
    EXPECT_NEAR(s.chord_m, m.chord_m(h), 1e-9);
    EXPECT_NEAR(s.camber_percent, 100 * m.camber_ratio(h), 1e-9);
  }
  // Between j-lines the cut interpolates linearly, so the chord angle errs by at most
  // about dv^2 / 8 * max|theta''| on that interval (linear-interpolation error bound).
  const double v0 = 0.6, v1 = 0.65, vm = 0.6125;
  double curv = 0.0;  // max |theta''| on [v0, v1] by central differences
  for (double v = v0; v <= v1; v += 0.005)
    curv =
        std::max(curv, std::abs(m.twist_deg(v + 1e-3) - 2 * m.twist_deg(v) + m.twist_deg(v - 1e-3)) / 1e-6);
  const auto mid = tg::analyse_stripe(g, vm);
  EXPECT_NEAR(mid.twist_deg, m.twist_deg(vm), (v1 - v0) * (v1 - v0) / 8 * curv + 1e-6);
  std::printf("twist between j-lines: %.5f deg vs mould %.5f deg (bound %.5f)\n", mid.twist_deg,
              m.twist_deg(vm), (v1 - v0) * (v1 - v0) / 8 * curv);
}

TEST(Stripes, HeelAndBadInput) {
  const tg::MouldSurface heeled(tg::paper_test2_sail(), {25.0, 0.0});
  const auto s = tg::analyse_stripe(tg::mesh(heeled), 0.5);
  // Heel about X keeps the chord horizontal in its own plane; its horizontal projection
  // from the X axis is atan(tan 13.5 cos 25) (y scaled by cos heel).
  EXPECT_NEAR(s.chord_angle_deg, std::atan(std::tan(13.5 * kDeg) * std::cos(25 * kDeg)) / kDeg, 1e-9);
  EXPECT_NEAR(s.twist_deg, 0.0, 1e-9);
  EXPECT_NEAR(s.camber_percent, 12.5, 1e-3);  // camber is frame-independent (30 panels, as above)
  const auto g = tg::mesh(tg::MouldSurface(tg::paper_test2_sail()));
  EXPECT_THROW((void)tg::analyse_stripe(g, 1.5), telltale::ValidationError);
  auto bad = g;
  bad.at(3, 4).x() = NAN;
  EXPECT_THROW((void)tg::analyse_stripe(bad, 0.5), telltale::ValidationError);
  const auto three = tg::analyse_stripes(g);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_DOUBLE_EQ(three[2].height_fraction, 0.75);
}
