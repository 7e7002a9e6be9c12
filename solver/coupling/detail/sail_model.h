// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: one sail of a running case: its mould, aero grid, structures grid and membrane,
// and the two transfers of paper Figure 6 (ΔCp to the nodes, flying shape to the aero grid).
#pragma once
#include <memory>
#include <vector>

#include "aero/solver.h"
#include "coupling/case.h"
#include "geometry/mesh.h"
#include "geometry/sail.h"
#include "structure/membrane.h"
#include "structure/structures_grid.h"

namespace telltale::coupling {

class SailModel {
 public:
  /// `path` is the sail's JSON path ("sails[1]"): the membrane's refusals and the
  /// water-plane check after the trim name it. Throws ValidationError.
  /// rigid: a rigid-mould (aero-only) run, which never solves the membrane; a sail without
  /// a valid structure (none given) then gets a placeholder one, so that it needs none.
  SailModel(const SailCase& sail, const SailTrim& trim, const geometry::RigAttitude& attitude,
            const std::string& path = "sail", bool rigid = false);

  const std::string& name() const { return name_; }
  /// This sail's component in the aero Configuration (invalid until the runner adds it).
  aero::ComponentId component() const { return component_; }
  void set_component(aero::ComponentId id) { component_ = id; }
  const StructuredGrid& mould_aero() const { return mould_aero_; }
  const StructuredGrid& flying_aero() const { return flying_aero_; }
  const structure::StructuresGrid& structures_grid() const { return sgrid_; }
  structure::Membrane& membrane() { return *membrane_; }
  const structure::Membrane& membrane() const { return *membrane_; }
  double luff_length_m() const { return luff_m_; }

  /// ΔCp of the current aero step moved to every structures node, and the node pressure
  /// p = q ΔCp along the +normal. Sign: ΔCp = Cp_L - Cp_W (aero/solver.h) and the +normal
  /// of both grids points to windward, so the net pressure p_W - p_L pushes the sail to
  /// leeward (-normal) by q (Cp_W - Cp_L) = -q ΔCp, i.e. +q ΔCp along +normal.
  /// With `panel_friction_gff_N` (the boundary layer's wall shear of both faces per panel,
  /// boundary_layer::SailBoundaryLayer, in the snapshot's panel order), each panel's
  /// friction force also goes to the nodes by the same weights, conservatively
  /// (PanelToNodeTransfer::distribute), as the friction traction on each node's area
  /// (structure::node_area_m2 on the current shape): the nodes carry the panels' total.
  /// Without it, no friction traction. Throws CouplingError on a size mismatch or a
  /// non-finite value.
  void load_from_aero(const aero::SurfaceSnapshot& aero, double q_Pa,
                      const std::vector<Vec3>* panel_friction_gff_N = nullptr);
  /// Structure-only: the prescribed pressure at each node's mould (u, v).
  void load_prescribed(const PrescribedPressure& pressure);

  /// One damped structural update under the current loads, then the aero grid rebuilt on
  /// the new flying shape. Returns the report and the largest node move [m].
  structure::StepReport relax(double damping, double& max_move_m);

  /// Puts the membrane in the shape `node_positions_gff_m` (one per structures node; the
  /// mould stays the strain-free reference) and rebuilds the flying aero grid on it.
  /// Throws ValidationError on a wrong size or a non-finite position.
  void set_flying_shape(const std::vector<Vec3>& node_positions_gff_m);

  const structure::NodeLoads& loads() const { return loads_; }
  const std::vector<double>& node_delta_cp() const { return node_dcp_; }
  /// The wall-shear force moved to each node by the last load_from_aero [N] (empty without).
  const std::vector<Vec3>& node_friction_gff_N() const { return node_friction_N_; }
  std::vector<Vec3> displacement_gff_m() const;
  double max_deflection_m() const;

 private:
  void rebuild_flying_aero();

  std::string name_;
  aero::ComponentId component_;
  GridParameters aero_params_;
  StructuredGrid mould_aero_, flying_aero_;
  structure::StructuresGrid sgrid_;
  std::unique_ptr<structure::Membrane> membrane_;
  structure::NodeLoads loads_;
  std::vector<double> node_dcp_;
  std::vector<Vec3> node_friction_N_;
  double luff_m_ = 1.0;
};

/// After the trim: no two sails coincide (the same surface twice, e.g. a sail copied without
/// moving it). The lattice cannot separate them: their rings cancel and the wake speed runs
/// away. Throws ValidationError naming both sails (JSON paths) and their distance.
void check_sails_apart(const std::vector<SailModel>& sails);

/// On the sails' flying grids: no two within `wake_standoff_fraction` of a panel of each
/// other (aero/sail_gap.h), the lattice's limit. Throws SailsTouchError (coupling/runner.h)
/// naming both sails (JSON paths), the gap in m and in panels, and the limit.
void check_sails_gap(const std::vector<SailModel>& sails, double wake_standoff_fraction);

/// The membrane spec of `sail` on its structures grid: grid parameters, expanded fibre
/// layouts and battens placed on their rows.
structure::MembraneSpec membrane_spec_on_grid(const SailCase& sail, const structure::StructuresGrid& grid);

}  // namespace telltale::coupling
