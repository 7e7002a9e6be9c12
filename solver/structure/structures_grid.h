// SPDX-License-Identifier: GPL-3.0-or-later
// The structures grid on a sail's mould surface (paper "Sail Membrane Structural Model"):
// equally spaced rows and columns, generated in vertical regions whose edges fall on the
// battens. Independent of the geometry library: the mould comes in as a callable S(u, v).
#pragma once
#include <functional>
#include <vector>

#include "core/grid_parameters.h"
#include "core/types.h"
#include "core/validation.h"

namespace telltale::structure {

/// Mould surface S(u, v) -> GFF point [m]; u in [0,1] luff -> leech, v in [0,1] foot -> head.
using MouldSurfaceFn = std::function<Vec3(double u, double v)>;

struct StructuresGridSpec {
  int intervals_u = 10;                  ///< chordwise intervals (ni = intervals_u + 1)
  int intervals_v = 10;                  ///< spanwise intervals in total (nj = intervals_v + 1)
  std::vector<double> batten_heights_v;  ///< batten lines (mould v in (0,1)), strictly increasing

  Validator validate() const;
};

struct StructuresGrid {
  StructuredGrid grid;
  GridParameters params;         ///< mould (u, v) of each column i and row j
  std::vector<int> batten_rows;  ///< row j of each batten height
};

/// Builds the grid: u equally spaced; v aligned on the battens (batten_aligned_values: regions
/// [0, b1], [b1, b2], ..., [bk, 1], intervals in proportion to their heights).
/// Throws ValidationError on a bad spec or a non-finite surface point.
StructuresGrid build_structures_grid(const MouldSurfaceFn& surface, const StructuresGridSpec& spec);

}  // namespace telltale::structure
