// SPDX-License-Identifier: GPL-3.0-or-later
// The block operator, its block preconditioner and restarted GMRES against a direct LU.
#include <gtest/gtest.h>

#include <random>

#include "bodies/block_system.h"

namespace telltale::bodies {
namespace {

// A 2 x 2 block system like the coming body + sail one: a diagonally dominant body block
// (-1/2 I + small, like the Dirichlet operator), a general sail block, weak coupling.
BlockOperator test_operator(Eigen::MatrixXd& dense) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int nb = 120, ns = 40;
  dense = Eigen::MatrixXd(nb + ns, nb + ns);
  for (int i = 0; i < dense.rows(); ++i)
    for (int j = 0; j < dense.cols(); ++j) dense(i, j) = u(rng) * (i < nb && j < nb ? 0.004 : 0.02);
  dense.topLeftCorner(nb, nb) -= 0.5 * Eigen::MatrixXd::Identity(nb, nb);
  dense.bottomRightCorner(ns, ns) += Eigen::MatrixXd::Identity(ns, ns) * 2.0;
  BlockOperator op({nb, ns});
  op.set_block(0, 0, dense.topLeftCorner(nb, nb));
  op.set_block(0, 1, dense.topRightCorner(nb, ns));
  op.set_block(1, 0, dense.bottomLeftCorner(ns, nb));
  op.set_block(1, 1, dense.bottomRightCorner(ns, ns));
  return op;
}

TEST(Gmres, BlockSystemMatchesDirectSolve) {
  Eigen::MatrixXd dense;
  const BlockOperator op = test_operator(dense);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(op.size(), -1.0, 2.0);
  const Eigen::VectorXd direct = dense.partialPivLu().solve(b);
  EXPECT_LT((op.apply(direct) - b).norm(), 1e-12 * b.norm());  // apply() is the dense product
  const BlockPreconditioner m(op, {16, 40});                   // block Jacobi on the body, LU on the "sail"
  GmresOptions opt;
  opt.tolerance = 1e-12;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(op.size());
  const GmresSummary s = gmres(op, m, b, x, opt);
  ASSERT_TRUE(s.converged()) << s.message;
  EXPECT_LE(s.relative_residual, 1e-11);  // 10 x the tolerance: the true vs estimated residual
  // cond(A) is about 4 here, so the error is within a few times the residual
  EXPECT_LT((x - direct).norm(), 1e-10 * direct.norm());
  EXPECT_LT(s.iterations, 20);  // a well-conditioned, preconditioned system: 8-12 iterations
}

TEST(Gmres, RestartsAndIterationLimit) {
  Eigen::MatrixXd dense;
  const BlockOperator op = test_operator(dense);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(op.size());
  const BlockPreconditioner none(op, {1, 1});  // Jacobi only
  GmresOptions opt;
  opt.restart = 3;  // restarted: still converges, more iterations
  opt.tolerance = 1e-10;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(op.size());
  const GmresSummary s = gmres(op, none, b, x, opt);
  EXPECT_TRUE(s.converged()) << s.message;
  EXPECT_LT((op.apply(x) - b).norm(), 1e-9 * b.norm());
  opt.max_iterations = 2;
  x.setZero();
  const GmresSummary t = gmres(op, none, b, x, opt);
  EXPECT_EQ(t.termination, GmresSummary::Termination::kIterationLimit);
  EXPECT_EQ(t.iterations, 2);
  EXPECT_NE(t.message.find("after 2 iterations"), std::string::npos) << t.message;
}

TEST(Gmres, FullLuPreconditionerIsOneIteration) {
  Eigen::MatrixXd dense;
  BlockOperator op({5});
  dense = Eigen::MatrixXd::Random(5, 5) + 3.0 * Eigen::MatrixXd::Identity(5, 5);
  op.set_block(0, 0, dense);
  const BlockPreconditioner lu(op, {5});
  Eigen::VectorXd x = Eigen::VectorXd::Zero(5);
  const GmresSummary s = gmres(op, lu, Eigen::VectorXd::Ones(5), x, GmresOptions{});
  EXPECT_TRUE(s.converged());
  EXPECT_EQ(s.iterations, 1);  // M^-1 = A^-1: the first Krylov vector is the answer
}

TEST(Gmres, BadBlockIsRejected) {
  BlockOperator op({3, 2});
  EXPECT_THROW(op.set_block(0, 1, Eigen::MatrixXd::Zero(3, 3)), ValidationError);
  EXPECT_THROW(op.set_block(2, 0, Eigen::MatrixXd::Zero(3, 3)), ValidationError);
}

}  // namespace
}  // namespace telltale::bodies
