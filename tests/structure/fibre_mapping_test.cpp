// SPDX-License-Identifier: GPL-3.0-or-later
// Fibre -> cord strength mapping (paper: a fibre's strength goes to the nearest cords of each
// cell it crosses by orientation; requirement: the total along the fibre is conserved).
#include <gtest/gtest.h>

#include <cmath>

#include "structure/detail/fibre_mapping.h"
#include "structure/detail/model.h"
#include "structure/layouts.h"
#include "structure/membrane.h"
#include "structure_test_util.h"

namespace telltale::structure {
namespace {

// A cambered, non-uniform mould so that cells are neither square nor flat.
StructuredGrid cambered_mould(int nu, int nv) {
  StructuredGrid g(nu + 1, nv + 1);
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const double u = static_cast<double>(i) / nu, v = static_cast<double>(j) / nv;
      const double chord = 3.0 - 1.5 * v;
      g.at(i, j) = Vec3(0.3 * v + chord * u, 0.4 * chord * u * (1 - u), 6.0 * v);
    }
  return g;
}

double strength_length(const std::vector<Cord>& cords) {
  double s = 0.0;
  for (const auto& c : cords) s += c.strength_N * c.rest_length_m;
  return s;
}

TEST(FibreMapping, FreeFormFibresConserveStrengthLength) {
  const StructuredGrid g = cambered_mould(9, 7);
  const GridParameters mp = GridParameters::equal(g.ni, g.nj);
  std::vector<Fibre> fibres = {
      {{Vec2(0.0, 0.1), Vec2(0.37, 0.52), Vec2(0.9, 0.61), Vec2(1.0, 1.0)}, {}, 1200.0},
      {{Vec2(0.05, 0.95), Vec2(0.95, 0.05)}, {}, 800.0},
      {{Vec2(0.5, 0.0), Vec2(0.5, 1.0)}, {}, 300.0},  // exactly on a grid column
  };
  const auto strings = string_layout(SailCorner::kClew, 12, 500.0);
  fibres.insert(fibres.end(), strings.begin(), strings.end());
  std::vector<Cord> cords = build_cords(g, BaseMaterial{});
  Validator v;
  const FibreMappingTotals t = map_fibres(g, mp, fibres, cords, v);
  ASSERT_TRUE(v.ok()) << v.message();
  ASSERT_GT(t.fibre_strength_length_Nm, 0.0);
  // Conservation is exact by construction (angle weights and position weights each sum to
  // one): only round-off remains, 1e-12 relative.
  EXPECT_NEAR(strength_length(cords), t.fibre_strength_length_Nm, 1e-12 * t.fibre_strength_length_Nm);
  EXPECT_NEAR(t.cord_strength_length_Nm, t.fibre_strength_length_Nm, 1e-12 * t.fibre_strength_length_Nm);
}

TEST(FibreMapping, FibreAlongUGoesToTheTwoUCordsOfItsCells) {
  // A straight fibre along u at a quarter of a cell height: 3/4 of its strength to the lower
  // u-cords, 1/4 to the upper ones, nothing to v or diagonal cords (flat square cells).
  const StructuredGrid g = testing::flat_mould(4, 4, 1.0, 1.0);
  const GridParameters mp = GridParameters::equal(g.ni, g.nj);
  std::vector<Cord> cords = build_cords(g, BaseMaterial{});
  Validator v;
  map_fibres(g, mp, {{{Vec2(0.0, 0.25 + 0.0625), Vec2(1.0, 0.25 + 0.0625)}, {}, 1000.0}}, cords, v);
  ASSERT_TRUE(v.ok());
  const CordNumbering num(5, 5);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(cords[static_cast<size_t>(num.u_cord(i, 1))].strength_N, 750.0, 1e-9);  // exact split
    EXPECT_NEAR(cords[static_cast<size_t>(num.u_cord(i, 2))].strength_N, 250.0, 1e-9);
  }
  for (const auto& c : cords) {
    if (c.kind != CordKind::kU) {
      EXPECT_EQ(c.strength_N, 0.0);
    }
  }
}

TEST(FibreMapping, FibreAtFortyFiveDegreesGoesToTheDiagonal) {
  const StructuredGrid g = testing::flat_mould(4, 4, 1.0, 1.0);
  std::vector<Cord> cords = build_cords(g, BaseMaterial{});
  Validator v;
  map_fibres(g, GridParameters::equal(g.ni, g.nj), {{{Vec2(0.0, 0.0), Vec2(1.0, 1.0)}, {}, 1000.0}}, cords,
             v);
  const CordNumbering num(5, 5);
  for (int k = 0; k < 4; ++k)  // the fibre runs along each diag+ cord: all of AE to it
    EXPECT_NEAR(cords[static_cast<size_t>(num.diag_plus(k, k))].strength_N, 1000.0, 1e-9);
}

