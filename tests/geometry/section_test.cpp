// SPDX-License-Identifier: GPL-3.0-or-later
// The one section of a sail (geometry/section.h): the cut, its chord frame and the
// camber depth of its points and of every node.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.h"
#include "core/validation.h"
#include "geometry/section.h"

namespace telltale::geometry {
namespace {

constexpr double kCamberRatio = 0.125;
constexpr double kSheeting_deg = 13.5;
double chord_m(double v) {
  return 5.0 - 3.0 * v;
}

// The Test 2 planform (validation A3: foot 1 m above the water, foot chord 5 m, head
// chord 2 m, luff 10 m, sheeting 13.5 deg) with a parabolic camber line of f/c = 0.125
// laid off horizontally: every row is a horizontal parabola, so depths are known exactly.
StructuredGrid trapezoid(int ni = 31, int nj = 11) {
  StructuredGrid g(ni, nj);
  const double d = kSheeting_deg * constants::kDegToRad;
  const Vec3 chord_dir(std::cos(d), std::sin(d), 0.0);
  const Vec3 camber_dir(-std::sin(d), std::cos(d), 0.0);
  for (int j = 0; j < nj; ++j) {
    const double v = 0.5 * (1.0 - std::cos(constants::kPi * j / (nj - 1)));
    for (int i = 0; i < ni; ++i) {
      const double u = static_cast<double>(i) / (ni - 1);
      const double c = chord_m(v);
      g.at(i, j) = Vec3(0.0, 0.0, 1.0 + 10.0 * v) + u * c * chord_dir +
                   4.0 * kCamberRatio * c * u * (1.0 - u) * camber_dir;
    }
  }
  return g;
}

TEST(CamberDepth, ParabolaPeaksAtCamberRatioTimesChord) {
  const StructuredGrid g = trapezoid();
  const auto depth = camber_depth_m(g);
  ASSERT_EQ(depth.size(), static_cast<size_t>(g.ni * g.nj));
  for (int j = 0; j < g.nj; ++j) {
    const double v = 0.5 * (1.0 - std::cos(constants::kPi * j / (g.nj - 1)));
    const double c = chord_m(v);
    // The camber is 4 f c u (1 - u) perpendicular to a straight chord, so at u = 0.5 the
    // depth is exactly f c; 1e-12 m is rounding only.
    EXPECT_NEAR(depth[static_cast<size_t>(j * g.ni + 15)], kCamberRatio * c, 1e-12) << "row " << j;
    EXPECT_NEAR(depth[static_cast<size_t>(j * g.ni)], 0.0, 1e-12);
    EXPECT_NEAR(depth[static_cast<size_t>(j * g.ni + g.ni - 1)], 0.0, 1e-12);
  }
  // Node 6 of 30 (u = 0.2): 4 f c 0.2 0.8 = 0.64 f c.
  EXPECT_NEAR(depth[6], 0.64 * kCamberRatio * chord_m(0.0), 1e-12);
}

TEST(Section, TheMaterialLineAtAFractionOfTheLuff) {
  // The luff is straight and vertical with rows at Z = 1 + 10 v_j, so arc length up the
  // luff is Z - 1 and the cut at h = 0.3 is the horizontal line Z = 4 m between rows; each
  // column is straight between rows (chord and camber are linear in v), so the cut is the
  // analytic section at v = 0.3: chord 5 - 3 * 0.3 = 4.1 m, depth 0.125 * 4.1 m.
  const StructuredGrid g = trapezoid();
  const std::vector<Vec3> cut = cut_section(g, 0.3);
  ASSERT_EQ(cut.size(), static_cast<size_t>(g.ni));
  for (const Vec3& p : cut) EXPECT_NEAR(p.z(), 4.0, 1e-12);  // 1e-12: rounding of the interpolation
  const SectionFrame f = section_frame(cut);
  EXPECT_NEAR(f.chord_m, 4.1, 1e-12);
  EXPECT_NEAR(f.depth_m[15], 0.125 * 4.1, 1e-12);
  EXPECT_NEAR(f.offset_m[15], 0.125 * 4.1, 1e-12);  // along the camber direction: positive
  EXPECT_NEAR(f.chordwise_m[15], 0.5 * 4.1, 1e-12);
  const double d = kSheeting_deg * constants::kDegToRad;
  EXPECT_NEAR((f.chord_dir - Vec3(std::cos(d), std::sin(d), 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((f.camber_dir - Vec3(-std::sin(d), std::cos(d), 0.0)).norm(), 0.0, 1e-12);
  // On a node row the cut is that row.
  const std::vector<Vec3> foot = cut_section(g, 0.0);
  for (int i = 0; i < g.ni; ++i) EXPECT_EQ(foot[size_t(i)], g.at(i, 0));
  EXPECT_THROW((void)cut_section(g, 1.5), ValidationError);
  EXPECT_THROW((void)cut_section(StructuredGrid(2, 2), 0.5), ValidationError);
}

TEST(Section, FollowsTheClothOfATiltedFoot) {
  // Lift the clew 2 m (the foot rises to it, fading to nothing at the head): a material
  // line starts at its luff point and ends at the same fraction of each column, so at
  // the foot (h = 0) the cut is the tilted foot itself, not a horizontal plane.
  StructuredGrid g = trapezoid();
  for (int j = 0; j < g.nj; ++j)
    for (int i = 0; i < g.ni; ++i)
      g.at(i, j).z() += 2.0 * i / (g.ni - 1) * (1.0 - static_cast<double>(j) / (g.nj - 1));
  const std::vector<Vec3> foot = cut_section(g, 0.0);
  EXPECT_NEAR(foot.front().z(), 1.0, 1e-12);
  EXPECT_NEAR(foot.back().z(), 3.0, 1e-12);
}

}  // namespace
}  // namespace telltale::geometry
