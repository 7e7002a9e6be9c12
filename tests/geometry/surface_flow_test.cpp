// SPDX-License-Identifier: GPL-3.0-or-later
// The surface-flow tracer and the bilinear surface (geometry/surface_flow.h) on surfaces
// and fields with known streamlines.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.h"
#include "core/validation.h"
#include "geometry/surface_flow.h"
#include "tests/common/flat_plate.h"

namespace telltale::geometry {
namespace {

using telltale::test::flat_plate;
using telltale::test::uniform;

std::vector<FlowSeed> luff_seeds(int rows) {
  std::vector<FlowSeed> s;
  for (int k = 0; k < rows; ++k) s.push_back({0.0, (k + 0.5) / rows});
  return s;
}

const GridParameters kIndex;  // the grid's index fractions

TEST(SurfaceFlow, UniformChordwiseFlowOnAFlatPlateGivesStraightChordLines) {
  const StructuredGrid g = flat_plate();
  // A normal component (Y) must be projected away; the lines stay on the plate.
  const auto lines =
      trace_surface_flow(g, kIndex, Face::kWindward, uniform(g, Vec3(10.0, 3.0, 0.0)), luff_seeds(9));
  ASSERT_EQ(lines.size(), 9u);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const auto& l = lines[k];
    const double z0 = 10.0 * (k + 0.5) / 9.0;
    for (std::size_t p = 0; p < l.points_gff_m.size(); ++p) {
      // Uniform field on a uniform grid: bilinear interpolation and RK4 are exact up to
      // rounding, so 1e-9 m (a thousand times rounding at these magnitudes).
      EXPECT_NEAR(l.points_gff_m[p].z(), z0, 1e-9);
      EXPECT_NEAR(l.points_gff_m[p].y(), 0.0, 1e-12);
      EXPECT_NEAR(l.speed_mps[p], 10.0, 1e-9);  // the tangential part of (10, 3, 0)
      // Arc length of a straight chordwise line: the distance from the luff; u = x / c.
      EXPECT_NEAR(l.s_m[p], l.points_gff_m[p].x(), 1e-9);
      EXPECT_NEAR(l.u[p], l.points_gff_m[p].x() / 5.0, 1e-12);
      EXPECT_NEAR(l.v[p], (k + 0.5) / 9.0, 1e-12);
      EXPECT_NEAR((l.normal_gff[p] - Vec3(0.0, -1.0, 0.0)).norm(), 0.0, 1e-15);  // windward: -Y
    }
    EXPECT_NEAR(l.points_gff_m.front().x(), 0.0, 1e-12);  // starts on the luff
    EXPECT_NEAR(l.points_gff_m.back().x(), 5.0, 1e-9);    // ends exactly on the leech
    EXPECT_EQ(l.stop, FlowStop::kLeech);
  }
  // The leeward face: the same lines, the opposite normal.
  const auto lee =
      trace_surface_flow(g, kIndex, Face::kLeeward, uniform(g, Vec3(10.0, 3.0, 0.0)), luff_seeds(9));
  ASSERT_EQ(lee.size(), 9u);
  EXPECT_EQ(lee[4].points_gff_m, lines[4].points_gff_m);
  EXPECT_EQ(lee[4].normal_gff.front(), Vec3(0.0, 1.0, 0.0));
}

TEST(SurfaceFlow, RotatedFieldGivesLinesAtThatAngleEndingAtTheHeadOrLeech) {
  const StructuredGrid g = flat_plate();
  const double a = 30.0 * constants::kDegToRad;
  const auto lines = trace_surface_flow(g, kIndex, Face::kWindward,
                                        uniform(g, Vec3(std::cos(a), 0.0, std::sin(a))), luff_seeds(9));
  ASSERT_EQ(lines.size(), 9u);
  for (const auto& l : lines) {
    const Vec3 seed = l.points_gff_m.front();
    for (std::size_t p = 0; p < l.points_gff_m.size(); ++p) {
      const Vec3 d = l.points_gff_m[p] - seed;
      EXPECT_NEAR(l.s_m[p], d.norm(), 1e-9);  // a straight line: arc length = distance
      if (d.norm() < 1e-9) continue;
      // The physical angle of the line, not the parameter-space one (cells are 1:5).
      EXPECT_NEAR(std::atan2(d.z(), d.x()), a, 1e-9);
    }
    const bool to_head = seed.z() + 5.0 * std::tan(a) > 10.0;
    EXPECT_EQ(l.stop, to_head ? FlowStop::kHead : FlowStop::kLeech);
    EXPECT_NEAR(to_head ? l.points_gff_m.back().z() : l.points_gff_m.back().x(), to_head ? 10.0 : 5.0, 1e-9);
  }
}

TEST(SurfaceFlow, DownwardAndReversedFlowStopAtTheFootAndTheLuff) {
  const StructuredGrid g = flat_plate();
  const auto down =
      trace_surface_flow(g, kIndex, Face::kWindward, uniform(g, Vec3(0.0, 0.0, -2.0)), {{0.5, 0.5}});
  EXPECT_EQ(down[0].stop, FlowStop::kFoot);
  EXPECT_NEAR(down[0].points_gff_m.back().z(), 0.0, 1e-9);
  EXPECT_NEAR(down[0].s_m.back(), 5.0, 1e-9);  // from half the 10 m span
  const auto back = trace_surface_flow(g, kIndex, Face::kLeeward, uniform(g, Vec3(-1.0, 0.0, 0.0)),
                                       {{0.0, 0.5}, {0.4, 0.5}});
  EXPECT_EQ(back[0].stop, FlowStop::kLuff);
  EXPECT_EQ(back[0].points_gff_m.size(), 1u);  // on the luff already: no length
  EXPECT_EQ(back[1].stop, FlowStop::kLuff);
  EXPECT_NEAR(back[1].s_m.back(), 2.0, 1e-9);  // 40% of the 5 m chord
}

TEST(SurfaceFlow, StalledFlowStopsAtOnceAndACapStopsARecirculation) {
  const StructuredGrid g = flat_plate();
  const auto still = trace_surface_flow(g, kIndex, Face::kWindward, uniform(g, Vec3::Zero()), {{0.2, 0.5}});
  EXPECT_EQ(still[0].stop, FlowStop::kStagnation);
  EXPECT_EQ(still[0].points_gff_m.size(), 1u);
  const auto normal =
      trace_surface_flow(g, kIndex, Face::kWindward, uniform(g, Vec3(0.0, 5.0, 0.0)), {{0.2, 0.5}});
  EXPECT_EQ(normal[0].stop, FlowStop::kStagnation);  // all normal: no tangential flow
  TraceOptions few;
  few.max_steps = 3;
  const auto capped =
      trace_surface_flow(g, kIndex, Face::kWindward, uniform(g, Vec3::UnitX()), {{0.0, 0.5}}, few);
  EXPECT_EQ(capped[0].stop, FlowStop::kStepLimit);
  EXPECT_EQ(capped[0].points_gff_m.size(), 4u);  // the seed and three steps
  // Three steps of 0.2 cells, a cell being 0.2 m: 0.12 m of chord.
  EXPECT_NEAR(capped[0].s_m.back(), 0.12, 1e-12);
}

TEST(SurfaceFlow, FollowsTheCurvedSurfaceOfACylinder) {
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
  const auto lines = trace_surface_flow(g, kIndex, Face::kWindward, v, luff_seeds(4));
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
    // The polygon of 30 chords of the quarter circle: 30 * 2 r sin(dtheta / 2).
    EXPECT_NEAR(l.s_m.back(), 60.0 * r * std::sin(0.5 * dtheta), 1e-9);
    EXPECT_EQ(l.stop, FlowStop::kLeech);
  }
}

