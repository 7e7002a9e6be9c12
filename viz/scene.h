// SPDX-License-Identifier: GPL-3.0-or-later
// The rig scene on a VTK renderer: sails coloured by a scalar with a scalar bar and the
// field's definition, faded wake sheets, the translucent water plane, an axis triad in a
// corner, the view presets and fit-to-view. Used by the GUI's
// VtkViewWidget and by the offscreen renderer, so both draw the same pictures.
#pragma once
#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "viz/scene_content.h"
#include "viz/view_presets.h"

class vtkActor;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace telltale::viz {

/// See Scene::set_overlay_extent.
struct OverlayExtent {
  double legend_width_px = 0.0;
  double legend_depth_px = 0.0;
  std::vector<Vec3> points_gff_m;
};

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
  /// What the overlays draw that the fits keep in view and clear of: the legend in the upper
  /// left corner, {width, depth from the view's top} [px] (Overlays::legend_right_px,
  /// legend_bottom_px), kept clear of the sails (beside them or above them, whichever lets
  /// them be larger) with the scalar bar under it; and points drawn beyond the sails (the
  /// arrows' tips, the mould ghost: Overlays::fit_points_gff_m), fitted with them. Asked at
  /// every fit and render (a change of the legend's size fits an untouched camera again; a
  /// moving arrow does not); none by default.
  void set_overlay_extent(std::function<OverlayExtent()> extent);
  /// A band [px] at the view's top that something drawn over the view holds (the GUI's
  /// stale-result banner): the field's definition, the legend (Overlays::set_top_inset_px)
  /// and the scalar bar start under it, and the fits keep the sails clear of it. An untouched
  /// default camera is fitted again at the next render when it changes. 0 by default.
  void set_top_inset_px(double px);
  double top_inset_px() const;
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
  /// The bodies' scalar bar (for tests): on the left, under the legend.
  vtkScalarBarActor* body_bar_actor() const;
  /// The field's definition's text (for tests: where it is drawn), top left.
  vtkTextActor* definition_actor() const;
  /// The actors of content().bodies, in order (for tests and exporters).
  std::vector<vtkActor*> body_actors() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace telltale::viz
