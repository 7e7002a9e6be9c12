// SPDX-License-Identifier: GPL-3.0-or-later
#include "structure/newton.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <cmath>
#include <sstream>

namespace telltale::structure {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

double inf_norm(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

double max_node_norm(const Eigen::VectorXd& v) {
  double m = 0.0;
  for (Eigen::Index k = 0; k + 2 < v.size(); k += 3) m = std::max(m, v.segment<3>(k).norm());
  return m;
}

// Symmetric tangent: LDLT, accepted only with positive pivots; otherwise (follower stiffness,
// indefinite after the eq. 10 peak) SparseLU. Returns false if the matrix is singular.
bool solve_tangent(const SpMat& k, const Eigen::VectorXd& r, bool symmetric, Eigen::VectorXd& dx) {
  if (symmetric) {
    Eigen::SimplicialLDLT<SpMat> ldlt(k);
    if (ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0.0).all()) {
      dx = ldlt.solve(r);
      if (dx.allFinite()) return true;
    }
  }
  Eigen::SparseLU<SpMat> lu;
  lu.analyzePattern(k);
  lu.factorize(k);
  if (lu.info() != Eigen::Success) return false;
  dx = lu.solve(r);
  return dx.allFinite();
}

void apply(const Model& m, std::vector<Vec3>& x, const Eigen::VectorXd& dx, double s) {
  for (int k = 0; k < m.node_count(); ++k) {
    const int f = m.free_index[static_cast<size_t>(k)];
    if (f >= 0) x[static_cast<size_t>(k)] += s * dx.segment<3>(3 * f);
  }
}

}  // namespace

NewtonUpdate evaluate(const Model& m, const std::vector<Vec3>& x, const NodeLoads& loads, double lf) {
  Assembly a;
  AssemblyOptions o;
  o.tangent = false;
  o.load_factor = lf;
  assemble(m, x, loads, o, a);
  NewtonUpdate u;
  u.residual_before_N = inf_norm(free_residual(m, a));
  u.residual_after_N = u.residual_before_N;
  u.external_scale_N = max_node_norm(a.external_N);
  u.max_strain = a.max_strain;
  if (!std::isfinite(u.residual_before_N)) u.status = Termination::kNonFinite;
  return u;
}

NewtonUpdate newton_update(const Model& m, std::vector<Vec3>& x, const NodeLoads& loads, const SolveOptions& opt,
                           double lf, double damping) {
  NewtonUpdate u;
  Assembly a;
  AssemblyOptions o{true, opt.follower_stiffness, opt.slack_stiffness_fraction, lf};
  assemble(m, x, loads, o, a);
  const Eigen::VectorXd r = free_residual(m, a);
  u.residual_before_N = inf_norm(r);
  u.external_scale_N = max_node_norm(a.external_N);
  u.max_strain = a.max_strain;
  if (!std::isfinite(u.residual_before_N) || !a.external_N.allFinite()) {
    u.status = Termination::kNonFinite;
    u.message = "non-finite node force (check the loads: NaN or Inf pressure/traction)";
    return u;
  }
  SpMat k(3 * m.free_count, 3 * m.free_count);
  k.setFromTriplets(a.triplets.begin(), a.triplets.end());
  Eigen::VectorXd dx;
  const bool has_pressure = !loads.pressure_Pa.empty();
  if (!solve_tangent(k, r, !(opt.follower_stiffness && has_pressure), dx)) {
    u.status = Termination::kMechanism;
    u.message = "singular tangent stiffness: a node or region has no supporting cords (mechanism)";
    return u;
  }
  const double step = max_node_norm(dx);
  // An update a thousand times the sail's size only comes from a near-singular direction.
  if (step > 1e3 * m.size_m) {
    std::ostringstream os;
    os << "unbounded Newton update " << step << " m > 1000 x grid size " << m.size_m
       << " m: the sail or part of it is unsupported (mechanism)";
    u.status = Termination::kMechanism;
    u.message = os.str();
    return u;
  }
  double s = damping * (step > 0.0 ? std::min(1.0, opt.max_step_rel * m.size_m / step) : 1.0);
  // Backtracking on |R|_2: the Newton direction is a descent direction of |R|^2 for an exact
  // tangent, so halving finds a decrease unless the tangent is badly off.
  const double r0 = r.norm();
  double best_s = s, best_r = HUGE_VAL;
  std::vector<Vec3> trial;
  for (int ls = 0; ls < 8; ++ls, s *= 0.5) {
    trial = x;
    apply(m, trial, dx, s);
    Assembly at;
    assemble(m, trial, loads, AssemblyOptions{false, false, 0.0, lf}, at);
    const double rn = free_residual(m, at).norm();
    if (std::isfinite(rn) && rn < best_r) {
      best_r = rn;
      best_s = s;
    }
    if (rn < r0) break;
  }
  if (!std::isfinite(best_r)) {
    u.status = Termination::kNonFinite;
    u.message = "non-finite residual after the update; state kept at the last finite shape";
    return u;
  }
  apply(m, x, dx, best_s);
  u.step_scale = best_s;
  u.max_update_m = best_s * step;
  u.residual_after_N = evaluate(m, x, loads, lf).residual_before_N;
  return u;
}

