// SPDX-License-Identifier: GPL-3.0-or-later
// Private to viz/overlays.cpp: the off-body flow survey's drawing (OverlayContent::flow_lines
// and flow_slice): streamlines and a translucent slice, both coloured by V / V_R on one fixed
// viridis scale (kFlowSpeedRatioRange; not the ΔCp map's blue-white-red, which the sails wear)
// with its own scalar bar.
#pragma once
#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>

#include "viz/overlay_content.h"

class vtkLookupTable;
class vtkRenderer;

namespace telltale::viz::detail {

struct FlowLayer {
  vtkNew<vtkActor> lines;
  vtkNew<vtkPolyDataMapper> lines_mapper;
  vtkNew<vtkActor> slice;
  vtkNew<vtkPolyDataMapper> slice_mapper;
  vtkNew<vtkScalarBarActor> bar;
  vtkSmartPointer<vtkLookupTable> lut;

  FlowLayer();
  void add_to(vtkRenderer* r);
  void remove_from(vtkRenderer* r);
  /// The content's lines and slice (empty ones hide their actor).
  void set(const OverlayContent& c);
  void set_visible(bool shown, const OverlayContent& c);
};

}  // namespace telltale::viz::detail
