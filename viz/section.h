// SPDX-License-Identifier: GPL-3.0-or-later
// What the 3-D view draws for the section at a fraction of each sail's luff: the
// solver's section (geometry/section.h cut_section, the sections.csv curve) and a faint
// rectangle of its plane round it. Plain computation: no Qt, no VTK.
#pragma once
#include <array>
#include <vector>

#include "core/types.h"

namespace telltale::viz {

struct SectionDrawing {
  double fraction = 0.5;              ///< of the luff's arc length, tack (0) to head (1)
  std::vector<Vec3> curve_gff_m;      ///< geometry::cut_section(grid, fraction), luff to leech
  Vec3 plane_normal = Vec3::UnitZ();  ///< of the plane through the chord and the camber (Z >= 0)
  /// A rectangle in that plane round the cut, 15% of the cut's chord wider on each side
  /// (corners in order, for drawing the plane faintly). Its sides follow X and the
  /// plane's second axis (Y for a horizontal section).
  std::array<Vec3, 4> plane_corners{};
};

/// Throws ValidationError for a fraction outside [0, 1] or a grid below 3 x 2
/// (geometry::cut_section).
SectionDrawing section_drawing(const StructuredGrid& grid, double fraction);

}  // namespace telltale::viz
