// SPDX-License-Identifier: GPL-3.0-or-later
// Renders a SceneContent without a GUI (tests, command-line image export). Needs an
// X display (run under xvfb-run): Debian's VTK is built for GLX only.
#pragma once
#include "viz/image.h"
#include "viz/scene_content.h"
#include "viz/view_presets.h"

namespace telltale::viz {

struct OffscreenOptions {
  int width_px = 800;
  int height_px = 600;
  ViewPreset view = ViewPreset::kReset;
  double azimuth_deg = 0.0;  ///< extra camera turn about the view-up axis after the preset
};

/// Renders offscreen and reads the frame back. Throws ValidationError for bad
/// content or a size outside 16..8192 px; std::runtime_error when no display.
Image render_offscreen(const SceneContent& content, const OffscreenOptions& options);

}  // namespace telltale::viz