void place_fixed_nodes(const Model& m, std::vector<Vec3>& x) {
  for (int k = 0; k < m.node_count(); ++k)
    if (m.is_fixed(k))
      x[static_cast<size_t>(k)] = m.mould.points_gff_m[static_cast<size_t>(k)] + m.prescribed_disp_gff_m[static_cast<size_t>(k)];
}

void apply_initial_shape(const Model& m, const NodeLoads& loads, std::vector<Vec3>& x) {
  x = m.mould.points_gff_m;
  place_fixed_nodes(m, x);
  const double amp = m.spec.initial_normal_displacement_m;
  if (amp <= 0.0 || m.free_count == 0) return;
  // Discrete Poisson problem L phi = 1 on free (unsprung) nodes, phi = 0 on supported ones:
  // the small-deflection shape of a uniformly tensioned membrane under uniform pressure.
  const auto& g = m.mould;
  std::vector<char> held(static_cast<size_t>(m.node_count()), 0);
  for (int k = 0; k < m.node_count(); ++k) held[static_cast<size_t>(k)] = m.is_fixed(k);
  for (const auto& s : m.springs) held[static_cast<size_t>(s.node)] = 1;
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < g.nj; ++j)
    for (int i = 0; i < g.ni; ++i) {
      const int k = j * g.ni + i;
      if (held[static_cast<size_t>(k)]) {
        t.emplace_back(k, k, 1.0);
        continue;
      }
      const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[0] >= g.ni || q[1] < 0 || q[1] >= g.nj) continue;  // free edge: Neumann
        t.emplace_back(k, k, 1.0);
        const int kq = q[1] * g.ni + q[0];
        if (!held[static_cast<size_t>(kq)]) t.emplace_back(k, kq, -1.0);
      }
    }
  SpMat lap(m.node_count(), m.node_count());
  lap.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd rhs(m.node_count());
  for (int k = 0; k < m.node_count(); ++k) rhs[k] = held[static_cast<size_t>(k)] ? 0.0 : 1.0;
  Eigen::SparseLU<SpMat> lu(lap);
  if (lu.info() != Eigen::Success) return;  // e.g. only springs: start from the mould
  const Eigen::VectorXd phi = lu.solve(rhs);
  const double pmax = phi.cwiseAbs().maxCoeff();
  if (!(pmax > 0.0) || !phi.allFinite()) return;
  // Sign: the way the load pushes, i.e. the sign of the work of the mould-state loads on phi n.
  Assembly a;
  assemble(m, x, loads, AssemblyOptions{false, false, 0.0, 1.0}, a);
  double work = 0.0;
  for (int k = 0; k < m.node_count(); ++k) work += phi[k] * a.external_N.segment<3>(3 * k).dot(m.mould_normal[static_cast<size_t>(k)]);
  const double sign = work < 0.0 ? -1.0 : 1.0;
  for (int k = 0; k < m.node_count(); ++k)
    if (!m.is_fixed(k)) x[static_cast<size_t>(k)] += sign * amp * phi[k] / pmax * m.mould_normal[static_cast<size_t>(k)];
}

}  // namespace telltale::structure
