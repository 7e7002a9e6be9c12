// SPDX-License-Identifier: GPL-3.0-or-later
#include "coupling/metrics.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/constants.h"
#include "core/validation.h"
#include "geometry/section_theory.h"

namespace telltale::coupling {

RelaxationEffect relaxation_effect(const RunSummary& s) {
  RelaxationEffect e;
  e.reference_step = s.relaxation_start_step - 1;
  if (s.relaxation_start_step < 2 || static_cast<int>(s.history.size()) < s.relaxation_start_step)
    throw std::invalid_argument("relaxation_effect: the history does not reach the relaxation start step");
  const StepRecord& before = s.history[static_cast<size_t>(e.reference_step - 1)];
  const StepRecord& after = s.history.back();
  e.final_step = after.step;
  e.thrust_before_N = before.total.thrust_N;
  e.thrust_after_N = after.total.thrust_N;
  e.side_before_N = before.total.side_force_N;
  e.side_after_N = after.total.side_force_N;
  e.thrust_change_percent = 100.0 * (e.thrust_after_N - e.thrust_before_N) / e.thrust_before_N;
  e.side_change_percent = 100.0 * (e.side_after_N - e.side_before_N) / e.side_before_N;
  if (s.converged_step > 0)
    e.steps_to_converge_after_relaxation = s.converged_step - s.relaxation_start_step + 1;
  const StepRecord& first = s.history[static_cast<size_t>(s.relaxation_start_step - 1)];
  e.strain_first_relaxation_step = first.max_strain;
  for (size_t k = static_cast<size_t>(s.relaxation_start_step - 1); k < s.history.size(); ++k)
    e.strain_peak = std::max(e.strain_peak, s.history[k].max_strain);
  e.strain_final = after.max_strain;
  e.strain_overshoot_percent =
      e.strain_final > 0 ? 100.0 * (e.strain_peak - e.strain_final) / e.strain_final : 0.0;
  return e;
}

CircleFit fit_circle(const std::vector<Vec3>& pts) {
  if (pts.size() < 3) throw std::invalid_argument("fit_circle: at least 3 points are needed");
  Vec3 c = Vec3::Zero();
  for (const auto& p : pts) c += p;
  c /= static_cast<double>(pts.size());
  Eigen::MatrixXd A(static_cast<Eigen::Index>(pts.size()), 3);
  for (size_t k = 0; k < pts.size(); ++k) A.row(static_cast<Eigen::Index>(k)) = (pts[k] - c).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinV);
  const Vec3 e1 = svd.matrixV().col(0), e2 = svd.matrixV().col(1);
  // Kasa: x^2 + y^2 + D x + E y + F = 0, linear least squares.
  Eigen::MatrixXd M(static_cast<Eigen::Index>(pts.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(pts.size()));
  std::vector<Eigen::Vector2d> q(pts.size());
  for (size_t k = 0; k < pts.size(); ++k) {
    q[k] = Eigen::Vector2d((pts[k] - c).dot(e1), (pts[k] - c).dot(e2));
    M.row(static_cast<Eigen::Index>(k)) << q[k].x(), q[k].y(), 1.0;
    b(static_cast<Eigen::Index>(k)) = -q[k].squaredNorm();
  }
  const Eigen::Vector3d s = M.colPivHouseholderQr().solve(b);
  Eigen::Vector2d m(-s(0) / 2, -s(1) / 2);
  double r = std::sqrt(std::max(0.0, m.squaredNorm() - s(2)));
  // Gauss-Newton on the geometric residuals |q - m| - r.
  for (int it = 0; it < 20; ++it) {
    Eigen::MatrixXd J(static_cast<Eigen::Index>(q.size()), 3);
    Eigen::VectorXd res(static_cast<Eigen::Index>(q.size()));
    for (size_t k = 0; k < q.size(); ++k) {
      const Eigen::Vector2d d = q[k] - m;
      const double n = std::max(d.norm(), 1e-300);
      res(static_cast<Eigen::Index>(k)) = n - r;
      J.row(static_cast<Eigen::Index>(k)) << -d.x() / n, -d.y() / n, -1.0;
    }
    const Eigen::Vector3d step = J.colPivHouseholderQr().solve(-res);
    m += step.head<2>();
    r += step(2);
    if (step.norm() < 1e-14 * (1.0 + r)) break;
  }
  CircleFit f;
  f.centre_gff_m = c + m.x() * e1 + m.y() * e2;
  f.radius_m = r;
  double ss = 0;
  for (const auto& p : q) {
    const double d = std::abs((p - m).norm() - r);
    ss += d * d;
    f.max_residual_m = std::max(f.max_residual_m, d);
  }
  f.rms_residual_m = std::sqrt(ss / static_cast<double>(q.size()));
  return f;
}

namespace {

struct RowReading {
  double chord_m = 0.0;
  double alpha_minus_l0_deg = 0.0;
};

RowReading read_row(const StructuredGrid& g, int j, const std::function<Vec3(double)>& wind) {
  std::vector<Vec3> row;
  for (int i = 0; i < g.ni; ++i) row.push_back(g.at(i, j));
  const double alpha_l0 = geometry::thin_aerofoil_zero_lift_angle_deg(row);
  const Vec3 chord_vec = row.back() - row.front();
  // The camber side: the offset of the farthest point from the chord line.
  const Vec3 e = chord_vec.normalized();
  Vec3 side = Vec3::Zero();
  for (const Vec3& p : row) {
    const Vec3 r = p - row.front();
    const Vec3 d = r - r.dot(e) * e;
    if (d.norm() > side.norm()) side = d;
  }
  const Vec3 mid = 0.5 * (row.front() + row.back());
  const Vec3 u = wind(mid.z());
  const Vec3 eh(chord_vec.x(), chord_vec.y(), 0.0), nh(side.x(), side.y(), 0.0), uh(u.x(), u.y(), 0.0);
  if (eh.norm() <= 0.0 || nh.norm() <= 0.0 || uh.norm() <= 0.0)
    throw ValidationError(
        {"strip theory: row " + std::to_string(j) +
         " has no horizontal chord, camber side or apparent wind, violated constraint: all three "
         "non-zero"});
  const double alpha = std::atan2(uh.dot(nh.normalized()), uh.dot(eh.normalized())) / constants::kDegToRad;
  return {chord_vec.norm(), alpha - alpha_l0};
}

}  // namespace

StripTheoryChange strip_theory_lift_change(const StructuredGrid& before, const StructuredGrid& after,
                                           const std::function<Vec3(double z_m)>& wind) {
  if (before.ni != after.ni || before.nj != after.nj || before.nj < 2)
    throw ValidationError({"strip theory: grids " + std::to_string(before.ni) + " x " +
                           std::to_string(before.nj) + " and " + std::to_string(after.ni) + " x " +
                           std::to_string(after.nj) +
                           ", violated constraint: the same sizes, at least 2 rows"});
  StripTheoryChange out;
  double lift_before = 0.0, lift_after = 0.0;
  for (int j = 0; j < before.nj; ++j) {
    // Height share of row j: half the luff distance to each neighbouring row.
    const Vec3 lo = before.at(0, std::max(j - 1, 0)), hi = before.at(0, std::min(j + 1, before.nj - 1));
    const double share = 0.5 * (hi - lo).norm();
    const RowReading b = read_row(before, j, wind), a = read_row(after, j, wind);
    out.alpha_minus_alpha_l0_before_deg.push_back(b.alpha_minus_l0_deg);
    out.alpha_minus_alpha_l0_after_deg.push_back(a.alpha_minus_l0_deg);
    lift_before += share * b.chord_m * b.alpha_minus_l0_deg;
    lift_after += share * a.chord_m * a.alpha_minus_l0_deg;
  }
  out.lift_change_rel = lift_after / lift_before - 1.0;
  return out;
}

}  // namespace telltale::coupling
