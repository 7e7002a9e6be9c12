// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "geometry/mesh.h"
#include "geometry/rig_examples.h"

namespace tg = telltale::geometry;
using telltale::Vec3;
constexpr double kPi = telltale::constants::kPi;

TEST(Mesh, DefaultGridIs31By11WithFullCosineSpan) {
  const tg::MouldSurface s(tg::paper_test2_sail());
  const auto g = tg::mesh(s);
  ASSERT_EQ(g.ni, 31);
  ASSERT_EQ(g.nj, 11);
  for (int j = 0; j < g.nj; ++j)  // docs/theory.md §2: full cosine up the span; vertical luff from z = 1
    EXPECT_NEAR(g.at(0, j).z(), 1.0 + 10.0 * 0.5 * (1 - std::cos(kPi * j / 10.0)), 1e-12);
  // Equal chordwise: the chord-line projection of vertex i is i/30 of the chord.
  const Vec3 along = (g.at(30, 0) - g.at(0, 0)).normalized();
  for (int i = 0; i < g.ni; ++i) EXPECT_NEAR((g.at(i, 0) - g.at(0, 0)).dot(along), 5.0 * i / 30.0, 1e-12);
}

TEST(Mesh, OrientationPointsToWindward) {
  for (const auto& s : tg::masthead_sloop_rig().mould_surfaces()) {
    const auto g = tg::mesh(s, 20, 8, telltale::Spacing::kEqual, telltale::Spacing::kHalfCosine);
    for (int j = 0; j + 1 < g.nj; ++j)
      for (int i = 0; i + 1 < g.ni; ++i) {
        const Vec3 n = (g.at(i + 1, j) - g.at(i, j)).cross(g.at(i, j + 1) - g.at(i, j));
        EXPECT_LT(n.y(), 0.0) << s.plan().name << " panel " << i << "," << j;  // windward is -Y
      }
    EXPECT_LT(s.normal(0.5, 0.5).y(), 0.0);
  }
}

TEST(Mesh, SpacingValuesAndBadCounts) {
  const auto t = telltale::spacing_values(4, telltale::Spacing::kHalfCosine);
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.back(), 1.0);
  EXPECT_NEAR(t[2], 1 - std::cos(kPi / 4), 1e-15);
  const tg::MouldSurface s(tg::paper_test2_sail());
  EXPECT_THROW((void)tg::mesh(s, 0, 10), telltale::ValidationError);
  EXPECT_THROW((void)tg::mesh(s, 30, 5000), telltale::ValidationError);
}

TEST(Projection, RecoversParametersOfOffsetPoints) {
  tg::SailPlan p = tg::paper_test2_sail();
  p.stations = {{0.0, 0.1, 0.5, 0.0}, {1.0, 0.14, 0.5, 12.0}};  // twisted, varying camber
  const tg::MouldSurface s(p);
  for (double u : {0.1, 0.5, 0.9})
    for (double v : {0.05, 0.5, 0.95}) {
      const Vec3 q = s.point(u, v) + 0.05 * s.normal(u, v);  // 5 cm off along the normal
      const auto r = tg::project(s, q);
      ASSERT_EQ(r.status, tg::ProjectionStatus::kConverged);
      // Gauss-Newton converges to the closest point; 1e-7 in (u, v) ~ 0.5 um on a 5 m chord.
      EXPECT_NEAR(r.u, u, 1e-7);
      EXPECT_NEAR(r.v, v, 1e-7);
      EXPECT_NEAR(r.distance_m, 0.05, 1e-9);
    }
}

TEST(Projection, FarPointsAndBadInput) {
  const tg::MouldSurface s(tg::paper_test2_sail());
  for (double off : {-1.0, 0.5, 2.0}) {  // up to 2 m off a 3.5 m chord, both faces
    const Vec3 q = s.point(0.4, 0.5) + off * s.normal(0.4, 0.5);
    const auto r = tg::project(s, q);
    EXPECT_EQ(r.status, tg::ProjectionStatus::kConverged) << "offset " << off;
    EXPECT_NEAR(r.distance_m, std::abs(off), 1e-8)
        << "offset " << off;  // the foot of the normal is the closest point
    EXPECT_NEAR(r.u, 0.4, 1e-6);
  }
  EXPECT_THROW((void)tg::project(s, Vec3(NAN, 0, 0)), telltale::ValidationError);
}

TEST(Projection, ClampsToTheEdges) {
  const tg::MouldSurface s(tg::paper_test2_sail());
  const auto r = tg::project(s, s.point(1.0, 0.5) + Vec3(2.0, 0.0, 0.0) + Vec3(0, 0, 0.1));
  EXPECT_EQ(r.status, tg::ProjectionStatus::kConverged);
  EXPECT_NEAR(r.u, 1.0, 1e-12);  // beyond the leech: closest point on the leech edge
  const auto h = tg::project(s, Vec3(0.5, 0.2, 20.0));
  EXPECT_NEAR(h.v, 1.0, 1e-12);  // far above the head
}

TEST(Mesh, ExampleRigSailsDoNotTouch) {
  // A panel method needs the sails apart: the genoa's leech passes to leeward of the
  // main (overlap). Smallest vertex-to-vertex gap on 40 x 40 grids, upright and heeled.
  for (double heel : {0.0, 20.0}) {
    tg::Rig rig = tg::masthead_sloop_rig();
    rig.attitude.heel_deg = heel;
    const auto s = rig.mould_surfaces();
    const auto a = tg::mesh(s[0], 40, 40, telltale::Spacing::kEqual, telltale::Spacing::kEqual);
    const auto b = tg::mesh(s[1], 40, 40, telltale::Spacing::kEqual, telltale::Spacing::kEqual);
    double gap = 1e9;
    for (const Vec3& p : a.points_gff_m)
      for (const Vec3& q : b.points_gff_m) gap = std::min(gap, (p - q).norm());
    // Regression guard: 0.32 m measured (60 x 60 grids); 0.25 m is more than one
    // 30-panel chordwise spacing of either foot (main 0.16 m, genoa 0.22 m).
    EXPECT_GT(gap, 0.25) << "heel " << heel;
  }
}
