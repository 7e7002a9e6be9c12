// SPDX-License-Identifier: GPL-3.0-or-later
// What a 3-D view shows, as plain data (no VTK): sails with a scalar field, wake
// sheets, the water plane. The GUI and the offscreen renderer both draw a SceneContent.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"
#include "core/validation.h"

namespace telltale::viz {

/// Where a scalar lives on a StructuredGrid: one value per node (ni*nj) or per panel
/// ((ni-1)*(nj-1)), both i-fastest like StructuredGrid::points_gff_m.
enum class ScalarLocation { kNode, kPanel };

enum class ColourMap { kRainbow, kCoolWarm, kViridis };

struct ScalarField {
  std::string title;  ///< scalar bar title, with unit, e.g. "camber depth [m]"
  ScalarLocation location = ScalarLocation::kNode;
  std::vector<double> values;
};

struct SurfaceLayer {
  std::string label;
  StructuredGrid grid;
  ScalarField scalar;  ///< empty values: drawn in a uniform sail colour
};

/// A thick body (mast, hull; docs/bodies.md): its panel mesh, quadrilaterals, or
/// triangles where the 4th index is -1, corners counter-clockwise seen from outside.
struct BodyLayer {
  std::string label;
  std::vector<Vec3> vertices_gff_m;
  std::vector<std::array<int, 4>> panels;
  ScalarField scalar;  ///< one value per panel (location kPanel); empty: drawn uniform grey
  /// Separation lines and the separated region's edges (the mast's lee bubble), drawn over
  /// the panels as polylines; empty when the body has no separated region.
  std::vector<std::vector<Vec3>> lines_gff_m;
};

struct ScalarRange {
  double min = 0.0;
  double max = 1.0;
};

struct SceneContent {
  std::vector<SurfaceLayer> sails;
  std::vector<SurfaceLayer> wakes;  ///< wake sheets (scalar e.g. doublet strength)
  /// Mast and hull, coloured by their own scalar (Cp) on their own colour scale and bar.
  std::vector<BodyLayer> bodies;
  bool show_water = true;  ///< the calm water plane Z = 0 (translucent)
  bool show_scalar_bar = true;
  ColourMap colour_map = ColourMap::kRainbow;
  std::optional<ScalarRange> sail_range;  ///< fixed colour range; otherwise the data range
  std::string range_note;                 ///< scalar bar's second title line, e.g. "clipped 2-98 %"
  /// The field's definition, drawn under the scalar bar (UTF-8), e.g. kDeltaCpDefinition.
  std::string scalar_definition;
};

/// Sizes and finiteness: every grid at least 2 x 2, every scalar the right length, every
/// body panel's indices in range.
Validator validate(const SceneContent& scene);

/// Expected number of values of a field on a grid.
std::size_t expected_scalar_count(const StructuredGrid& grid, ScalarLocation location);

/// +1 or -1: the sign of GFF Y on the convex (leeward) side of the sail, found from
/// the camber bulge; +1 (starboard, port tack per docs/theory.md §1) when flat.
double leeward_sign_y(const StructuredGrid& grid);

/// Data range over the sails' scalars (min == max widened by 1e-9 so a colour map exists).
std::optional<ScalarRange> data_range(const std::vector<SurfaceLayer>& layers);
/// The same over the bodies' scalars.
std::optional<ScalarRange> data_range(const std::vector<BodyLayer>& layers);

}  // namespace telltale::viz
