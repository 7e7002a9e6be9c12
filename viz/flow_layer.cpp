// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/detail/flow_layer.h"

#include <vtkLookupTable.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "viz/detail/overlays_vtk.h"
#include "viz/detail/sail_mesh.h"

namespace telltale::viz::detail {

namespace {
// The slice is a backdrop: translucent enough that the sails and the lines behind it read.
constexpr double kSliceOpacity = 0.6;
}  // namespace

FlowLayer::FlowLayer() : lut(make_lookup_table(ColourMap::kViridis, kFlowSpeedRatioRange)) {
  for (vtkPolyDataMapper* m : {lines_mapper.Get(), slice_mapper.Get()}) {
    m->SetLookupTable(lut);
    m->UseLookupTableScalarRangeOn();
  }
  lines->SetMapper(lines_mapper);
  lines->GetProperty()->SetLineWidth(2.0f);
  lines->GetProperty()->LightingOff();
  lines->PickableOff();
  slice->SetMapper(slice_mapper);
  slice->GetProperty()->SetOpacity(kSliceOpacity);
  slice->GetProperty()->LightingOff();
  slice->PickableOff();
  bar->SetLookupTable(lut);
  // Low on the left, where the cord bar goes (the two are not shown together).
  style_lower_left_bar(bar, "Off-body speed\nV / V_R", "%-#6.2f", 0.45);
}

void FlowLayer::add_to(vtkRenderer* r) {
  r->AddActor(lines);
  r->AddActor(slice);
  r->AddActor2D(bar);
}

void FlowLayer::remove_from(vtkRenderer* r) {
  r->RemoveActor(lines);
  r->RemoveActor(slice);
  r->RemoveActor2D(bar);
}

void FlowLayer::set(const OverlayContent& c) {
  lines_mapper->SetInputData(lines_polydata(c.flow_lines));
  lines_mapper->SetScalarVisibility(c.flow_lines.values.empty() ? 0 : 1);
  if (c.flow_slice) {
    slice_mapper->SetInputData(make_surface_polydata(*c.flow_slice));
    slice_mapper->SetScalarVisibility(c.flow_slice->scalar.values.empty() ? 0 : 1);
  }
}

void FlowLayer::set_visible(bool shown, const OverlayContent& c) {
  lines->SetVisibility(shown && !c.flow_lines.empty() ? 1 : 0);
  slice->SetVisibility(shown && c.flow_slice ? 1 : 0);
  bar->SetVisibility(shown && (!c.flow_lines.empty() || c.flow_slice) ? 1 : 0);
}

}  // namespace telltale::viz::detail
