// SPDX-License-Identifier: GPL-3.0-or-later
#include "structure/detail/network.h"

namespace telltale::structure {

Vec3 cell_area_vector(const StructuredGrid& g, const std::vector<Vec3>& x, int i, int j) {
  const Vec3& p1 = x[static_cast<size_t>(j * g.ni + i)];
  const Vec3& p2 = x[static_cast<size_t>(j * g.ni + i + 1)];
  const Vec3& p3 = x[static_cast<size_t>((j + 1) * g.ni + i + 1)];
  const Vec3& p4 = x[static_cast<size_t>((j + 1) * g.ni + i)];
  return 0.5 * (p3 - p1).cross(p4 - p2);
}

namespace {

Cord make_cord(const StructuredGrid& g, int a, int b, CordKind kind) {
  Cord c;
  c.a = a;
  c.b = b;
  c.kind = kind;
  c.rest_length_m = (g.points_gff_m[static_cast<size_t>(b)] - g.points_gff_m[static_cast<size_t>(a)]).norm();
  return c;
}

}  // namespace

std::vector<Cord> build_cords(const StructuredGrid& g, const BaseMaterial& m) {
  const CordNumbering num(g.ni, g.nj);
  std::vector<Cord> cords(static_cast<size_t>(num.count()));
  for (int j = 0; j < g.nj; ++j)
    for (int i = 0; i + 1 < g.ni; ++i)
      cords[static_cast<size_t>(num.u_cord(i, j))] =
          make_cord(g, num.node(i, j), num.node(i + 1, j), CordKind::kU);
  for (int j = 0; j + 1 < g.nj; ++j)
    for (int i = 0; i < g.ni; ++i)
      cords[static_cast<size_t>(num.v_cord(i, j))] =
          make_cord(g, num.node(i, j), num.node(i, j + 1), CordKind::kV);
  for (int j = 0; j + 1 < g.nj; ++j) {
    for (int i = 0; i + 1 < g.ni; ++i) {
      auto& dp = cords[static_cast<size_t>(num.diag_plus(i, j))];
      auto& dm = cords[static_cast<size_t>(num.diag_minus(i, j))];
      dp = make_cord(g, num.node(i, j), num.node(i + 1, j + 1), CordKind::kDiagonalPlus);
      dm = make_cord(g, num.node(i + 1, j), num.node(i, j + 1), CordKind::kDiagonalMinus);
      // A cell's material along a direction is a strip of width area / length; the two edge
      // cords of a direction share it (each edge cord also gets half from the next cell).
      const double area = cell_area_vector(g, g.points_gff_m, i, j).norm();
      auto give = [&](int idx, double s_per_m, double share) {
        auto& c = cords[static_cast<size_t>(idx)];
        if (c.rest_length_m > 0.0) c.strength_N += share * s_per_m * area / c.rest_length_m;
      };
      give(num.u_cord(i, j), m.strength_u_N_per_m, 0.5);
      give(num.u_cord(i, j + 1), m.strength_u_N_per_m, 0.5);
      give(num.v_cord(i, j), m.strength_v_N_per_m, 0.5);
      give(num.v_cord(i + 1, j), m.strength_v_N_per_m, 0.5);
      give(num.diag_plus(i, j), m.strength_diagonal_N_per_m, 1.0);
      give(num.diag_minus(i, j), m.strength_diagonal_N_per_m, 1.0);
    }
  }
  return cords;
}

void add_edge_reinforcements(const StructuredGrid& g, const std::vector<EdgeReinforcement>& edges,
                             std::vector<Cord>& cords) {
  const CordNumbering num(g.ni, g.nj);
  for (const auto& e : edges) {
    if (e.edge == SailEdge::kLuff || e.edge == SailEdge::kLeech) {
      const int i = e.edge == SailEdge::kLuff ? 0 : g.ni - 1;
      for (int j = 0; j + 1 < g.nj; ++j)
        cords[static_cast<size_t>(num.v_cord(i, j))].strength_N += e.strength_N;
    } else {
      const int j = e.edge == SailEdge::kFoot ? 0 : g.nj - 1;
      for (int i = 0; i + 1 < g.ni; ++i)
        cords[static_cast<size_t>(num.u_cord(i, j))].strength_N += e.strength_N;
    }
  }
}

}  // namespace telltale::structure
