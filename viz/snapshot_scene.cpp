// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/snapshot_scene.h"

#include <algorithm>

#include "viz/colour_range.h"

namespace telltale::viz {

std::string field_title(SailField field) {
  switch (field) {
    case SailField::kDeltaCp:
      return "Delta Cp [-]";  // ASCII: VTK's embedded fonts lack a Greek Delta (the scene draws
                              // kDeltaCpDefinition under it with a font that has one)
    case SailField::kCpWindward:
      return "Cp windward [-]";
    case SailField::kCpLeeward:
      return "Cp leeward [-]";
    case SailField::kStrain:
      return "Strain [-]";  // the largest of the node's cords
    case SailField::kTension:
      return "Tension [N]";  // the largest of the node's cords
    case SailField::kDeflection:
      return "Deflection [m]";  // from the mould
  }
  return "?";
}

namespace {

bool structural(SailField field) {
  return field == SailField::kStrain || field == SailField::kTension || field == SailField::kDeflection;
}

const std::vector<double>& field_values(const aero::SurfaceSnapshot& s, SailField field) {
  switch (field) {
    case SailField::kCpWindward:
      return s.cp_windward;
    case SailField::kCpLeeward:
      return s.cp_leeward;
    default:
      break;
  }
  return s.delta_cp;
}

const std::vector<double>& node_values(const coupling::SailState& s, SailField field) {
  switch (field) {
    case SailField::kTension:
      return s.node_tension_N;
    case SailField::kDeflection:
      return s.node_deflection_m;
    default:
      break;
  }
  return s.node_strain;
}

const aero::SurfaceSnapshot* aero_sail(const coupling::Snapshot& snap, const coupling::SailState& state) {
  return snap.aero ? snap.aero->surface(state.component) : nullptr;
}

SurfaceLayer sail_layer(const coupling::SailState& state, const aero::SurfaceSnapshot* aero,
                        SailField field) {
  SurfaceLayer layer;
  layer.label = state.name;
  layer.grid = state.flying_aero.ni >= 2 ? state.flying_aero : state.mould_aero;
  if (structural(field)) {
    // The deflected structures grid with its node values, when this step has a membrane.
    const StructuredGrid& g = state.structure.positions;
    const auto& values = node_values(state, field);
    if (g.ni >= 2 && g.nj >= 2 && values.size() == expected_scalar_count(g, ScalarLocation::kNode)) {
      layer.grid = g;
      layer.scalar = {field_title(field), ScalarLocation::kNode, values};
    }
    return layer;
  }
  if (aero == nullptr) return layer;
  const auto& values = field_values(*aero, field);
  // Only when the panel layout matches the grid drawn (it always should; never guess).
  if (values.size() == expected_scalar_count(layer.grid, ScalarLocation::kPanel)) {
    layer.scalar = {field_title(field), ScalarLocation::kPanel, values};
  }
  return layer;
}

// Wake rows r (0 at the shed line) by spanwise points j: as a grid, i = j (fastest), j = r.
// The first `rows` rows only (all of them when rows >= w.rows).
std::optional<SurfaceLayer> wake_layer(const aero::WakeSnapshot& w, const std::string& sail_name, int rows) {
  rows = std::min(rows, w.rows);
  if (rows < 2 || w.points_per_row < 2) return std::nullopt;
  if (w.points_gff_m.size() < static_cast<std::size_t>(w.rows) * static_cast<std::size_t>(w.points_per_row))
    return std::nullopt;  // never guess a layout
  SurfaceLayer layer;
  layer.label = sail_name + " wake";
  layer.grid.ni = w.points_per_row;
  layer.grid.nj = rows;
  const auto points = static_cast<std::ptrdiff_t>(rows) * w.points_per_row;
  layer.grid.points_gff_m.assign(w.points_gff_m.begin(), w.points_gff_m.begin() + points);
  const auto rings = static_cast<std::ptrdiff_t>(rows - 1) * (w.points_per_row - 1);
  if (w.ring_strength_m2ps.size() == static_cast<std::size_t>(w.rows - 1) * (w.points_per_row - 1)) {
    layer.scalar = {"Wake ring strength [m^2/s]", ScalarLocation::kPanel,
                    std::vector<double>(w.ring_strength_m2ps.begin(), w.ring_strength_m2ps.begin() + rings)};
  }
  return layer;
}

}  // namespace

double largest_chord_m(const StructuredGrid& g) {
  double c = 0.0;
  for (int j = 0; j < g.nj; ++j) c = std::max(c, (g.at(g.ni - 1, j) - g.at(0, j)).norm());
  return c;
}

int near_wake_rows(const aero::WakeSnapshot& w, double length_m) {
  const auto n = static_cast<std::size_t>(w.points_per_row);
  if (w.rows < 2 || n == 0 || w.points_gff_m.size() < static_cast<std::size_t>(w.rows) * n) return w.rows;
  int rows = 1;
  for (int r = 1; r < w.rows; ++r) {
    bool inside = true;
    for (std::size_t j = 0; j < n && inside; ++j)
      inside = (w.points_gff_m[static_cast<std::size_t>(r) * n + j] - w.points_gff_m[j]).norm() <= length_m;
    if (!inside) break;
    rows = r + 1;
  }
  return std::max(rows, 2);
}

SceneContent scene_from_snapshot(const coupling::Snapshot& snapshot, const SnapshotStyle& style) {
  SceneContent scene;
  // ΔCp takes the diverging map on a symmetric range (colour_range.h): white is zero load,
  // blue and red its two signs.
  scene.colour_map = style.field == SailField::kDeltaCp ? ColourMap::kCoolWarm
                     : structural(style.field)          ? ColourMap::kViridis
                                                        : ColourMap::kCoolWarm;
  scene.sail_range = style.fixed_range;
  if (style.field == SailField::kDeltaCp) {
    scene.scalar_definition = kDeltaCpDefinition;
    // The diverging map's middle colour is zero load only on a range symmetric about 0.
    if (!scene.sail_range) {
      scene.sail_range = ScalarRange{-kSymmetricDeltaCpLimit, kSymmetricDeltaCpLimit};
      scene.range_note = range_note(RangeSettings{});
    }
  }
  for (std::size_t k = 0; k < snapshot.sails.size(); ++k) {
    const auto& state = snapshot.sails[k];
    scene.sails.push_back(sail_layer(state, aero_sail(snapshot, state), style.field));
  }
  if (snapshot.aero) {
    for (const aero::BodySnapshot& b : snapshot.aero->bodies) {
      if (!b.mesh) continue;
      BodyLayer layer{b.name, b.mesh->vertices_gff_m, b.mesh->panels, {}, {}};
      if (b.cp.size() == b.mesh->panels.size()) layer.scalar = {kBodyCpTitle, ScalarLocation::kPanel, b.cp};
      if (b.separated) {  // the lee bubble's separation lines and edges (docs/bodies.md)
        for (const auto* lines : {&b.separated->separation_lines_gff_m, &b.separated->edges_gff_m})
          for (const auto& l : *lines)
            if (l.size() >= 2) layer.lines_gff_m.push_back(l);
      }
      scene.bodies.push_back(std::move(layer));
    }
  }
  if (style.show_wakes && snapshot.aero) {
    for (const auto& w : snapshot.aero->wakes) {
      const auto shed_by =
          std::find_if(snapshot.sails.begin(), snapshot.sails.end(),
                       [&](const coupling::SailState& s) { return s.component == w.component; });
      int rows = w.rows;
      if (style.wake_extent == WakeExtent::kNear && shed_by != snapshot.sails.end()) {
        const StructuredGrid& g = shed_by->flying_aero.ni >= 2 ? shed_by->flying_aero : shed_by->mould_aero;
        if (g.ni >= 2) rows = near_wake_rows(w, kNearWakeChords * largest_chord_m(g));
      }
      if (auto layer = wake_layer(w, shed_by != snapshot.sails.end() ? shed_by->name : std::string(), rows))
        scene.wakes.push_back(std::move(*layer));
    }
  }
  return scene;
}

}  // namespace telltale::viz
