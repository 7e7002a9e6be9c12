// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodies/blocked_lu.h"

#include <Eigen/LU>
#include <algorithm>

#include "core/run.h"

namespace telltale::bodies {

using Eigen::Index;

void BlockedLu::compute(const Eigen::MatrixXd& A, const Observer& observer, double tile_multiply_adds,
                        const char* where) {
  using Impl = Eigen::internal::partial_lu_impl<double, Eigen::ColMajor, int>;
  valid_ = false;
  checkpoints_ = 0;
  lu_ = A;
  const Index n = lu_.rows();
  transpositions_.assign(static_cast<size_t>(n), 0);
  auto checkpoint = [&] {
    ++checkpoints_;
    if (observer) observer(checkpoints_);
    throw_if_cancelled(where);
  };
  int swaps = 0;                    // (their count, the determinant's sign, is not needed)
  if (n <= Impl::UnBlockedBound) {  // as Eigen: no blocking
    if (n > 0) Impl::blocked_lu(n, n, lu_.data(), n, transpositions_.data(), swaps);
    valid_ = true;
    return;
  }
  // Eigen's block size for the top level (partial_lu_impl::blocked_lu, maxBlockSize 256).
  Index bsize = n / 8;
  bsize = (bsize / 16) * 16;
  bsize = std::min(std::max(bsize, Index(8)), Index(256));
  int* t = transpositions_.data();
  for (Index k = 0; k < n; k += bsize) {
    const Index bs = std::min(n - k, bsize);
    const Index trows = n - k - bs;  // trailing rows (= trailing columns: square)
    // The panel [A11; A21], by Eigen's recursive blocked LU with block size 16.
    Impl::blocked_lu(trows + bs, bs, &lu_.coeffRef(k, k), n, t + k, swaps, 16);
    auto A_0 = lu_.leftCols(k);
    for (Index i = k; i < k + bs; ++i) {  // the panel's row swaps, to the left columns
      const Index piv = (t[i] += static_cast<int>(k));
      A_0.row(i).swap(A_0.row(piv));
    }
    if (trows > 0) {
      auto A_2 = lu_.block(0, k + bs, n, trows);
      for (Index i = k; i < k + bs; ++i) A_2.row(i).swap(A_2.row(t[i]));
      auto A11 = lu_.block(k, k, bs, bs);
      auto A12 = lu_.block(k, k + bs, bs, trows);
      A11.triangularView<Eigen::UnitLower>().solveInPlace(A12);
      checkpoint();
      // A22 -= A21 A12 by tiles of whole block columns and rows.
      const Index cols =
          std::max<Index>(bs, static_cast<Index>(tile_multiply_adds / double(bs * trows)) / bs * bs);
      for (Index c0 = 0; c0 < trows; c0 += cols) {
        const Index cw = std::min(cols, trows - c0);
        const Index rows =
            std::max<Index>(bs, static_cast<Index>(tile_multiply_adds / double(bs * cw)) / bs * bs);
        for (Index r0 = 0; r0 < trows; r0 += rows) {
          const Index rh = std::min(rows, trows - r0);
          lu_.block(k + bs + r0, k + bs + c0, rh, cw).noalias() -=
              lu_.block(k + bs + r0, k, rh, bs) * lu_.block(k, k + bs + c0, bs, cw);
          checkpoint();
        }
      }
    } else {
      checkpoint();
    }
  }
  valid_ = true;
}

Eigen::VectorXd BlockedLu::solve(const Eigen::Ref<const Eigen::VectorXd>& b) const {
  Eigen::VectorXd x = b;
  for (Index i = 0; i < x.size(); ++i) std::swap(x(i), x(transpositions_[static_cast<size_t>(i)]));
  lu_.triangularView<Eigen::UnitLower>().solveInPlace(x);
  lu_.triangularView<Eigen::Upper>().solveInPlace(x);
  return x;
}

Eigen::VectorXd BlockedLu::solve(const Eigen::Ref<const Eigen::VectorXd>& b, const Checkpoints& cp) const {
  Eigen::VectorXd x = b;
  for (Index i = 0; i < x.size(); ++i) std::swap(x(i), x(transpositions_[static_cast<size_t>(i)]));
  lu_substitute(lu_, x, cp);
  return x;
}

}  // namespace telltale::bodies
