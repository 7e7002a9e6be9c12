// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodies/checked_product.h"

#include <algorithm>

namespace telltale::bodies {

using Eigen::Index;

void add_product(Eigen::Ref<Eigen::VectorXd> y, const Eigen::Ref<const Eigen::MatrixXd>& A,
                 const Eigen::Ref<const Eigen::VectorXd>& x, const Checkpoints& cp) {
  const Index rows = A.rows(), cols = A.cols();
  // One row is Eigen's dot product, not its matrix-vector kernel: a block of one row would
  // round otherwise than the whole product. Blocks of at least two rows, then.
  if (!cp.checkpoint || rows < 2 || cols == 0) {
    y.noalias() += A * x;
    if (cp.checkpoint) cp.checkpoint();
    return;
  }
  const Index per = std::max<Index>(2, static_cast<Index>(cp.multiply_adds / double(cols)));
  for (Index r0 = 0; r0 < rows;) {
    Index len = std::min(per, rows - r0);
    if (rows - r0 - len == 1) ++len;  // no block of one row at the end
    y.segment(r0, len).noalias() += A.middleRows(r0, len) * x;
    r0 += len;
    cp.checkpoint();
  }
}

namespace {

constexpr Index kPanel = EIGEN_TUNE_TRIANGULAR_PANEL_WIDTH;

// x(r0 .. r0+rr) -= lu(r0 .., c0 .. c0+w) x(c0 .. c0+w): Eigen's matrix-vector kernel with
// alpha = -1, as its triangular solve calls it; for one row the kernel's own scalar loop (the
// product expression would take Eigen's dot product instead).
void update(const Eigen::MatrixXd& lu, Eigen::Ref<Eigen::VectorXd> x, Index r0, Index rr, Index c0, Index w) {
  if (rr >= 2) {
    x.segment(r0, rr).noalias() -= lu.block(r0, c0, rr, w) * x.segment(c0, w);
    return;
  }
  double c = 0.0;
  for (Index j = c0; j < c0 + w; ++j) c += lu(r0, j) * x(j);
  x(r0) += -1.0 * c;
}

}  // namespace

void lu_substitute(const Eigen::MatrixXd& lu, Eigen::Ref<Eigen::VectorXd> x, const Checkpoints& cp) {
  const Index n = lu.rows();
  double work = 0.0;
  auto account = [&](double w) {
    work += w;
    if (cp.checkpoint && work >= cp.multiply_adds) {
      work = 0.0;
      cp.checkpoint();
    }
  };
  // Forward substitution, unit lower triangle (Eigen's triangular_solve_vector, lower).
  for (Index pi = 0; pi < n; pi += kPanel) {
    const Index w = std::min(n - pi, kPanel);
    for (Index k = 0; k < w; ++k) {
      const Index i = pi + k, r = w - k - 1;
      if (x(i) != 0.0 && r > 0) x.segment(i + 1, r) -= x(i) * lu.col(i).segment(i + 1, r);
    }
    const Index rr = n - pi - w;
    if (rr > 0) update(lu, x, pi + w, rr, pi, w);
    account(double(w) * double(rr + w));
  }
  // Back substitution, upper triangle with its diagonal (as above, upper).
  for (Index pi = n; pi > 0; pi -= kPanel) {
    const Index w = std::min(pi, kPanel), start = pi - w;
    for (Index k = 0; k < w; ++k) {
      const Index i = pi - k - 1, r = w - k - 1;
      if (x(i) != 0.0) {
        x(i) /= lu(i, i);
        if (r > 0) x.segment(i - r, r) -= x(i) * lu.col(i).segment(i - r, r);
      }
    }
    if (start > 0) update(lu, x, 0, start, start, w);
    account(double(w) * double(start + w));
  }
  if (cp.checkpoint) cp.checkpoint();
}

}  // namespace telltale::bodies
