// SPDX-License-Identifier: GPL-3.0-or-later
// Fibre -> cord strength mapping (paper: "Where a fibre crosses each grid interval its strength
// is transferred to the nearest cords in accordance with their orientation relative to the
// fibre"). Each piece of a fibre inside a cell, of length ell and direction theta, is split
// between the two cord directions of that cell nearest in angle (u, v, diag+, diag-), linearly
// in angle; a u or v share is split again between the cell's two parallel edge cords by the
// piece's position. The cord receives AE_f * ell * weight / L_cord, so that the strength-length
// sum(AE_c L_c) gained by the cords equals AE_f x fibre length: the fibre material is conserved.
#pragma once
#include <vector>

#include "core/grid_parameters.h"
#include "core/validation.h"
#include "structure/detail/network.h"

namespace telltale::structure {

struct FibreMappingTotals {
  double fibre_strength_length_Nm = 0.0;  ///< sum over fibres of AE_f x length on the mould
  double cord_strength_length_Nm = 0.0;   ///< sum over cords of added AE_c x L_c
};

/// Projects a GFF point onto the mould grid (closest point on the bilinear cells), whose
/// columns and rows lie at `params` (sizes ni, nj). Returns the distance [m]; `uv` receives
/// the mould parameters.
double project_to_mould(const StructuredGrid& mould, const GridParameters& params, const Vec3& p_gff_m,
                        Vec2& uv);

/// Adds every fibre's strength to `cords`. Problems (fibre off the sail, non-positive strength,
/// fewer than two points) go to `problems`; such fibres are skipped.
FibreMappingTotals map_fibres(const StructuredGrid& mould, const GridParameters& params,
                              const std::vector<Fibre>& fibres, std::vector<Cord>& cords,
                              Validator& problems);

}  // namespace telltale::structure
