// SPDX-License-Identifier: GPL-3.0-or-later
// Surface streamlines (viz/streamlines.h) on surfaces and fields with known streamlines.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/constants.h"
#include "tests/viz/fixture_sail.h"
#include "viz/streamlines.h"

namespace telltale::viz {
namespace {

// A flat plate in the plane Y = 0: i along +X (chord `chord_m`), j along +Z (span
// `span_m`), so dP/di x dP/dj = -Y is the windward normal. Cells are 20 x 100 cm at the
// defaults: far from square, so a wrong parameter mapping would bend the lines.
StructuredGrid flat_plate(int ni = 26, int nj = 11, double chord_m = 5.0, double span_m = 10.0) {
  StructuredGrid g(ni, nj);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) g.at(i, j) = Vec3(chord_m * i / (ni - 1), 0.0, span_m * j / (nj - 1));
  return g;
}

std::vector<Vec3> uniform(const StructuredGrid& g, const Vec3& v) {
  return std::vector<Vec3>(static_cast<std::size_t>(g.panel_count()), v);
}

TEST(Streamlines, UniformChordwiseFlowOnAFlatPlateGivesStraightChordLines) {
  const StructuredGrid g = flat_plate();
  // A normal component (Y) must be projected away; the lines stay on the plate.
  const auto lines = trace_streamlines(g, uniform(g, Vec3(10.0, 3.0, 0.0)), {});
  ASSERT_EQ(lines.size(), 9u);  // every luff seed reaches the leech
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const auto& l = lines[k];
    const double z0 = 10.0 * (k + 0.5) / 9.0;
    for (std::size_t p = 0; p < l.points_gff_m.size(); ++p) {
      // Uniform field on a uniform grid: bilinear interpolation and RK4 are exact up to
      // rounding, so 1e-9 m (a thousand times rounding at these magnitudes).
      EXPECT_NEAR(l.points_gff_m[p].z(), z0, 1e-9);
      EXPECT_NEAR(l.points_gff_m[p].y(), 0.0, 1e-12);
      EXPECT_NEAR(l.speed_mps[p], 10.0, 1e-9);  // the tangential part of (10, 3, 0)
    }
    EXPECT_NEAR(l.points_gff_m.front().x(), 0.0, 1e-12);  // starts on the luff
    EXPECT_NEAR(l.points_gff_m.back().x(), 5.0, 1e-9);    // ends exactly on the leech
  }
}

TEST(Streamlines, RotatedFieldGivesLinesAtThatAngleEndingAtTheHead) {
  const StructuredGrid g = flat_plate();
  const double a = 30.0 * constants::kDegToRad;
  const auto lines = trace_streamlines(g, uniform(g, Vec3(std::cos(a), 0.0, std::sin(a))), {});
  ASSERT_EQ(lines.size(), 9u);
  for (const auto& l : lines) {
    const Vec3 seed = l.points_gff_m.front();
    for (const Vec3& p : l.points_gff_m) {
      if ((p - seed).norm() < 1e-9) continue;
      // The physical angle of the line, not the parameter-space one (cells are 1:5).
      EXPECT_NEAR(std::atan2(p.z() - seed.z(), p.x() - seed.x()), a, 1e-9);
    }
    const Vec3 end = l.points_gff_m.back();
    // It stops at whichever edge it meets first: the leech (X = 5) or the head (Z = 10).
    const bool at_leech = std::abs(end.x() - 5.0) < 1e-9, at_head = std::abs(end.z() - 10.0) < 1e-9;
    EXPECT_TRUE(at_leech || at_head) << "ends at " << end.transpose();
    EXPECT_EQ(at_head, seed.z() + 5.0 * std::tan(a) > 10.0);
  }
}

