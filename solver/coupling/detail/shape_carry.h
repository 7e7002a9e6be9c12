// SPDX-License-Identifier: GPL-3.0-or-later
// "More cases" (paper Figure 6): the flying shape carried from one mould to the next when the
// trim changes, so that the membranes continue from their current state instead of the mould.
#pragma once
#include <vector>

#include "core/types.h"

namespace telltale::coupling {

/// Node positions on `new_mould` that carry the deflection `old_current - old_mould`.
/// At every node the deflection is expressed in the old mould's local orthonormal frame
/// (chordwise e_u along i, normal n = e_u x dP/dj normalised, e_v = n x e_u, from central
/// differences of the grid) and re-applied in the new mould's frame at the same node. A
/// rigid turn of the mould (sheeting about the luff, twist, heel, leeway) turns the deflection
/// with it; a camber change keeps the local (chordwise, normal, spanwise) deflection. Where
/// either frame is degenerate (coincident grid points) the GFF displacement is kept as it is.
/// The three grids must have the same size (throws std::invalid_argument otherwise).
std::vector<Vec3> carry_deflection(const StructuredGrid& old_mould, const StructuredGrid& old_current,
                                   const StructuredGrid& new_mould);

}  // namespace telltale::coupling
