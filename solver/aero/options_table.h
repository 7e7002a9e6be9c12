// SPDX-License-Identifier: GPL-3.0-or-later
// The field table of aero::Options (core/option_table.h) and the spelling of its enums.
#pragma once
#include "aero/options.h"
#include "core/option_table.h"

namespace telltale::aero {

extern const opt::EnumNames<LatticeLayout> kLatticeLayoutNames;
extern const opt::EnumNames<AeroMode> kAeroModeNames;
extern const opt::EnumNames<ReferenceArea> kReferenceAreaNames;
extern const opt::EnumNames<CoreModel> kCoreModelNames;
extern const opt::EnumNames<LinearSolverPolicy> kLinearSolverNames;
extern const opt::EnumNames<VelocityEvaluator> kVelocityEvaluatorNames;

/// Every field of Options, in project-file order.
const opt::Table<Options>& options_table();

}  // namespace telltale::aero
