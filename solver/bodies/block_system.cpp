// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodies/block_system.h"

#include <cmath>
#include <sstream>

#include "core/run.h"

namespace telltale::bodies {

BlockOperator::BlockOperator(std::vector<int> sizes) : sizes_(std::move(sizes)) {
  offsets_.push_back(0);
  for (int s : sizes_) offsets_.push_back(offsets_.back() + s);
  blocks_.resize(sizes_.size() * sizes_.size());
}

void BlockOperator::set_block(int row, int col, Eigen::MatrixXd m) {
  Validator v;
  v.require(row >= 0 && row < blocks() && col >= 0 && col < blocks(),
            "block (" + std::to_string(row) + ", " + std::to_string(col) + ") outside the " +
                std::to_string(blocks()) + " x " + std::to_string(blocks()) + " operator");
  v.throw_if_any();
  v.require(m.rows() == sizes_[size_t(row)] && m.cols() == sizes_[size_t(col)],
            "block (" + std::to_string(row) + ", " + std::to_string(col) + ") is " +
                std::to_string(m.rows()) + " x " + std::to_string(m.cols()) + ", violated constraint: " +
                std::to_string(sizes_[size_t(row)]) + " x " + std::to_string(sizes_[size_t(col)]));
  v.throw_if_any();
  blocks_[size_t(row * blocks() + col)] = std::move(m);
}

const Eigen::MatrixXd* BlockOperator::block(int row, int col) const {
  const auto& m = blocks_[size_t(row * blocks() + col)];
  return m.size() > 0 ? &m : nullptr;
}

Eigen::VectorXd BlockOperator::apply(const Eigen::VectorXd& x, const Checkpoints& cp) const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(size());
  for (int r = 0; r < blocks(); ++r)
    for (int c = 0; c < blocks(); ++c)
      if (const auto* m = block(r, c)) {
        if (cp.checkpoint)
          add_product(y.segment(offset(r), block_size(r)), *m, x.segment(offset(c), block_size(c)), cp);
        else
          y.segment(offset(r), block_size(r)).noalias() += *m * x.segment(offset(c), block_size(c));
      }
  return y;
}

BlockPreconditioner::BlockPreconditioner(const BlockOperator& op, const std::vector<int>& group_per_block,
                                         const BlockedLu::Observer& observer, double tile_multiply_adds)
    : size_(op.size()) {
  long checkpoints = 0;  // over all groups: the LUs' own and one after each group
  const BlockedLu::Observer counted = [&](long) {
    ++checkpoints;
    if (observer) observer(checkpoints);
  };
  for (int b = 0; b < op.blocks(); ++b) {
    const Eigen::MatrixXd* d = op.block(b, b);
    const int n = op.block_size(b);
    const int g = std::max(1, group_per_block[size_t(b)]);
    for (int s = 0; s < n; s += g) {
      const int len = std::min(g, n - s);
      Group grp;
      grp.begin = op.offset(b) + s;
      grp.lu.compute(d ? Eigen::MatrixXd(d->block(s, s, len, len)) : Eigen::MatrixXd::Identity(len, len),
                     counted, tile_multiply_adds, "bodies block preconditioner LU factorisation");
      groups_.push_back(std::move(grp));
      counted(0);
      throw_if_cancelled("bodies block preconditioner LU factorisation");
    }
  }
}

Eigen::VectorXd BlockPreconditioner::apply(const Eigen::VectorXd& r, const Checkpoints& cp) const {
  Eigen::VectorXd z(size_);
  for (const auto& g : groups_) {
    const auto len = g.lu.rows();  // BlockedLu::solve is PartialPivLU::solve
    z.segment(g.begin, len) =
        cp.checkpoint ? g.lu.solve(r.segment(g.begin, len), cp) : g.lu.solve(r.segment(g.begin, len));
  }
  return z;
}

void GmresOptions::validate(Validator& v) const {
  v.in_range("gmres.restart", double(restart), 1.0, 1000.0);
  v.in_range("gmres.max_iterations", double(max_iterations), 1.0, 1e6);
  v.in_range("gmres.tolerance", tolerance, 1e-15, 0.1);
}

