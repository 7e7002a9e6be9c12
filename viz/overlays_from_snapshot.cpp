// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/overlays_from_snapshot.h"

#include <algorithm>
#include <cstdio>

#include "viz/boundary_layer_lines.h"

namespace telltale::viz {

namespace {

const aero::SurfaceSnapshot* aero_sail(const coupling::Snapshot& snap, const coupling::SailState& state) {
  return snap.aero ? snap.aero->surface(state.component) : nullptr;
}

double max_distance_m(const StructuredGrid& a, const StructuredGrid& b) {
  if (a.points_gff_m.size() != b.points_gff_m.size()) return 0.0;
  double d = 0.0;
  for (std::size_t k = 0; k < a.points_gff_m.size(); ++k)
    d = std::max(d, (a.points_gff_m[k] - b.points_gff_m[k]).norm());
  return d;
}

// Lines on one face, `offset_m` off it (along the face's outward normal).
void add_streamlines(PolylineSet& out, const StructuredGrid& grid, geometry::Face face,
                     const std::vector<Vec3>& velocity, int seed_rows, double offset_m) {
  if (velocity.size() != static_cast<std::size_t>(grid.panel_count())) return;  // never guess a layout
  StreamlineOptions o;
  o.seed_rows = seed_rows;
  o.offset_m = offset_m;
  for (const Streamline& s : face_streamlines(grid, face, velocity, o)) out.add(s.points_gff_m, s.speed_mps);
}

void add_cords(OverlayContent& out, const structure::Result& r) {
  const auto& pts = r.positions.points_gff_m;
  for (const auto& c : r.cords) {
    if (c.node_a < 0 || c.node_b < 0 || static_cast<std::size_t>(std::max(c.node_a, c.node_b)) >= pts.size())
      continue;
    const double t = std::max(0.0, c.tension_N);  // slack cords carry none (paper eq. 10)
    out.cords.add({pts[static_cast<std::size_t>(c.node_a)], pts[static_cast<std::size_t>(c.node_b)]}, {t, t});
  }
}

// 0 to the 98th percentile of the tensions: the few leech-tape cords carry ten times the
// cloth's tension and would leave the rest of the sail one colour. Above it: the top colour.
std::optional<ScalarRange> cord_colour_range(std::vector<double> t) {
  if (t.empty()) return std::nullopt;
  const auto k = static_cast<std::size_t>(0.98 * static_cast<double>(t.size() - 1));
  std::nth_element(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(k), t.end());
  return ScalarRange{0.0, std::max(t[k], 1e-9)};
}

// The mast line: the mast body's axis, or the luff of the aftmost sail (largest tack X: the
// mainsail, the headsails are tacked forward of it) continued straight down to the water.
void add_mast(OverlayContent& out, const std::vector<const StructuredGrid*>& sails,
              const OverlayOptions& options) {
  if (options.mast) {
    const Vec3 foot = options.mast->foot_gff_m;
    out.mast.add({foot, foot + options.mast->height_m * Vec3::UnitZ()});
    out.mast_note = "Mast (its axis drawn over the sails)";
    return;
  }
  const StructuredGrid* main = nullptr;
  for (const StructuredGrid* g : sails) {
    if (g->ni < 2 || g->nj < 2) continue;
    if (main == nullptr || g->at(0, 0).x() > main->at(0, 0).x()) main = g;
  }
  if (main == nullptr) return;
  std::vector<Vec3> line;
  const Vec3 tack = main->at(0, 0), above = main->at(0, 1);
  const Vec3 d = above - tack;
  if (tack.z() > 0.0 && d.z() > 1e-9) line.push_back(tack - (tack.z() / d.z()) * d);  // down to Z = 0
  for (int j = 0; j < main->nj; ++j) line.push_back(main->at(0, j));
  out.mast.add(line);
  // A section of 1.6 % of the luff (0.19 m on a 12 m luff, a cruiser's mast): wide enough
  // that its forward face, drawn over the sails, lies 4-6 px clear of the luff in the default view.
  constexpr double kMastRadiusPerLuff = 0.008;
  out.mast_tube_radius_m = kMastRadiusPerLuff * luff_length_m(*main);
  out.mast_note = "Mast (dark tube forward of the mainsail's luff,\n  its forward face drawn over the sails)";
}

// The apparent wind at the top of the mast line, from the run's onset flow.
void add_wind(OverlayContent& out, const OverlayOptions& options, double tallest_m) {
  if (options.onset == nullptr || out.mast.empty()) return;
  const Vec3 top = *std::max_element(out.mast.points_gff_m.begin(), out.mast.points_gff_m.end(),
                                     [](const Vec3& a, const Vec3& b) { return a.z() < b.z(); });
  WindArrow w;
  w.masthead_gff_m = top;
  w.velocity_gff_mps = options.onset->apparent_velocity_gff_mps(top.z());
  w.angle_deg = options.onset->apparent_angle_deg(top.z());
  w.speed_mps = options.onset->apparent_speed_mps(top.z());
  w.length_m = std::max(0.5, 0.25 * tallest_m);  // a quarter of the tallest luff: beside the rig
  if (w.velocity_gff_mps.allFinite() && w.velocity_gff_mps.norm() > 0.0) out.wind = w;
}

}  // namespace

void set_flow_slice(OverlayContent& out, const aero::FlowSurvey& f, const aero::FlowSlice& sl) {
  out.flow_slice.reset();
  out.flow_slice_place.clear();
  if (sl.nx < 2 || sl.ny < 2 || sl.points_gff_m.size() != static_cast<std::size_t>(sl.nx * sl.ny) ||
      sl.velocity_gff_mps.size() != sl.points_gff_m.size())
    return;
  const double v_ref = f.reference_speed_mps > 0.0 ? f.reference_speed_mps : 1.0;
  SurfaceLayer layer;
  layer.label = "flow slice";
  layer.grid.ni = sl.nx;
  layer.grid.nj = sl.ny;
  layer.grid.points_gff_m = sl.points_gff_m;
  layer.scalar.title = "V / V_R";
  layer.scalar.location = ScalarLocation::kNode;
  for (const Vec3& v : sl.velocity_gff_mps) layer.scalar.values.push_back(v.norm() / v_ref);
  out.flow_slice = std::move(layer);
  char place[96];
  if (sl.normal_axis == 0)
    std::snprintf(place, sizeof place, "vertical at X = %.2f m (across the wind)", sl.position_m);
  else if (f.rig_top_m > 0.0)
    std::snprintf(place, sizeof place, "horizontal at Z = %.2f m (%.0f %% of the rig's top)", sl.height_m,
                  100.0 * sl.height_m / f.rig_top_m);
  else
    std::snprintf(place, sizeof place, "horizontal at Z = %.2f m", sl.height_m);
  out.flow_slice_place = place;
}

namespace {

// The survey's lines and slice, coloured by V / V_R (the survey's reference speed).
void add_flow(OverlayContent& out, const aero::FlowSurvey& f) {
  const double v_ref = f.reference_speed_mps > 0.0 ? f.reference_speed_mps : 1.0;
  for (const aero::FlowLine& l : f.lines) {
    std::vector<double> ratio;
    ratio.reserve(l.speed_mps.size());
    for (double s : l.speed_mps) ratio.push_back(s / v_ref);
    out.flow_lines.add(l.points_gff_m, ratio);
  }
  set_flow_slice(out, f, f.slice);
  out.flow_step = f.step;
}

}  // namespace

double luff_length_m(const StructuredGrid& g) {
  double len = 0.0;
  for (int j = 0; j + 1 < g.nj; ++j) len += (g.at(0, j + 1) - g.at(0, j)).norm();
  return len;
}

OverlayContent overlays_from_snapshot(const coupling::Snapshot& snap, const OverlayOptions& options) {
  OverlayContent out;
  double tallest_m = 0.0, largest_N = 0.0;
  for (std::size_t k = 0; k < snap.sails.size(); ++k) {
    const auto& st = snap.sails[k];
    const bool flying = st.flying_aero.ni >= 2;
    const StructuredGrid& grid = flying ? st.flying_aero : st.mould_aero;
    if (grid.ni < 2 || grid.nj < 2) continue;
    const double luff_m = luff_length_m(grid);
    tallest_m = std::max(tallest_m, luff_m);
    out.section_grids.push_back({st.name, grid});
    if (flying && max_distance_m(st.flying_aero, st.mould_aero) >= options.ghost_min_deflection_m) {
      out.ghosts.push_back({st.name + " mould", st.mould_aero, {}});
    }
    add_cords(out, st.structure);
    const aero::SurfaceSnapshot* a = aero_sail(snap, st);
    if (a == nullptr) continue;
    // Off the surface by 0.3% of the luff (3 cm on a 10 m luff): clear of the depth
    // buffer's resolution at a full-rig view, invisible as a gap.
    const double offset_m = std::max(0.01, 0.003 * luff_m);
    add_streamlines(out.streamlines_windward, grid, geometry::Face::kWindward, a->windward_velocity_gff_mps,
                    options.seed_rows, offset_m);
    add_streamlines(out.streamlines_leeward, grid, geometry::Face::kLeeward, a->leeward_velocity_gff_mps,
                    options.seed_rows, offset_m);
    add_boundary_layer_lines(snap, k, grid, 1.5 * offset_m, out.transition_lines, out.separation_lines);
    // The solver's centre of effort (geometry/centre_of_effort.h), the one summary.json
    // reports for this sail: drawn, never recomputed.
    if (k < snap.record.sails.size() && snap.record.sails[k].centre_of_effort_gff_m.allFinite()) {
      const aero::Loads& l = snap.record.sails[k];
      out.forces.push_back({st.name, l.centre_of_effort_gff_m, l.force_gff_N});
      largest_N = std::max(largest_N, l.force_gff_N.norm());
    }
  }
  out.cord_range = cord_colour_range(out.cords.values);
  // Constant over a run: fitted to q_ref A_ref (C_F = 1), not to this step's largest force.
  out.force_scale_m_per_N = fitted_force_scale_m_per_N(
      options.reference_force_N > 0.0 ? options.reference_force_N : largest_N, tallest_m);
  out.force_scale_fixed = options.reference_force_N > 0.0;
  std::vector<const StructuredGrid*> drawn;
  for (const auto& st : snap.sails)
    drawn.push_back(st.flying_aero.ni >= 2 ? &st.flying_aero : &st.mould_aero);
  add_mast(out, drawn, options);
  add_wind(out, options, tallest_m);
  out.marker_radius_m = std::max(0.02, 0.015 * tallest_m);  // wider than the arrow's shaft (3% of its length)
  if (snap.flow_survey) add_flow(out, *snap.flow_survey);
  return out;
}

OverlayContent overlays_for_moulds(const std::vector<StructuredGrid>& moulds, const OverlayOptions& options) {
  OverlayContent out;
  double tallest_m = 0.0;
  std::vector<const StructuredGrid*> drawn;
  for (const StructuredGrid& g : moulds) {
    if (g.ni < 2 || g.nj < 2) continue;
    tallest_m = std::max(tallest_m, luff_length_m(g));
    drawn.push_back(&g);
  }
  add_mast(out, drawn, options);  // the same line and arrow as a run's first step draws
  add_wind(out, options, tallest_m);
  return out;
}

}  // namespace telltale::viz
