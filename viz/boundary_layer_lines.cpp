// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/boundary_layer_lines.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "geometry/surface_flow.h"

namespace telltale::viz {
namespace {

using boundary_layer::LinePoint;
using boundary_layer::SailLine;

Vec3 lifted(const StructuredGrid& grid, geometry::Face face, double u, double v, double offset_m) {
  const GridParameters index;  // the layer's (u, v) are the grid's index fractions
  const Vec3 n = geometry::surface_normal(grid, index, u, v);
  const double side = face == geometry::Face::kWindward ? 1.0 : -1.0;
  return geometry::surface_point(grid, index, u, v) + side * offset_m * n;
}

// One face's points (or their absence) in seed order, as polylines.
void add_face(const std::vector<const SailLine*>& lines, std::optional<LinePoint> SailLine::*which,
              const StructuredGrid& grid, double offset_m, PolylineSet& out) {
  const double half_row = 0.5 / std::max(1, grid.nj - 1);
  std::vector<Vec3> run;
  const auto flush = [&](const LinePoint* lone) {
    if (run.size() >= 2) {
      out.add(run);
    } else if (lone != nullptr) {  // a dash one row tall at the lone point
      out.add({lifted(grid, lone->face, lone->u, std::max(0.0, lone->v - half_row), offset_m),
               lifted(grid, lone->face, lone->u, std::min(1.0, lone->v + half_row), offset_m)});
    }
    run.clear();
  };
  const LinePoint* last = nullptr;
  for (const SailLine* l : lines) {
    const std::optional<LinePoint>& p = l->*which;
    if (!p) {
      flush(run.size() == 1 ? last : nullptr);
      continue;
    }
    run.push_back(lifted(grid, p->face, p->u, p->v, offset_m));
    last = &*p;
  }
  flush(run.size() == 1 ? last : nullptr);
}

}  // namespace

void add_boundary_layer_lines(const coupling::Snapshot& snap, std::size_t sail, const StructuredGrid& grid,
                              double offset_m, PolylineSet& transition, PolylineSet& separation) {
  if (sail >= snap.boundary_layers.size() || grid.ni < 2 || grid.nj < 2) return;
  const boundary_layer::SailBoundaryLayer& b = snap.boundary_layers[sail];
  if (b.panels_i != grid.ni - 1 || b.panels_j != grid.nj - 1) return;  // never guess a layout
  for (geometry::Face f : {geometry::Face::kWindward, geometry::Face::kLeeward}) {
    std::vector<const SailLine*> lines;
    for (const SailLine& l : b.lines)
      if (l.face == f) lines.push_back(&l);
    std::stable_sort(lines.begin(), lines.end(),
                     [](const SailLine* a, const SailLine* c) { return a->seed_v < c->seed_v; });
    add_face(lines, &SailLine::transition, grid, offset_m, transition);
    add_face(lines, &SailLine::separation, grid, offset_m, separation);
  }
}

}  // namespace telltale::viz
