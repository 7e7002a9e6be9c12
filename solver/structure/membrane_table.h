// SPDX-License-Identifier: GPL-3.0-or-later
// The field tables of the membrane spec (core/option_table.h) and the spelling of the
// sail edges and corners.
#pragma once
#include "core/option_table.h"
#include "structure/layouts.h"
#include "structure/membrane.h"

namespace telltale::structure {

extern const opt::EnumNames<SailEdge> kSailEdgeNames;
extern const opt::EnumNames<SailCorner> kSailCornerNames;

/// The scalar fields of MembraneSpec (the material has its own table).
const opt::Table<MembraneSpec>& membrane_table();
const opt::Table<BaseMaterial>& material_table();

}  // namespace telltale::structure
