// SPDX-License-Identifier: GPL-3.0-or-later
// Offscreen render of a scene with its overlays (tests, image export). Needs an X
// display, like viz/offscreen.h.
#pragma once
#include "viz/offscreen.h"
#include "viz/overlays.h"

namespace telltale::viz {

/// Like render_offscreen, with `overlays` drawn over `content` as `visibility` says.
Image render_offscreen(const SceneContent& content, const OverlayContent& overlays,
                       const OverlayVisibility& visibility, const OffscreenOptions& options);

}  // namespace telltale::viz