TEST(FibreMapping, FibreGivenIn3dMatchesTheSameFibreInUV) {
  const StructuredGrid g = cambered_mould(6, 5);
  const GridParameters mp = GridParameters::equal(g.ni, g.nj);
  // Points on the mould: cell corners and mid-edge points, so the bilinear surface holds them.
  const std::vector<Vec2> uv = {Vec2(0.0, 0.2), Vec2(0.5, 0.6), Vec2(1.0, 0.8)};
  Fibre f3;
  f3.strength_N = 500.0;
  for (const Vec2& q : uv) {
    Vec2 back;
    const int i = static_cast<int>(q.x() * 6 + 1e-9), j = static_cast<int>(q.y() * 5 + 1e-9);
    const double s = q.x() * 6 - i, r = q.y() * 5 - j;
    const int i1 = std::min(i + 1, 6), j1 = std::min(j + 1, 5);
    f3.points_gff_m.push_back((1 - s) * (1 - r) * g.at(i, j) + s * (1 - r) * g.at(i1, j) +
                              s * r * g.at(i1, j1) + (1 - s) * r * g.at(i, j1));
    EXPECT_LT(project_to_mould(g, mp, f3.points_gff_m.back(), back), 1e-9);
    EXPECT_NEAR((back - q).norm(), 0.0, 1e-6);  // the projection finds the same (u, v)
  }
  std::vector<Cord> a = build_cords(g, BaseMaterial{}), b = a;
  Validator v;
  map_fibres(g, mp, {{uv, {}, 500.0}}, a, v);
  map_fibres(g, mp, {f3}, b, v);
  ASSERT_TRUE(v.ok()) << v.message();
  for (size_t k = 0; k < a.size(); ++k)
    EXPECT_NEAR(a[k].strength_N, b[k].strength_N, 1e-4);  // projection 1e-6
}

TEST(FibreMapping, LayoutPresetsStayOnTheSailAndConserve) {
  const StructuredGrid g = cambered_mould(10, 8);
  const GridParameters mp = GridParameters::equal(g.ni, g.nj);
  for (const auto& layout :
       {cross_cut_layout(20, 100.0), tri_radial_layout(15, 100.0),
        string_layout(SailCorner::kHead, 15, 100.0), string_layout(SailCorner::kTack, 15, 100.0)}) {
    std::vector<Cord> cords = build_cords(g, BaseMaterial{});
    Validator v;
    const auto t = map_fibres(g, mp, layout, cords, v);
    EXPECT_TRUE(v.ok()) << v.message();
    EXPECT_NEAR(strength_length(cords), t.fibre_strength_length_Nm, 1e-12 * t.fibre_strength_length_Nm);
  }
  // Cross-cut fibres lie along u: only u-cords gain strength.
  std::vector<Cord> cords = build_cords(testing::flat_mould(4, 4, 1.0, 1.0), BaseMaterial{});
  const StructuredGrid flat = testing::flat_mould(4, 4, 1.0, 1.0);
  Validator v;
  map_fibres(flat, GridParameters::equal(flat.ni, flat.nj), cross_cut_layout(8, 100.0), cords, v);
  for (const auto& c : cords) {
    if (c.kind != CordKind::kU) {
      EXPECT_EQ(c.strength_N, 0.0);
    }
  }
}

TEST(FibreMapping, BaseMaterialStrengthPerWidthTimesTributaryWidth) {
  // 1 m x 1 m, 4 x 2 cells: an interior u-cord has tributary width 0.5 m (two half cells of
  // 0.5 m), an edge u-cord 0.25 m; S_u = 1000 N/m. Diagonal: cell area 0.125 / length.
  const StructuredGrid g = testing::flat_mould(4, 2, 1.0, 1.0);
  const auto cords = build_cords(g, {1000.0, 2000.0, 3000.0});
  const CordNumbering num(5, 3);
  EXPECT_NEAR(cords[static_cast<size_t>(num.u_cord(1, 1))].strength_N, 500.0, 1e-9);
  EXPECT_NEAR(cords[static_cast<size_t>(num.u_cord(1, 0))].strength_N, 250.0, 1e-9);
  EXPECT_NEAR(cords[static_cast<size_t>(num.v_cord(2, 0))].strength_N, 2000.0 * 0.25, 1e-9);
  EXPECT_NEAR(cords[static_cast<size_t>(num.diag_plus(0, 0))].strength_N,
              3000.0 * 0.125 / std::hypot(0.25, 0.5), 1e-9);
  // denier: 1600 g / 9000 m of PEN (1360 kg/m^3), 25 GPa: A = 1.307e-7 m^2, AE = 3268 N
  EXPECT_NEAR(Fibre::strength_from_denier(1600.0, 25.0, 1360.0), 1600.0 / 9e6 / 1360.0 * 25e9, 1e-9);
}

}  // namespace
}  // namespace telltale::structure