TEST(Streamlines, FollowTheCurvedSurfaceOfACylinder) {
  // A quarter cylinder of radius 4 m about the Z axis, i around it, j up it; the flow runs
  // round it (azimuthal). The lines must stay at their seed height and on the surface:
  // bilinear panels sit inside the circle by at most the sagitta R (1 - cos(dtheta/2)).
  const int ni = 31, nj = 6;
  const double r = 4.0, dtheta = 0.5 * constants::kPi / (ni - 1);
  StructuredGrid g(ni, nj);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i)
      g.at(i, j) = Vec3(r * std::cos(i * dtheta), r * std::sin(i * dtheta), 2.0 * j);
  std::vector<Vec3> v;
  for (int j = 0; j + 1 < nj; ++j)
    for (int i = 0; i + 1 < ni; ++i) {
      const double th = (i + 0.5) * dtheta;
      v.emplace_back(-std::sin(th) * 7.0, std::cos(th) * 7.0, 0.0);
    }
  StreamlineOptions o;
  o.seed_rows = 4;
  const auto lines = trace_streamlines(g, v, o);
  ASSERT_EQ(lines.size(), 4u);
  const double sagitta = r * (1.0 - std::cos(0.5 * dtheta));
  for (const auto& l : lines) {
    for (const Vec3& p : l.points_gff_m) {
      EXPECT_NEAR(p.z(), l.points_gff_m.front().z(), 1e-9);
      const double radius = p.head<2>().norm();
      EXPECT_LE(radius, r + 1e-12);
      EXPECT_GE(radius, r - sagitta - 1e-12);
    }
    EXPECT_NEAR(std::atan2(l.points_gff_m.back().y(), l.points_gff_m.back().x()), 0.5 * constants::kPi, 1e-9);
  }
}

TEST(Streamlines, OffsetGoesToTheFaceAsked) {
  const StructuredGrid g = test::fixture_sail();  // cambered: dP/di x dP/dj points to windward (-Y here)
  StreamlineOptions o;
  o.offset_m = 0.05;
  const auto windward = trace_streamlines(g, uniform(g, Vec3(1.0, 0.2, 0.0)), o);
  o.offset_m = -0.05;
  const auto leeward = trace_streamlines(g, uniform(g, Vec3(1.0, 0.2, 0.0)), o);
  ASSERT_EQ(windward.size(), leeward.size());
  ASSERT_FALSE(windward.empty());
  for (std::size_t k = 0; k < windward.size(); ++k) {
    ASSERT_EQ(windward[k].points_gff_m.size(), leeward[k].points_gff_m.size());  // same path in (s, t)
    for (std::size_t p = 0; p < windward[k].points_gff_m.size(); ++p) {
      const Vec3 n = surface_normal(g, windward[k].s[p], windward[k].t[p]);
      const Vec3 on = surface_point(g, windward[k].s[p], windward[k].t[p]);
      EXPECT_NEAR((windward[k].points_gff_m[p] - on).dot(n), 0.05, 1e-12);
      EXPECT_NEAR((leeward[k].points_gff_m[p] - on).dot(n), -0.05, 1e-12);
      EXPECT_LT(n.y(), 0.0);  // the fixture's leeward side is +Y (port tack)
    }
  }
}

TEST(Streamlines, ReversedFlowIsReseededAftAndRunsForwardToTheLuff) {
  const StructuredGrid g = flat_plate();
  StreamlineOptions no_reseed;
  no_reseed.reseed_step = 0.0;
  EXPECT_TRUE(trace_streamlines(g, uniform(g, Vec3(-1.0, 0.0, 0.0)), no_reseed)
                  .empty());  // leaves at the luff at once
  const auto lines = trace_streamlines(g, uniform(g, Vec3(-1.0, 0.0, 0.0)), {});
  ASSERT_EQ(lines.size(), 9u);
  for (const auto& l : lines) {
    EXPECT_NEAR(l.points_gff_m.front().x(), 0.5, 1e-9);  // the first reseed: 10% of the 5 m chord
    EXPECT_NEAR(l.points_gff_m.back().x(), 0.0, 1e-9);   // out through the luff
  }
}

TEST(Streamlines, StalledOrNormalFlowGivesNoLines) {
  const StructuredGrid g = flat_plate();
  EXPECT_TRUE(trace_streamlines(g, uniform(g, Vec3::Zero()), {}).empty());
  EXPECT_TRUE(
      trace_streamlines(g, uniform(g, Vec3(0.0, 5.0, 0.0)), {}).empty());  // all normal: no tangential flow
}

TEST(Streamlines, RefusesAVelocityCountThatDoesNotMatchTheGrid) {
  const StructuredGrid g = flat_plate();
  auto v = uniform(g, Vec3::UnitX());
  v.pop_back();
  try {
    trace_streamlines(g, v, {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("249 panel velocities, expected 250"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace telltale::viz
