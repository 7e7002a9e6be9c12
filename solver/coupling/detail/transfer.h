// SPDX-License-Identifier: GPL-3.0-or-later
// Data transfer between the aero and structures grids (paper "COUPLED PROGRAM",
// docs/theory.md §6): each structures node is projected normally onto the aero surface and
// takes an inverse-squared-distance weighted mean of the neighbouring aero points'
// values; the new aero grid is interpolated in the deformed structures grid.
#pragma once
#include <memory>
#include <vector>

#include "core/grid_parameters.h"
#include "core/types.h"

namespace telltale::coupling {

/// Aero panel values -> structures nodes. Built once per aero geometry (k-d tree over the
/// panel centres, nanoflann); apply() is cheap.
class PanelToNodeTransfer {
 public:
  /// `panel_centres` and `panel_normals` (unit) of the aero grid; `neighbours` the number of
  /// aero points weighted (4: the panels around the projected point).
  PanelToNodeTransfer(const std::vector<Vec3>& panel_centres, const std::vector<Vec3>& panel_normals,
                      const std::vector<Vec3>& nodes, int neighbours = 4);
  ~PanelToNodeTransfer();
  /// Value at each node from the per-panel values (same order as panel_centres).
  std::vector<double> apply(const std::vector<double>& panel_values) const;
  std::vector<Vec3> apply(const std::vector<Vec3>& panel_values) const;
  /// Forces on the panels -> forces on the nodes with the same weights, conservatively (the
  /// transpose of apply(), each panel's column scaled to sum to one): a panel's force is
  /// shared by the nodes whose means use it, in proportion to their weights; a panel no node
  /// uses goes whole to its nearest node. The node forces sum to the panel forces to
  /// round-off. Used for the wall shear (a force per panel, docs/boundary-layer.md).
  std::vector<Vec3> distribute(const std::vector<Vec3>& panel_forces) const;
  /// Distance of each node to its projection on the aero surface [m] (diagnostics).
  const std::vector<double>& projection_distance_m() const { return proj_dist_; }

 private:
  void index_columns(const std::vector<Vec3>& panel_centres, const std::vector<Vec3>& nodes);
  struct Weights {
    std::vector<int> panel;
    std::vector<double> w;
  };
  std::vector<Weights> weights_;
  std::vector<double> column_sum_;  ///< per panel: the sum of the weights that use it
  std::vector<int> nearest_node_;   ///< per panel no weight uses: its nearest node, else -1
  std::vector<double> proj_dist_;
};

/// Rebuilds the aero grid on the flying shape: aero vertex (u_a, v_a) of the mould moves by
/// the structures displacement field interpolated at (u_a, v_a) with a natural cubic spline
/// in u then in v (C2, so the flying camber line has no kinks at structures nodes, which
/// would show up as ΔCp spikes). x_aero = S(u_a, v_a) + D(u_a, v_a). `aero` are the (u, v)
/// of the aero grid's columns and rows, `structure` those of the structures grid.
StructuredGrid interpolate_flying_aero_grid(const StructuredGrid& mould_aero, const GridParameters& aero,
                                            const GridParameters& structure,
                                            const std::vector<Vec3>& struct_displacement_gff_m);

/// Natural cubic spline through (x_k, y_k), x strictly increasing, evaluated at xs.
std::vector<double> natural_cubic_spline(const std::vector<double>& x, const std::vector<double>& y,
                                         const std::vector<double>& xs);

}  // namespace telltale::coupling
