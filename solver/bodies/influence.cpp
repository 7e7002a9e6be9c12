// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodies/influence.h"

#include <cmath>

#include <Eigen/Geometry>

#include "core/constants.h"

namespace telltale::bodies {
namespace {

using constants::kPi;
constexpr double kInv4Pi = 1.0 / (4.0 * kPi);

Eigen::Vector3d to_local(const Panel& panel, const Vec3& x) {
  const Vec3 d = x - panel.centroid_gff_m;
  return {d.dot(panel.e1), d.dot(panel.e2), d.dot(panel.normal)};
}

Vec3 to_global(const Panel& panel, const Eigen::Vector3d& v) {
  return v.x() * panel.e1 + v.y() * panel.e2 + v.z() * panel.normal;
}

// Signed solid angle of the flat polygon seen from p, positive from the +n side
// (Van Oosterom & Strackee 1983, triangles (0,1,2), (0,2,3)). For the in-plane point
// inside the polygon the value is +-2 pi, decided by the caller.
double solid_angle(const Panel& panel, const Eigen::Vector3d& p) {
  double omega = 0.0;
  const Eigen::Vector3d a(panel.local_m[0].x() - p.x(), panel.local_m[0].y() - p.y(), -p.z());
  const double la = a.norm();
  for (int t = 0; t + 2 < panel.corners; ++t) {
    const auto& qb = panel.local_m[size_t(t + 1)];
    const auto& qc = panel.local_m[size_t(t + 2)];
    const Eigen::Vector3d b(qb.x() - p.x(), qb.y() - p.y(), -p.z());
    const Eigen::Vector3d c(qc.x() - p.x(), qc.y() - p.y(), -p.z());
    const double lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    omega -= 2.0 * std::atan2(num, den);  // num < 0 above a counter-clockwise triangle
  }
  return omega;
}

// Per edge k -> k+1: the line integral Q_k = int 1/r dl = ln((r_k + r_k1 + d)/(r_k + r_k1 - d)),
// the in-plane distance of p from the edge (positive on the polygon's side) and the
// outward in-plane edge normal.
struct EdgeTerms {
  double sum_delta_q = 0.0;        // sum delta_k Q_k
  Eigen::Vector2d sum_nu_q{0, 0};  // sum nu_k Q_k
};

EdgeTerms edge_terms(const Panel& panel, const Eigen::Vector3d& p) {
  EdgeTerms out;
  const int n = panel.corners;
  std::array<double, 4> r{};
  for (int k = 0; k < n; ++k) {
    const auto& q = panel.local_m[size_t(k)];
    r[size_t(k)] =
        std::sqrt((p.x() - q.x()) * (p.x() - q.x()) + (p.y() - q.y()) * (p.y() - q.y()) + p.z() * p.z());
  }
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    const Eigen::Vector2d e = panel.local_m[size_t(k1)] - panel.local_m[size_t(k)];
    const double d = e.norm();
    if (d <= 0.0) continue;
    const double s = r[size_t(k)] + r[size_t(k1)];
    if (s - d <= 1e-14 * d) continue;  // the point is on the edge: the log is singular
    const double q = std::log((s + d) / (s - d));
    const Eigen::Vector2d w(p.x() - panel.local_m[size_t(k)].x(), p.y() - panel.local_m[size_t(k)].y());
    out.sum_delta_q += (e.x() * w.y() - e.y() * w.x()) / d * q;
    out.sum_nu_q += Eigen::Vector2d(e.y(), -e.x()) / d * q;
  }
  return out;
}

// A vortex segment a -> b of unit circulation at p (Biot-Savart; 0 on the segment's line).
Eigen::Vector3d segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d r1 = p - a, r2 = p - b;
  const double l1 = r1.norm(), l2 = r2.norm();
  const double den = l1 * l2 * (l1 * l2 + r1.dot(r2));
  if (den <= 1e-24 * (l1 * l1 * l2 * l2 + 1e-300)) return Eigen::Vector3d::Zero();
  return r1.cross(r2) * ((l1 + l2) / den * kInv4Pi);
}

}  // namespace

PotentialInfluence potential_influence_exact(const Panel& panel, const Vec3& point, bool self_inside) {
  const Eigen::Vector3d p = self_inside ? Eigen::Vector3d::Zero() : to_local(panel, point);
  const double omega = self_inside ? -2.0 * kPi : solid_angle(panel, p);
  const EdgeTerms e = edge_terms(panel, p);
  // int 1/r dS = sum delta_k Q_k - z Omega (Hess & Smith 1967; Newman 1986 eq. 2.7)
  return {-kInv4Pi * (e.sum_delta_q - p.z() * omega), kInv4Pi * omega};
}

VelocityInfluence velocity_influence_exact(const Panel& panel, const Vec3& point) {
  const Eigen::Vector3d p = to_local(panel, point);
  const double omega = solid_angle(panel, p);
  const EdgeTerms e = edge_terms(panel, p);
  VelocityInfluence out;
  // grad of -(1/4 pi) int 1/r dS = (1/4 pi) int (P - Q)/r^3 dS: in-plane part by the
  // divergence theorem on the panel (sum nu_k Q_k), normal part the solid angle.
  out.source = to_global(panel, kInv4Pi * Eigen::Vector3d(e.sum_nu_q.x(), e.sum_nu_q.y(), omega));
  // A unit normal doublet is a vortex ring of circulation -1 round the counter-clockwise
  // corners (Katz & Plotkin §10.4.2 with this page's sign of mu).
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int k = 0; k < panel.corners; ++k) {
    const auto& a = panel.local_m[size_t(k)];
    const auto& b = panel.local_m[size_t((k + 1) % panel.corners)];
    v -= segment({a.x(), a.y(), 0.0}, {b.x(), b.y(), 0.0}, p);
  }
  out.doublet = to_global(panel, v);
  return out;
}

PotentialInfluence potential_influence(const Panel& panel, const Vec3& point, const InfluenceOptions& opt,
                                       bool self_inside) {
  const Vec3 d = point - panel.centroid_gff_m;
  const double r2 = d.squaredNorm();
  if (self_inside || r2 <= opt.far_ratio * opt.far_ratio * panel.diameter_m * panel.diameter_m)
    return potential_influence_exact(panel, point, self_inside);
  const double r = std::sqrt(r2);
  // point source and point dipole of the panel's area at its centroid
  return {-kInv4Pi * panel.area_m2 / r, kInv4Pi * panel.area_m2 * panel.normal.dot(d) / (r2 * r)};
}

VelocityInfluence velocity_influence(const Panel& panel, const Vec3& point, const InfluenceOptions& opt) {
  const Vec3 d = point - panel.centroid_gff_m;
  const double r2 = d.squaredNorm();
  if (r2 <= opt.far_ratio * opt.far_ratio * panel.diameter_m * panel.diameter_m)
    return velocity_influence_exact(panel, point);
  const double r = std::sqrt(r2), r3 = r2 * r;
  const double k = kInv4Pi * panel.area_m2;
  VelocityInfluence out;
  out.source = k * d / r3;
  out.doublet = k * (panel.normal / r3 - 3.0 * panel.normal.dot(d) * d / (r3 * r2));
  return out;
}

}  // namespace telltale::bodies
