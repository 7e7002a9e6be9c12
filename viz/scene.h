// SPDX-License-Identifier: GPL-3.0-or-later
// The rig scene on a VTK renderer: sails coloured by a scalar with a scalar bar and the
// field's definition, faded wake sheets, the translucent water plane, an axis triad in a
// corner, the view presets and fit-to-view. Used by the GUI's
// VtkViewWidget and by the offscreen renderer, so both draw the same pictures.
#pragma once
#include <functional>
#include <memory>
#include <vector>

#include "viz/scene_content.h"
#include "viz/view_presets.h"

class vtkActor;
class vtkRenderer;
class vtkScalarBarActor;

namespace telltale::viz {

class Scene {
 public:
  /// Adds its actors to `renderer` (not owned; must outlive the Scene).
  explicit Scene(vtkRenderer* renderer);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// Replaces what is drawn. Throws ValidationError (naming field and size) on
  /// inconsistent content; the previous content stays drawn then.
  void set_content(const SceneContent& content);
  const SceneContent& content() const;

  /// Moves the camera to a preset, fitted to the sails and bodies (the water plane is ignored).
  void apply_view(ViewPreset preset);
  /// Fit to view: the sails fill the view, seen from the current direction (View > Fit to view).
  void fit_view();
  /// A strip at the top of the view [px] the fits keep the sails (and the scalar bar) clear
  /// of: the overlays' legend in the upper left (Overlays::legend_bottom_px). Asked at every
  /// fit and render; none by default.
  void set_top_reserve(std::function<double()> reserve_px);
  /// The axis triad in the lower left corner (GFF X, Y, Z; on by default).
  void set_triad_visible(bool visible);
  bool triad_visible() const;
  /// Bounds of the sails and bodies (or a unit box at the origin when there are none).
  Bounds sail_bounds() const;
  /// The colour range in use (fixed or from the data); empty without scalars.
  std::optional<ScalarRange> colour_range() const;
  /// The sails' scalar bar (for tests): laid out before every render, against the right
  /// edge, as wide as its title; the fits keep the sails clear of it.
  vtkScalarBarActor* scalar_bar_actor() const;
  /// The actors of content().bodies, in order (for tests and exporters).
  std::vector<vtkActor*> body_actors() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace telltale::viz