TEST(SurfaceFlow, MeshParametersMapSeedsAndPositionsToTheSailsUV) {
  // A cosine-spaced span (as the aero mesh, docs/theory.md §2): v of node j is
  // (1 - cos(pi j / n)) / 2, not j / n. A seed at v = 0.3 must start at Z = 3 m of the
  // 10 m plate, and chordwise flow keeps v = 0.3 along the line.
  const StructuredGrid g0 = flat_plate(26, 11);
  GridParameters p = mesh_parameters(25, 10, Spacing::kEqual, Spacing::kFullCosine);
  StructuredGrid g = g0;
  for (int j = 0; j < g.nj; ++j)
    for (int i = 0; i < g.ni; ++i) g.at(i, j).z() = 10.0 * p.v[size_t(j)];
  const auto lines = trace_surface_flow(g, p, Face::kWindward, uniform(g, Vec3::UnitX()), {{0.0, 0.3}});
  ASSERT_EQ(lines.size(), 1u);
  // The plate is flat and Z is linear in v inside each cell: exact up to rounding.
  EXPECT_NEAR(lines[0].points_gff_m.front().z(), 3.0, 1e-12);
  for (double v : lines[0].v) EXPECT_NEAR(v, 0.3, 1e-12);
  EXPECT_NEAR((surface_point(g, p, 0.4, 0.3) - Vec3(2.0, 0.0, 3.0)).norm(), 0.0, 1e-12);
}

