// SPDX-License-Identifier: GPL-3.0-or-later
// Snapshot -> VTK PolyData pieces: flying sails (aero panels), membranes (structures
// nodes), wakes and cords.
#include "io/run_output.h"

namespace telltale::io {
namespace {

void sails_piece(const coupling::Snapshot& s, PolyData& d) {
  DataArray cpw{"cp_windward", 1, {}}, cpl{"cp_leeward", 1, {}}, dcp{"delta_cp", 1, {}},
      idx{"sail_index", 1, {}};
  DataArray defl{"deflection_m", 1, {}};
  for (size_t k = 0; k < s.sails.size(); ++k) {
    const auto& st = s.sails[k];
    d.append_grid(st.flying_aero);
    for (size_t p = 0; p < st.flying_aero.points_gff_m.size(); ++p)
      defl.values.push_back((st.flying_aero.points_gff_m[p] - st.mould_aero.points_gff_m[p]).norm());
    const size_t panels = static_cast<size_t>(st.flying_aero.panel_count());
    const aero::SurfaceSnapshot* a = s.aero ? s.aero->surface(st.component) : nullptr;
    for (size_t p = 0; p < panels; ++p) {
      cpw.values.push_back(a ? a->cp_windward.at(p) : 0.0);
      cpl.values.push_back(a ? a->cp_leeward.at(p) : 0.0);
      dcp.values.push_back(a ? a->delta_cp.at(p) : 0.0);
      idx.values.push_back(static_cast<double>(k));
    }
  }
  d.cell_data = {cpw, cpl, dcp, idx};
  d.point_data = {defl};
}

void membrane_piece(const coupling::Snapshot& s, PolyData& d) {
  DataArray dcp{"delta_cp", 1, {}}, p{"pressure_Pa", 1, {}}, defl{"deflection_m", 1, {}};
  DataArray strain{"strain", 1, {}}, tension{"tension_N", 1, {}}, disp{"displacement_m", 3, {}};
  for (const auto& st : s.sails) {
    d.append_grid(st.structure.positions);
    const size_t n = st.structure.positions.points_gff_m.size();
    for (size_t k = 0; k < n; ++k) {
      dcp.values.push_back(st.node_delta_cp.at(k));
      p.values.push_back(st.node_pressure_Pa.at(k));
      defl.values.push_back(st.node_deflection_m.at(k));
      strain.values.push_back(st.node_strain.at(k));
      tension.values.push_back(st.node_tension_N.at(k));
      const Vec3& u = st.structure.displacement_gff_m.at(k);
      disp.values.insert(disp.values.end(), {u.x(), u.y(), u.z()});
    }
  }
  d.point_data = {dcp, p, defl, strain, tension, disp};
}

void wakes_piece(const coupling::Snapshot& s, PolyData& d) {
  DataArray g{"ring_strength_m2ps", 1, {}};
  if (!s.aero) return;
  for (const auto& w : s.aero->wakes) {
    if (w.rows < 2) continue;
    StructuredGrid grid(w.points_per_row, w.rows);  // i along the shed line, j downstream
    grid.points_gff_m = w.points_gff_m;
    d.append_grid(grid);
    g.values.insert(g.values.end(), w.ring_strength_m2ps.begin(), w.ring_strength_m2ps.end());
  }
  d.cell_data = {g};
}

void cords_piece(const coupling::Snapshot& s, PolyData& d) {
  DataArray t{"tension_N", 1, {}}, e{"strain", 1, {}}, kind{"kind", 1, {}};
  for (const auto& st : s.sails) {
    const int base = static_cast<int>(d.points.size());
    d.points.insert(d.points.end(), st.structure.positions.points_gff_m.begin(),
                    st.structure.positions.points_gff_m.end());
    for (const auto& c : st.structure.cords) {
      d.lines.push_back({base + c.node_a, base + c.node_b});
      t.values.push_back(c.tension_N);
      e.values.push_back(c.strain);
      kind.values.push_back(static_cast<double>(static_cast<int>(c.kind)));
    }
  }
  d.cell_data = {t, e, kind};
}

// The newest off-body flow survey (aero/flow_survey.h): its streamlines as polylines, then
// its slice as quads; the speed and V / V_R at every point, per cell what it is (0 a line
// seeded upstream, 1 a slot's line, 2 the slice) and the step surveyed.
void flow_piece(const aero::FlowSurvey& f, PolyData& d) {
  DataArray speed{"speed_mps", 1, {}}, ratio{"speed_ratio", 1, {}};
  DataArray kind{"kind", 1, {}}, step{"survey_step", 1, {}};
  const double v_ref = f.reference_speed_mps > 0.0 ? f.reference_speed_mps : 1.0;
  for (const aero::FlowLine& l : f.lines) {
    d.append_polyline(l.points_gff_m);
    for (double v : l.speed_mps) {
      speed.values.push_back(v);
      ratio.values.push_back(v / v_ref);
    }
    kind.values.push_back(l.seed == "slot" ? 1.0 : 0.0);
    step.values.push_back(f.step);
  }
  const aero::FlowSlice& sl = f.slice;
  if (sl.nx >= 2 && sl.ny >= 2 && sl.velocity_gff_mps.size() == static_cast<size_t>(sl.nx * sl.ny)) {
    StructuredGrid g(sl.nx, sl.ny);
    g.points_gff_m = sl.points_gff_m;
    d.append_grid(g);
    for (const Vec3& v : sl.velocity_gff_mps) {
      speed.values.push_back(v.norm());
      ratio.values.push_back(v.norm() / v_ref);
    }
    for (int q = 0; q < g.panel_count(); ++q) {
      kind.values.push_back(2.0);
      step.values.push_back(f.step);
    }
  }
  d.point_data = {speed, ratio};
  d.cell_data = {kind, step};
}

}  // namespace

PolyData flow_polydata(const aero::FlowSurvey& f) {
  PolyData d;
  flow_piece(f, d);
  return d;
}

PolyData snapshot_polydata(const coupling::Snapshot& s) {
  PolyData d;
  sails_piece(s, d);
  return d;
}

std::vector<std::pair<std::string, PolyData>> snapshot_parts(const coupling::Snapshot& s) {
  std::vector<std::pair<std::string, PolyData>> parts(4);
  parts[0].first = "sails";
  sails_piece(s, parts[0].second);
  parts[1].first = "membrane";
  membrane_piece(s, parts[1].second);
  parts[2].first = "wakes";
  wakes_piece(s, parts[2].second);
  parts[3].first = "cords";
  cords_piece(s, parts[3].second);
  if (has_bodies(s)) bodies_piece(s, parts.emplace_back("bodies", PolyData{}).second);
  if (s.flow_survey) flow_piece(*s.flow_survey, parts.emplace_back("flow", PolyData{}).second);
  return parts;
}

}  // namespace telltale::io
