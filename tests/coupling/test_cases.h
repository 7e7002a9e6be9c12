// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the coupling tests: the example projects of resources/examples as Cases.
#pragma once
#include <filesystem>
#include <string>

#include "coupling/case.h"
#include "io/project.h"

namespace telltale::coupling::testing {

inline io::Project example_project(const std::string& name) {
  return io::load_project(std::filesystem::path(TELLTALE_SOURCE_DIR) / "resources" / "examples" / name)
      .project;
}

/// The Test 2 sail on coarser grids and a short schedule, for fast behaviour tests.
inline Case small_test2(int relax_at, int steps) {
  Case c = example_project("test2-trapezoid.json").analysis;
  c.sails[0].aero_chord_panels = 12;
  c.sails[0].aero_span_panels = 6;
  c.sails[0].structure_grid.intervals_u = 6;
  c.sails[0].structure_grid.intervals_v = 6;
  c.coupling.relaxation_start_step = relax_at;
  c.coupling.max_steps = steps;
  return c;
}

/// resources/examples/sloop-mast-hull.json on coarse bodies (mast 16 x 24, hull
/// 24 x (4 + 6 + 4)), for the tests of the mast's bubble in a run and in the view.
inline Case sloop_mast_hull_coarse_bodies() {
  Case c = example_project("sloop-mast-hull.json").analysis;
  if (c.mast) {
    c.mast->n_around = 16;
    c.mast->n_height = 24;
  }
  if (c.hull) {
    c.hull->n_length = 24;
    c.hull->n_side = 4;
    c.hull->n_deck = 6;
  }
  return c;
}

// Test 2 (resources/examples/test2-trapezoid.json) with no camber, sheeted along the
// apparent wind (25 deg): chords 5 m (foot) to 2 m (head), 10 m/s, Re_c 1.3e6-3.3e6; an
// aero run of 3 steps with the boundary layer on.
inline Case flat_test2() {
  Case c = example_project("test2-trapezoid.json").analysis;
  c.kind = AnalysisKind::kAero;
  for (auto& s : c.sails[0].plan.stations) s.camber_ratio = 0.0;
  c.sails[0].plan.sheeting_angle_deg = c.wind.apparent_angle_deg;
  c.coupling.max_steps = 3;
  c.boundary_layer.enabled = true;
  return c;
}

// The flat plate's friction of a flat sail (docs/validation.md C1, C4): the sum over the
// aero rows of 2 q c_j dz_j C_F(Re_cj), both faces, with c_j the row's chord at mid-row and
// dz_j its height along the luff (the rows are horizontal: a trapezoid row's area is
// c_j dz_j), from the aero grid `g`.
template <typename CF>
double strip_sum(const StructuredGrid& g, double q, double U, double nu, CF cf) {
  double d = 0.0;
  for (int j = 0; j + 1 < g.nj; ++j) {
    const double c =
        0.5 * ((g.at(g.ni - 1, j) - g.at(0, j)).norm() + (g.at(g.ni - 1, j + 1) - g.at(0, j + 1)).norm());
    const double dz = (g.at(0, j + 1) - g.at(0, j)).norm();  // the luff is straight and normal to the rows
    d += 2.0 * q * c * dz * cf(U * c / nu);
  }
  return d;
}

}  // namespace telltale::coupling::testing
