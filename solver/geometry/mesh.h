// SPDX-License-Identifier: GPL-3.0-or-later
// Structured grids on a mould surface (docs/theory.md §2: aero grid equal chordwise,
// full-cosine up the span).
#pragma once
#include <vector>

#include "core/grid_parameters.h"
#include "core/types.h"
#include "geometry/sail.h"

namespace telltale::geometry {

/// (n_chord + 1) x (n_span + 1) vertices, i along u (luff -> leech), j along v
/// (foot -> head). Orientation: (dP/di x dP/dj) points to WINDWARD (-Y for a
/// port-tack sail). Throws ValidationError if a count is outside [1, 2000].
StructuredGrid mesh(const MouldSurface& surface, int n_chord_panels = 30, int n_span_panels = 10,
                    Spacing chord = Spacing::kEqual, Spacing span = Spacing::kFullCosine);

/// The (u, v) of every vertex of mesh(...) with the same arguments: n_chord + 1 values of u,
/// n_span + 1 of v. Throws ValidationError if a count is outside [1, 2000].
GridParameters mesh_parameters(int n_chord_panels = 30, int n_span_panels = 10,
                               Spacing chord = Spacing::kEqual, Spacing span = Spacing::kFullCosine);

}  // namespace telltale::geometry
