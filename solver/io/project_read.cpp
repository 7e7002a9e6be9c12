// SPDX-License-Identifier: GPL-3.0-or-later
// JSON -> coupling::Case, sails and structure part. Every number is range-checked here
// with its JSON path; the discipline validators then check the cross-field rules.
#include "io/project_read.h"

namespace telltale::io::detail {
namespace {

Vec3 read_vec3(JsonReader& r, const std::string& key, const Vec3& fallback, double lim = 1000.0) {
  const auto v =
      r.numbers(key, -lim, lim, "m", 3, 3, std::vector<double>{fallback.x(), fallback.y(), fallback.z()});
  return v.size() == 3 ? Vec3(v[0], v[1], v[2]) : fallback;
}

geometry::SailPlan read_plan(JsonReader r, const std::string& name) {
  geometry::SailPlan p;
  p.name = name;
  p.tack_gff_m = read_vec3(r, "tack_gff_m", p.tack_gff_m);
  p.luff_input = read_enum(r, "luff_input", kLuffInput, p.luff_input);
  p.head_gff_m = read_vec3(r, "head_gff_m", p.head_gff_m);
  p.luff_length_m = r.number("luff_length_m", 0.1, 200.0, "m", p.luff_length_m);
  p.luff_rake_deg = r.number("luff_rake_deg", -45.0, 45.0, "deg", p.luff_rake_deg);
  p.luff_curve_m = r.number("luff_curve_m", -5.0, 5.0, "m", p.luff_curve_m);
  p.foot_chord_m = r.number("foot_chord_m", 0.01, 100.0, "m", p.foot_chord_m);
  p.head_chord_m = r.number("head_chord_m", 0.0, 100.0, "m", p.head_chord_m);
  p.roach_m = r.number("roach_m", -10.0, 10.0, "m", p.roach_m);
  p.roach_shape = read_enum(r, "roach_shape", kRoachShape, p.roach_shape);
  p.sheeting_angle_deg = r.number("sheeting_angle_deg", -60.0, 60.0, "deg", p.sheeting_angle_deg);
  p.camber_family = read_enum(r, "camber_family", kCamberFamily, p.camber_family);
  auto stations = r.objects("stations", 1, 50);
  if (!stations.empty()) p.stations.clear();
  for (auto& s : stations) {
    geometry::MouldStation m;
    m.height_fraction = s.number("height_fraction", 0.0, 1.0, "", m.height_fraction);
    m.camber_ratio = s.number("camber_ratio", 0.0, geometry::kMaxCamberRatio, "", m.camber_ratio);
    m.draft_fraction = s.number("draft_fraction", geometry::kMinDraftFraction, geometry::kMaxDraftFraction,
                                "", m.draft_fraction);
    m.twist_deg = s.number("twist_deg", -90.0, 90.0, "deg", m.twist_deg);
    p.stations.push_back(m);
  }
  return p;
}

void read_grids(JsonReader r, coupling::SailCase& s) {
  s.aero_chord_panels = r.integer("aero_chord_panels", 2, 200, s.aero_chord_panels);
  s.aero_span_panels = r.integer("aero_span_panels", 1, 200, s.aero_span_panels);
  s.aero_chord_spacing = read_enum(r, "aero_chord_spacing", kSpacing, s.aero_chord_spacing);
  s.aero_span_spacing = read_enum(r, "aero_span_spacing", kSpacing, s.aero_span_spacing);
  s.structure_grid.intervals_u = r.integer("structure_chord_intervals", 1, 200, s.structure_grid.intervals_u);
  s.structure_grid.intervals_v = r.integer("structure_span_intervals", 1, 200, s.structure_grid.intervals_v);
}

structure::NodeIndex read_node(JsonReader& parent, const std::string& path, const nlohmann::json& v) {
  structure::NodeIndex n;
  if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer()) {
    parent.error(path + ": expected [i, j], two integers");
    return n;
  }
  n.i = v[0].get<int>();
  n.j = v[1].get<int>();
  if (n.i < 0 || n.j < 0 || n.i > 200 || n.j > 200)
    parent.error(path + " = [" + std::to_string(n.i) + ", " + std::to_string(n.j) +
                 "], violated constraint: 0 <= i, j <= 200");
  return n;
}

void read_constraints(JsonReader& r, structure::Constraints& c) {
  if (r.has("fixed_edges")) {
    const auto& arr = r.node().at("fixed_edges");
    r.skip("fixed_edges");
    if (!arr.is_array()) r.error_at("fixed_edges", "expected an array of edge names");
    for (size_t k = 0; arr.is_array() && k < arr.size(); ++k) {
      const std::string path = r.child_path("fixed_edges") + "[" + std::to_string(k) + "]";
      bool ok = false;
      for (const auto& [e, n] : kSailEdge)
        if (arr[k].is_string() && arr[k].get<std::string>() == n) {
          c.fixed_edges.push_back(e);
          ok = true;
        }
      if (!ok) r.error(path + ": expected one of \"luff\", \"leech\", \"foot\", \"head\"");
    }
  }
  if (r.has("fixed_nodes")) {
    const auto& arr = r.node().at("fixed_nodes");
    r.skip("fixed_nodes");
    for (size_t k = 0; arr.is_array() && k < arr.size(); ++k)
      c.fixed_nodes.push_back(
          read_node(r, r.child_path("fixed_nodes") + "[" + std::to_string(k) + "]", arr[k]));
  }
  for (auto& s : r.objects("springs", 0, 1000)) {
    structure::SpringSupport sp;
    if (s.has("node")) {
      s.skip("node");
      sp.node = read_node(s, s.child_path("node"), s.node().at("node"));
    } else {
      s.error_at("node", "required key is missing");
    }
    sp.stiffness_N_per_m = s.number("stiffness_N_per_m", 0.0, 1e9, "N/m");
    sp.anchor_at_mould = !s.has("anchor_gff_m");
    sp.anchor_gff_m = read_vec3(s, "anchor_gff_m", Vec3::Zero());
    c.springs.push_back(sp);
  }
}

void read_structure(JsonReader r, coupling::SailCase& s) {
  structure::MembraneSpec& m = s.membrane;
  {
    auto mat = r.object("material");
    m.material.strength_u_N_per_m = mat.number("strength_u_N_per_m", 0.0, 1e9, "N/m", 0.0);
    m.material.strength_v_N_per_m = mat.number("strength_v_N_per_m", 0.0, 1e9, "N/m", 0.0);
    m.material.strength_diagonal_N_per_m = mat.number("strength_diagonal_N_per_m", 0.0, 1e9, "N/m", 0.0);
  }
  m.poisson_ratio = r.number("poisson_ratio", 0.0, 0.49, "", m.poisson_ratio);
  m.initial_normal_displacement_m =
      r.number("initial_normal_displacement_m", 0.0, 1.0, "m", m.initial_normal_displacement_m);
  m.areal_mass_kg_m2 = r.number("areal_mass_kg_m2", 0.0, 10.0, "kg/m^2", m.areal_mass_kg_m2);
  read_constraints(r, m.constraints);
  for (auto& e : r.objects("edge_reinforcements", 0, 4)) {
    structure::EdgeReinforcement er;
    er.edge = read_enum(e, "edge", kSailEdge, er.edge, true);
    er.strength_N = e.number("strength_N", 0.0, 1e9, "N");
    m.edge_reinforcements.push_back(er);
  }
  for (auto& f : r.objects("fibre_layouts", 0, 100)) {
    coupling::FibreLayout l;
    l.kind = read_enum(f, "kind", kFibreLayout, l.kind, true);
    l.corner = read_enum(f, "corner", kSailCorner, l.corner);
    l.count = f.integer("count", 1, 2000, l.count);
    l.strength_N_each = f.number("strength_N_each", 0.0, 1e9, "N", l.strength_N_each);
    l.bow = f.number("bow", -0.5, 0.5, "", l.bow);
    s.fibre_layouts.push_back(l);
  }
  for (auto& f : r.objects("fibres", 0, 10000)) {
    structure::Fibre fb;
    fb.strength_N = f.number("strength_N", 0.0, 1e9, "N");
    const auto uv = f.numbers("points_uv", 0.0, 1.0, "", 4, 2000);
    if (uv.size() % 2 != 0) f.error_at("points_uv", "expected (u, v) pairs: an even count of numbers");
    for (size_t k = 0; k + 1 < uv.size(); k += 2) fb.points_uv.emplace_back(uv[k], uv[k + 1]);
    m.fibres.push_back(fb);
  }
  for (auto& b : r.objects("battens", 0, 20)) {
    coupling::BattenPlacement bp;
    bp.height_fraction = b.number("height_fraction", 0.01, 0.99, "");
    bp.length_fraction = b.number("length_fraction", 0.01, 1.0, "", bp.length_fraction);
    bp.bending_stiffness_Nm2 = b.number("bending_stiffness_Nm2", 0.0, 1e6, "N m^2", bp.bending_stiffness_Nm2);
    bp.end_load_N = b.number("end_load_N", 0.0, 1e5, "N", bp.end_load_N);
    s.battens.push_back(bp);
  }
}

}  // namespace

coupling::SailCase read_sail(JsonReader r) {
  coupling::SailCase s;
  const std::string name = r.text("name");
  s.plan = read_plan(r.object("plan", true), name);
  read_grids(r.object("grids"), s);
  read_structure(r.object("structure"), s);
  return s;
}

}  // namespace telltale::io::detail
