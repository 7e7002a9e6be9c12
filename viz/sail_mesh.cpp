// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/detail/sail_mesh.h"

#include <algorithm>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>

namespace telltale::viz::detail {

vtkSmartPointer<vtkDoubleArray> scalar_array(const std::vector<double>& values) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName("scalar");
  a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) a->SetValue(static_cast<vtkIdType>(k), values[k]);
  return a;
}

vtkSmartPointer<vtkPolyData> make_surface_polydata(const SurfaceLayer& layer) {
  const StructuredGrid& g = layer.grid;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(g.points_gff_m.size()));
  for (std::size_t k = 0; k < g.points_gff_m.size(); ++k) {
    const Vec3& p = g.points_gff_m[k];
    points->SetPoint(static_cast<vtkIdType>(k), p.x(), p.y(), p.z());
  }
  auto quads = vtkSmartPointer<vtkCellArray>::New();
  quads->AllocateExact(g.panel_count(), 4 * g.panel_count());
  for (int j = 0; j + 1 < g.nj; ++j) {
    for (int i = 0; i + 1 < g.ni; ++i) {
      const vtkIdType a = j * g.ni + i;
      const std::array<vtkIdType, 4> ids = {a, a + 1, a + 1 + g.ni, a + g.ni};
      quads->InsertNextCell(4, ids.data());
    }
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(quads);
  if (!layer.scalar.values.empty()) {
    const auto values = scalar_array(layer.scalar.values);
    if (layer.scalar.location == ScalarLocation::kNode) {
      poly->GetPointData()->SetScalars(values);
    } else {
      poly->GetCellData()->SetScalars(values);
    }
  }
  return poly;
}

LayerTopology topology_of(const SurfaceLayer& layer) {
  return {layer.grid.ni, layer.grid.nj, !layer.scalar.values.empty(), layer.scalar.location};
}

void update_surface_polydata(vtkPolyData* poly, const SurfaceLayer& layer) {
  auto* points = vtkDoubleArray::SafeDownCast(poly->GetPoints()->GetData());
  const auto& src = layer.grid.points_gff_m;
  double* dst = points->WritePointer(0, 3 * static_cast<vtkIdType>(src.size()));
  for (const Vec3& p : src) {
    *dst++ = p.x();
    *dst++ = p.y();
    *dst++ = p.z();
  }
  points->Modified();
  poly->GetPoints()->Modified();
  if (layer.scalar.values.empty()) return;
  vtkDataArray* scalars = layer.scalar.location == ScalarLocation::kNode ? poly->GetPointData()->GetScalars()
                                                                         : poly->GetCellData()->GetScalars();
  auto* values = vtkDoubleArray::SafeDownCast(scalars);
  std::copy(layer.scalar.values.begin(), layer.scalar.values.end(),
            values->WritePointer(0, static_cast<vtkIdType>(layer.scalar.values.size())));
  values->Modified();
}

namespace {

struct ColourStop {
  double t;
  double r, g, b;
};

// Control points: rainbow as in pressure plots of panel codes; cool-warm (Moreland
// 2009) for signed fields; viridis (matplotlib) for magnitudes.
std::vector<ColourStop> stops_of(ColourMap map) {
  switch (map) {
    case ColourMap::kRainbow:
      return {{0.0, 0.0, 0.0, 0.8},
              {0.25, 0.0, 0.7, 1.0},
              {0.5, 0.1, 0.85, 0.2},
              {0.75, 1.0, 0.85, 0.0},
              {1.0, 0.85, 0.0, 0.0}};
    case ColourMap::kCoolWarm:
      return {{0.0, 0.230, 0.299, 0.754}, {0.5, 0.865, 0.865, 0.865}, {1.0, 0.706, 0.016, 0.150}};
    case ColourMap::kViridis:
      return {{0.0, 0.267, 0.005, 0.329},
              {0.25, 0.229, 0.322, 0.546},
              {0.5, 0.128, 0.567, 0.551},
              {0.75, 0.369, 0.789, 0.383},
              {1.0, 0.993, 0.906, 0.144}};
  }
  return {{0.0, 0.0, 0.0, 0.0}, {1.0, 1.0, 1.0, 1.0}};
}

}  // namespace

void fill_lookup_table(vtkLookupTable* lut, ColourMap map) {
  fill_lookup_table(lut, map, 0.5);
}

void fill_lookup_table(vtkLookupTable* lut, ColourMap map, double middle) {
  auto ctf = vtkSmartPointer<vtkColorTransferFunction>::New();
  ctf->SetColorSpaceToRGB();
  // A stop at t maps to t' piecewise linearly, 0.5 -> middle (the identity at 0.5).
  const double m = std::clamp(middle, 0.0, 1.0);
  auto moved = [m](double t) { return t <= 0.5 ? 2.0 * t * m : m + (t - 0.5) * 2.0 * (1.0 - m); };
  for (const ColourStop& s : stops_of(map)) ctf->AddRGBPoint(moved(s.t), s.r, s.g, s.b);
  constexpr int kEntries = 256;
  lut->SetNumberOfTableValues(kEntries);
  for (int k = 0; k < kEntries; ++k) {
    std::array<double, 3> rgb{};
    ctf->GetColor(static_cast<double>(k) / (kEntries - 1), rgb.data());
    lut->SetTableValue(k, rgb[0], rgb[1], rgb[2], 1.0);
  }
}

vtkSmartPointer<vtkLookupTable> make_lookup_table(ColourMap map, const ScalarRange& range) {
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetRange(range.min, range.max);
  fill_lookup_table(lut, map);
  return lut;  // no Build(): it would overwrite the table with its default hue ramp
}

}  // namespace telltale::viz::detail
