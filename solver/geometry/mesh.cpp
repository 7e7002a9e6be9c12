// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/mesh.h"

#include <cmath>
#include <string>

#include "core/constants.h"
#include "core/validation.h"

namespace telltale::geometry {
namespace {

constexpr int kMaxPanels = 2000;

void check_count(Validator& v, const std::string& field, int n) {
  v.require(n >= 1 && n <= kMaxPanels, field + " = " + std::to_string(n) + ", violated constraint: 1 <= " +
                                           field + " <= " + std::to_string(kMaxPanels));
}

}  // namespace

std::vector<double> spacing_values(int n, Spacing spacing) {
  Validator val;
  check_count(val, "n_panels", n);
  val.throw_if_any();
  std::vector<double> t(static_cast<size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    switch (spacing) {
      case Spacing::kEqual:
        t[k] = s;
        break;
      case Spacing::kFullCosine:
        t[k] = 0.5 * (1.0 - std::cos(constants::kPi * s));
        break;
      case Spacing::kHalfCosine:
        t[k] = 1.0 - std::cos(0.5 * constants::kPi * s);
        break;
    }
  }
  t.front() = 0.0;  // exact ends whatever the round-off of cos
  t.back() = 1.0;
  return t;
}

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
