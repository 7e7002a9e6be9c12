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

}  // namespace telltale::coupling::testing
