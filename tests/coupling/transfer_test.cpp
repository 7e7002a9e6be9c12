// SPDX-License-Identifier: GPL-3.0-or-later
#include "coupling/detail/transfer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace telltale::coupling {
namespace {

// A flat 3 m x 2 m plate in the X-Z plane, normal along -Y.
StructuredGrid plate(int ni, int nj) {
  StructuredGrid g(ni, nj);
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) g.at(i, j) = Vec3(3.0 * i / (ni - 1), 0.0, 2.0 * j / (nj - 1));
  return g;
}

void centres_of(const StructuredGrid& g, std::vector<Vec3>& c, std::vector<Vec3>& n) {
  for (int j = 0; j + 1 < g.nj; ++j)
    for (int i = 0; i + 1 < g.ni; ++i) {
      c.push_back(0.25 * (g.at(i, j) + g.at(i + 1, j) + g.at(i, j + 1) + g.at(i + 1, j + 1)));
      n.push_back(Vec3(0, -1, 0));
    }
}

TEST(PanelToNodeTransfer, ConstantFieldIsExactAndOffSurfaceNodesProject) {
  const StructuredGrid aero = plate(31, 11);
  std::vector<Vec3> c, n;
  centres_of(aero, c, n);
  std::vector<Vec3> nodes = plate(11, 11).points_gff_m;
  for (auto& p : nodes) p.y() += 0.05;  // 5 cm off the surface: the normal projection removes it
  const PanelToNodeTransfer t(c, n, nodes);
  for (double v : t.apply(std::vector<double>(c.size(), -1.25)))
    EXPECT_NEAR(v, -1.25, 1e-12);  // weights sum to 1
  for (double d : t.projection_distance_m()) EXPECT_NEAR(d, 0.05, 1e-12);
}

TEST(PanelToNodeTransfer, LinearFieldIsExactAtInteriorNodes) {
  const StructuredGrid aero = plate(31, 11);
  std::vector<Vec3> c, n;
  centres_of(aero, c, n);
  std::vector<double> f;
  for (const auto& p : c) f.push_back(2.0 * p.x() - p.z());
  const std::vector<Vec3> nodes = plate(11, 11).points_gff_m;
  const PanelToNodeTransfer t(c, n, nodes);
  const auto v = t.apply(f);
  for (int j = 0; j < 11; ++j)
    for (int i = 0; i < 11; ++i) {
      const size_t k = static_cast<size_t>(j * 11 + i);
      const double exact = 2.0 * nodes[k].x() - nodes[k].z();
      if (i > 0 && i < 10 && j > 0 && j < 10) {
        // Interior nodes sit on aero vertices: the 4 nearest centres are symmetric about
        // the node, so the weighted mean of a linear field is exact (round-off only).
        EXPECT_NEAR(v[k], exact, 1e-9) << i << "," << j;
      } else {
        // Edge and corner nodes: the 4 nearest centres all lie on the inner side, at most
        // 0.25 m away in x and 0.3 m in z (corner (0, 2): centres (0.05|0.15|0.25, 1.9) and
        // (0.05, 1.7)); a weighted mean of values is bounded by the extreme offsets:
        // |df| <= 2 x 0.25 + 1 x 0.3 = 0.8. (The IDW transfer is only first order at edges.)
        EXPECT_NEAR(v[k], exact, 0.8) << i << "," << j;
      }
    }
  EXPECT_NEAR(v[5 * 11 + 5], 2.0 * 1.5 - 1.0, 1e-9);  // centre node: symmetric neighbours
}

// distribute(): the panel forces' total reaches the nodes to round-off, on a structures grid
// finer than the aero grid (every panel used by some node) and on a coarser one (most panels
// used by none: they go whole to their nearest node); a single panel's force stays local.
TEST(PanelToNodeTransfer, DistributeConservesTheTotalAndStaysLocal) {
  const StructuredGrid aero = plate(31, 11);
  std::vector<Vec3> c, n;
  centres_of(aero, c, n);
  std::vector<Vec3> f;
  Vec3 total = Vec3::Zero();
  for (const auto& p : c) {
    f.emplace_back(1.0 + p.x() * p.z(), 0.1 * p.x(), std::sin(p.z()));
    total += f.back();
  }
  for (const int nodes_i : {61, 7}) {
    const std::vector<Vec3> nodes = plate(nodes_i, 5).points_gff_m;
    const PanelToNodeTransfer t(c, n, nodes);
    Vec3 sum = Vec3::Zero();
    for (const Vec3& v : t.distribute(f)) sum += v;
    // 300 panels, each split in at most 4 parts whose weights sum to 1: round-off only.
    EXPECT_LT((sum - total).norm(), 1e-12 * total.norm()) << nodes_i;
    std::vector<Vec3> one(c.size(), Vec3::Zero());
    one[155] = Vec3(0.0, 0.0, 2.0);  // the panel centred at (0.55, 1.1)
    const auto d = t.distribute(one);
    for (std::size_t k = 0; k < nodes.size(); ++k)
      if (d[k].norm() > 0.0) {
        // Its share goes to nodes within one structures cell of it (0.5 m x 0.5 m: 0.71 m).
        EXPECT_LT((nodes[k] - c[155]).norm(), 0.75) << nodes_i << " node " << k;
      }
  }
  EXPECT_THROW((void)PanelToNodeTransfer(c, n, plate(7, 5).points_gff_m).distribute({Vec3::Zero()}),
               std::invalid_argument);
}

