// SPDX-License-Identifier: GPL-3.0-or-later
// The field tables of WindSpec and WindGradient (core/option_table.h) and the spelling
// of the wind enums.
#pragma once
#include "core/option_table.h"
#include "wind/wind.h"

namespace telltale::wind {

extern const opt::EnumNames<WindMode> kWindModeNames;
extern const opt::EnumNames<GradientKind> kGradientKindNames;

/// The scalar fields of WindSpec (the gradient has its own table), in file order.
const opt::Table<WindSpec>& wind_table();
/// The scalar fields of WindGradient (not the (z, factor) table).
const opt::Table<WindGradient>& gradient_table();

}  // namespace telltale::wind
