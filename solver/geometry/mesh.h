// SPDX-License-Identifier: GPL-3.0-or-later
// Structured grids on a mould surface (docs/theory.md §2: aero grid equal chordwise,
// full-cosine up the span).
#pragma once
#include <vector>

#include "core/types.h"
#include "geometry/sail.h"

namespace telltale::geometry {

enum class Spacing {
  kEqual,       ///< t_k = k / n
  kFullCosine,  ///< t_k = (1 - cos(pi k / n)) / 2: small at both ends
  kHalfCosine,  ///< t_k = 1 - cos(pi k / (2 n)): small at t = 0 only
};

/// n + 1 parameter values 0 = t_0 < ... < t_n = 1. Throws ValidationError if n < 1.
std::vector<double> spacing_values(int n, Spacing spacing);

/// (n_chord + 1) x (n_span + 1) vertices, i along u (luff -> leech), j along v
/// (foot -> head). Orientation: (dP/di x dP/dj) points to WINDWARD (-Y for a
/// port-tack sail). Throws ValidationError if a count is outside [1, 2000].
StructuredGrid mesh(const MouldSurface& surface, int n_chord_panels = 30, int n_span_panels = 10,
                    Spacing chord = Spacing::kEqual, Spacing span = Spacing::kFullCosine);

/// The (u, v) of every vertex of mesh(...) with the same arguments (i-fastest).
struct GridParameters {
  std::vector<double> u;  ///< n_chord + 1 values
  std::vector<double> v;  ///< n_span + 1 values
};
GridParameters mesh_parameters(int n_chord_panels = 30, int n_span_panels = 10,
                               Spacing chord = Spacing::kEqual, Spacing span = Spacing::kFullCosine);

}  // namespace telltale::geometry
