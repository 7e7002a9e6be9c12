// SPDX-License-Identifier: GPL-3.0-or-later
// What the GUI checks before it starts a run or writes into a folder, as the command line
// does (docs/bad-input.md): the memory estimate of the case against the machine's available
// memory or TELLTALE_MEMORY_BUDGET_GB (coupling/memory.h), refused with the estimate and the
// largest grid that fits before the run starts. (The exports honour the run lock of a folder
// through io::folder_in_use and io::FolderLock, io/output_folder.h.)
#pragma once
#include <QString>

#include "coupling/case.h"

class QWidget;

namespace telltale::app {

/// The environment variable of the GUI's memory budget [GB]; unset or not a positive number:
/// the machine's available memory.
inline constexpr const char* kMemoryBudgetVariable = "TELLTALE_MEMORY_BUDGET_GB";

/// Empty when the case fits the budget; else the refusal (the estimate, its parts, the limit
/// and the largest aero grid per sail that fits).
QString memory_refusal(const coupling::Case& c);

/// A window-modal message box (open(), not exec(): the caller goes on) named `object_name`.
void show_refusal(QWidget* parent, const QString& object_name, const QString& title, const QString& text,
                  const QString& informative);

}  // namespace telltale::app
