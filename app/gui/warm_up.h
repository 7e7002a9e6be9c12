// SPDX-License-Identifier: GPL-3.0-or-later
// The shader warm-up (docs/qt6-vtk.md, "The first run frame"): VTK compiles a GL program for
// every shader variant the first time an actor of that kind is drawn, and a run's first
// frames meet several the mould view never drew (ΔCp on panels with the diverging map, the
// wake sheets, surface streamlines, force arrows, cords, the off-body lines and slice,
// bodies' panels). The window draws this content once, unshown, when its view is first
// shown, so that the run's first frames compile nothing.
#pragma once
#include <utility>

#include "coupling/case.h"
#include "viz/overlay_content.h"
#include "viz/scene_content.h"

namespace telltale::app {

/// A run frame's kinds of content over the moulds of `c` (mould_scene's sails): every layer
/// a run's frame can draw, with scalars where the run has them. Throws as mould_scene does.
std::pair<viz::SceneContent, viz::OverlayContent> warm_up_content(const coupling::Case& c);

}  // namespace telltale::app
