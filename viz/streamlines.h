// SPDX-License-Identifier: GPL-3.0-or-later
// The surface streamlines the 3-D view draws: seeds along the luff, traced by the
// solver's tracer (geometry/surface_flow.h) and lifted off the face so that the depth
// buffer keeps them in front of it. Only the drawing policy lives here. Plain
// computation: no Qt, no VTK (runs on the run's worker thread).
#pragma once
#include <vector>

#include "core/types.h"
#include "geometry/surface_flow.h"

namespace telltale::viz {

struct StreamlineOptions {
  int seed_rows = 9;  ///< seeds along the luff at v = (k + 0.5) / seed_rows of the span
  std::vector<double> seed_chord_fractions = {0.0};  ///< u of each seed column (0: the luff)
  /// A seed whose line has no length (the flow there runs forward off the luff, as on a
  /// backwinded main's windward face) is moved aft by this fraction of the chord, up to
  /// reseed_limit, until a line starts; 0 disables it.
  double reseed_step = 0.1;
  double reseed_limit = 0.5;
  double offset_m = 0.0;  ///< drawn this far off the face, along its outward normal
  geometry::TraceOptions trace;
};

struct Streamline {
  std::vector<Vec3> points_gff_m;  ///< the traced line, offset_m off the face
  std::vector<double> speed_mps;   ///< tangential speed at each point
};

/// The lines of one face, `panel_velocity_gff_mps` being that face's velocity per panel
/// ((ni-1)*(nj-1), i-fastest). Parameter space: the grid's index fractions. Lines with
/// fewer than two points (a seed in reversed or stalled flow, after reseeding) are left
/// out. Throws ValidationError when the velocity count does not match the grid.
std::vector<Streamline> face_streamlines(const StructuredGrid& grid, geometry::Face face,
                                         const std::vector<Vec3>& panel_velocity_gff_mps,
                                         const StreamlineOptions& options = {});

}  // namespace telltale::viz
