// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/mesh.h"

#include <cmath>
#include <string>

#include "core/validation.h"

namespace telltale::geometry {
namespace {

constexpr int kMaxPanels = 2000;

void check_count(Validator& v, const std::string& field, int n) {
  v.require(n >= 1 && n <= kMaxPanels, field + " = " + std::to_string(n) + ", violated constraint: 1 <= " +
                                           field + " <= " + std::to_string(kMaxPanels));
}

}  // namespace

GridParameters mesh_parameters(int n_chord_panels, int n_span_panels, Spacing chord, Spacing span) {
  Validator val;
  check_count(val, "n_chord_panels", n_chord_panels);
  check_count(val, "n_span_panels", n_span_panels);
  val.throw_if_any();
  return {spacing_values(n_chord_panels, chord), spacing_values(n_span_panels, span)};
}

StructuredGrid mesh(const MouldSurface& surface, int n_chord_panels, int n_span_panels, Spacing chord,
                    Spacing span) {
  const GridParameters p = mesh_parameters(n_chord_panels, n_span_panels, chord, span);
  StructuredGrid g(n_chord_panels + 1, n_span_panels + 1);
  for (int j = 0; j < g.nj; ++j)
    for (int i = 0; i < g.ni; ++i)
      g.at(i, j) = surface.point(p.u[static_cast<size_t>(i)], p.v[static_cast<size_t>(j)]);
  return g;
}

}  // namespace telltale::geometry
