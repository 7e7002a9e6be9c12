// SPDX-License-Identifier: GPL-3.0-or-later
// Private to viz/scene.cpp: where the default camera puts the sails in the view, clear of
// what is drawn over them (the scalar bars, the overlays' legend, the field's definition,
// the axis triad). The sails' projected outline is scaled and shifted as a whole to the
// largest size at which it fits the view and misses every such box: a tall rig then stands
// beside the legend in the upper left instead of under it, and a bar on one side takes room
// on that side only.
#pragma once
#include <array>
#include <vector>

#include "core/types.h"

class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace telltale::viz::detail {

/// A box in the view's pixels, y up from the view's bottom edge.
struct PixelBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// The fit: scale about the view's centre, then shift [px].
struct ViewFit {
  double scale = 1.0;
  double shift_x_px = 0.0, shift_y_px = 0.0;
};

/// `points_px`: the sails' points as projected by the camera to fit, in pixels from the
/// view's centre (y up). Returns the largest scale (and a shift for it, the outline kept as
/// near the view's centre as it may be) at which the outline's convex hull stays
/// `margin_px` inside the view's edges and `gap_px` clear of every box in `keep_clear`. With
/// no such scale (boxes over the whole view), the outline is fitted to the view, centred.
ViewFit fit_clear_of(const std::vector<std::array<double, 2>>& points_px, double width_px, double height_px,
                     const std::vector<PixelBox>& keep_clear, double margin_px, double gap_px);

/// A scalar bar's frame with its title above it (VTK draws the title from about a margin
/// above the frame: three margins, viz/bar_layout.cpp).
PixelBox bar_box(vtkScalarBarActor* bar, vtkRenderer* renderer);
/// A text actor's box, where it is drawn.
PixelBox text_box(vtkTextActor* text, vtkRenderer* renderer);

/// Fits the renderer's camera (after ResetCamera, which sets its direction and distance) so
/// that `points_gff_m` are as large as fit_clear_of allows in a 5 % margin of the view's
/// smaller side, kBarMargin_px clear of `keep_clear`: the lens narrowed (or the parallel scale
/// cut) by exactly the scale, and the window centre shifting the picture.
void fit_camera_clear_of(vtkRenderer* renderer, const std::vector<Vec3>& points_gff_m,
                         const std::vector<PixelBox>& keep_clear);

}  // namespace telltale::viz::detail
