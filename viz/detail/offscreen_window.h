// SPDX-License-Identifier: GPL-3.0-or-later
// The offscreen render window the offscreen renderers share (offscreen.cpp,
// overlays_offscreen.cpp, offscreen_sequence.cpp): option checks, the display check,
// the window set up for deterministic baselines, and the RGB read-back.
#pragma once
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "core/validation.h"
#include "viz/image.h"
#include "viz/offscreen.h"

namespace telltale::viz {
class Scene;
}

namespace telltale::viz::detail {

/// Size (16..8192 px) and azimuth (-360..360 deg) checks, added to `v`.
void check_options(Validator& v, const OffscreenOptions& options);

class OffscreenWindow {
 public:
  /// Throws std::runtime_error naming `who` when there is no X display (without one
  /// Debian's VTK aborts the process: "bad X server connection").
  OffscreenWindow(const char* who, int width_px, int height_px);
  vtkRenderer* renderer() { return renderer_; }
  /// After a scene's apply_view: the options' extra turn about the view-up axis, then the
  /// scene fitted again along the new direction (clear of its bars and legend, as the preset).
  void turn(double azimuth_deg, Scene& scene);
  void render() { window_->Render(); }
  /// Renders and reads the frame back, top row first.
  Image grab();

 private:
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkRenderWindow> window_;
};

}  // namespace telltale::viz::detail
