// SPDX-License-Identifier: GPL-3.0-or-later
// The project a new document starts from: the paper's Test 2 sail (validation A3) in a
// true wind with the default gradient, so every editor has something to show.
#pragma once
#include "io/project.h"

namespace telltale::gui {

io::Project default_project();

}  // namespace telltale::gui
