// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/warm_up.h"

#include <cstddef>

#include "app/gui/default_scene.h"
#include "viz/colour_range.h"

namespace telltale::app {
namespace {

// Values alternating in sign: a run's ΔCp, tension or speed, on a range that is not a point.
std::vector<double> alternating(std::size_t n, double scale) {
  std::vector<double> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = (k % 2 == 0 ? 1.0 : -0.5) * scale;
  return v;
}

// The middle chordwise row of `g` (as a surface streamline runs) and its leech line.
std::vector<Vec3> middle_row(const StructuredGrid& g) {
  std::vector<Vec3> row;
  for (int i = 0; i < g.ni; ++i) row.push_back(g.at(i, g.nj / 2));
  return row;
}

// Two rows behind the leech, a chord downstream (+X): a near wake's sheet.
viz::SurfaceLayer wake_of(const viz::SurfaceLayer& sail) {
  const StructuredGrid& g = sail.grid;
  viz::SurfaceLayer w;
  w.label = sail.label + " wake";
  w.grid.ni = g.nj;
  w.grid.nj = 2;
  const double chord = (g.at(g.ni - 1, 0) - g.at(0, 0)).norm();
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < g.nj; ++j)
      w.grid.points_gff_m.push_back(g.at(g.ni - 1, j) + Vec3(r * chord, 0.0, 0.0));
  w.scalar = {"Wake ring strength [m^2/s]", viz::ScalarLocation::kPanel,
              alternating(static_cast<std::size_t>(g.nj - 1), 1.0)};
  return w;
}

// A small box at the foot of the first sail: a body's panels with a panel scalar and a line.
viz::BodyLayer body_at(const Vec3& p) {
  viz::BodyLayer b;
  b.label = "warm-up body";
  for (int k = 0; k < 8; ++k) b.vertices_gff_m.push_back(p + 0.1 * Vec3(k & 1, (k >> 1) & 1, (k >> 2) & 1));
  b.panels = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, -1}};
  b.scalar = {"Cp [-]", viz::ScalarLocation::kPanel, alternating(b.panels.size(), 1.0)};
  b.lines_gff_m = {{b.vertices_gff_m[0], b.vertices_gff_m[7]}};
  return b;
}

}  // namespace

std::pair<viz::SceneContent, viz::OverlayContent> warm_up_content(const coupling::Case& c) {
  viz::SceneContent scene = mould_scene(c);
  std::vector<StructuredGrid> moulds;
  for (const viz::SurfaceLayer& s : scene.sails) moulds.push_back(s.grid);
  viz::OverlayContent over = mould_overlays(c, moulds);
  // The run's ΔCp: per panel, the diverging map on the symmetric range (viz/snapshot_scene.cpp).
  scene.colour_map = viz::ColourMap::kCoolWarm;
  scene.sail_range = viz::ScalarRange{-viz::kSymmetricDeltaCpLimit, viz::kSymmetricDeltaCpLimit};
  scene.scalar_definition = viz::kDeltaCpDefinition;
  for (viz::SurfaceLayer& s : scene.sails) {
    const auto panels = static_cast<std::size_t>(s.grid.ni - 1) * static_cast<std::size_t>(s.grid.nj - 1);
    s.scalar = {"Delta Cp [-]", viz::ScalarLocation::kPanel, alternating(panels, 1.0)};
    scene.wakes.push_back(wake_of(s));
    viz::SurfaceLayer ghost = s;
    ghost.scalar = {};
    over.ghosts.push_back(ghost);
    const std::vector<Vec3> row = middle_row(s.grid);
    over.streamlines_windward.add(row, alternating(row.size(), 5.0));
    over.streamlines_leeward.add(row, alternating(row.size(), 5.0));
    over.transition_lines.add(row);
    over.separation_lines.add(row);
    over.cords.add({row.front(), row.back()}, {100.0, 200.0});
    over.forces.push_back({s.label, row[row.size() / 2], Vec3(100.0, 300.0, 0.0)});
    over.section_grids.push_back({s.label, s.grid});
    over.flow_lines.add(row, alternating(row.size(), 1.0));
  }
  over.cord_range = viz::ScalarRange{0.0, 200.0};
  if (!scene.sails.empty()) {
    const StructuredGrid& g = scene.sails.front().grid;
    scene.bodies.push_back(body_at(g.at(0, 0)));
    viz::SurfaceLayer slice;  // the off-body slice: node values V / V_R
    slice.label = "flow slice";
    slice.grid.ni = 2;
    slice.grid.nj = 2;
    slice.grid.points_gff_m = {g.at(0, 0), g.at(g.ni - 1, 0), g.at(0, 1), g.at(g.ni - 1, 1)};
    slice.scalar = {"V / V_R", viz::ScalarLocation::kNode, {0.8, 1.2, 1.0, 1.1}};
    over.flow_slice = slice;
    over.flow_slice_place = "warm-up";
  }
  return {std::move(scene), std::move(over)};
}

}  // namespace telltale::app
