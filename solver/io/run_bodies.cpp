// SPDX-License-Identifier: GPL-3.0-or-later
// The bodies' per-panel results (docs/bodies.md): the "bodies" part of each written step
// (vtp/step_NNNNN_bodies.vtp) and bodies.csv.
#include <algorithm>
#include <string>

#include "io/run_output.h"

namespace telltale::io {

bool has_bodies(const coupling::Snapshot& s) {
  return s.aero && !s.aero->bodies.empty();
}

void bodies_piece(const coupling::Snapshot& s, PolyData& d) {
  DataArray cp{"cp", 1, {}}, sigma{"source_mps", 1, {}}, mu{"doublet_m2ps", 1, {}},
      vel{"velocity_mps", 3, {}}, idx{"body_index", 1, {}};
  if (!has_bodies(s)) return;
  for (size_t b = 0; b < s.aero->bodies.size(); ++b) {
    const aero::BodySnapshot& body = s.aero->bodies[b];
    if (!body.mesh) continue;
    const int base = static_cast<int>(d.points.size());
    d.points.insert(d.points.end(), body.mesh->vertices_gff_m.begin(), body.mesh->vertices_gff_m.end());
    for (size_t k = 0; k < body.mesh->panels.size(); ++k) {
      const auto& p = body.mesh->panels[k];
      std::vector<int> poly;
      for (int c = 0; c < bodies::BodyMesh::corner_count(p); ++c) poly.push_back(base + p[size_t(c)]);
      d.polys.push_back(std::move(poly));
      cp.values.push_back(body.cp.at(k));
      sigma.values.push_back(body.source_mps.at(k));
      mu.values.push_back(body.doublet_m2ps.at(k));
      const Vec3& v = body.velocity_gff_mps.at(k);
      vel.values.insert(vel.values.end(), {v.x(), v.y(), v.z()});
      idx.values.push_back(static_cast<double>(b));
    }
  }
  d.cell_data = {cp, sigma, mu, vel, idx};
}

CsvTable bodies_table(const coupling::Snapshot& s) {
  CsvTable t;
  t.header = {"body",       "panel",        "x_m",    "y_m",    "z_m",    "nx", "ny",   "nz",   "area_m2",
              "source_mps", "doublet_m2ps", "vx_mps", "vy_mps", "vz_mps", "cp", "fx_N", "fy_N", "fz_N"};
  if (!has_bodies(s)) return t;
  for (const aero::BodySnapshot& b : s.aero->bodies)
    for (size_t k = 0; k < b.cp.size(); ++k) {
      const Vec3 &c = b.panel_centre_gff_m.at(k), &n = b.normal_gff.at(k), &v = b.velocity_gff_mps.at(k),
                 &f = b.panel_force_gff_N.at(k);
      t.rows.push_back({b.name, static_cast<long long>(k), c.x(), c.y(), c.z(), n.x(), n.y(), n.z(),
                        b.panel_area_m2.at(k), b.source_mps.at(k), b.doublet_m2ps.at(k), v.x(), v.y(), v.z(),
                        b.cp.at(k), f.x(), f.y(), f.z()});
    }
  return t;
}

nlohmann::ordered_json separated_region_json(const bodies::SeparatedRegion& g) {
  double vn_min = 0.0, vn_max = 0.0;
  for (double v : g.outflow_mps) {
    vn_min = std::min(vn_min, v);
    vn_max = std::max(vn_max, v);
  }
  return {{"model", g.model},
          {"criterion", g.criterion},
          {"panels", g.panels.size()},
          {"stagnation_deg", g.stagnation_deg},
          {"separation_deg", {g.separation_deg[0], g.separation_deg[1]}},
          {"z_range_m", {g.z_min_m, g.z_max_m}},
          {"cp", g.cp},
          {"cp_rms_deviation", g.cp_rms_deviation},
          {"net_outflow_m3ps", g.net_outflow_m3ps},
          {"outflow_range_mps", {vn_min, vn_max}}};
}

}  // namespace telltale::io
