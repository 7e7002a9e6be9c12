// SPDX-License-Identifier: GPL-3.0-or-later
// coupling::Case -> the canonical JSON document (every field, defaults included).
#include "io/project.h"
#include "io/project_enums.h"

namespace telltale::io {
namespace {

using json = nlohmann::ordered_json;
using namespace detail;

json vec3(const Vec3& v) {
  return json::array({v.x(), v.y(), v.z()});
}
json opt(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

json plan_json(const geometry::SailPlan& p) {
  json st = json::array();
  for (const auto& s : p.stations)
    st.push_back({{"height_fraction", s.height_fraction},
                  {"camber_ratio", s.camber_ratio},
                  {"draft_fraction", s.draft_fraction},
                  {"twist_deg", s.twist_deg}});
  return {{"tack_gff_m", vec3(p.tack_gff_m)},
          {"luff_input", name_of(kLuffInput, p.luff_input)},
          {"head_gff_m", vec3(p.head_gff_m)},
          {"luff_length_m", p.luff_length_m},
          {"luff_rake_deg", p.luff_rake_deg},
          {"luff_curve_m", p.luff_curve_m},
          {"foot_chord_m", p.foot_chord_m},
          {"head_chord_m", p.head_chord_m},
          {"roach_m", p.roach_m},
          {"roach_shape", name_of(kRoachShape, p.roach_shape)},
          {"sheeting_angle_deg", p.sheeting_angle_deg},
          {"camber_family", name_of(kCamberFamily, p.camber_family)},
          {"stations", st}};
}

json node_json(const structure::NodeIndex& n) {
  return json::array({n.i, n.j});
}

json structure_json(const coupling::SailCase& s) {
  const auto& m = s.membrane;
  json edges = json::array(), nodes = json::array(), springs = json::array(), er = json::array();
  for (auto e : m.constraints.fixed_edges) edges.push_back(name_of(kSailEdge, e));
  for (const auto& n : m.constraints.fixed_nodes) nodes.push_back(node_json(n));
  for (const auto& sp : m.constraints.springs) {
    json j = {{"node", node_json(sp.node)}, {"stiffness_N_per_m", sp.stiffness_N_per_m}};
    if (!sp.anchor_at_mould) j["anchor_gff_m"] = vec3(sp.anchor_gff_m);
    springs.push_back(j);
  }
  for (const auto& e : m.edge_reinforcements)
    er.push_back({{"edge", name_of(kSailEdge, e.edge)}, {"strength_N", e.strength_N}});
  json layouts = json::array(), fibres = json::array(), battens = json::array();
  for (const auto& l : s.fibre_layouts)
    layouts.push_back({{"kind", name_of(kFibreLayout, l.kind)},
                       {"corner", name_of(kSailCorner, l.corner)},
                       {"count", l.count},
                       {"strength_N_each", l.strength_N_each},
                       {"bow", l.bow}});
  for (const auto& f : m.fibres) {
    json uv = json::array();
    for (const auto& p : f.points_uv) {
      uv.push_back(p.x());
      uv.push_back(p.y());
    }
    fibres.push_back({{"points_uv", uv}, {"strength_N", f.strength_N}});
  }
  for (const auto& b : s.battens)
    battens.push_back({{"height_fraction", b.height_fraction},
                       {"length_fraction", b.length_fraction},
                       {"bending_stiffness_Nm2", b.bending_stiffness_Nm2},
                       {"end_load_N", b.end_load_N}});
  return {{"material",
           {{"strength_u_N_per_m", m.material.strength_u_N_per_m},
            {"strength_v_N_per_m", m.material.strength_v_N_per_m},
            {"strength_diagonal_N_per_m", m.material.strength_diagonal_N_per_m}}},
          {"poisson_ratio", m.poisson_ratio},
          {"initial_normal_displacement_m", m.initial_normal_displacement_m},
          {"areal_mass_kg_m2", m.areal_mass_kg_m2},
          {"fixed_edges", edges},
          {"fixed_nodes", nodes},
          {"springs", springs},
          {"edge_reinforcements", er},
          {"fibre_layouts", layouts},
          {"fibres", fibres},
          {"battens", battens}};
}

json sail_json(const coupling::SailCase& s) {
  return {{"name", s.plan.name},
          {"plan", plan_json(s.plan)},
          {"grids",
           {{"aero_chord_panels", s.aero_chord_panels},
            {"aero_span_panels", s.aero_span_panels},
            {"aero_chord_spacing", name_of(kSpacing, s.aero_chord_spacing)},
            {"aero_span_spacing", name_of(kSpacing, s.aero_span_spacing)},
            {"structure_chord_intervals", s.structure_grid.intervals_u},
            {"structure_span_intervals", s.structure_grid.intervals_v}}},
          {"structure", structure_json(s)}};
}

json wind_json(const wind::WindSpec& w) {
  json table = json::array();
  for (const auto& [z, f] : w.gradient.table) {
    table.push_back(z);
    table.push_back(f);
  }
  return {{"mode", name_of(kWindMode, w.mode)},
          {"true_wind_speed_mps", w.true_wind_speed_mps},
          {"reference_height_m", w.reference_height_m},
          {"true_wind_angle_deg", w.true_wind_angle_deg},
          {"boat_speed_mps", w.boat_speed_mps},
          {"apparent_angle_deg", w.apparent_angle_deg},
          {"apparent_speed_mps", w.apparent_speed_mps},
          {"gradient",
           {{"kind", name_of(kGradient, w.gradient.kind)},
            {"power_exponent", w.gradient.power_exponent},
            {"roughness_z0_m", w.gradient.roughness_z0_m},
            {"table", table}}}};
}

json aero_json(const aero::Options& o) {
  return {{"layout", name_of(kLayout, o.layout)},
          {"mirror", o.mirror},
          {"wake_row_chords", o.wake_row_chords},
          {"time_step_s", opt(o.time_step_s)},
          {"freeze_wake_after_steps", o.freeze_wake_after_steps},
          {"max_wake_rows", o.max_wake_rows},
          {"wake_standoff_fraction", o.wake_standoff_fraction},
          {"core_model", name_of(kCore, o.core_model)},
          {"bound_core_fraction", o.bound_core_fraction},
          {"wake_core_fraction", o.wake_core_fraction},
          {"linear_solver", name_of(kLinear, o.linear_solver)},
          {"gmres_threshold_unknowns", o.gmres_threshold_unknowns},
          {"gmres_tolerance", o.gmres_tolerance},
          {"gmres_max_iterations", o.gmres_max_iterations},
          {"threads", o.threads},
          {"force_tolerance", o.force_tolerance},
          {"convergence_window", o.convergence_window},
          {"min_steps", o.min_steps},
          {"divergence_speed_ratio", o.divergence_speed_ratio},
          {"reference_area_m2", opt(o.reference_area_m2)},
          {"reference_height_m", opt(o.reference_height_m)},
          {"reference_speed_mps", opt(o.reference_speed_mps)},
          {"air_density_kgm3", o.air_density_kgm3}};
}

json settings_json(const Project& p) {
  const coupling::Case& c = p.analysis;
  json trims = json::array();
  for (const auto& t : c.trims)
    trims.push_back({{"sheeting_delta_deg", t.sheeting_delta_deg},
                     {"twist_delta_deg", t.twist_delta_deg},
                     {"camber_scale", t.camber_scale}});
  const auto& k = c.coupling;
  json pressure = {{"kind", c.pressure.tabulated ? "table" : "uniform"},
                   {"uniform_Pa", c.pressure.uniform_Pa}};
  if (c.pressure.tabulated) {
    pressure["u"] = c.pressure.table_u;
    pressure["v"] = c.pressure.table_v;
    pressure["pressure_Pa"] = c.pressure.table_Pa;
  }
  json formats = json::array();
  for (auto f : p.outputs.shape_formats) formats.push_back(name_of(kShapeFormat, f));
  return {
      {"trim", {{"heel_deg", c.attitude.heel_deg}, {"leeway_deg", c.attitude.leeway_deg}, {"sails", trims}}},
      {"wind", wind_json(c.wind)},
      {"aero", aero_json(c.aero)},
      {"coupling",
       {{"relaxation_start_step", k.relaxation_start_step},
        {"max_steps", k.max_steps},
        {"damping", k.damping},
        {"force_tolerance_rel", k.force_tolerance_rel},
        {"shape_tolerance_rel", k.shape_tolerance_rel},
        {"convergence_window", k.convergence_window},
        {"structure_iterations", k.structure_iterations}}},
      {"pressure", pressure},
      {"outputs",
       {{"write_every", p.outputs.write_every},
        {"vtp_encoding", p.outputs.binary_vtp ? "binary" : "ascii"},
        {"shape_formats", formats},
        {"include_mould", p.outputs.include_mould},
        {"section_heights", p.outputs.section_heights},
        {"stripe_heights", p.outputs.stripe_heights}}}};
}

}  // namespace

nlohmann::ordered_json project_to_json(const Project& p) {
  json doc = {{"format", kProjectFormatName},
              {"version", kProjectFormatVersion},
              {"name", p.analysis.name},
              {"notes", p.notes},
              {"analysis", name_of(kAnalysis, p.analysis.kind)}};
  json sails = json::array();
  for (const auto& s : p.analysis.sails) sails.push_back(sail_json(s));
  doc["sails"] = sails;
  doc.update(settings_json(p));
  return doc;
}

}  // namespace telltale::io
