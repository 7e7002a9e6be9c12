// SPDX-License-Identifier: GPL-3.0-or-later
// Private: StructuredGrid -> vtkPolyData of quads, with the layer's scalar attached.
#pragma once
#include <vtkSmartPointer.h>

#include "viz/scene_content.h"

class vtkPolyData;
class vtkLookupTable;

namespace telltale::viz::detail {

/// One quad per panel (i, j)-(i+1, j)-(i+1, j+1)-(i, j+1); the scalar goes to point or
/// cell data as its location says, named "scalar".
vtkSmartPointer<vtkPolyData> make_surface_polydata(const SurfaceLayer& layer);

/// A 256-entry lookup table for the map over [range.min, range.max].
vtkSmartPointer<vtkLookupTable> make_lookup_table(ColourMap map, const ScalarRange& range);

}  // namespace telltale::viz::detail
