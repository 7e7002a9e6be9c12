// SPDX-License-Identifier: GPL-3.0-or-later
// The drawing policy of the surface streamlines (viz/streamlines.h): luff seeds,
// reseeding aft, the lift off the face. The tracer itself: tests/geometry/surface_flow_test.cpp.
#include <gtest/gtest.h>

#include "geometry/surface_flow.h"
#include "tests/common/flat_plate.h"
#include "tests/viz/fixture_sail.h"
#include "viz/streamlines.h"

namespace telltale::viz {
namespace {

using telltale::test::flat_plate;
using telltale::test::uniform;

using geometry::Face;

TEST(Streamlines, OffsetGoesToTheFaceAsked) {
  const StructuredGrid g = test::fixture_sail();  // cambered: dP/di x dP/dj points to windward (-Y here)
  StreamlineOptions o;
  o.offset_m = 0.05;
  const auto windward = face_streamlines(g, Face::kWindward, uniform(g, Vec3(1.0, 0.2, 0.0)), o);
  const auto leeward = face_streamlines(g, Face::kLeeward, uniform(g, Vec3(1.0, 0.2, 0.0)), o);
  o.offset_m = 0.0;
  const auto on = face_streamlines(g, Face::kWindward, uniform(g, Vec3(1.0, 0.2, 0.0)), o);
  ASSERT_EQ(windward.size(), 9u);
  ASSERT_EQ(leeward.size(), 9u);
  ASSERT_EQ(on.size(), 9u);
  const GridParameters index;
  for (std::size_t k = 0; k < windward.size(); ++k) {
    ASSERT_EQ(windward[k].points_gff_m.size(), on[k].points_gff_m.size());  // same path
    ASSERT_EQ(leeward[k].points_gff_m.size(), on[k].points_gff_m.size());
    for (std::size_t p = 0; p < on[k].points_gff_m.size(); ++p) {
      const Vec3 off_w = windward[k].points_gff_m[p] - on[k].points_gff_m[p];
      const Vec3 off_l = leeward[k].points_gff_m[p] - on[k].points_gff_m[p];
      // 1e-12 m: rounding of a 5 cm offset.
      EXPECT_NEAR(off_w.norm(), 0.05, 1e-12);
      EXPECT_NEAR((off_w + off_l).norm(), 0.0, 1e-12);  // the leeward lift is the opposite one
      EXPECT_LT(off_w.y(), 0.0);                        // the fixture's leeward side is +Y (port tack)
    }
  }
}

TEST(Streamlines, ReversedFlowIsReseededAftAndRunsForwardToTheLuff) {
  const StructuredGrid g = flat_plate();
  StreamlineOptions no_reseed;
  no_reseed.reseed_step = 0.0;
  EXPECT_TRUE(face_streamlines(g, Face::kWindward, uniform(g, Vec3(-1.0, 0.0, 0.0)), no_reseed)
                  .empty());  // leaves at the luff at once
  const auto lines = face_streamlines(g, Face::kWindward, uniform(g, Vec3(-1.0, 0.0, 0.0)), {});
  ASSERT_EQ(lines.size(), 9u);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const auto& l = lines[k];
    EXPECT_NEAR(l.points_gff_m.front().x(), 0.5, 1e-9);  // the first reseed: 10% of the 5 m chord
    EXPECT_NEAR(l.points_gff_m.front().z(), 10.0 * (k + 0.5) / 9.0, 1e-9);  // rows stay in order
    EXPECT_NEAR(l.points_gff_m.back().x(), 0.0, 1e-9);                      // out through the luff
  }
}

TEST(Streamlines, StalledFlowGivesNoLines) {
  const StructuredGrid g = flat_plate();
  EXPECT_TRUE(face_streamlines(g, Face::kLeeward, uniform(g, Vec3::Zero()), {}).empty());
}

}  // namespace
}  // namespace telltale::viz
