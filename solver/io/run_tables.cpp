// SPDX-License-Identifier: GPL-3.0-or-later
// history.csv, stripes.csv, sections.csv.
#include "geometry/stripes.h"
#include "io/run_output.h"

namespace telltale::io {

CsvTable history_table(const std::vector<coupling::StepRecord>& history) {
  CsvTable t;
  t.header = {"step",
              "phase",
              "Fx_N",
              "Fy_N",
              "Fz_N",
              "Mx_Nm",
              "My_Nm",
              "Mz_Nm",
              "CL",
              "CD",
              "CDi_trefftz",
              "max_deflection_m",
              "max_strain",
              "force_change_rel",
              "shape_change_m"};
  // With the boundary layer on, its wall shear is in the loads above and also apart.
  const bool viscous = !history.empty() && history.front().viscous;
  if (viscous)
    for (const char* h : {"viscous_drag_N", "induced_drag_N", "viscous_thrust_N", "viscous_side_force_N",
                          "displacement_change_mps"})
      t.header.emplace_back(h);
  for (const auto& r : history) {
    const auto& F = r.total.force_gff_N;
    const auto& M = r.total.moment_gff_Nm;
    t.rows.push_back({static_cast<long long>(r.step), coupling::to_string(r.phase), F.x(), F.y(), F.z(),
                      M.x(), M.y(), M.z(), r.total.CL, r.total.CD, r.total.CDi_trefftz, r.max_deflection_m,
                      r.max_strain, r.force_change_rel, r.shape_change_m});
    if (!viscous) continue;
    const aero::Loads& v = r.viscous_total;
    for (double x :
         {v.drag_N, r.total.drag_N - v.drag_N, v.thrust_N, v.side_force_N, r.displacement_change_mps})
      t.rows.back().emplace_back(x);
  }
  return t;
}

CsvTable stripes_table(const coupling::Snapshot& snap, const std::vector<double>& heights) {
  CsvTable t;
  t.header = {"sail",          "shape",           "height_fraction", "chord_m",   "camber_percent",
              "draft_percent", "entry_angle_deg", "exit_angle_deg",  "twist_deg", "chord_angle_deg"};
  for (const auto& s : snap.sails)
    for (const auto& [shape, grid] : {std::pair{"mould", &s.mould_aero}, std::pair{"flying", &s.flying_aero}})
      for (const auto& st : geometry::analyse_stripes(*grid, heights))
        t.rows.push_back({s.name, std::string(shape), st.height_fraction, st.chord_m, st.camber_percent,
                          st.draft_percent, st.entry_angle_deg, st.exit_angle_deg, st.twist_deg,
                          st.chord_angle_deg});
  return t;
}

CsvTable sections_table(const coupling::Snapshot& snap, const std::vector<double>& heights) {
  CsvTable t;
  t.header = {"sail", "height_fraction", "point", "x_m", "y_m", "z_m"};
  for (const auto& s : snap.sails)
    for (double h : heights) {
      const std::vector<Vec3> pts = geometry::cut_section(s.flying_aero, h);
      for (size_t k = 0; k < pts.size(); ++k)
        t.rows.push_back({s.name, h, static_cast<long long>(k), pts[k].x(), pts[k].y(), pts[k].z()});
    }
  return t;
}

}  // namespace telltale::io
