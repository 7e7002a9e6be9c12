// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/detail/overlays_vtk.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include <algorithm>

#include <Eigen/Geometry>  // cross()

#include "viz/detail/sail_mesh.h"

namespace telltale::viz::detail {

vtkSmartPointer<vtkPolyData> lines_polydata(const PolylineSet& s) {
  const auto n = static_cast<vtkIdType>(s.points_gff_m.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType k = 0; k < n; ++k) points->SetPoint(k, s.points_gff_m[static_cast<std::size_t>(k)].data());
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(s.line_starts.size()) + 1);
  for (std::size_t k = 0; k < s.line_starts.size(); ++k)
    offsets->SetValue(static_cast<vtkIdType>(k), s.line_starts[k]);
  offsets->SetValue(static_cast<vtkIdType>(s.line_starts.size()), n);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(n);
  for (vtkIdType k = 0; k < n; ++k) connectivity->SetValue(k, k);
  vtkNew<vtkCellArray> lines;
  lines->SetData(offsets, connectivity);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  if (!s.values.empty()) {
    poly->GetPointData()->SetScalars(detail::scalar_array(s.values));
  }
  return poly;
}

LineLayer::LineLayer(double r, double g, double b, float width) {
  actor->SetMapper(mapper);
  mapper->ScalarVisibilityOff();
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();  // lines read the same from every side
  actor->PickableOff();
}

void LineLayer::set(const PolylineSet& s) {
  mapper->SetInputData(lines_polydata(s));
}

void style_overlay_text(vtkTextProperty* t) {
  t->SetColor(0.1, 0.1, 0.1);
  t->ShadowOff();
  t->ItalicOff();
  t->SetFontFamilyToArial();
  t->SetFontSize(12);
}

void style_lower_left_bar(vtkScalarBarActor* bar, const char* title, const char* label_format,
                          double height) {
  bar->SetOrientationToVertical();
  bar->SetPosition(0.02, 0.08);
  bar->SetWidth(0.22);
  bar->SetHeight(height);
  bar->SetBarRatio(0.25);
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat(label_format);
  bar->SetTitle(title);
  bar->UnconstrainedFontSizeOn();
  style_overlay_text(bar->GetTitleTextProperty());
  style_overlay_text(bar->GetLabelTextProperty());
  bar->GetTitleTextProperty()->BoldOn();
  bar->GetTitleTextProperty()->SetFontSize(14);
}

void arrow_matrix(vtkMatrix4x4* m, const Vec3& origin, const Vec3& dir, double length) {
  const Vec3 x = dir.normalized();
  const Vec3 helper = std::abs(x.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  const Vec3 y = helper.cross(x).normalized();
  const Vec3 z = x.cross(y);
  m->Identity();
  for (int r = 0; r < 3; ++r) {
    m->SetElement(r, 0, length * x[r]);
    m->SetElement(r, 1, length * y[r]);
    m->SetElement(r, 2, length * z[r]);
    m->SetElement(r, 3, origin[r]);
  }
}

std::vector<Vec3> offset_in_plane(const std::vector<Vec3>& curve, const Vec3& plane_normal, double d) {
  std::vector<Vec3> out(curve.size());
  for (std::size_t k = 0; k < curve.size(); ++k) {
    const Vec3 tangent = curve[std::min(k + 1, curve.size() - 1)] - curve[k > 0 ? k - 1 : 0];
    Vec3 n = tangent.cross(plane_normal);
    n = n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::Zero();
    out[k] = curve[k] + d * n;
  }
  return out;
}

}  // namespace telltale::viz::detail
