// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/detail/linear_solver.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/run.h"

namespace telltale::aero {

namespace {

// A x and LU solves at 40,000 unknowns are 1.6e9 multiply-adds each: the token is read
// inside them (bodies/checked_product.h; the arithmetic is Eigen's, bit for bit).
bodies::Checkpoints checkpoints(const char* where) {
  bodies::Checkpoints cp;
  cp.checkpoint = [where] { throw_if_cancelled(where); };
  return cp;
}

Eigen::VectorXd product(const Eigen::MatrixXd& A, const Eigen::VectorXd& x, const bodies::Checkpoints& cp) {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(A.rows());
  bodies::add_product(y, A, x, cp);
  return y;
}

}  // namespace

void LinearSolver::set_matrix(Eigen::MatrixXd A) {
  A_ = std::move(A);
  lu_current_ = false;
}

void LinearSolver::factorise(int threads) {
  // Eigen's GEMM threads are OpenMP threads: inside an enclosing parallel region (a sweep
  // running one case per thread) the LU stays on its own thread instead of nesting a team.
  Eigen::setNbThreads(omp_in_parallel() ? 1 : std::max(threads, 0));  // 0: the OpenMP default
  lu_valid_ = lu_current_ = false;                                    // a cancelled factorisation leaves none
  lu_.compute(A_);
  lu_valid_ = true;
  lu_current_ = true;
}

Eigen::VectorXd LinearSolver::solve(const Eigen::VectorXd& b, const Eigen::VectorXd& x0, const Options& opt,
                                    SolveInfo& info) {
  info = SolveInfo{};
  if (!lu_current_) {
    const bool try_gmres =
        lu_valid_ && x0.size() == b.size() &&
        (opt.linear_solver == LinearSolverPolicy::kGmresOnly ||
         (opt.linear_solver == LinearSolverPolicy::kAuto && A_.rows() > opt.gmres_threshold_unknowns));
    if (try_gmres) {
      Eigen::VectorXd x = x0;
      if (gmres(b, x, opt, info)) return x;
    }
    factorise(opt.threads);  // no factorisation yet, policy, or GMRES stalled
    info.refactorised = true;
  }
  const bodies::Checkpoints cp = checkpoints("aero dense LU solve");
  Eigen::VectorXd x = lu_.solve(b, cp);
  const double bn = b.norm();
  info.relative_residual = bn > 0.0 ? (product(A_, x, cp) - b).norm() / bn : 0.0;
  return x;
}

// Right-preconditioned GMRES (Saad, Iterative Methods for Sparse Linear Systems, alg. 9.5)
// with M^-1 = the LU of a previous geometry: for small shape changes a handful of
// iterations. Returns false if the tolerance was not reached.
bool LinearSolver::gmres(const Eigen::VectorXd& b, Eigen::VectorXd& x, const Options& opt,
                         SolveInfo& info) const {
  const int m = opt.gmres_max_iterations;
  const double bn = b.norm();
  if (bn == 0.0) {
    x.setZero();
    return true;
  }
  const bodies::Checkpoints cp = checkpoints("aero GMRES iterations");
  Eigen::VectorXd r = b - product(A_, x, cp);
  double beta = r.norm();
  if (beta / bn <= opt.gmres_tolerance) {
    info.relative_residual = beta / bn;
    return true;
  }
  const Eigen::Index n = b.size();
  Eigen::MatrixXd V(n, m + 1), H = Eigen::MatrixXd::Zero(m + 1, m);
  std::vector<double> cs(static_cast<size_t>(m)), sn(static_cast<size_t>(m));
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m + 1);
  V.col(0) = r / beta;
  g(0) = beta;
  int k = 0;
  for (; k < m; ++k) {
    throw_if_cancelled("aero GMRES iterations");
    Eigen::VectorXd w = product(A_, lu_.solve(V.col(k), cp), cp);
    for (int i = 0; i <= k; ++i) {  // modified Gram-Schmidt
      H(i, k) = w.dot(V.col(i));
      w -= H(i, k) * V.col(i);
    }
    H(k + 1, k) = w.norm();
    if (H(k + 1, k) > 0.0) V.col(k + 1) = w / H(k + 1, k);
    for (int i = 0; i < k; ++i) {  // previous Givens rotations
      const double t = cs[size_t(i)] * H(i, k) + sn[size_t(i)] * H(i + 1, k);
      H(i + 1, k) = -sn[size_t(i)] * H(i, k) + cs[size_t(i)] * H(i + 1, k);
      H(i, k) = t;
    }
    const double d = std::hypot(H(k, k), H(k + 1, k));
    cs[size_t(k)] = H(k, k) / d;
    sn[size_t(k)] = H(k + 1, k) / d;
    H(k, k) = d;
    H(k + 1, k) = 0.0;
    g(k + 1) = -sn[size_t(k)] * g(k);
    g(k) = cs[size_t(k)] * g(k);
    info.iterations = k + 1;
    if (std::abs(g(k + 1)) / bn <= opt.gmres_tolerance) {
      ++k;
      break;
    }
  }
  const Eigen::VectorXd y = H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
  x += lu_.solve(V.leftCols(k) * y, cp);
  info.relative_residual = (b - product(A_, x, cp)).norm() / bn;
  return info.relative_residual <= 10.0 * opt.gmres_tolerance;
}

}  // namespace telltale::aero
