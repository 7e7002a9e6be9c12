// SPDX-License-Identifier: GPL-3.0-or-later
// Plain-data overlay computations: centre of effort, arrow scale, section cuts, validation.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/viz/fixture_sail.h"
#include "viz/overlay_content.h"
#include "viz/section.h"

#include <Eigen/Geometry>

namespace telltale::viz {
namespace {

// Known answer: a flat plate in Y = 0, chord 0 <= X <= 4 m, span 1 <= Z <= 9 m, loaded by
// point forces along +Y that fall linearly from luff to leech (a triangular chordwise
// load, the thin-aerofoil picture of a loaded luff) and are uniform up the span. The
// resultant acts through the load's centroid: X = c/3 from the luff (exactly, for
// these midpoint sums of a linear load), Z = 5 m; the force line is parallel to Y and
// the plate's area centroid lies on Y = 0, so the CE is (4/3, 0, 5).
TEST(CentreOfEffort, TriangularChordwiseLoadActsAtAThirdOfTheChord) {
  const int n = 400, m = 8;
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (int j = 0; j < m; ++j) {
    const double z = 1.0 + 8.0 * (j + 0.5) / m;
    for (int i = 0; i < n; ++i) {
      const double x = 4.0 * (i + 0.5) / n;
      const Vec3 f(0.0, 10.0 * (1.0 - x / 4.0), 0.0);
      force += f;
      moment += Vec3(x, 0.0, z).cross(f);
    }
  }
  const auto ce = centre_of_effort(force, moment, Vec3(2.0, 0.0, 5.0));
  ASSERT_TRUE(ce.has_value());
  // Midpoint sums of a linear load: X_cp = c/3 + c/(6 n^2) (the 1/n^2 term is the sum's
  // own error; 4/(6*400^2) = 4e-6 m), so 1e-5 m.
  EXPECT_NEAR(ce->x(), 4.0 / 3.0, 1e-5);
  EXPECT_NEAR(ce->y(), 0.0, 1e-12);
  EXPECT_NEAR(ce->z(), 5.0, 1e-12);
}

TEST(CentreOfEffort, IsThePointOfTheForceLineNearestTheReference) {
  // One force F through A: the CE is A moved along F to the foot of the reference's perpendicular.
  const Vec3 a(1.0, 2.0, 3.0), f(300.0, -400.0, 0.0), ref(5.0, 0.0, 4.0);
  const auto ce = centre_of_effort(f, a.cross(f), ref);
  ASSERT_TRUE(ce.has_value());
  const Vec3 dir = f.normalized();
  const Vec3 expected = a + dir.dot(ref - a) * dir;
  EXPECT_LT((*ce - expected).norm(), 1e-12);
  EXPECT_LT((*ce - a).cross(dir).norm(), 1e-12);  // on the line of action
  // A couple about F (a wrench with pitch) does not move the axis.
  const auto pitched = centre_of_effort(f, a.cross(f) + 50.0 * dir, ref);
  EXPECT_LT((*pitched - expected).norm(), 1e-12);
  EXPECT_FALSE(centre_of_effort(Vec3::Zero(), Vec3(1, 2, 3), ref).has_value());
}

TEST(ForceScale, RoundScaleNearAThirdOfTheSailHeight) {
  // 2 kN on a 10 m sail: 0.35 * 10 / 2 = 1.75 m per kN -> 2 m per kN (nearest in ratio).
  EXPECT_DOUBLE_EQ(fitted_force_scale_m_per_N(2000.0, 10.0), 2e-3);
  // 40 kN on a 20 m rig: 0.175 m per kN -> 0.2 m per kN.
  EXPECT_NEAR(fitted_force_scale_m_per_N(40000.0, 20.0), 2e-4, 1e-15);
  // 100 N on 1 m: 3.5 m per kN -> 5 (ratio 1.43) rather than 2 (ratio 1.75).
  EXPECT_NEAR(fitted_force_scale_m_per_N(100.0, 1.0), 5e-3, 1e-15);
  EXPECT_DOUBLE_EQ(fitted_force_scale_m_per_N(0.0, 10.0), 1e-3);
}

TEST(Section, CutsTheFixtureTrapezoidOnItsAnalyticSection) {
  // Each chordwise grid line of the fixture is straight in 3-D (chord and camber are
  // linear in the span fraction v), so the linear cut is exact: at 30% of the luff the
  // plane is Z = 1 + 3 m, the chord 5 - 3 * 0.3 = 4.1 m and the parabolic camber
  // depth 0.125 * 4.1 m.
  const StructuredGrid g = test::fixture_sail();
  const SailSection s = cut_at_luff_fraction(g, 0.3);
  EXPECT_NEAR(s.height_m, 4.0, 1e-12);
  ASSERT_EQ(s.curves.size(), 1u);
  EXPECT_EQ(s.curves[0].size(), static_cast<std::size_t>(g.ni));
  for (const Vec3& p : s.curves[0]) EXPECT_NEAR(p.z(), 4.0, 1e-12);
  // 1e-12: rounding of the interpolation only.
  EXPECT_NEAR(section_chord_m(s), 4.1, 1e-12);
  EXPECT_NEAR(section_depth_m(s), 0.125 * 4.1, 1e-12);
  for (const Vec3& c : s.plane_corners) EXPECT_NEAR(c.z(), 4.0, 1e-12);
  EXPECT_GT(s.plane_corners[2].x() - s.plane_corners[0].x(), 4.1 * std::cos(13.5 * constants::kDegToRad));
}

TEST(Section, AFootRisingToTheClewLeavesTheLowColumnsOut) {
  // Tilt the fixture's foot: the clew 2 m higher than the tack. At 5% of the luff
  // (Z = 1.5 m) the aft columns start above the plane, so the cut stops short of the leech.
  StructuredGrid g = test::fixture_sail();
  for (int j = 0; j < g.nj; ++j)
    for (int i = 0; i < g.ni; ++i)
      g.at(i, j).z() += 2.0 * i / (g.ni - 1) * (1.0 - static_cast<double>(j) / (g.nj - 1));
  const SailSection s = cut_at_luff_fraction(g, 0.05);
  ASSERT_EQ(s.curves.size(), 1u);
  EXPECT_LT(s.curves[0].size(), static_cast<std::size_t>(g.ni));
  EXPECT_GE(s.curves[0].size(), 2u);
  EXPECT_THROW(cut_at_luff_fraction(g, 1.5), std::invalid_argument);
}

TEST(OverlayContent, ValidationNamesTheField) {
  OverlayContent c;
  c.cords.add({Vec3::Zero(), Vec3::UnitX()}, {1.0, -2.0});
  c.streamlines_windward.add({Vec3::Zero()});  // one point is not a line
  c.force_scale_m_per_N = 0.0;
  const std::string what = [&] {
    try {
      validate(c).throw_if_any();
    } catch (const ValidationError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(what.find("cords.values: a negative tension"), std::string::npos) << what;
  EXPECT_NE(what.find("streamlines_windward.line_starts"), std::string::npos) << what;
  EXPECT_NE(what.find("force_scale_m_per_N = 0"), std::string::npos) << what;
  EXPECT_TRUE(validate(OverlayContent{}).ok());
}

}  // namespace
}  // namespace telltale::viz
