// SPDX-License-Identifier: GPL-3.0-or-later
// Private to viz/scene.cpp: the scalar bars' frames laid out in pixels before every render,
// and the camera's fit kept clear of them. VTK centres a bar's title on its frame and lets a
// wider title overflow, and its normalised frame grows and shrinks with the view, so a
// fixed 0.22 x 0.74 frame covered the sails' corner in a small view.
#pragma once
#include <array>

class vtkScalarBarActor;
class vtkRenderer;

namespace telltale::viz::detail {

enum class BarSide { kRight, kLeft };

/// Gap [px] between a bar's frame and the view's edge (and between the frame and the sails).
inline constexpr double kBarMargin_px = 8.0;
/// Below this view height [px] the bars' fonts are two points smaller and carry 3 labels.
inline constexpr int kSmallView_px = 420;

/// A bar's look: vertical, dark Arial text, fonts not scaled to the frame (laid out below).
void style_scalar_bar(vtkScalarBarActor* bar);

/// Sets `bar`'s fonts for the renderer's size, then its frame: as wide as its title and
/// labels, against the `side` edge, from `bottom_px` up to `top_px` (pixels from the view's
/// bottom). Returns the frame's width [px] (0 when the renderer has no size yet).
double layout_scalar_bar(vtkScalarBarActor* bar, vtkRenderer* renderer, BarSide side, double bottom_px,
                         double top_px);

/// The camera's pose and lens, to tell whether the user moved it since the scene's fit.
std::array<double, 13> camera_state(vtkRenderer* renderer);

}  // namespace telltale::viz::detail
