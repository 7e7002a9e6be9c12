// SPDX-License-Identifier: GPL-3.0-or-later
// One cycle of right-preconditioned GMRES, shared by the dense system's solve (the LU of a
// previous geometry as M^-1, aero/linear_solver.cpp) and the matrix-free one (the blocks'
// LUs, aero/matrix_free.cpp).
#pragma once
#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "core/run.h"

namespace telltale::aero::detail {

/// From x with its residual r = b - A x (beta = |r| > 0, bn = |b|): at most m products
/// apply_am(v) = A M^-1 v (Saad, Iterative Methods for Sparse Linear Systems, alg. 9.5:
/// modified Gram-Schmidt, Givens rotations), ending when the rotations' residual estimate
/// |g_{k+1}| / bn <= tol or the Krylov space is exhausted; then x += precondition(V y).
/// Returns the products made. `cancel_what` names the loop when a run is cancelled in it.
template <class ApplyAM, class Precondition>
int gmres_cycle(const ApplyAM& apply_am, const Precondition& precondition, const Eigen::VectorXd& r,
                double beta, double bn, double tol, int m, const char* cancel_what, Eigen::VectorXd& x) {
  const Eigen::Index n = r.size();
  Eigen::MatrixXd V(n, m + 1), H = Eigen::MatrixXd::Zero(m + 1, m);
  std::vector<double> cs(static_cast<size_t>(m)), sn(static_cast<size_t>(m));
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m + 1);
  V.col(0) = r / beta;
  g(0) = beta;
  int k = 0;
  for (; k < m; ++k) {
    throw_if_cancelled(cancel_what);
    Eigen::VectorXd w = apply_am(V.col(k));
    for (int i = 0; i <= k; ++i) {  // modified Gram-Schmidt
      H(i, k) = w.dot(V.col(i));
      w -= H(i, k) * V.col(i);
    }
    H(k + 1, k) = w.norm();
    const bool breakdown = !(H(k + 1, k) > 0.0);  // the Krylov space is exhausted: x is exact
    if (!breakdown) V.col(k + 1) = w / H(k + 1, k);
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
    if (std::abs(g(k + 1)) / bn <= tol || breakdown) {
      ++k;
      break;
    }
  }
  const Eigen::VectorXd y = H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
  x += precondition(V.leftCols(k) * y);
  return k;
}

}  // namespace telltale::aero::detail
