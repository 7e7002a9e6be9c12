// SPDX-License-Identifier: GPL-3.0-or-later
// The horizontal section of a sail at a fraction of its luff height (as a sail designer
// reads stripes: 0 at the tack, 1 at the head), cut through the panel grid. Plain
// computation: no Qt, no VTK.
#pragma once
#include <array>
#include <vector>

#include "core/types.h"

namespace telltale::viz {

struct SailSection {
  double fraction = 0.5;  ///< of the luff height, tack (0) to head (1)
  double height_m = 0.0;  ///< Z of the cutting plane (GFF)
  /// The cut, luff to leech: each chordwise grid line i = const that crosses the plane
  /// gives one point (linear along j between the nodes either side). Columns that do
  /// not reach the plane (a foot rising to the clew) split the cut into several runs.
  std::vector<std::vector<Vec3>> curves;
  /// A rectangle on the plane round the cut, 15% of the cut's chord wider on each side
  /// (corners in order, for drawing the plane faintly); meaningless when curves is empty.
  std::array<Vec3, 4> plane_corners{};
};

/// Throws std::invalid_argument for a fraction outside [0, 1] or a grid below 2 x 2.
SailSection cut_at_luff_fraction(const StructuredGrid& grid, double fraction);

/// Length of the straight line from the cut's first to its last point (0 without a cut).
double section_chord_m(const SailSection& section);
/// Largest distance of the cut's points from that chord line (the section's camber depth).
double section_depth_m(const SailSection& section);

}  // namespace telltale::viz
