// SPDX-License-Identifier: GPL-3.0-or-later
#include "structure/detail/model.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace telltale::structure {

Model::Model(const StructuredGrid& mould_in, const MembraneSpec& spec_in) : mould(mould_in), spec(spec_in) {
  spec.validate(mould).throw_if_any();
  params = spec.grid_on(mould);
  cords = build_cords(mould, spec.material);
  add_edge_reinforcements(mould, spec.edge_reinforcements, cords);
  Validator fibre_problems;
  fibre_totals = map_fibres(mould, params, spec.fibres, cords, fibre_problems);
  fibre_problems.throw_if_any();
  for (const auto& c : cords) max_strength_N = std::max(max_strength_N, c.strength_N);
  Eigen::AlignedBox3d box;
  for (const auto& p : mould.points_gff_m) box.extend(p);
  size_m = std::max(box.diagonal().norm(), 1e-12);
  build_supports();
  build_battens();
  build_areas();
}

void Model::build_supports() {
  const int n = node_count();
  std::vector<char> fixed(static_cast<size_t>(n), 0);
  prescribed_disp_gff_m.assign(static_cast<size_t>(n), Vec3::Zero());
  const auto& c = spec.constraints;
  for (SailEdge e : c.fixed_edges) {
    for (int j = 0; j < mould.nj; ++j)
      for (int i = 0; i < mould.ni; ++i) {
        const bool on = (e == SailEdge::kLuff && i == 0) || (e == SailEdge::kLeech && i == mould.ni - 1) ||
                        (e == SailEdge::kFoot && j == 0) || (e == SailEdge::kHead && j == mould.nj - 1);
        if (on) fixed[static_cast<size_t>(j * mould.ni + i)] = 1;
      }
  }
  for (const auto& f : c.fixed_nodes) fixed[static_cast<size_t>(f.j * mould.ni + f.i)] = 1;
  for (const auto& p : c.prescribed) {
    const auto k = static_cast<size_t>(p.node.j * mould.ni + p.node.i);
    fixed[k] = 1;
    prescribed_disp_gff_m[k] = p.displacement_gff_m;
  }
  for (const auto& s : c.springs) {
    const int k = s.node.j * mould.ni + s.node.i;
    springs.push_back({k, s.stiffness_N_per_m,
                       s.anchor_at_mould ? mould.points_gff_m[static_cast<size_t>(k)] : s.anchor_gff_m});
  }
  free_index.assign(static_cast<size_t>(n), -1);
  free_count = 0;
  for (int k = 0; k < n; ++k)
    if (!fixed[static_cast<size_t>(k)]) free_index[static_cast<size_t>(k)] = free_count++;
}

void Model::build_battens() {
  for (const auto& b : spec.battens) {
    const int last = b.i_last < 0 ? mould.ni - 1 : b.i_last;
    const int j = b.row_j;
    for (int i = b.i_first; i <= last; ++i) {
      const int k = j * mould.ni + i;
      if (i < last && b.end_load_N > 0.0) batten_struts.push_back({k, k + 1, b.end_load_N});
      if (i == b.i_first || i == last || b.bending_stiffness_Nm2 <= 0.0) continue;
      const Vec3& pa = mould.at(i - 1, j);
      const Vec3& pb = mould.at(i, j);
      const Vec3& pc = mould.at(i + 1, j);
      const double h1 = (pb - pa).norm(), h2 = (pc - pb).norm();
      if (h1 <= 0.0 || h2 <= 0.0) continue;
      BattenTriple t;
      t.nodes = {k - 1, k, k + 1};
      // Second derivative on an uneven 3-point stencil.
      t.weights = {2.0 / (h1 * (h1 + h2)), -2.0 / (h1 * h2), 2.0 / (h2 * (h1 + h2))};
      const Vec3 tan = (pc - pa).normalized();
      t.p_perp = Eigen::Matrix3d::Identity() - tan * tan.transpose();
      t.ei_span = b.bending_stiffness_Nm2 * 0.5 * (h1 + h2);
      batten_triples.push_back(t);
    }
  }
}

void Model::build_areas() {
  const int n = node_count();
  mould_area_m2.assign(static_cast<size_t>(n), 0.0);
  std::vector<Vec3> s(static_cast<size_t>(n), Vec3::Zero());
  for (int j = 0; j + 1 < mould.nj; ++j)
    for (int i = 0; i + 1 < mould.ni; ++i) {
      const Vec3 a = cell_area_vector(mould, mould.points_gff_m, i, j);
      for (int k :
           {j * mould.ni + i, j * mould.ni + i + 1, (j + 1) * mould.ni + i + 1, (j + 1) * mould.ni + i}) {
        mould_area_m2[static_cast<size_t>(k)] += 0.25 * a.norm();
        s[static_cast<size_t>(k)] += 0.25 * a;
      }
    }
  mould_normal.resize(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) mould_normal[static_cast<size_t>(k)] = s[static_cast<size_t>(k)].normalized();
}

}  // namespace telltale::structure
