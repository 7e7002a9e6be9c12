// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/detail/trefftz.h"

#include <cmath>

#include "core/constants.h"

namespace telltale::aero {
namespace {

/// A trailing vortex of the Trefftz plane: an infinite line along U through `point`.
struct Trailer {
  Vec3 point;
  double gamma;
};

/// Velocity of infinite straight vortices along the unit vector U at p: the 2-D point
/// vortex g / (2 pi h) in the direction U x r, r the offset of p seen in the Trefftz plane
/// (Biot-Savart for an infinite line, Katz & Plotkin eq. 2.71). Evaluated in closed form,
/// not with long finite segments: the segment kernel's floor h >= 1e-6 |r0| would drop
/// the trailers within 1e-6 of the segment length, i.e. the narrow cosine-spaced tip
/// strips (validation B2: their loss made the span efficiency 1.02-1.03 instead of <= 1).
Vec3 trefftz_velocity(const std::vector<Trailer>& trailers, const Vec3& U, const Vec3& p) {
  Vec3 v = Vec3::Zero();
  for (const Trailer& t : trailers) {
    Vec3 r = p - t.point;
    r -= r.dot(U) * U;
    const double h2 = r.squaredNorm();
    if (h2 == 0.0 || t.gamma == 0.0) continue;  // a line's own axis: no self-induced velocity
    v += t.gamma / (2.0 * constants::kPi * h2) * U.cross(r);
  }
  return v;
}

}  // namespace

TrefftzLoads trefftz_loads(const std::vector<SurfaceLattice>& surfaces,
                           const std::vector<std::vector<double>>& te, const Vec3& U, double speed,
                           double rho, bool mirror) {
  // Trailing vortices from the shed points along U, strengths as the wake's streamwise
  // segments (Gamma_j - Gamma_{j-1}); the mirror image in the water plane z = 0 has the
  // opposite strength (U horizontal: the image line is again along U).
  std::vector<Trailer> T;
  for (size_t s = 0; s < surfaces.size(); ++s) {
    const auto& P = surfaces[s].shed_line;
    for (size_t k = 0; k < P.size(); ++k) {
      const double g = (k + 1 < P.size() ? te[s][k] : 0.0) - (k > 0 ? te[s][k - 1] : 0.0);
      T.push_back({P[k], g});
    }
  }
  if (mirror) {
    const size_t n = T.size();
    for (size_t k = 0; k < n; ++k)
      T.push_back({Vec3(T[k].point.x(), T[k].point.y(), -T[k].point.z()), -T[k].gamma});
  }
  TrefftzLoads out;
  out.induced_drag_N.assign(surfaces.size(), 0.0);
  out.lift_N.assign(surfaces.size(), 0.0);
  for (size_t s = 0; s < surfaces.size(); ++s) {
    const SurfaceLattice& L = surfaces[s];
    for (int j = 0; j < L.panels_j; ++j) {
      const Vec3 a = L.shed_line[size_t(j)], b = L.shed_line[size_t(j + 1)];
      Vec3 ds = b - a;
      ds -= ds.dot(U) * U;  // the strip seen in the Trefftz plane
      Vec3 n = L.normal[size_t(j * L.panels_i + L.panels_i - 1)];
      n -= n.dot(U) * U;
      if (ds.norm() == 0.0 || n.norm() == 0.0) continue;
      const Vec3 v = trefftz_velocity(T, U, 0.5 * (a + b));
      // Positive Gamma lifts to leeward (-n); the induced velocity along n is its downwash.
      out.induced_drag_N[s] += 0.5 * rho * te[s][size_t(j)] * v.dot(n.normalized()) * ds.norm();
      out.lift_N[s] -= rho * speed * te[s][size_t(j)] * ds.cross(U).dot(n.normalized());
    }
  }
  return out;
}

}  // namespace telltale::aero
