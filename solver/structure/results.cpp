// SPDX-License-Identifier: GPL-3.0-or-later
#include "structure/detail/results.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "structure/detail/assembly.h"

namespace telltale::structure {

CellStrain cell_strain(const Model& m, const std::vector<CordState>& cords, int i, int j) {
  const CordNumbering num(m.mould.ni, m.mould.nj);
  const int ids[6] = {num.u_cord(i, j),     num.u_cord(i, j + 1), num.v_cord(i, j),
                      num.v_cord(i + 1, j), num.diag_plus(i, j),  num.diag_minus(i, j)};
  const auto& g = m.mould;
  const Vec3 du = g.at(i + 1, j) - g.at(i, j) + g.at(i + 1, j + 1) - g.at(i, j + 1);
  const Vec3 dv = g.at(i, j + 1) - g.at(i, j) + g.at(i + 1, j + 1) - g.at(i + 1, j);
  const Vec3 e1 = du.normalized();
  const Vec3 e2 = du.cross(dv).normalized().cross(e1);
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (int id : ids) {
    const auto& c = cords[static_cast<size_t>(id)];
    if (c.rest_length_m <= 0.0) continue;
    const Vec3 d =
        (g.points_gff_m[static_cast<size_t>(c.node_b)] - g.points_gff_m[static_cast<size_t>(c.node_a)]) /
        c.rest_length_m;
    const double cs = d.dot(e1), sn = d.dot(e2);
    const Eigen::Vector3d row(cs * cs, sn * sn, 2 * cs * sn);
    ata += row * row.transpose();
    atb += row * c.strain;
  }
  const Eigen::Vector3d e = ata.ldlt().solve(atb);
  Eigen::Matrix2d t;
  t << e[0], e[2], e[2], e[1];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(t);
  CellStrain out;
  out.principal_min = es.eigenvalues()[0];
  out.principal_max = es.eigenvalues()[1];
  out.angle_from_u_rad = std::atan2(es.eigenvectors()(1, 1), es.eigenvectors()(0, 1));
  return out;
}

Result make_state(const Model& m, const StructuredGrid& current, const NodeLoads& loads) {
  Result r;
  r.positions = current;
  const auto& x = current.points_gff_m;
  const int n = m.node_count();
  r.displacement_gff_m.resize(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k)
    r.displacement_gff_m[static_cast<size_t>(k)] =
        x[static_cast<size_t>(k)] - m.mould.points_gff_m[static_cast<size_t>(k)];
  r.cords.reserve(m.cords.size());
  for (const Cord& c : m.cords) {
    CordState s{c.a, c.b, c.kind, c.strength_N, c.rest_length_m, 0.0, 0.0};
    if (c.rest_length_m > 0.0) {
      s.strain = (x[static_cast<size_t>(c.b)] - x[static_cast<size_t>(c.a)]).norm() / c.rest_length_m - 1.0;
      s.tension_N = cord_tension_N(c.strength_N, m.spec.poisson_ratio, s.strain);
    }
    r.cords.push_back(s);
  }
  for (int j = 0; j + 1 < m.mould.nj; ++j)
    for (int i = 0; i + 1 < m.mould.ni; ++i) r.cell_strains.push_back(cell_strain(m, r.cords, i, j));
  Assembly a;
  assemble(m, x, loads, AssemblyOptions{false, false, 0.0, 1.0}, a);
  r.reactions_gff_N.assign(static_cast<size_t>(n), Vec3::Zero());
  for (int k = 0; k < n; ++k)  // the support balances the node's cord and load forces
    if (m.is_fixed(k)) r.reactions_gff_N[static_cast<size_t>(k)] = -a.force_N.segment<3>(3 * k);
  r.residual_norm_N = free_residual(m, a).size() ? free_residual(m, a).cwiseAbs().maxCoeff() : 0.0;
  return r;
}

}  // namespace telltale::structure
