// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: cord topology of the structures grid (paper Figure 5) with a fixed numbering, so
// that fibre mapping and the assembly can address "the u-cord on the lower edge of cell (i,j)".
#pragma once
#include <vector>

#include <Eigen/Geometry>

#include "structure/membrane.h"

namespace telltale::structure {

struct Cord {
  int a = 0;  ///< node index j*ni + i
  int b = 0;
  CordKind kind = CordKind::kU;
  double strength_N = 0.0;
  double rest_length_m = 0.0;
};

/// Numbering: u-cords (ni-1)*nj, then v-cords ni*(nj-1), then diag+ and diag- one per cell.
class CordNumbering {
 public:
  CordNumbering(int ni, int nj) : ni_(ni), nj_(nj) {}
  int count() const { return u_count() + v_count() + 2 * cells(); }
  int u_cord(int i, int j) const { return j * (ni_ - 1) + i; }        ///< (i,j)-(i+1,j)
  int v_cord(int i, int j) const { return u_count() + j * ni_ + i; }  ///< (i,j)-(i,j+1)
  int diag_plus(int i, int j) const { return u_count() + v_count() + cell(i, j); }
  int diag_minus(int i, int j) const { return u_count() + v_count() + cells() + cell(i, j); }
  int cell(int i, int j) const { return j * (ni_ - 1) + i; }
  int cells() const { return (ni_ - 1) * (nj_ - 1); }
  int node(int i, int j) const { return j * ni_ + i; }

 private:
  int u_count() const { return (ni_ - 1) * nj_; }
  int v_count() const { return ni_ * (nj_ - 1); }
  int ni_, nj_;
};

/// Mould area vector of cell (i,j): half the cross product of its diagonals; it points along
/// dP/di x dP/dj (+normal, windward).
Vec3 cell_area_vector(const StructuredGrid& g, const std::vector<Vec3>& x, int i, int j);

/// All cords with rest lengths from the mould and the base-material strengths
/// (strength per width x tributary width = cell area / cord length, halves on shared edges).
std::vector<Cord> build_cords(const StructuredGrid& mould, const BaseMaterial& material);

/// Adds edge reinforcement strength to the cords along each reinforced edge.
void add_edge_reinforcements(const StructuredGrid& mould, const std::vector<EdgeReinforcement>& edges,
                             std::vector<Cord>& cords);

}  // namespace telltale::structure
