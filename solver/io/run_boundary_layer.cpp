// SPDX-License-Identifier: GPL-3.0-or-later
// The boundary layer's part of a run's outputs (docs/project-format.md "Run outputs"):
// boundary_layer_lines.csv (transition and separation points of every streamline),
// boundary_layer.csv (the layer at every station of every streamline) and the per-sail
// "boundary_layer" object of summary.json. Written only when the viscous stage ran.
#include <string>

#include "boundary_layer/sail_streamlines.h"
#include "geometry/surface_flow.h"
#include "io/run_output.h"

namespace telltale::io {
namespace {

using ojson = nlohmann::ordered_json;

std::string face_name(geometry::Face f) {
  return f == geometry::Face::kWindward ? "windward" : "leeward";
}

ojson point_json(const boundary_layer::LinePoint& p) {
  return {{"on_face", face_name(p.face)},
          {"s_m", p.s_m},
          {"u", p.u},
          {"v", p.v},
          {"point_gff_m", ojson::array({p.point_gff_m.x(), p.point_gff_m.y(), p.point_gff_m.z()})}};
}

}  // namespace

CsvTable boundary_layer_lines_table(const coupling::Snapshot& snap) {
  CsvTable t;
  t.header = {"sail", "face", "line", "row", "seed_v", "event", "on_face",
              "s_m",  "u",    "v",    "x_m", "y_m",    "z_m"};
  for (std::size_t k = 0; k < snap.boundary_layers.size() && k < snap.sails.size(); ++k) {
    const auto& lines = snap.boundary_layers[k].lines;
    for (std::size_t n = 0; n < lines.size(); ++n) {
      const boundary_layer::SailLine& l = lines[n];
      for (const auto& [event, p] :
           {std::pair{"transition", &l.transition}, std::pair{"separation", &l.separation}}) {
        if (!*p) continue;
        const boundary_layer::LinePoint& q = **p;
        t.rows.push_back({snap.sails[k].name, face_name(l.face), static_cast<long long>(n),
                          static_cast<long long>(l.row), l.seed_v, std::string(event), face_name(q.face),
                          q.s_m, q.u, q.v, q.point_gff_m.x(), q.point_gff_m.y(), q.point_gff_m.z()});
      }
    }
  }
  return t;
}

CsvTable boundary_layer_table(const coupling::Snapshot& snap) {
  CsvTable t;
  t.header = {"sail", "face", "line",     "station", "on_face", "s_m",     "u",
              "v",    "x_m",  "y_m",      "z_m",     "ue_mps",  "theta_m", "delta_star_m",
              "H",    "cf",   "re_theta", "n_amp",   "state",   "inverse"};
  for (std::size_t k = 0; k < snap.boundary_layers.size() && k < snap.sails.size(); ++k) {
    const auto& lines = snap.boundary_layers[k].lines;
    for (std::size_t n = 0; n < lines.size(); ++n) {
      const boundary_layer::SailLine& l = lines[n];
      for (std::size_t i = 0; i < l.layer.stations.size() && i < l.points.size(); ++i) {
        const boundary_layer::Station& s = l.layer.stations[i];
        const boundary_layer::LinePoint& p = l.points[i];
        t.rows.push_back({snap.sails[k].name,
                          face_name(l.face),
                          static_cast<long long>(n),
                          static_cast<long long>(i),
                          face_name(p.face),
                          s.s_m,
                          p.u,
                          p.v,
                          p.point_gff_m.x(),
                          p.point_gff_m.y(),
                          p.point_gff_m.z(),
                          s.ue_bl_mps,
                          s.theta_m,
                          s.delta_star_m,
                          s.h,
                          s.cf,
                          s.re_theta,
                          s.n_amp,
                          std::string(boundary_layer::to_string(s.state)),
                          static_cast<long long>(s.inverse ? 1 : 0)});
      }
    }
  }
  return t;
}

nlohmann::ordered_json boundary_layer_json(const coupling::Snapshot& snap, std::size_t sail) {
  if (sail >= snap.boundary_layers.size()) return nullptr;
  const boundary_layer::SailBoundaryLayer& b = snap.boundary_layers[sail];
  ojson j;
  if (snap.record.viscous && sail < snap.record.viscous_sails.size() && sail < snap.record.sails.size()) {
    const aero::Loads& v = snap.record.viscous_sails[sail];
    j["viscous_drag_N"] = v.drag_N;
    j["induced_drag_N"] = snap.record.sails[sail].drag_N - v.drag_N;
    j["viscous_thrust_N"] = v.thrust_N;
    j["viscous_side_force_N"] = v.side_force_N;
    j["viscous_CD"] = v.CD;
  }
  j["friction_force_gff_N"] =
      ojson::array({b.friction_force_gff_N.x(), b.friction_force_gff_N.y(), b.friction_force_gff_N.z()});
  j["friction_moment_gff_Nm"] = ojson::array(
      {b.friction_moment_gff_Nm.x(), b.friction_moment_gff_Nm.y(), b.friction_moment_gff_Nm.z()});
  j["degraded_lines"] = b.degraded_lines;
  for (geometry::Face f : {geometry::Face::kWindward, geometry::Face::kLeeward}) {
    ojson face = {
        {"separated_area_m2", (f == geometry::Face::kWindward ? b.windward : b.leeward).separated_area_m2},
        {"transition_line", ojson::array()},
        {"separation_line", ojson::array()}};
    int lines = 0, stagnation = 0;
    for (const boundary_layer::SailLine& l : b.lines) {
      if (l.face != f) continue;
      ++lines;
      stagnation += l.stagnation_start ? 1 : 0;
      for (const auto& [key, p] :
           {std::pair{"transition_line", &l.transition}, std::pair{"separation_line", &l.separation}}) {
        if (!*p) continue;
        ojson q = point_json(**p);
        q["seed_v"] = l.seed_v;
        face[key].push_back(q);
      }
    }
    face["streamlines"] = lines;
    face["attachment_behind_luff"] = stagnation;
    j[face_name(f)] = face;
  }
  return j;
}

}  // namespace telltale::io
