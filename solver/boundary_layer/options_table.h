// SPDX-License-Identifier: GPL-3.0-or-later
// The field table of boundary_layer::SailOptions (core/option_table.h): the project file's
// "boundary_layer" section, its validation, the GUI fields and docs/project-format.md.
#pragma once
#include "boundary_layer/sail_options.h"
#include "core/option_table.h"

namespace telltale::boundary_layer {

extern const opt::EnumNames<TransitionModel> kTransitionModelNames;

/// Every field of SailOptions, in project-file order.
const opt::Table<SailOptions>& sail_options_table();

}  // namespace telltale::boundary_layer
