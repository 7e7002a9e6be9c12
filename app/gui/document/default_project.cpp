// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/default_project.h"

#include "geometry/sail.h"

namespace telltale::gui {

io::Project default_project() {
  io::Project p;
  p.notes = "New project: the paper's Test 2 sail (validation A3).";
  coupling::Case& c = p.analysis;
  c.name = "test2";
  c.kind = coupling::AnalysisKind::kAero;
  coupling::SailCase sail;
  sail.plan = geometry::paper_test2_sail();
  sail.plan.name = "main";
  // 1 mil Mylar, 2 plies (membrane.h example: 91 kN/m per layer); luff and foot held.
  sail.membrane.material = structure::BaseMaterial::isotropic_film(4.8e9, 25.4e-6, 2);
  sail.membrane.constraints.fixed_edges = {structure::SailEdge::kLuff, structure::SailEdge::kFoot};
  sail.fibre_layouts.push_back(coupling::FibreLayout{});
  c.sails.push_back(sail);
  c.trims.assign(c.sails.size(), coupling::SailTrim{});
  // New projects run with the boundary layer on both faces (the library's default stays
  // off, so that a case built in code is the inviscid lattice unless it asks); lines whose
  // face speeds moved by at most 0.2 % are kept from the last step
  // (docs/boundary-layer.md, "Re-marching only what moved").
  c.boundary_layer.enabled = true;
  c.boundary_layer.remarch_tolerance = 0.002;
  return p;
}

}  // namespace telltale::gui
