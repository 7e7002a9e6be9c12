// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/trefftz.h"

#include <cmath>

#include "aero/biot_savart.h"

namespace telltale::aero {

TrefftzLoads trefftz_loads(const std::vector<SailLattice>& sails, const std::vector<std::vector<double>>& te,
                           const Vec3& U, double speed, double rho, bool mirror) {
  // Trailing vortices: long straight lines from the shed points along U, strengths as the
  // wake's streamwise segments (Gamma_j - Gamma_{j-1}); evaluated half-way along, where
  // they are two-dimensional to ~(span / length)^2.
  double span = 0.0;
  for (const SailLattice& L : sails) span = std::max(span, (L.shed_line.back() - L.shed_line.front()).norm());
  const double length = 1e4 * std::max(span, 1e-3);
  SegmentSet T;
  for (size_t s = 0; s < sails.size(); ++s) {
    const auto& P = sails[s].shed_line;
    for (size_t k = 0; k < P.size(); ++k) {
      const double g = (k + 1 < P.size() ? te[s][k] : 0.0) - (k > 0 ? te[s][k - 1] : 0.0);
      T.add(P[k], P[k] + length * U, g, 0.0, CoreModel::kSingular);
    }
  }
  if (mirror) T.append_mirror_images(T.size());
  TrefftzLoads out;
  out.induced_drag_N.assign(sails.size(), 0.0);
  out.lift_N.assign(sails.size(), 0.0);
  for (size_t s = 0; s < sails.size(); ++s) {
    const SailLattice& L = sails[s];
    for (int j = 0; j < L.panels_j; ++j) {
      const Vec3 a = L.shed_line[size_t(j)], b = L.shed_line[size_t(j + 1)];
      Vec3 ds = b - a;
      ds -= ds.dot(U) * U;  // the strip seen in the Trefftz plane
      Vec3 n = L.normal[size_t(j * L.panels_i + L.panels_i - 1)];
      n -= n.dot(U) * U;
      if (ds.norm() == 0.0 || n.norm() == 0.0) continue;
      const Vec3 v = induced_velocity(T, CoreModel::kSingular, 0.5 * (a + b) + 0.5 * length * U);
      // Positive Gamma lifts to leeward (-n); the induced velocity along n is its downwash.
      out.induced_drag_N[s] += 0.5 * rho * te[s][size_t(j)] * v.dot(n.normalized()) * ds.norm();
      out.lift_N[s] -= rho * speed * te[s][size_t(j)] * ds.cross(U).dot(n.normalized());
    }
  }
  return out;
}

}  // namespace telltale::aero
