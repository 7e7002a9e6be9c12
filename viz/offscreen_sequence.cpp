// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/offscreen_sequence.h"

#include "viz/detail/offscreen_window.h"
#include "viz/scene.h"

namespace telltale::viz {

Image render_offscreen_sequence(const std::vector<SceneContent>& contents, const OffscreenOptions& options) {
  Validator v;
  v.require(!contents.empty(), "contents is empty, violated constraint: at least one scene");
  detail::check_options(v, options);
  for (const auto& c : contents) v.merge(validate(c));
  v.throw_if_any();
  detail::OffscreenWindow window("render_offscreen_sequence", options.width_px, options.height_px);
  Scene scene(window.renderer());
  for (const auto& c : contents) {
    scene.set_content(c);
    scene.apply_view(options.view);  // each step, so the last camera is a fresh Scene's
    window.render();                 // every step executes its pipelines, as a paint would
  }
  window.turn(options.azimuth_deg, scene);
  return window.grab();
}

}  // namespace telltale::viz
