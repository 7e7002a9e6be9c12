// SPDX-License-Identifier: GPL-3.0-or-later
#include "coupling/memory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "aero/options.h"

namespace telltale::coupling {
namespace {

constexpr double kDouble = sizeof(double);

}  // namespace

MemoryEstimate estimate_memory(const Case& c) {
  MemoryEstimate e;
  double wake_vertices = 0.0, nodes = 0.0, fill = 0.0, blocks = 0.0;
  for (const SailCase& s : c.sails) {
    e.aero_unknowns += s.aero_chord_panels * s.aero_span_panels;
    // One row of span + 1 wake vertices shed per step, each with about two segments of
    // 12 doubles (ends, strength, core) in the Biot-Savart sets, and the mirror image.
    wake_vertices += (s.aero_span_panels + 1.0) * (c.coupling.max_steps + 1.0);
    const double ni = s.structure_grid.intervals_u + 1.0, nj = s.structure_grid.intervals_v + 1.0;
    nodes += ni * nj;
    // The sparse LU of the 3-dof tangent: a band of about 3 min(ni, nj) + 3 on each side of
    // the diagonal for each of the 3 ni nj unknowns (a 2-D grid's fill), values and indices.
    fill += 3.0 * ni * nj * 2.0 * (3.0 * std::min(ni, nj) + 3.0) * (kDouble + 4.0);
    // The matrix-free preconditioner's blocks of whole strips (aero/matrix_free.cpp): each an
    // LU of size^2 doubles and its pivots.
    const int strips = aero::matrix_free_block_strips(s.aero_chord_panels);
    for (int j = 0; j < s.aero_span_panels; j += strips) {
      const double size = std::min(strips, s.aero_span_panels - j) * double(s.aero_chord_panels);
      blocks += kDouble * size * size + 4.0 * size;
    }
  }
  const double n = e.aero_unknowns;
  e.matrix_free = aero::uses_matrix_free(c.aero, e.aero_unknowns, c.mast.has_value() || c.hull.has_value());
  e.influence_matrix_B = e.matrix_free ? 0.0 : kDouble * n * n;
  e.factorisation_B = e.matrix_free ? blocks : kDouble * n * n;
  e.gmres_B = kDouble * n * (c.aero.gmres_max_iterations + 1);
  e.wakes_B = wake_vertices * 2.0 * 2.0 * 12.0 * kDouble;
  // Nodes and about 4 cords each (a few dozen doubles), the tangent's triplets (81 per node).
  e.structure_B = nodes * (4.0 * 24.0 + 81.0 * 16.0) + fill;
  if (c.kind == AnalysisKind::kStructureOnly) {
    e.aero_unknowns = 0;
    e.matrix_free = false;
    e.influence_matrix_B = e.factorisation_B = e.gmres_B = e.wakes_B = 0.0;
  }
  return e;
}

double available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  for (std::string key; in >> key;) {
    double kb = 0.0;
    std::string unit;
    in >> kb >> unit;
    if (key == "MemAvailable:") return kb * 1024.0;
  }
  return 0.0;
}

std::string format_bytes(double b) {
  char buf[32];
  if (b >= 1e9)
    std::snprintf(buf, sizeof buf, "%.1f GB", b / 1e9);
  else
    std::snprintf(buf, sizeof buf, "%.0f MB", std::ceil(b / 1e6));
  return buf;
}

void check_memory(const Case& c, double budget_B, const std::string& budget_name) {
  const bool from_machine = !(budget_B > 0.0);
  const double limit = from_machine ? available_memory_bytes() : budget_B;
  if (!(limit > 0.0)) return;  // unknown: nothing to check against
  const MemoryEstimate e = estimate_memory(c);
  if (e.total_B() <= limit) return;
  // The largest k x k aero grid per sail that fits, by the same estimate (dense or matrix-free
  // as the solver would choose for that grid).
  int k = 0;
  if (c.kind != AnalysisKind::kStructureOnly) {
    Case g = c;
    for (int m = 1; m <= 200; ++m) {
      for (SailCase& s : g.sails) s.aero_chord_panels = s.aero_span_panels = m;
      if (estimate_memory(g).total_B() <= limit) k = m;
    }
  }
  std::ostringstream os;
  os << "memory: the case needs an estimated " << format_bytes(e.total_B());
  if (e.matrix_free)
    os << " (aero matrix-free, above aero.matrix_free_above_unknowns = " << c.aero.matrix_free_above_unknowns
       << ": its block preconditioner's LU " << format_bytes(e.factorisation_B);
  else
    os << " (aero influence matrix " << format_bytes(e.influence_matrix_B) << " and its LU "
       << format_bytes(e.factorisation_B);
  os << " for " << e.aero_unknowns << " panels, structure " << format_bytes(e.structure_B) << ", wakes "
     << format_bytes(e.wakes_B) << "), violated constraint: estimate <= " << format_bytes(limit)
     << (from_machine ? std::string(" (MemAvailable of this machine)") : " (" + budget_name + ")");
  if (c.kind == AnalysisKind::kStructureOnly || k == 0)
    os << "; no aero grid fits: reduce the structures grid";
  else
    os << "; the largest grid that fits: " << k << " x " << k << " aero panels per sail (" << c.sails.size()
       << (c.sails.size() == 1 ? " sail)" : " sails)");
  throw ValidationError({os.str()});
}

}  // namespace telltale::coupling
