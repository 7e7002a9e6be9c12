// SPDX-License-Identifier: GPL-3.0-or-later
// The field tables of the case structs (core/option_table.h) and the spelling of the
// case enums. The discipline structs have theirs beside them (aero/options_table.h,
// wind/wind_table.h, geometry/sail_table.h, structure/membrane_table.h).
#pragma once
#include "core/option_table.h"
#include "coupling/case.h"

namespace telltale::coupling {

extern const opt::EnumNames<AnalysisKind> kAnalysisKindNames;
extern const opt::EnumNames<FibreLayoutKind> kFibreLayoutKindNames;

/// The scalar fields of the top level of the project file ("analysis").
const opt::Table<Case>& case_table();
const opt::Table<CouplingOptions>& coupling_table();
/// The "grids" object of a sail.
const opt::Table<SailCase>& sail_grids_table();
const opt::Table<SailTrim>& sail_trim_table();
const opt::Table<FibreLayout>& fibre_layout_table();
const opt::Table<BattenPlacement>& batten_table();

}  // namespace telltale::coupling
