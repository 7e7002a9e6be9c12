// SPDX-License-Identifier: GPL-3.0-or-later
// The one centre of effort (geometry/centre_of_effort.h) on force systems with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "geometry/centre_of_effort.h"

namespace telltale::geometry {
namespace {

// A flat plate in Y = 0, chord 0 <= X <= 4 m, span 1 <= Z <= 9 m, loaded by point forces
// along +Y that fall linearly from luff to leech (a triangular chordwise load, the
// thin-aerofoil picture of a loaded luff) and are uniform up the span. The resultant acts
// through the load's centroid: X = c/3 from the luff, Z = 5 m; the force line is parallel
// to Y and crosses the plane Y = 0 (the plate's mean Y) at (4/3, 0, 5).
TEST(CentreOfEffort, TriangularChordwiseLoadActsAtAThirdOfTheChord) {
  const int n = 400, m = 8;
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  std::vector<double> area;
  std::vector<Vec3> centre;
  for (int j = 0; j < m; ++j) {
    const double z = 1.0 + 8.0 * (j + 0.5) / m;
    for (int i = 0; i < n; ++i) {
      const double x = 4.0 * (i + 0.5) / n;
      const Vec3 f(0.0, 10.0 * (1.0 - x / 4.0), 0.0);
      force += f;
      moment += Vec3(x, 0.0, z).cross(f);
      area.push_back(4.0 / n * 8.0 / m);
      centre.emplace_back(x, 0.0, z);
    }
  }
  const double plane_y = centre_of_effort_plane_y_m(area, centre);
  EXPECT_EQ(plane_y, 0.0);
  const Vec3 ce = centre_of_effort_gff_m(force, moment, plane_y);
  // Midpoint sums of a linear load: X_cp = c/3 + c/(6 n^2) (the 1/n^2 term is the sum's
  // own error; 4/(6*400^2) = 4e-6 m), so 1e-5 m.
  EXPECT_NEAR(ce.x(), 4.0 / 3.0, 1e-5);
  EXPECT_NEAR(ce.y(), 0.0, 1e-12);
  EXPECT_NEAR(ce.z(), 5.0, 1e-12);
}

TEST(CentreOfEffort, IsWhereTheForceLineCrossesThePlane) {
  // One force F through A: the CE is the point A + k F with Y = plane_y.
  const Vec3 a(1.0, 2.0, 3.0), f(300.0, -400.0, 50.0);
  const double plane_y = 0.5;
  const Vec3 ce = centre_of_effort_gff_m(f, a.cross(f), plane_y);
  const Vec3 expected = a + (plane_y - a.y()) / f.y() * f;
  // 1e-12 m: rounding of r0 = F x M / |F|^2 at metre magnitudes.
  EXPECT_LT((ce - expected).norm(), 1e-12);
  // A couple about F (a wrench with pitch) does not move the axis.
  const Vec3 pitched = centre_of_effort_gff_m(f, a.cross(f) + 50.0 * f.normalized(), plane_y);
  EXPECT_LT((pitched - expected).norm(), 1e-12);
  // No force, or a force parallel to the plane: no crossing.
  EXPECT_FALSE(centre_of_effort_gff_m(Vec3::Zero(), Vec3(1, 2, 3), plane_y).allFinite());
  EXPECT_FALSE(centre_of_effort_gff_m(Vec3(1.0, 0.0, 0.0), Vec3(0, 0, 1), plane_y).allFinite());
}

TEST(CentreOfEffort, ThePlaneIsTheAreaWeightedMeanY) {
  EXPECT_DOUBLE_EQ(centre_of_effort_plane_y_m({1.0, 3.0}, {Vec3(0, 1, 0), Vec3(0, 2, 0)}), 1.75);
  EXPECT_EQ(centre_of_effort_plane_y_m({}, {}), 0.0);
}

}  // namespace
}  // namespace telltale::geometry
