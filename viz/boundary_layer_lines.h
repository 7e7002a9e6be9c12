// SPDX-License-Identifier: GPL-3.0-or-later
// The boundary layer's transition and separation lines as the 3-D view draws them: per
// sail and face, the point of each streamline (boundary_layer/sail_streamlines.h, the
// solver's; drawn, never recomputed) joined in seed order, a line broken where a
// streamline has none; a lone point is drawn as a dash one aero row tall. Lifted off the
// face the point lies on, like the surface streamlines. Plain computation: no Qt, no VTK.
#pragma once
#include "coupling/runner.h"
#include "viz/overlay_content.h"

namespace telltale::viz {

/// Appends the lines of sail `sail` of `snap` (nothing when the viscous stage did not run)
/// drawn on `grid` (the grid the layer was computed on), `offset_m` off the face.
void add_boundary_layer_lines(const coupling::Snapshot& snap, std::size_t sail, const StructuredGrid& grid,
                              double offset_m, PolylineSet& transition, PolylineSet& separation);

}  // namespace telltale::viz
