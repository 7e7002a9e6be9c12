// SPDX-License-Identifier: GPL-3.0-or-later
#include "coupling/detail/sail_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "aero/sail_gap.h"
#include "coupling/detail/transfer.h"
#include "coupling/runner.h"

namespace telltale::coupling {
namespace {

// The membrane's messages name its own fields ("constraints.fixed_nodes[0]", "material.E");
// in the project file they are under the sail's "structure" object, where the supports sit
// directly ("structure.fixed_nodes[0]"): give them that path.
std::vector<std::string> structure_paths(const std::string& sail_path,
                                         const std::vector<std::string>& problems) {
  std::vector<std::string> out;
  for (std::string m : problems) {
    if (m.rfind("constraints.", 0) == 0) m.erase(0, std::string("constraints.").size());
    out.push_back(sail_path + ".structure." + m);
  }
  return out;
}

// After the trim (heel, leeway): the water plane Z = 0 is the lattice's reflection plane and
// the sea; a sail that reaches below it has no physical flow (docs/theory.md §1).
void check_above_water(const std::string& sail_path, const std::string& name, const StructuredGrid& g,
                       const geometry::RigAttitude& a) {
  double z_min = HUGE_VAL;
  for (const Vec3& p : g.points_gff_m) z_min = std::min(z_min, p.z());
  if (z_min >= 0.0) return;
  std::ostringstream os;
  os << sail_path << " ('" << name << "'): lowest point z = " << z_min
     << " m at trim.heel_deg = " << a.heel_deg << " deg, trim.leeway_deg = " << a.leeway_deg
     << " deg, violated constraint: every sail point on or above the water plane z = 0 m";
  throw ValidationError({os.str()});
}

// At most 40 x 40 points of an aero grid (every k-th row and column, the edges kept).
std::vector<Vec3> sample_points(const StructuredGrid& g) {
  const int si = std::max(1, (g.ni + 38) / 39), sj = std::max(1, (g.nj + 38) / 39);
  std::vector<Vec3> out;
  for (int j = 0; j < g.nj; j += sj)
    for (int i = 0; i < g.ni; i += si) out.push_back(g.at(i, j));
  for (int j = 0; j < g.nj; j += sj) out.push_back(g.at(g.ni - 1, j));
  for (int i = 0; i < g.ni; i += si) out.push_back(g.at(i, g.nj - 1));
  return out;
}

}  // namespace

void check_sails_apart(const std::vector<SailModel>& sails) {
  for (size_t a = 0; a < sails.size(); ++a)
    for (size_t b = a + 1; b < sails.size(); ++b) {
      const StructuredGrid& ga = sails[a].mould_aero();
      const StructuredGrid& gb = sails[b].mould_aero();
      const auto pa = sample_points(ga), pb = sample_points(gb);
      // Coincident: every sampled point of one sail on the other's, to 1e-3 of a panel.
      const double tol = 1e-3 * std::min(aero::mean_panel_size_m(ga), aero::mean_panel_size_m(gb));
      size_t on = 0;
      double d_max = 0.0;
      for (const Vec3& p : pa) {
        double d = HUGE_VAL;
        for (const Vec3& q : pb) d = std::min(d, (p - q).norm());
        on += d <= tol ? 1 : 0;
        d_max = std::max(d_max, d);
      }
      if (on < pa.size()) continue;
      std::ostringstream os;
      os << "sails[" << b << "] ('" << sails[b].name() << "') lies on sails[" << a << "] ('"
         << sails[a].name() << "'): every point within " << d_max
         << " m of the other sail, violated constraint: sails apart (the "
         << "lattice cannot separate coincident sails; their wakes would diverge)";
      throw ValidationError({os.str()});
    }
}

void check_sails_gap(const std::vector<SailModel>& sails, double wake_standoff_fraction) {
  std::vector<StructuredGrid> grids;
  grids.reserve(sails.size());
  for (const auto& s : sails) grids.push_back(s.flying_aero());
  const auto g = aero::closest_surfaces(grids);
  if (!g || !aero::surfaces_touch(*g, wake_standoff_fraction)) return;
  auto named = [&](size_t k) { return "sails[" + std::to_string(k) + "] ('" + sails[k].name() + "')"; };
  throw SailsTouchError(aero::touching_message(*g, named(g->a), named(g->b), wake_standoff_fraction),
                        g->in_panels());
}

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
                     const std::string& path, bool rigid)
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
  check_above_water(path, name_, mould_aero_, attitude);
  check_above_water(path, name_, sgrid_.grid, attitude);
  structure::MembraneSpec spec = membrane_spec_on_grid(sail, sgrid_);
  if (rigid && !spec.validate(sgrid_.grid).ok()) {
    // A rigid-mould run never solves the membrane: it only carries the structures grid for
    // the outputs. A sail given without a (valid) structure gets a placeholder: 1 mil film,
    // luff held.
    spec = structure::MembraneSpec{};
    spec.material = structure::BaseMaterial::isotropic_film(4.8e9, 25e-6);
    spec.constraints.fixed_edges.push_back(structure::SailEdge::kLuff);
  }
  try {
    membrane_ = std::make_unique<structure::Membrane>(sgrid_.grid, spec);
  } catch (const ValidationError& e) {
    throw ValidationError(structure_paths(path, e.problems()));
  }
  luff_m_ = (mould.point(0.0, 1.0) - mould.point(0.0, 0.0)).norm();
  const size_t n = sgrid_.grid.points_gff_m.size();
  loads_.pressure_Pa.assign(n, 0.0);
  node_dcp_.assign(n, 0.0);
}

