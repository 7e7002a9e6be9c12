// SPDX-License-Identifier: GPL-3.0-or-later
// Draws an OverlayContent on the renderer of a viz::Scene: streamlines (white on the
// windward face, black on the leeward), the mould as a translucent ghost, cords coloured
// by tension with their own scalar bar, force arrows with centre-of-effort spheres and a
// legend, and the section plane with each sail's cut. The actors stay; set_content only
// replaces their data, so a frame costs array copies, not pipeline rebuilds.
#pragma once
#include <memory>

#include "viz/overlay_content.h"
#include "viz/scene.h"

class vtkRenderer;
class vtkTextActor;

namespace telltale::viz {

struct OverlayVisibility {
  bool ghost = true;
  bool streamlines = true;
  bool forces = true;
  bool cords = false;
  bool section = false;
  bool wind = true;          ///< the apparent-wind arrow at the masthead
  bool mast = true;          ///< the mast line
  bool legend = true;        ///< the legend in the upper left (viz/legend_text.h)
  bool full_legend = false;  ///< every line spelled out, not the compact legend
  bool flow = true;          ///< the off-body flow survey (streamlines, slice), when the run takes one
};

class Overlays {
 public:
  /// Adds its actors to `renderer` (not owned; must outlive the Overlays).
  explicit Overlays(vtkRenderer* renderer);
  ~Overlays();
  Overlays(const Overlays&) = delete;
  Overlays& operator=(const Overlays&) = delete;

  /// Replaces what is drawn. Throws ValidationError on inconsistent content (the previous
  /// content stays drawn then).
  void set_content(const OverlayContent& content);
  const OverlayContent& content() const;
  void clear();

  void set_visibility(const OverlayVisibility& visibility);
  OverlayVisibility visibility() const;

  /// Height of the section plane as a fraction of each sail's luff (0..1; clamped).
  void set_section_fraction(double fraction);
  double section_fraction() const;

  /// The legend text (force scale, forces, line colours), drawn in the upper left under the
  /// field's definition: the sails fill the lower left of a small view (their feet), the
  /// sky above the genoa's clew stays clear.
  std::string legend_text() const;
  /// A band [px] at the view's top the legend starts under (Scene::set_top_inset_px, the
  /// GUI's stale-result banner); 0 by default.
  void set_top_inset_px(double px);
  /// The legend's actor (for tests: where it is drawn).
  vtkTextActor* legend_actor() const;
  /// How far the legend reaches down from the view's top [px] (0 when it is hidden or empty),
  /// for Scene::set_overlay_extent.
  double legend_bottom_px() const;
  /// How far the legend reaches right from the view's left edge [px] (0 when hidden or empty).
  double legend_right_px() const;
  /// The shown layers' points beyond the sails that a fit keeps in view: each force arrow's
  /// tip, the wind arrow's tail, the mould ghosts' vertices.
  std::vector<Vec3> fit_points_gff_m() const;
  /// The legend's box and fit_points_gff_m, for Scene::set_overlay_extent.
  OverlayExtent extent() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace telltale::viz
