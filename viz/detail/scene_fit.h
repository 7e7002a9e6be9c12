// SPDX-License-Identifier: GPL-3.0-or-later
// Private to viz/scene.cpp: what the scene's fits frame and keep clear of. The points (the
// sails, the bodies and the overlays' points beyond them), the boxes drawn over the view
// (the scalar bars, the overlays' legend, the field's definition, the axis triad, a band at
// the top the GUI's banner holds), and when an untouched default camera is fitted again
// (viz/detail/camera_fit.h does the fit itself).
#pragma once
#include <array>
#include <vector>

#include "viz/detail/camera_fit.h"
#include "viz/scene_content.h"
#include "viz/view_presets.h"

class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace telltale::viz::detail {

/// Bounds of the sails and bodies (a unit box from the origin when there are none).
Bounds content_bounds(const SceneContent& content);

/// The bounds as VTK's {xmin, xmax, ymin, ymax, zmin, zmax}.
std::array<double, 6> vtk_box(const Bounds& b);

/// What a fit keeps in view: the sails' grid points and the bodies' vertices, with `more`
/// (the overlays' points) when there are any; the corners of `box` when there are none.
std::vector<Vec3> fit_points(const SceneContent& content, const std::vector<Vec3>& more,
                             const std::array<double, 6>& box);

/// What is drawn over the view. Hidden actors are skipped.
struct DrawnOver {
  std::vector<vtkScalarBarActor*> bars;
  std::array<double, 2> legend_px{};  ///< the legend's {width, depth from the view's top}
  vtkTextActor* definition = nullptr;
  double triad_side_px = 0.0;  ///< the triad's square in the lower right corner (0: hidden)
  double top_inset_px = 0.0;   ///< the band at the view's top (Scene::set_top_inset_px)
};
/// The boxes the fit keeps the sails clear of, in the renderer's pixels (y up).
std::vector<PixelBox> drawn_over_boxes(vtkRenderer* renderer, const DrawnOver& over);

/// What a fit depends on besides the content: the side strip the bars take [px], the
/// legend's {width, depth} [px] and the top band [px].
struct FitLayout {
  double reserve_px = 0.0;
  std::array<double, 2> legend_px{};
  double top_inset_px = 0.0;
};

/// The last fit (a preset, or Fit to view) and what it was made for: while the user has not
/// moved the camera since, a new view size, bar width, legend or top band fits it again.
struct FitRecord {
  enum class Kind { kNone, kPreset, kFitView };
  Kind kind = Kind::kNone;
  ViewPreset preset = ViewPreset::kReset;
  std::array<double, 13> camera{};
  std::array<int, 2> size{};
  FitLayout layout;

  void remember(vtkRenderer* renderer, Kind k, ViewPreset p, const FitLayout& now);
  /// Whether the camera is still the fit's and the view's layout has changed since. The
  /// legend's width moves with its numbers during a run (a force passing 10 kN): within the
  /// fit's gap to it the sails stay clear, so only a larger change counts (the camera would
  /// otherwise shift with the digits).
  bool wants_refit(vtkRenderer* renderer, const FitLayout& now) const;
};

}  // namespace telltale::viz::detail