namespace {

// One GMRES cycle of at most m steps from x; returns the steps taken, updates x and the
// residual estimate |g(k)|.
int gmres_cycle(const BlockOperator& A, const BlockPreconditioner& M, const Eigen::VectorXd& b,
                Eigen::VectorXd& x, int m, double stop_abs, double& residual, const Checkpoints& cp) {
  const Eigen::Index n = b.size();
  Eigen::VectorXd r = b - A.apply(x, cp);
  const double beta = r.norm();
  residual = beta;
  if (beta <= stop_abs) return 0;
  Eigen::MatrixXd V(n, m + 1), H = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd cs = Eigen::VectorXd::Zero(m), sn = Eigen::VectorXd::Zero(m),
                  g = Eigen::VectorXd::Zero(m + 1);
  V.col(0) = r / beta;
  g(0) = beta;
  int k = 0;
  while (k < m) {
    Eigen::VectorXd w = A.apply(M.apply(V.col(k), cp), cp);
    for (int i = 0; i <= k; ++i) {  // modified Gram-Schmidt
      H(i, k) = w.dot(V.col(i));
      w -= H(i, k) * V.col(i);
    }
    H(k + 1, k) = w.norm();
    const bool breakdown = !(H(k + 1, k) > 0.0);  // w in the Krylov space: x is exact there
    if (!breakdown) V.col(k + 1) = w / H(k + 1, k);
    for (int i = 0; i < k; ++i) {  // the previous Givens rotations
      const double t = cs(i) * H(i, k) + sn(i) * H(i + 1, k);
      H(i + 1, k) = -sn(i) * H(i, k) + cs(i) * H(i + 1, k);
      H(i, k) = t;
    }
    const double d = std::hypot(H(k, k), H(k + 1, k));
    cs(k) = H(k, k) / d;
    sn(k) = H(k + 1, k) / d;
    H(k, k) = d;
    H(k + 1, k) = 0.0;
    g(k + 1) = -sn(k) * g(k);
    g(k) = cs(k) * g(k);
    ++k;
    residual = std::abs(g(k));
    if (residual <= stop_abs || breakdown) break;
  }
  const Eigen::VectorXd y = H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
  x += M.apply(V.leftCols(k) * y, cp);  // (x changes only here, once the cycle is complete)
  return k;
}

}  // namespace

GmresSummary gmres(const BlockOperator& A, const BlockPreconditioner& M, const Eigen::VectorXd& b,
                   Eigen::VectorXd& x, const GmresOptions& opt) {
  Validator v;
  opt.validate(v);
  v.require(b.size() == A.size() && x.size() == A.size(),
            "gmres: b has " + std::to_string(b.size()) + " and x " + std::to_string(x.size()) +
                " entries, violated constraint: " + std::to_string(A.size()) + " (the operator's size)");
  v.throw_if_any();
  GmresSummary s;
  const double bn = b.norm();
  if (bn == 0.0) {
    x.setZero();
    s.termination = GmresSummary::Termination::kConverged;
    s.message = "b = 0: x = 0";
    return s;
  }
  const double stop = opt.tolerance * bn;
  long checkpoints = 0;
  Checkpoints cp;
  cp.multiply_adds = opt.multiply_adds_per_checkpoint;
  cp.checkpoint = [&] {
    ++checkpoints;
    if (opt.observer) opt.observer(checkpoints);
    throw_if_cancelled("bodies GMRES iteration");
  };
  double est = 0.0, previous = HUGE_VAL;
  while (s.iterations < opt.max_iterations) {
    const int m = std::min(opt.restart, opt.max_iterations - s.iterations);
    const int k = gmres_cycle(A, M, b, x, m, stop, est, cp);
    s.iterations += k;
    if (est <= stop || k == 0) break;
    // A whole cycle that does not halve the residual has met the round-off floor (seen at
    // 1e-10 relative on a sail beside a body): stop and let the true residual decide.
    if (est > 0.5 * previous) break;
    previous = est;
  }
  s.relative_residual = (b - A.apply(x, cp)).norm() / bn;
  if (!std::isfinite(s.relative_residual)) {
    s.termination = GmresSummary::Termination::kBreakdown;
    s.message = "gmres: the residual is not finite (a NaN in the matrix or the right-hand side)";
  } else if (s.relative_residual <= 10.0 * opt.tolerance) {  // the Givens estimate vs the
    s.termination = GmresSummary::Termination::kConverged;   // true residual: round-off
  } else {
    std::ostringstream os;
    os << "gmres: relative residual " << s.relative_residual << " after " << s.iterations
       << " iterations, violated constraint: <= " << opt.tolerance;
    s.message = os.str();
  }
  return s;
}

}  // namespace telltale::bodies
