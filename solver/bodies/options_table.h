// SPDX-License-Identifier: GPL-3.0-or-later
// The option tables of the mast and the hull (core/option_table.h): the project file's
// optional `mast` and `hull` sections (docs/project-format.md), their validation ranges
// and help, written once.
#pragma once
#include "bodies/hull.h"
#include "bodies/shapes.h"
#include "core/option_table.h"

namespace telltale::bodies {

extern const opt::EnumNames<MastSection> kMastSectionNames;
extern const opt::EnumNames<SeparationCriterion> kSeparationCriterionNames;
extern const opt::EnumNames<BasePressure> kBasePressureNames;
extern const opt::EnumNames<BubblePressure> kBubblePressureNames;  ///< the run's: no kFree
const opt::Table<MastSpec>& mast_table();
const opt::Table<HullSpec>& hull_table();

}  // namespace telltale::bodies
