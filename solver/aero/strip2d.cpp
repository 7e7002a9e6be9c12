// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/strip2d.h"

#include <Eigen/LU>
#include <cmath>
#include <string>

#include "aero/detail/lattice.h"
#include "core/constants.h"
#include "core/validation.h"

namespace telltale::aero {
namespace {

using Vec2 = Eigen::Vector2d;

/// Velocity at p of a 2-D point vortex at q with unit counter-clockwise circulation.
Vec2 vortex_velocity(const Vec2& p, const Vec2& q) {
  const Vec2 r = p - q;
  const double r2 = r.squaredNorm();
  if (r2 == 0.0) return Vec2::Zero();  // self term: no self-induced velocity
  return Vec2(-r.y(), r.x()) / (2.0 * constants::kPi * r2);
}

Vec2 xy(const Vec3& v) {
  return Vec2(v.x(), v.y());
}

}  // namespace

Strip2dResult solve_strip_2d(const std::vector<Vec2>& line, double alpha_deg, LatticeLayout layout) {
  Validator v;
  v.require(line.size() >= 2,
            "camber_line: size = " + std::to_string(line.size()) + ", violated constraint: size >= 2");
  v.throw_if_any();
  const Vec2 chord_vec = line.back() - line.front();
  const double c = chord_vec.norm();
  v.positive("camber_line chord", c, " m");
  v.in_range("alpha_deg", alpha_deg, -90.0, 90.0, " deg");
  v.throw_if_any();

  const int n = static_cast<int>(line.size()) - 1;
  const LayoutRule rule = layout_rule(layout);
  std::vector<Vec3> line3(line.size());
  for (size_t k = 0; k < line.size(); ++k) line3[k] = Vec3(line[k].x(), line[k].y(), 0.0);
  const std::vector<Vec3> edges = ring_edges(line3, rule);  // edge n is cancelled by the wake

  const double theta = std::atan2(chord_vec.y(), chord_vec.x()) + alpha_deg * constants::kDegToRad;
  const Vec2 U(std::cos(theta), std::sin(theta));  // unit onset flow
  std::vector<Vec2> vort(static_cast<size_t>(n)), col(static_cast<size_t>(n)), nrm(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const auto u = static_cast<size_t>(k);
    vort[u] = xy(edges[u]);
    const double sc = static_cast<double>(k) + rule.collocation_fraction;
    const Vec2 t = xy(line_tangent(line3, sc));
    col[u] = xy(line_point(line3, sc));
    nrm[u] = Vec2(-t.y(), t.x()).normalized();
  }
  // Neumann condition at every collocation point: (U + sum g_k v_k) . n = 0.
  Eigen::MatrixXd A(n, n);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k)
      A(i, k) = vortex_velocity(col[size_t(i)], vort[size_t(k)]).dot(nrm[size_t(i)]);
    b(i) = -U.dot(nrm[size_t(i)]);
  }
  const Eigen::VectorXd g = A.partialPivLu().solve(b);

  // Kutta-Joukowski on every vortex with the velocity of all the others (paper eq. 8):
  // F = rho V x (g z); rho = 1, U = 1, q = 1/2.
  Strip2dResult res;
  Vec2 F = Vec2::Zero();
  double Mz = 0.0;
  const Vec2 le = line.front();
  for (int i = 0; i < n; ++i) {
    Vec2 V = U;
    for (int k = 0; k < n; ++k) V += g(k) * vortex_velocity(vort[size_t(i)], vort[size_t(k)]);
    const Vec2 f = g(i) * Vec2(V.y(), -V.x());
    F += f;
    const Vec2 r = vort[size_t(i)] - le;
    Mz += r.x() * f.y() - r.y() * f.x();
    res.vortex_x_over_c.push_back((vort[size_t(i)] - le).dot(chord_vec) / (c * c));
    res.vortex_strength.push_back(g(i) / c);
  }
  const double q = 0.5;
  const Vec2 lift_dir(-U.y(), U.x());
  res.Cl = F.dot(lift_dir) / (q * c);
  res.Cd = F.dot(U) / (q * c);
  res.Cm_le = -Mz / (q * c * c);  // counter-clockwise M_z is nose-down (LE at the left)

  for (int i = 0; i < n; ++i) {
    Vec2 V = U;
    for (int k = 0; k < n; ++k) V += g(k) * vortex_velocity(col[size_t(i)], vort[size_t(k)]);
    const Vec2 t = (line[size_t(i) + 1] - line[size_t(i)]);
    const double ds = t.norm();
    const double g_next = i + 1 < n ? g(i + 1) : 0.0;       // the steady wake cancels edge n
    const double sheet_cw = -(g(i) + g_next) / (2.0 * ds);  // clockwise sheet strength
    const double vt = V.dot(t / ds);
    res.collocation_x_over_c.push_back((col[size_t(i)] - le).dot(chord_vec) / (c * c));
    res.loading_cp.push_back(2.0 * vt * sheet_cw);  // (V_u^2 - V_l^2) / U^2
  }
  return res;
}

}  // namespace telltale::aero
