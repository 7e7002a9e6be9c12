// SPDX-License-Identifier: GPL-3.0-or-later
// coupling::Case -> the canonical JSON document (every field, defaults included).
#include "aero/options_table.h"
#include "bodies/options_table.h"
#include "boundary_layer/options_table.h"
#include "coupling/case_table.h"
#include "geometry/sail_table.h"
#include "io/project.h"
#include "io/project_fields.h"
#include "structure/membrane_table.h"
#include "wind/wind_table.h"

namespace telltale::io {
namespace {

using json = nlohmann::ordered_json;
using opt::name_of;

json vec3(const Vec3& v) {
  return json::array({v.x(), v.y(), v.z()});
}

json plan_json(const geometry::SailPlan& p) {
  json st = json::array();
  for (const auto& s : p.stations) st.push_back(fields_json(geometry::mould_station_table(), s));
  json j = fields_json(geometry::sail_plan_table(), p);
  // Optional (docs/project-format.md): the rising foot and the gaff are written only when
  // set, so a plain sail's file is the one it was.
  if (p.plain())
    for (const char* k : {"clew_height_fraction", "foot_round_m", "foot_round_position", "gaff_length_m",
                          "gaff_angle_deg", "gaff_round_m", "gaff_round_position"})
      if (const auto* f = opt::find(geometry::sail_plan_table(), k); f && f->get(p) == f->default_value())
        j.erase(k);
  j["stations"] = st;
  if (!p.leech_offsets.empty()) {  // optional: written only when the leech is given by points
    json lo = json::array();
    for (const auto& o : p.leech_offsets) lo.push_back(fields_json(geometry::leech_offset_table(), o));
    j["leech_offsets"] = lo;
  }
  return j;
}

json node_json(const structure::NodeIndex& n) {
  return json::array({n.i, n.j});
}

json structure_json(const coupling::SailCase& s) {
  const auto& m = s.membrane;
  json edges = json::array(), nodes = json::array(), springs = json::array(), er = json::array();
  for (auto e : m.constraints.fixed_edges) edges.push_back(name_of(structure::kSailEdgeNames, e));
  for (const auto& n : m.constraints.fixed_nodes) nodes.push_back(node_json(n));
  for (const auto& sp : m.constraints.springs) {
    json j = {{"node", node_json(sp.node)}, {"stiffness_N_per_m", sp.stiffness_N_per_m}};
    if (!sp.anchor_at_mould) j["anchor_gff_m"] = vec3(sp.anchor_gff_m);
    springs.push_back(j);
  }
  for (const auto& e : m.edge_reinforcements)
    er.push_back({{"edge", name_of(structure::kSailEdgeNames, e.edge)}, {"strength_N", e.strength_N}});
  json layouts = json::array(), fibres = json::array(), battens = json::array();
  for (const auto& l : s.fibre_layouts) layouts.push_back(fields_json(coupling::fibre_layout_table(), l));
  for (const auto& f : m.fibres) {
    json uv = json::array();
    for (const auto& p : f.points_uv) {
      uv.push_back(p.x());
      uv.push_back(p.y());
    }
    fibres.push_back({{"points_uv", uv}, {"strength_N", f.strength_N}});
  }
  for (const auto& b : s.battens) battens.push_back(fields_json(coupling::batten_table(), b));
  json j = {{"material", fields_json(structure::material_table(), m.material)}};
  write_fields(structure::membrane_table(), m, j);
  j.update(json{{"fixed_edges", edges},
                {"fixed_nodes", nodes},
                {"springs", springs},
                {"edge_reinforcements", er},
                {"fibre_layouts", layouts},
                {"fibres", fibres},
                {"battens", battens}});
  return j;
}

json sail_json(const coupling::SailCase& s) {
  return {{"name", s.plan.name},
          {"plan", plan_json(s.plan)},
          {"grids", fields_json(coupling::sail_grids_table(), s)},
          {"structure", structure_json(s)}};
}

json wind_json(const wind::WindSpec& w) {
  json table = json::array();
  for (const auto& [z, f] : w.gradient.table) {
    table.push_back(z);
    table.push_back(f);
  }
  json g = fields_json(wind::gradient_table(), w.gradient);
  g["table"] = table;
  json j = fields_json(wind::wind_table(), w);
  j["gradient"] = g;
  return j;
}

json settings_json(const Project& p) {
  const coupling::Case& c = p.analysis;
  json trims = json::array();
  for (const auto& t : c.trims) trims.push_back(fields_json(coupling::sail_trim_table(), t));
  json pressure = {{"kind", c.pressure.tabulated ? "table" : "uniform"},
                   {"uniform_Pa", c.pressure.uniform_Pa}};
  if (c.pressure.tabulated) {
    pressure["u"] = c.pressure.table_u;
    pressure["v"] = c.pressure.table_v;
    pressure["pressure_Pa"] = c.pressure.table_Pa;
  }
  json formats = json::array();
  for (auto f : p.outputs.shape_formats) formats.push_back(name_of(kShapeFormatNames, f));
  json trim = fields_json(geometry::rig_attitude_table(), c.attitude);
  trim["sails"] = trims;
  json outputs = fields_json(output_table(), p.outputs);
  outputs["shape_formats"] = formats;
  outputs["section_heights"] = p.outputs.section_heights;
  outputs["stripe_heights"] = p.outputs.stripe_heights;
  json out = {{"trim", trim},
              {"wind", wind_json(c.wind)},
              {"aero", fields_json(aero::options_table(), c.aero)},
              {"coupling", fields_json(coupling::coupling_table(), c.coupling)},
              {"boundary_layer", fields_json(boundary_layer::sail_options_table(), c.boundary_layer)},
              {"pressure", pressure},
              {"outputs", outputs}};
  if (c.mast) out["mast"] = fields_json(bodies::mast_table(), *c.mast);  // optional sections
  if (c.hull) {
    out["hull"] = fields_json(bodies::hull_table(), *c.hull);
    if (!c.hull->offsets_csv.empty())
      out["hull"]["offsets_csv"] = c.hull->offsets_csv;  // the name, not the text
  }
  return out;
}

}  // namespace

nlohmann::ordered_json project_to_json(const Project& p) {
  json doc = {{"format", kProjectFormatName},
              {"version", kProjectFormatVersion},
              {"name", p.analysis.name},
              {"notes", p.notes}};
  write_fields(coupling::case_table(), p.analysis, doc);
  json sails = json::array();
  for (const auto& s : p.analysis.sails) sails.push_back(sail_json(s));
  doc["sails"] = sails;
  doc.update(settings_json(p));
  if (!p.vpp_section.is_null()) doc["vpp"] = p.vpp_section;
  return doc;
}

}  // namespace telltale::io
