// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/detail/linear_solver.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "aero/detail/gmres.h"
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
  info.iterations =
      detail::gmres_cycle([&](const Eigen::VectorXd& v) { return product(A_, lu_.solve(v, cp), cp); },
                          [&](const Eigen::VectorXd& v) { return lu_.solve(v, cp); }, r, beta, bn,
                          opt.gmres_tolerance, m, "aero GMRES iterations", x);
  info.relative_residual = (b - product(A_, x, cp)).norm() / bn;
  return info.relative_residual <= 10.0 * opt.gmres_tolerance;
}

}  // namespace telltale::aero