void SailModel::load_from_aero(const aero::SurfaceSnapshot& a, double q_Pa,
                               const std::vector<Vec3>* panel_friction_gff_N) {
  const StructuredGrid& now = membrane_->current();
  const PanelToNodeTransfer t(a.panel_centre_gff_m, a.normal_gff, now.points_gff_m);
  node_dcp_ = t.apply(a.delta_cp);
  for (size_t n = 0; n < node_dcp_.size(); ++n) {
    if (!std::isfinite(node_dcp_[n]))
      throw CouplingError("sail '" + name_ + "': non-finite ΔCp moved to node " + std::to_string(n));
    loads_.pressure_Pa[n] = q_Pa * node_dcp_[n];
  }
  loads_.friction_traction_gff_Pa.clear();
  node_friction_N_.clear();
  if (panel_friction_gff_N == nullptr) return;  // inviscid: no wall shear
  if (panel_friction_gff_N->size() != a.panel_centre_gff_m.size())
    throw CouplingError("sail '" + name_ + "': " + std::to_string(panel_friction_gff_N->size()) +
                        " panel friction forces for " + std::to_string(a.panel_centre_gff_m.size()) +
                        " panels");
  // The force per node, then the traction the membrane multiplies by the same node area
  // (structure::node_area_m2 on the shape it is loaded on): the nodes carry the panels' total.
  node_friction_N_ = t.distribute(*panel_friction_gff_N);
  const std::vector<double> area = structure::node_area_m2(now, now.points_gff_m);
  loads_.friction_traction_gff_Pa.assign(node_friction_N_.size(), Vec3::Zero());
  for (size_t n = 0; n < node_friction_N_.size(); ++n) {
    const Vec3& f = node_friction_N_[n];
    if (!f.allFinite() || (area[n] <= 0.0 && f.squaredNorm() > 0.0))
      throw CouplingError("sail '" + name_ + "': wall-shear force " + std::to_string(f.norm()) +
                          " N at node " + std::to_string(n) + " on an area of " + std::to_string(area[n]) +
                          " m2 (a finite force on a positive area needed)");
    if (area[n] > 0.0) loads_.friction_traction_gff_Pa[n] = f / area[n];
  }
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
