// SPDX-License-Identifier: GPL-3.0-or-later
// MembraneSpec::validate: every message names the field, its value and the limit.
#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "structure/detail/fibre_mapping.h"
#include "structure/detail/network.h"
#include "structure/membrane.h"
#include "structure/membrane_table.h"

namespace telltale::structure {
namespace {

std::string idx(const std::string& field, size_t k) {
  return field + "[" + std::to_string(k) + "]";
}

void non_negative(Validator& v, const std::string& field, double value, const std::string& unit) {
  v.in_range(field, value, 0.0, HUGE_VAL, unit);
}

void check_node(Validator& v, const std::string& field, const NodeIndex& n, const StructuredGrid& g) {
  std::ostringstream os;
  os << field << " = (" << n.i << ", " << n.j << "), violated constraint: 0 <= i < " << g.ni
     << " and 0 <= j < " << g.nj;
  v.require(n.i >= 0 && n.i < g.ni && n.j >= 0 && n.j < g.nj, os.str());
}

void check_params(Validator& v, const std::string& field, const std::vector<double>& p, int n) {
  if (p.empty()) return;
  v.require(static_cast<int>(p.size()) == n,
            field + " has " + std::to_string(p.size()) +
                " entries, violated constraint: size == " + std::to_string(n));
  bool ok = p.size() >= 2 && std::abs(p.front()) < 1e-12 && std::abs(p.back() - 1.0) < 1e-12;
  for (size_t k = 0; k + 1 < p.size(); ++k) ok = ok && p[k + 1] > p[k];
  v.require(ok, field + " violated constraint: strictly increasing from 0 to 1");
}

void check_mould(Validator& v, const StructuredGrid& g) {
  v.require(g.ni >= 2 && g.nj >= 2, "mould.ni x mould.nj = " + std::to_string(g.ni) + " x " +
                                        std::to_string(g.nj) + ", violated constraint: ni >= 2 and nj >= 2");
  if (!(g.ni >= 2 && g.nj >= 2) || g.points_gff_m.size() != static_cast<size_t>(g.ni * g.nj)) {
    v.require(false, "mould.points_gff_m has " + std::to_string(g.points_gff_m.size()) +
                         " points, violated constraint: ni * nj points");
    return;
  }
  Eigen::AlignedBox3d box;
  for (size_t k = 0; k < g.points_gff_m.size(); ++k) {
    v.require(g.points_gff_m[k].allFinite(), idx("mould.points_gff_m", k) + " is not finite");
    box.extend(g.points_gff_m[k]);
  }
  const double size = box.diagonal().norm();
  // A cell smaller than 1e-10 of the grid's size squared has no usable normal or strength.
  const double min_area = 1e-10 * size * size;
  for (int j = 0; j + 1 < g.nj; ++j) {
    for (int i = 0; i + 1 < g.ni; ++i) {
      const double a = cell_area_vector(g, g.points_gff_m, i, j).norm();
      if (!(a > min_area)) {
        std::ostringstream os;
        os << "mould cell (" << i << ", " << j << ") area = " << a << " m^2, violated constraint: area > "
           << min_area << " m^2 (zero-area cell)";
        v.require(false, os.str());
      }
    }
  }
}

void check_constraints(Validator& v, const Constraints& c, const StructuredGrid& g) {
  for (size_t k = 0; k < c.fixed_nodes.size(); ++k)
    check_node(v, idx("constraints.fixed_nodes", k), c.fixed_nodes[k], g);
  for (size_t k = 0; k < c.prescribed.size(); ++k) {
    check_node(v, idx("constraints.prescribed", k) + ".node", c.prescribed[k].node, g);
    v.require(c.prescribed[k].displacement_gff_m.allFinite(),
              idx("constraints.prescribed", k) + ".displacement_gff_m is not finite");
  }
  for (size_t k = 0; k < c.springs.size(); ++k) {
    check_node(v, idx("constraints.springs", k) + ".node", c.springs[k].node, g);
    v.positive(idx("constraints.springs", k) + ".stiffness_N_per_m", c.springs[k].stiffness_N_per_m, " N/m");
  }
  v.require(
      !c.fixed_edges.empty() || !c.fixed_nodes.empty() || !c.prescribed.empty() || !c.springs.empty(),
      "constraints: no fixed edge, fixed node, prescribed node or spring, violated constraint: at least one "
      "support (the sail is unconstrained: a rigid-body mechanism)");
}

void check_battens(Validator& v, const std::vector<Batten>& battens, const StructuredGrid& g) {
  for (size_t k = 0; k < battens.size(); ++k) {
    const Batten& b = battens[k];
    const std::string f = idx("battens", k);
    v.in_range(f + ".row_j", b.row_j, 0, g.nj - 1);
    non_negative(v, f + ".bending_stiffness_Nm2", b.bending_stiffness_Nm2, " N m^2");
    non_negative(v, f + ".end_load_N", b.end_load_N, " N");
    const int last = b.i_last < 0 ? g.ni - 1 : b.i_last;
    v.require(b.i_first >= 0 && last < g.ni && last - b.i_first >= 2,
              f + ".i_first..i_last = " + std::to_string(b.i_first) + ".." + std::to_string(last) +
                  ", violated constraint: 0 <= i_first, i_last < " + std::to_string(g.ni) +
                  ", at least 3 nodes");
  }
}

}  // namespace

GridParameters MembraneSpec::grid_on(const StructuredGrid& mould) const {
  GridParameters p = grid;
  if (p.u.empty()) p.u = spacing_values(mould.ni - 1, Spacing::kEqual);
  if (p.v.empty()) p.v = spacing_values(mould.nj - 1, Spacing::kEqual);
  return p;
}

Validator MembraneSpec::validate(const StructuredGrid& mould) const {
  Validator v;
  check_mould(v, mould);
  if (!v.ok()) return v;
  opt::check_fields(material_table(), material, "material.", v);
  opt::check_fields(membrane_table(), *this, "", v);
  for (size_t k = 0; k < edge_reinforcements.size(); ++k)
    non_negative(v, idx("edge_reinforcements", k) + ".strength_N", edge_reinforcements[k].strength_N, " N");
  v.require(gravity_gff_ms2.allFinite(), "gravity_gff_ms2 is not finite");
  check_params(v, "grid.u", grid.u, mould.ni);
  check_params(v, "grid.v", grid.v, mould.nj);
  check_constraints(v, constraints, mould);
  check_battens(v, battens, mould);
  if (!v.ok()) return v;
  // Fibres and the total strength need the cord network.
  std::vector<Cord> cords = build_cords(mould, material);
  map_fibres(mould, grid_on(mould), fibres, cords, v);
  double total = 0.0;
  for (const auto& c : cords) total += c.strength_N;
  v.require(total > 0.0, "material and fibres give a total cord strength of 0 N, violated constraint: > 0 N");
  return v;
}

}  // namespace telltale::structure