TEST(SurfacePoint, BilinearPatchPointAndNormal) {
  // One hyperbolic-paraboloid cell P(s, t) = (s, t, s t) on [0,1]^2: the bilinear point
  // is exact, and dP/ds x dP/dt = (-t, -s, 1) normalised.
  StructuredGrid g(2, 2);
  g.at(0, 0) = Vec3(0, 0, 0);
  g.at(1, 0) = Vec3(1, 0, 0);
  g.at(0, 1) = Vec3(0, 1, 0);
  g.at(1, 1) = Vec3(1, 1, 1);
  const double s = 0.3, t = 0.8;
  EXPECT_NEAR((surface_point(g, kIndex, s, t) - Vec3(s, t, s * t)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((surface_normal(g, kIndex, s, t) - Vec3(-t, -s, 1.0).normalized()).norm(), 0.0, 1e-15);
  // Clamped outside the sail.
  EXPECT_NEAR((surface_point(g, kIndex, 1.5, -1.0) - Vec3(1, 0, 0)).norm(), 0.0, 1e-15);
  // A collapsed head edge (both top nodes at one point): the diagonals' normal.
  g.at(1, 1) = g.at(0, 1);
  EXPECT_NEAR(surface_normal(g, kIndex, 0.5, 1.0).norm(), 1.0, 1e-15);
  EXPECT_NEAR(surface_normal(g, kIndex, 0.5, 1.0).z(), 1.0, 1e-15);  // the cell lies in Z = 0, seen from +Z
}

TEST(SurfaceFlow, RefusesBadInputNamingTheField) {
  const StructuredGrid g = flat_plate();
  auto v = uniform(g, Vec3::UnitX());
  v.pop_back();
  auto message = [&](const GridParameters& p, const std::vector<Vec3>& vel, const std::vector<FlowSeed>& s) {
    try {
      trace_surface_flow(g, p, Face::kWindward, vel, s);
    } catch (const ValidationError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(kIndex, v, {}).find("panel velocities = 249, violated constraint: one per panel (250)"),
            std::string::npos);
  EXPECT_NE(message(kIndex, uniform(g, Vec3::UnitX()), {{1.5, 0.5}}).find("seeds[0].u = 1.5"),
            std::string::npos);
  EXPECT_NE(message(GridParameters{{0.0, 1.0}, {0.0, 1.0}}, uniform(g, Vec3::UnitX()), {})
                .find("2 u and 2 v values"),
            std::string::npos);
}

}  // namespace
}  // namespace telltale::geometry
