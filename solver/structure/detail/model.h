// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the assembled structural model of one membrane (cords with their strengths,
// supports, battens), built once from a mould and a MembraneSpec.
#pragma once
#include <array>
#include <vector>

#include <Eigen/Core>

#include "structure/detail/fibre_mapping.h"
#include "structure/detail/network.h"
#include "structure/membrane.h"

namespace telltale::structure {

/// Discrete beam bending on a node triple along a batten: energy
/// EI/2 * |P_perp (w_a u_a + w_b u_b + w_c u_c)|^2 * span, u the displacement from the mould,
/// w the second-derivative weights of the mould spacing, P_perp removing the batten-axis part.
struct BattenTriple {
  std::array<int, 3> nodes{};
  std::array<double, 3> weights{};
  Eigen::Matrix3d p_perp = Eigen::Matrix3d::Identity();
  double ei_span = 0.0;  ///< EI x (h1 + h2) / 2
};

/// A batten segment carrying the constant compression (end load) as a strut.
struct BattenStrut {
  int a = 0;
  int b = 0;
  double compression_N = 0.0;
};

struct NodeSpring {
  int node = 0;
  double stiffness_N_per_m = 0.0;
  Vec3 anchor_gff_m = Vec3::Zero();
};

class Model {
 public:
  Model(const StructuredGrid& mould, const MembraneSpec& spec);

  int node_count() const { return static_cast<int>(mould.points_gff_m.size()); }
  bool is_fixed(int node) const { return free_index[static_cast<size_t>(node)] < 0; }

  StructuredGrid mould;
  MembraneSpec spec;
  GridParameters params;  ///< mould (u, v) of the grid columns and rows
  std::vector<Cord> cords;
  FibreMappingTotals fibre_totals;
  std::vector<int> free_index;  ///< node -> index among free nodes, -1 if fixed
  int free_count = 0;
  std::vector<Vec3> prescribed_disp_gff_m;  ///< per node (zero unless prescribed)
  std::vector<NodeSpring> springs;
  std::vector<BattenTriple> batten_triples;
  std::vector<BattenStrut> batten_struts;
  std::vector<double> mould_area_m2;  ///< tributary (quarter of each adjacent cell)
  std::vector<Vec3> mould_normal;     ///< unit +normal per node
  double size_m = 1.0;                ///< grid bounding-box diagonal (length scale)
  double max_strength_N = 0.0;

 private:
  void build_supports();
  void build_battens();
  void build_areas();
};

}  // namespace telltale::structure
