// SPDX-License-Identifier: GPL-3.0-or-later
#include "coupling/detail/sail_model.h"

#include <cmath>

#include "coupling/detail/transfer.h"
#include "coupling/runner.h"

namespace telltale::coupling {
structure::MembraneSpec membrane_spec_on_grid(const SailCase& sail, const structure::StructuresGrid& g) {
  structure::MembraneSpec spec = sail.membrane;
  spec.grid = g.params;
  for (const auto& l : sail.fibre_layouts) {
    auto f = expand_fibre_layout(l);
    spec.fibres.insert(spec.fibres.end(), f.begin(), f.end());
  }
  const int ni = g.grid.ni;
  for (size_t k = 0; k < sail.battens.size() && k < g.batten_rows.size(); ++k) {
    const BattenPlacement& b = sail.battens[k];
    structure::Batten s;
    s.row_j = g.batten_rows[k];
    s.bending_stiffness_Nm2 = b.bending_stiffness_Nm2;
    s.end_load_N = b.end_load_N;
    s.i_first = std::max(0, static_cast<int>(std::lround((1.0 - b.length_fraction) * (ni - 1))));
    s.i_first = std::min(s.i_first, ni - 2);  // a batten spans at least one interval
    s.i_last = -1;
    spec.battens.push_back(s);
  }
  return spec;
}

SailModel::SailModel(const SailCase& sail, const SailTrim& trim, const geometry::RigAttitude& attitude,
                     bool rigid)
    : name_(sail.plan.name) {
  const geometry::MouldSurface mould(trimmed_plan(sail, trim), attitude);
  aero_params_ = geometry::mesh_parameters(sail.aero_chord_panels, sail.aero_span_panels,
                                           sail.aero_chord_spacing, sail.aero_span_spacing);
  mould_aero_ = geometry::mesh(mould, sail.aero_chord_panels, sail.aero_span_panels, sail.aero_chord_spacing,
                               sail.aero_span_spacing);
  flying_aero_ = mould_aero_;
  structure::StructuresGridSpec gs = sail.structure_grid;
  gs.batten_heights_v.clear();
  for (const auto& b : sail.battens) gs.batten_heights_v.push_back(b.height_fraction);
  sgrid_ = structure::build_structures_grid([&mould](double u, double v) { return mould.point(u, v); }, gs);
  structure::MembraneSpec spec = membrane_spec_on_grid(sail, sgrid_);
  if (rigid && !spec.validate(sgrid_.grid).ok()) {
    // A rigid-mould run never solves the membrane: it only carries the structures grid for
    // the outputs. A sail given without a (valid) structure gets a placeholder: 1 mil film,
    // luff held.
    spec = structure::MembraneSpec{};
    spec.material = structure::BaseMaterial::isotropic_film(4.8e9, 25e-6);
    spec.constraints.fixed_edges.push_back(structure::SailEdge::kLuff);
  }
  membrane_ = std::make_unique<structure::Membrane>(sgrid_.grid, spec);
  luff_m_ = (mould.point(0.0, 1.0) - mould.point(0.0, 0.0)).norm();
  const size_t n = sgrid_.grid.points_gff_m.size();
  loads_.pressure_Pa.assign(n, 0.0);
  node_dcp_.assign(n, 0.0);
}

void SailModel::load_from_aero(const aero::SurfaceSnapshot& a, double q_Pa) {
  const PanelToNodeTransfer t(a.panel_centre_gff_m, a.normal_gff, membrane_->current().points_gff_m);
  node_dcp_ = t.apply(a.delta_cp);
  for (size_t n = 0; n < node_dcp_.size(); ++n) {
    if (!std::isfinite(node_dcp_[n]))
      throw CouplingError("sail '" + name_ + "': non-finite ΔCp moved to node " + std::to_string(n));
    loads_.pressure_Pa[n] = q_Pa * node_dcp_[n];
  }
  // C_F is zero until the boundary layer exists (docs/theory.md §4): no friction traction yet.
  loads_.friction_traction_gff_Pa.clear();
}

void SailModel::load_prescribed(const PrescribedPressure& p) {
  const int ni = sgrid_.grid.ni;
  for (int j = 0; j < sgrid_.grid.nj; ++j)
    for (int i = 0; i < ni; ++i)
      loads_.pressure_Pa[static_cast<size_t>(j * ni + i)] =
          p.at(sgrid_.params.u[static_cast<size_t>(i)], sgrid_.params.v[static_cast<size_t>(j)]);
}

structure::StepReport SailModel::relax(double damping, double& max_move_m) {
  const StructuredGrid before = membrane_->current();
  const structure::StepReport rep = membrane_->relax_step(loads_, damping);
  max_move_m = 0.0;
  const auto& now = membrane_->current().points_gff_m;
  for (size_t n = 0; n < now.size(); ++n) {
    if (!now[n].allFinite())
      throw CouplingError("sail '" + name_ + "': non-finite node position after the structural update");
    max_move_m = std::max(max_move_m, (now[n] - before.points_gff_m[n]).norm());
  }
  rebuild_flying_aero();
  return rep;
}

void SailModel::set_flying_shape(const std::vector<Vec3>& nodes) {
  membrane_->set_positions(nodes);
  rebuild_flying_aero();
}

std::vector<Vec3> SailModel::displacement_gff_m() const {
  const auto& now = membrane_->current().points_gff_m;
  const auto& m = sgrid_.grid.points_gff_m;
  std::vector<Vec3> d(now.size());
  for (size_t n = 0; n < now.size(); ++n) d[n] = now[n] - m[n];
  return d;
}

double SailModel::max_deflection_m() const {
  double worst = 0.0;
  for (const auto& d : displacement_gff_m()) worst = std::max(worst, d.norm());
  return worst;
}

void SailModel::rebuild_flying_aero() {
  flying_aero_ = interpolate_flying_aero_grid(mould_aero_, aero_params_, sgrid_.params, displacement_gff_m());
}

}  // namespace telltale::coupling
