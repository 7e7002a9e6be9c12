// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/overlays_offscreen.h"

#include "viz/detail/offscreen_window.h"
#include "viz/scene.h"

namespace telltale::viz {

Image render_offscreen(const SceneContent& content, const OverlayContent& overlays,
                       const OverlayVisibility& visibility, const OffscreenOptions& options) {
  Validator v;
  detail::check_options(v, options);
  v.merge(validate(content));
  v.merge(validate(overlays));
  v.throw_if_any();
  detail::OffscreenWindow window("render_offscreen", options.width_px, options.height_px);
  Scene scene(window.renderer());
  scene.set_content(content);
  Overlays layers(window.renderer());
  layers.set_visibility(visibility);
  layers.set_content(overlays);
  // The same fit as the GUI's default camera (app/gui/main_window.cpp): clear of the legend.
  scene.set_overlay_extent([&layers] { return layers.extent(); });
  scene.apply_view(options.view);
  window.turn(options.azimuth_deg, scene);
  return window.grab();
}

}  // namespace telltale::viz
