// SPDX-License-Identifier: GPL-3.0-or-later
// What the window shows before a project is open: the paper's Test 2 mould
// (validation A3) on its aero grid, coloured by camber depth.
#pragma once
#include "coupling/case.h"
#include "viz/scene_content.h"

namespace telltale::app {

/// Test 2 mould meshed 30 x 10 (equal chordwise, full-cosine spanwise, docs/theory.md §2),
/// node scalar: camber depth [m] from each row's chord line.
viz::SceneContent test2_mould_scene();

/// Every sail of a case: its trimmed mould on the case's aero grid, with its attitude,
/// coloured by camber depth [m]. Throws ValidationError for an invalid plan.
viz::SceneContent mould_scene(const coupling::Case& c);

}  // namespace telltale::app
