// SPDX-License-Identifier: GPL-3.0-or-later
// Offscreen renders of a sequence of contents on ONE Scene, as a run's frames reach the
// GUI's view: the tests compare the last picture with a fresh Scene's, so updating the
// pipelines in place (viz/scene.cpp) can be checked to draw exactly what rebuilding does.
#pragma once
#include <vector>

#include "viz/offscreen.h"

namespace telltale::viz {

/// Renders each content in turn on one Scene and window (the view preset applied at each
/// step) and returns the last picture. Throws like render_offscreen; empty `contents`
/// is refused with a ValidationError.
Image render_offscreen_sequence(const std::vector<SceneContent>& contents, const OffscreenOptions& options);

}  // namespace telltale::viz