TEST(NaturalCubicSpline, LinearDataAndKnotsAreExact) {
  const std::vector<double> x{0.0, 0.1, 0.35, 0.6, 1.0}, y{1.0, 1.2, 1.7, 2.2, 3.0};  // y = 1 + 2x
  const auto s = natural_cubic_spline(x, y, {0.0, 0.05, 0.5, 0.99, 1.0});
  EXPECT_NEAR(s[1], 1.1, 1e-12);
  EXPECT_NEAR(s[2], 2.0, 1e-12);
  EXPECT_NEAR(s[3], 2.98, 1e-12);
  const std::vector<double> yk{0.0, 1.0, -1.0, 0.5, 2.0};
  const auto k = natural_cubic_spline(x, yk, x);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(k[i], yk[i], 1e-12);
}

TEST(NaturalCubicSpline, SmoothFunctionConvergesFourthOrderInside) {
  auto err = [](int n) {
    std::vector<double> x, y;
    for (int k = 0; k <= n; ++k) {
      x.push_back(double(k) / n);
      y.push_back(std::sin(M_PI * x.back()));  // zero curvature at both ends: the natural end condition holds
    }
    double e = 0;
    std::vector<double> xs;
    for (int k = 0; k <= 200; ++k) xs.push_back(k / 200.0);
    const auto s = natural_cubic_spline(x, y, xs);
    for (size_t k = 0; k < xs.size(); ++k) e = std::max(e, std::abs(s[k] - std::sin(M_PI * xs[k])));
    return e;
  };
  // Fourth order: halving h divides the error by ~16; 10 asks for clearly better than third order.
  EXPECT_GT(err(10) / err(20), 10.0);
  EXPECT_LT(err(10), 1e-4);
}

TEST(FlyingAeroGrid, UniformDisplacementShiftsEveryAeroPoint) {
  const StructuredGrid mould = plate(31, 11);
  std::vector<double> au, av, su, sv;
  for (int i = 0; i < 31; ++i) au.push_back(i / 30.0);
  for (int j = 0; j < 11; ++j) av.push_back(j / 10.0);
  for (int i = 0; i < 6; ++i) su.push_back(i / 5.0);
  for (int j = 0; j < 4; ++j) sv.push_back(j / 3.0);
  const std::vector<Vec3> d(24, Vec3(0.1, 0.2, -0.05));
  const StructuredGrid f = interpolate_flying_aero_grid(mould, {au, av}, {su, sv}, d);
  for (size_t k = 0; k < f.points_gff_m.size(); ++k)
    EXPECT_NEAR((f.points_gff_m[k] - mould.points_gff_m[k] - Vec3(0.1, 0.2, -0.05)).norm(), 0.0, 1e-12);
}

TEST(FlyingAeroGrid, ArcDisplacementIsFollowedBetweenStructuresNodes) {
  // Deflection y = 0.3 sin(pi u) sin(pi v): 10 x 10 structures intervals, checked on 30 x 10.
  const StructuredGrid mould = plate(31, 11);
  std::vector<double> au, av, su, sv;
  for (int i = 0; i < 31; ++i) au.push_back(i / 30.0);
  for (int j = 0; j < 11; ++j) av.push_back(j / 10.0);
  for (int i = 0; i < 11; ++i) su.push_back(i / 10.0);
  sv = su;
  std::vector<Vec3> d;
  for (double v : sv)
    for (double u : su) d.emplace_back(0, 0.3 * std::sin(M_PI * u) * std::sin(M_PI * v), 0);
  const StructuredGrid f = interpolate_flying_aero_grid(mould, {au, av}, {su, sv}, d);
  double worst = 0;
  for (int j = 0; j < 11; ++j)
    for (int i = 0; i < 31; ++i)
      worst =
          std::max(worst, std::abs(f.at(i, j).y() - 0.3 * std::sin(M_PI * au[i]) * std::sin(M_PI * av[j])));
  // Cubic spline error ~ h^4 f''''/384 = 0.1^4 * 0.3 pi^4 / 384 ~ 8e-6 m per direction.
  EXPECT_LT(worst, 5e-5);
}

}  // namespace
}  // namespace telltale::coupling
