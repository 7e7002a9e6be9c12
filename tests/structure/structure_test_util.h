// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the structure tests: flat and cambered moulds, circle fit, exact arcs.
#pragma once
#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <vector>

#include "structure/membrane.h"

namespace telltale::structure::testing {

/// Flat rectangular mould in the GFF x-y plane, chord along x (u), span along y (v); its
/// +normal (dP/di x dP/dj) is +z.
inline StructuredGrid flat_mould(int intervals_u, int intervals_v, double chord_m, double span_m) {
  StructuredGrid g(intervals_u + 1, intervals_v + 1);
  for (int j = 0; j <= intervals_v; ++j)
    for (int i = 0; i <= intervals_u; ++i)
      g.at(i, j) = Vec3(chord_m * i / intervals_u, span_m * j / intervals_v, 0.0);
  return g;
}

/// Circle through points (x, z) by the algebraic (Kasa) least-squares fit: exact when the
/// points lie on a circle. Returns the radius; centre in (xc, zc).
inline double fit_circle_xz(const std::vector<Vec3>& pts, double* xc = nullptr, double* zc = nullptr) {
  Eigen::MatrixXd a(pts.size(), 3);
  Eigen::VectorXd b(pts.size());
  for (size_t k = 0; k < pts.size(); ++k) {
    a(static_cast<Eigen::Index>(k), 0) = pts[k].x();
    a(static_cast<Eigen::Index>(k), 1) = pts[k].z();
    a(static_cast<Eigen::Index>(k), 2) = 1.0;
    b(static_cast<Eigen::Index>(k)) = pts[k].squaredNorm() - pts[k].y() * pts[k].y();
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  const double x0 = 0.5 * c(0), z0 = 0.5 * c(1);
  if (xc) *xc = x0;
  if (zc) *zc = z0;
  return std::sqrt(c(2) + x0 * x0 + z0 * z0);
}

/// Row j of a grid as a point list.
inline std::vector<Vec3> row_points(const StructuredGrid& g, int j) {
  std::vector<Vec3> p;
  for (int i = 0; i < g.ni; ++i) p.push_back(g.at(i, j));
  return p;
}

/// Mean u-cord tension per metre of width along row j (each cord's tension / its tributary
/// width); valid for a flat mould of uniform spacing.
inline double row_tension_per_width(const Result& r, const StructuredGrid& mould, int j, double width_m) {
  double sum = 0.0;
  const int n = mould.ni - 1;
  for (int i = 0; i < n; ++i) sum += r.cords[static_cast<size_t>(j * n + i)].tension_N;
  return sum / n / width_m;
}

/// Exact equilibrium of a string of n equal straight cords between supports `chord` apart,
/// strength S per width, Poisson ratio pr (paper eq. 10), each node loaded by p x its two
/// half-cords along the bisector: the nodes lie on a circle and T = p R exactly
/// (validation A2 note). Solves T(eps(R)) = p R for R by bisection; returns R, sets T and sag.
inline double exact_polygon_radius(int n, double chord, double s_per_w, double pr, double p, double* t_out,
                                   double* sag_out = nullptr) {
  // Unknown: the half angle th subtended by the whole string (past pi/2 = deeper than a
  // semicircle). R = chord / (2 sin th); each cord 2 R sin(th / n).
  auto state = [&](double th, double* r, double* t, double* sag) {
    const double rad = chord / (2.0 * std::sin(th));
    const double eps = n * 2.0 * rad * std::sin(th / n) / chord - 1.0;
    const double tension = s_per_w * (1.0 - pr * eps) * eps;
    if (r) *r = rad;
    if (t) *t = tension;
    if (sag) *sag = rad * (1.0 - std::cos(th));
    return tension - p * rad;
  };
  // First root from the flat side (the mismatch is negative for a nearly flat string).
  const int steps = 4000;
  double lo = 1e-6, hi = lo;
  for (int k = 1; k <= steps; ++k) {
    hi = 1e-6 + (3.14159265358979 - 2e-6) * k / steps;
    if (state(hi, nullptr, nullptr, nullptr) > 0.0) break;
    lo = hi;
  }
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (state(mid, nullptr, nullptr, nullptr) > 0.0 ? hi : lo) = mid;
  }
  double r = 0.0;
  state(0.5 * (lo + hi), &r, t_out, sag_out);
  return r;
}

}  // namespace telltale::structure::testing
