// SPDX-License-Identifier: GPL-3.0-or-later
// Private: StructuredGrid -> vtkPolyData of quads, with the layer's scalar attached.
#pragma once
#include <vtkSmartPointer.h>

#include "viz/scene_content.h"

#include <vector>

class vtkDoubleArray;
class vtkPolyData;
class vtkLookupTable;

namespace telltale::viz::detail {

/// The layers' scalar array: the values, named "scalar" (what the mappers colour by).
vtkSmartPointer<vtkDoubleArray> scalar_array(const std::vector<double>& values);

/// One quad per panel (i, j)-(i+1, j)-(i+1, j+1)-(i, j+1); the scalar goes to point or
/// cell data as its location says, named "scalar".
vtkSmartPointer<vtkPolyData> make_surface_polydata(const SurfaceLayer& layer);

/// What must match for update_surface_polydata: grid size, scalar presence and location.
struct LayerTopology {
  int ni = 0, nj = 0;
  bool scalar = false;
  ScalarLocation location = ScalarLocation::kNode;
  bool operator==(const LayerTopology&) const = default;
};
LayerTopology topology_of(const SurfaceLayer& layer);

/// Overwrites the points and scalar values of `poly` (made by make_surface_polydata for
/// a layer of the same topology) in place: no new cells, arrays or pipeline objects.
void update_surface_polydata(vtkPolyData* poly, const SurfaceLayer& layer);

/// A 256-entry lookup table for the map over [range.min, range.max].
vtkSmartPointer<vtkLookupTable> make_lookup_table(ColourMap map, const ScalarRange& range);
/// Writes the map's 256 colours into `lut` (its range is left as it is).
void fill_lookup_table(vtkLookupTable* lut, ColourMap map);
/// The same with a diverging map's middle colour at `middle` in [0, 1] of the table (not
/// its centre): the bodies' Cp keeps white at Cp = 0 on a range that is not symmetric.
void fill_lookup_table(vtkLookupTable* lut, ColourMap map, double middle);

}  // namespace telltale::viz::detail
