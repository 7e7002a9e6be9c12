// SPDX-License-Identifier: GPL-3.0-or-later
// A dense matrix-vector product and the triangular solves of an LU, cut so that a
// cancellation (core/cancel.h) is seen inside them: at 40,000 unknowns one product is 1.6e9
// multiply-adds (over a second on one core), and the run's token must be read about every
// 0.1 s. The arithmetic is Eigen's to the last bit: the product is Eigen's matrix-vector
// kernel on blocks of whole rows (each row's sum runs over the same columns in the same
// order), the solves are Eigen's forward and back substitution (panels of
// EIGEN_TUNE_TRIANGULAR_PANEL_WIDTH columns, then the update of the rows below or above),
// with a checkpoint between panels (tests/bodies/block_cancel_test.cpp).
#pragma once
#include <Eigen/Core>
#include <functional>

namespace telltale::bodies {

/// Where a long product or solve reads the token: `checkpoint` is called after about
/// `multiply_adds` of work (and throws CancelledError, core/run.h, to stop). An empty
/// checkpoint: none (the plain product).
struct Checkpoints {
  /// 2^24: a matrix-vector product is memory-bound, ~1e8 multiply-adds/s on this 2-core
  /// machine at load 17 (0.16 s a checkpoint), several times that when idle.
  static constexpr double kMultiplyAdds = 16777216.0;
  double multiply_adds = kMultiplyAdds;
  std::function<void()> checkpoint;
};

/// y += A x, by blocks of whole rows of about cp.multiply_adds, cp.checkpoint after each.
/// Bit for bit `y.noalias() += A * x`.
void add_product(Eigen::Ref<Eigen::VectorXd> y, const Eigen::Ref<const Eigen::MatrixXd>& A,
                 const Eigen::Ref<const Eigen::VectorXd>& x, const Checkpoints& cp);

/// x := L^-1 x (L unit lower, below the diagonal of lu) then U^-1 x (U on and above it), as
/// lu.triangularView<UnitLower>().solveInPlace(x) then triangularView<Upper>(), bit for bit,
/// cp.checkpoint about every cp.multiply_adds.
void lu_substitute(const Eigen::MatrixXd& lu, Eigen::Ref<Eigen::VectorXd> x, const Checkpoints& cp);

}  // namespace telltale::bodies
