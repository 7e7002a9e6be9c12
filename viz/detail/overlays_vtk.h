// SPDX-License-Identifier: GPL-3.0-or-later
// Private to viz/overlays.cpp: flat PolylineSet -> vtkPolyData, a line actor, and the
// arrow and offset geometry.
#pragma once
#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkSmartPointer.h>

#include <vector>

#include "viz/overlay_content.h"

class vtkMatrix4x4;
class vtkScalarBarActor;
class vtkTextProperty;
class vtkPolyData;

namespace telltale::viz::detail {

/// One polyline cell per line; the values (if any) as point scalars named "scalar".
vtkSmartPointer<vtkPolyData> lines_polydata(const PolylineSet& s);

/// An actor drawing a PolylineSet in one colour (or through a lookup table set on the mapper).
struct LineLayer {
  vtkNew<vtkActor> actor;
  vtkNew<vtkPolyDataMapper> mapper;

  LineLayer(double r, double g, double b, float width);
  void set(const PolylineSet& s);
};

/// The overlays' text: 12 pt Arial, near-black, no shadow or italics (legend and bars).
void style_overlay_text(vtkTextProperty* t);

/// A vertical scalar bar low on the left of the view (the legend holds the upper left),
/// `height` of the view tall, 5 labels in `label_format`, its title bold at 14 pt.
void style_lower_left_bar(vtkScalarBarActor* bar, const char* title, const char* label_format, double height);

/// 4x4 taking the unit +X arrow of vtkArrowSource to `length` along `dir` from `origin`.
void arrow_matrix(vtkMatrix4x4* m, const Vec3& origin, const Vec3& dir, double length);

/// `curve` (in the plane of normal `plane_normal`) moved `d` to its right-hand side in
/// that plane (the sail's normal at a section, up to sign and the sail's slope).
std::vector<Vec3> offset_in_plane(const std::vector<Vec3>& curve, const Vec3& plane_normal, double d);

}  // namespace telltale::viz::detail
