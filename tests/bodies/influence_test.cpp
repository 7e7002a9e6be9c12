// SPDX-License-Identifier: GPL-3.0-or-later
// The exact constant source / doublet panel influences (Hess & Smith 1967, Newman 1986)
// against brute-force quadrature, their gradients, their jumps, and the far field.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "bodies/influence.h"
#include "core/constants.h"

namespace telltale::bodies {
namespace {

// A skewed, non-rectangular flat quadrilateral, tilted in space.
Panel test_panel() {
  BodyMesh m;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized())).toRotationMatrix();
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(1.2, 0.1, 0), Vec3(1.0, 0.9, 0), Vec3(-0.1, 0.7, 0)})
    m.vertices_gff_m.push_back(R * p + Vec3(0.3, -0.2, 0.5));
  m.panels.push_back({0, 1, 2, 3});
  return make_panels(m)[0];
}

// Gauss-Legendre on the bilinear map of the flat quad: potentials by brute force.
PotentialInfluence quadrature(const Panel& p, const Vec3& x) {
  constexpr int kN = 48;  // 48 x 48 points: 1e-9 relative at a panel size or more away
  std::vector<double> t(kN), w(kN);
  for (int i = 0; i < kN; ++i) {  // Golub-Welsch would do; Newton on P_N is enough here
    double z = std::cos(constants::kPi * (i + 0.75) / (kN + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= kN; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = kN * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    t[size_t(i)] = 0.5 * (z + 1.0);
    w[size_t(i)] = 1.0 / ((1.0 - z * z) * dp * dp);
  }
  auto corner = [&](int k) {
    return Vec3(p.centroid_gff_m + p.local_m[size_t(k)].x() * p.e1 + p.local_m[size_t(k)].y() * p.e2);
  };
  PotentialInfluence out;
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j) {
      const double u = t[size_t(i)], v = t[size_t(j)];
      const Vec3 q = (1 - u) * (1 - v) * corner(0) + u * (1 - v) * corner(1) + u * v * corner(2) +
                     (1 - u) * v * corner(3);
      const Vec3 du = (1 - v) * (corner(1) - corner(0)) + v * (corner(2) - corner(3));
      const Vec3 dv = (1 - u) * (corner(3) - corner(0)) + u * (corner(2) - corner(1));
      const double ds = du.cross(dv).norm() * w[size_t(i)] * w[size_t(j)];
      const Vec3 d = x - q;
      const double r = d.norm();
      out.source += -ds / (4 * constants::kPi * r);
      out.doublet += ds * p.normal.dot(d) / (4 * constants::kPi * r * r * r);
    }
  return out;
}

const std::vector<Vec3> kOffsets = {Vec3(0.2, 0.3, 0.9), Vec3(-1.1, 0.4, -0.6), Vec3(2.0, -1.5, 0.3),
                                    Vec3(0.1, 0.1, -1.7), Vec3(1.6, 1.6, 1.6)};

TEST(Influence, PotentialsMatchQuadrature) {
  const Panel p = test_panel();
  for (const Vec3& d : kOffsets) {
    const Vec3 x = p.centroid_gff_m + d;
    const auto exact = potential_influence_exact(p, x, false);
    const auto quad = quadrature(p, x);
    // 48-point Gauss at >= 0.6 panel sizes from the panel: 1e-9 of the value
    EXPECT_NEAR(exact.source, quad.source, 1e-9 * std::abs(quad.source));
    EXPECT_NEAR(exact.doublet, quad.doublet, 1e-9 * std::abs(quad.source));
  }
}

TEST(Influence, VelocitiesAreTheGradientsOfThePotentials) {
  const Panel p = test_panel();
  const double h = 1e-5;  // central differences: error h^2 |phi'''| ~ 1e-10, round-off 1e-16/h ~ 1e-11
  for (const Vec3& d : kOffsets) {
    const Vec3 x = p.centroid_gff_m + 0.5 * d;
    const auto v = velocity_influence_exact(p, x);
    for (int c = 0; c < 3; ++c) {
      const Vec3 e = Vec3::Unit(c) * h;
      const auto a = potential_influence_exact(p, x + e, false),
                 b = potential_influence_exact(p, x - e, false);
      EXPECT_NEAR(v.source(c), (a.source - b.source) / (2 * h), 1e-8);
      EXPECT_NEAR(v.doublet(c), (a.doublet - b.doublet) / (2 * h), 1e-8);
    }
  }
}

TEST(Influence, JumpsAcrossThePanel) {
  const Panel p = test_panel();
  const double eps = 1e-9;  // the jumps are reached to O(eps / panel size)
  const Vec3 out = p.centroid_gff_m + eps * p.normal, in = p.centroid_gff_m - eps * p.normal;
  EXPECT_NEAR(potential_influence_exact(p, out, false).doublet, 0.5, 1e-8);
  EXPECT_NEAR(potential_influence_exact(p, in, false).doublet, -0.5, 1e-8);
  EXPECT_NEAR(potential_influence_exact(p, in, true).doublet, -0.5, 1e-15);  // the self term
  // the source's normal velocity jumps by sigma: +1/2 outside, -1/2 inside
  EXPECT_NEAR(velocity_influence_exact(p, out).source.dot(p.normal), 0.5, 1e-8);
  EXPECT_NEAR(velocity_influence_exact(p, in).source.dot(p.normal), -0.5, 1e-8);
  // the source potential is continuous: self value = the limit from either side
  EXPECT_NEAR(potential_influence_exact(p, in, true).source, potential_influence_exact(p, out, false).source,
              1e-8);
}

TEST(Influence, FarFieldBeyondFiveDiameters) {
  const Panel p = test_panel();
  const InfluenceOptions opt;  // far_ratio = 5
  for (const Vec3& d : kOffsets) {
    const Vec3 x = p.centroid_gff_m + d.normalized() * (5.01 * p.diameter_m);
    const auto far = potential_influence(p, x, opt), exact = potential_influence_exact(p, x, false);
    const auto vf = velocity_influence(p, x, opt), ve = velocity_influence_exact(p, x);
    // The first omitted terms are the panel's second moments: (size / r)^2 / 24 ~ 2e-3
    // of the monopole at 5 diameters (size ~ diameter / 1.4); 3e-3 of the monopole's scale.
    const double mono = p.area_m2 / (4 * constants::kPi * 5.01 * p.diameter_m);
    EXPECT_NEAR(far.source, exact.source, 3e-3 * mono);
    EXPECT_NEAR(far.doublet, exact.doublet, 3e-3 * mono / (5.01 * p.diameter_m) * 3.0);
    EXPECT_NEAR((vf.source - ve.source).norm(), 0.0, 3e-3 * mono / (5.01 * p.diameter_m) * 3.0);
  }
}

}  // namespace
}  // namespace telltale::bodies
