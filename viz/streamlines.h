// SPDX-License-Identifier: GPL-3.0-or-later
// Surface streamlines of one face of a sail: the panel velocities (at the collocation
// points, one per panel) projected onto each panel's tangent plane, mapped to the panel
// grid's (s, t) parameter space (s = i chordwise, t = j spanwise, in node-index units),
// interpolated bilinearly between panel centres and integrated with RK4 from seeds
// along the luff until the line leaves the sail (leech, head, foot or luff) or stalls.
// Plain computation: no Qt, no VTK (runs on the run's worker thread).
#pragma once
#include <vector>

#include "core/types.h"

namespace telltale::viz {

struct StreamlineOptions {
  int seed_rows = 9;  ///< seeds along the luff at t = (k + 0.5) / seed_rows of the span
  std::vector<double> seed_chord_fractions = {0.0};  ///< s / (ni - 1) of each seed column (0: the luff)
  /// A seed whose line has no length (the flow there runs forward off the luff, as on a
  /// backwinded main's windward face) is moved aft by this fraction of the chord, up to
  /// reseed_limit, until a line starts; 0 disables it.
  double reseed_step = 0.1;
  double reseed_limit = 0.5;
  double step_cells = 0.2;      ///< RK4 step length in parameter space [cells]
  int max_steps = 2000;         ///< per line: a closed recirculation cannot loop forever
  double offset_m = 0.0;        ///< drawn this far along the windward normal (negative: to leeward)
  double min_speed_mps = 1e-6;  ///< a line stops where the tangential speed falls below this
};

struct Streamline {
  std::vector<Vec3> points_gff_m;  ///< on the bilinear surface, plus offset_m along the normal
  std::vector<double> speed_mps;   ///< tangential speed at each point (bilinear between panels)
  std::vector<double> s, t;        ///< parameter-space positions (node-index units)
};

/// Velocity `panel_velocity_gff_mps` ((ni-1)*(nj-1), i-fastest like the grid's panels).
/// The windward normal is dP/di x dP/dj (aero::LiftingSurface). Lines with fewer than
/// two points (a seed in reversed or stalled flow) are left out. Throws
/// std::invalid_argument when the velocity count does not match the grid.
std::vector<Streamline> trace_streamlines(const StructuredGrid& grid,
                                          const std::vector<Vec3>& panel_velocity_gff_mps,
                                          const StreamlineOptions& options = {});

/// The bilinear surface point at parameter (s, t), clamped to the grid.
Vec3 surface_point(const StructuredGrid& grid, double s, double t);
/// Unit windward normal dP/ds x dP/dt of the bilinear surface at (s, t).
Vec3 surface_normal(const StructuredGrid& grid, double s, double t);

}  // namespace telltale::viz
