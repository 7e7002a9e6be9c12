// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: outputs of a membrane state (cord strains and tensions, principal cell strains,
// reactions at the fixed nodes).
#pragma once
#include "structure/detail/model.h"

namespace telltale::structure {

Result make_state(const Model& m, const StructuredGrid& current, const NodeLoads& loads);

/// Principal strains of cell (i,j) from its six cords' strains (least squares on
/// eps_dir = exx c^2 + eyy s^2 + 2 exy c s, directions from the mould).
CellStrain cell_strain(const Model& m, const std::vector<CordState>& cords, int i, int j);

}  // namespace telltale::structure
