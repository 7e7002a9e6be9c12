// SPDX-License-Identifier: GPL-3.0-or-later
// Plain-data overlay computations: arrow scale, the drawn section, validation.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/constants.h"
#include "geometry/section.h"
#include "tests/viz/fixture_sail.h"
#include "viz/overlay_content.h"
#include "viz/section.h"

#include <Eigen/Geometry>

namespace telltale::viz {
namespace {

TEST(ForceScale, RoundScaleNearAThirdOfTheSailHeight) {
  // 2 kN on a 10 m sail: 0.35 * 10 / 2 = 1.75 m per kN -> 2 m per kN (nearest in ratio).
  EXPECT_DOUBLE_EQ(fitted_force_scale_m_per_N(2000.0, 10.0), 2e-3);
  // 40 kN on a 20 m rig: 0.175 m per kN -> 0.2 m per kN.
  EXPECT_NEAR(fitted_force_scale_m_per_N(40000.0, 20.0), 2e-4, 1e-15);
  // 100 N on 1 m: 3.5 m per kN -> 5 (ratio 1.43) rather than 2 (ratio 1.75).
  EXPECT_NEAR(fitted_force_scale_m_per_N(100.0, 1.0), 5e-3, 1e-15);
  EXPECT_DOUBLE_EQ(fitted_force_scale_m_per_N(0.0, 10.0), 1e-3);
}

TEST(Section, DrawsTheSolversSectionInItsPlane) {
  // The drawn curve is geometry::cut_section's (the sections.csv curve); the fixture's rows
  // are horizontal, so at 30% of its straight vertical luff the plane is Z = 1 + 3 m,
  // horizontal, and its rectangle holds the 4.1 m chord with 15% margins.
  const StructuredGrid g = test::fixture_sail();
  const SectionDrawing s = section_drawing(g, 0.3);
  EXPECT_EQ(s.curve_gff_m, geometry::cut_section(g, 0.3));
  EXPECT_EQ(s.plane_normal, Vec3::UnitZ());
  for (const Vec3& c : s.plane_corners) EXPECT_NEAR(c.z(), 4.0, 1e-12);  // 1e-12: interpolation rounding
  // Sides along X and Y: the X extent is the chord's projection plus two margins.
  const double d = test::kSheeting_deg * constants::kDegToRad;
  EXPECT_GT(s.plane_corners[2].x() - s.plane_corners[0].x(), 4.1 * std::cos(d) + 2 * 0.15 * 4.1 - 1e-9);
  EXPECT_THROW((void)section_drawing(g, 1.5), ValidationError);
}

TEST(Section, APlaneThroughATiltedSection) {
  // Tilt the fixture's rows 10 deg about X (a heeled sail): the plane follows them.
  StructuredGrid g = test::fixture_sail();
  const double a = 10.0 * constants::kDegToRad;
  for (Vec3& p : g.points_gff_m)
    p = Vec3(p.x(), std::cos(a) * p.y() - std::sin(a) * p.z(), std::sin(a) * p.y() + std::cos(a) * p.z());
  const SectionDrawing s = section_drawing(g, 0.5);
  const Vec3 n(0.0, -std::sin(a), std::cos(a));
  EXPECT_NEAR((s.plane_normal - n).norm(), 0.0, 1e-12);
  const double height = s.curve_gff_m.front().dot(n);
  for (const Vec3& p : s.curve_gff_m) EXPECT_NEAR(p.dot(n), height, 1e-12);  // the section is planar
  for (const Vec3& c : s.plane_corners) EXPECT_NEAR(c.dot(n), height, 1e-12);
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
