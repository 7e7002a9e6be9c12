// SPDX-License-Identifier: GPL-3.0-or-later
// A cancellation reaches inside the bodies' linear solve (bodies/block_system.h): inside the
// block preconditioner's LU of a diagonal block (by panels and tiles, bodies/blocked_lu.h)
// and inside every GMRES iteration (by blocks of rows of the operator's product and panels of
// the preconditioner's substitutions, bodies/checked_product.h). The bound is in work done
// after the cancel: at most one checkpoint's worth (one tile of the LU's trailing update, one
// block of rows), never the rest of the factorisation, of the application or of the
// iterations. Not cancelled, the results are those of Eigen's PartialPivLU groups and of its
// matrix-vector product to the last bit.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "bodies/block_system.h"
#include "bodies/checked_product.h"
#include "core/cancel.h"
#include "core/run.h"

namespace telltale::bodies {
namespace {

// Two diagonal blocks (a "sail" of 600 unknowns, a "body" of 300) and their couplings. The
// sail block is a diagonally weighted random matrix (pivoting happens in its LU, as in
// tests/aero/blocked_lu_test.cpp); the body block is near the identity (its block-Jacobi
// groups leave out only small entries); the couplings are small. GMRES then converges in
// tens of iterations.
BlockOperator test_operator() {
  std::srand(11);
  BlockOperator op({600, 300});
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) {
      Eigen::MatrixXd m = Eigen::MatrixXd::Random(op.block_size(r), op.block_size(c));
      if (r == 0 && c == 0) {
        m.diagonal().array() += 0.5;
      } else {
        m *= 0.01;
        if (r == c) m.diagonal().array() += 1.0;
      }
      op.set_block(r, c, m);
    }
  return op;
}

// Groups: the sail block's full LU (600, blocked by panels of 72), the body's block-Jacobi
// groups of 50.
const std::vector<int> kGroups{600, 50};
// Tiles of 2^16 multiply-adds: many checkpoints inside the 600 x 600 LU (as the lattice's
// own test, tests/aero/blocked_lu_test.cpp).
constexpr double kSmallTile = 65536.0;

// Not cancelled (a token active and never set): the preconditioner is the blocked LU of each
// group (bodies/blocked_lu.h: Eigen's PartialPivLU to rounding, tests/aero/blocked_lu_test.cpp),
// bit for bit, and GMRES converges to the same x as with no token at all.
TEST(BodiesCancel, NotCancelledTheResultsAreEigensToTheLastBit) {
  const BlockOperator op = test_operator();
  const Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(op.size(), -1.0, 2.0);
  Eigen::VectorXd expected(op.size());
  const Eigen::MatrixXd& sail = *op.block(0, 0);
  auto blocked_solve = [](const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
    BlockedLu lu;
    lu.compute(A);
    return lu.solve(b);
  };
  expected.head(600) = blocked_solve(sail, r.head(600));
  const Eigen::MatrixXd& body = *op.block(1, 1);
  for (int s = 0; s < 300; s += 50)
    expected.segment(600 + s, 50) = blocked_solve(body.block(s, s, 50, 50), r.segment(600 + s, 50));
  const BlockPreconditioner plain(op, kGroups);
  EXPECT_EQ((plain.apply(r) - expected).cwiseAbs().maxCoeff(), 0.0);  // tolerance 0: the same arithmetic

  Eigen::VectorXd x_plain = Eigen::VectorXd::Zero(op.size());
  const GmresSummary s_plain = gmres(op, plain, r, x_plain, GmresOptions{});
  ASSERT_TRUE(s_plain.converged()) << s_plain.message;

  CancellationToken token;
  const ActiveCancelScope active(&token);
  const BlockPreconditioner tiled(op, kGroups, {}, kSmallTile);
  EXPECT_EQ((tiled.apply(r) - expected).cwiseAbs().maxCoeff(), 0.0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(op.size());
  const GmresSummary s = gmres(op, tiled, r, x, GmresOptions{});
  EXPECT_EQ(s.iterations, s_plain.iterations);
  EXPECT_EQ((x - x_plain).cwiseAbs().maxCoeff(), 0.0);
}

// A cancel at checkpoint 5 of the preconditioner's dozens (inside the 600 x 600 LU) stops it
// there: no further tile, panel or group is computed.
TEST(BodiesCancel, CancelInsideThePreconditionersLuStopsAtTheNextCheckpoint) {
  const BlockOperator op = test_operator();
  long whole = 0;
  {
    const BlockPreconditioner all(
        op, kGroups, [&](long c) { whole = c; }, kSmallTile);
  }
  CancellationToken token;
  const ActiveCancelScope active(&token);
  long seen = 0;
  try {
    const BlockPreconditioner cut(
        op, kGroups,
        [&](long c) {
          seen = c;
          if (c == 5) token.request_cancel();
        },
        kSmallTile);
    ADD_FAILURE() << "the preconditioner was built to its end";
  } catch (const CancelledError& e) {
    EXPECT_NE(std::string(e.what()).find("bodies block preconditioner LU"), std::string::npos) << e.what();
  }
  EXPECT_EQ(seen, 5);       // not one checkpoint of work after the cancel
  EXPECT_GT(whole, 5 * 4);  // the whole construction has many more
}

// A cancel during GMRES iteration 3 stops the solve at the next checkpoint: one operator
// application after the cancel at most, out of the many the solve needs.
TEST(BodiesCancel, CancelDuringGmresStopsAfterOneMoreOperatorApplication) {
  const BlockOperator op = test_operator();
  const BlockPreconditioner M(op, kGroups);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(op.size(), -1.0, 2.0);
  GmresOptions counted;
  long whole = 0;
  counted.observer = [&](long c) { whole = c; };
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(op.size());
  ASSERT_TRUE(gmres(op, M, b, x0, counted).converged());
  ASSERT_GT(whole, 5);

  CancellationToken token;
  const ActiveCancelScope active(&token);
  GmresOptions opt;
  long seen = 0;
  opt.observer = [&](long c) {
    seen = c;
    if (c == 3) token.request_cancel();  // after the third operator application
  };
  Eigen::VectorXd x = Eigen::VectorXd::Zero(op.size());
  try {
    (void)gmres(op, M, b, x, opt);
    ADD_FAILURE() << "GMRES ran to its end";
  } catch (const CancelledError& e) {
    EXPECT_NE(std::string(e.what()).find("bodies GMRES iteration"), std::string::npos) << e.what();
  }
  EXPECT_EQ(seen, 3);  // the token is read at the checkpoint where it was set: no more work
}

// The checked product and substitutions are Eigen's to the last bit (the substitution: Eigen's unchecked one
// of the same factors), whatever the block of work between checkpoints (one row, two rows, the whole): sizes
// around the kernel's packets and the substitution's panels of 8 (1, 2, 9, 17, 601), a row count left over of
// one.
TEST(BodiesCancel, CheckedProductAndSubstitutionAreEigensToTheLastBit) {
  std::srand(5);
  for (const int n : {1, 2, 9, 17, 130, 601}) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n);
    A.diagonal().array() += 2.0;
    const Eigen::VectorXd x = Eigen::VectorXd::Random(n);
    const Eigen::VectorXd y0 = Eigen::VectorXd::Random(n);
    Eigen::VectorXd expected = y0;
    expected.noalias() += A * x;
    BlockedLu lu;
    lu.compute(A);
    const Eigen::VectorXd solved = lu.solve(x);  // the substitution without checkpoints
    for (const double per : {1.0, 2.0 * n, 3.0 * n, 1e12}) {
      long passed = 0;
      Checkpoints cp;
      cp.multiply_adds = per;
      cp.checkpoint = [&] { ++passed; };
      Eigen::VectorXd y = y0;
      add_product(y, A, x, cp);
      EXPECT_EQ((y - expected).cwiseAbs().maxCoeff(), 0.0) << "n " << n << ", per " << per;
      EXPECT_EQ((lu.solve(x, cp) - solved).cwiseAbs().maxCoeff(), 0.0) << "n " << n << ", per " << per;
      EXPECT_GE(passed, 2);  // at least the end of each
    }
  }
}

// A cancel inside the first operator application (the residual of the initial guess, A x0,
// at 1,200 unknowns in blocks of about 20 rows) stops it at the next block of rows: no more
// work, and x keeps the caller's guess (no partial result).
TEST(BodiesCancel, CancelInsideOneOperatorApplicationStopsAtTheNextBlockOfRows) {
  const BlockOperator op = test_operator();
  const BlockPreconditioner M(op, kGroups);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(op.size(), -1.0, 2.0);
  GmresOptions opt;
  opt.multiply_adds_per_checkpoint = 600.0 * 20.0;  // blocks of 20 rows of the 600-column blocks
  long per_application = 0;
  {
    Checkpoints cp;
    cp.multiply_adds = opt.multiply_adds_per_checkpoint;
    cp.checkpoint = [&] { ++per_application; };
    (void)op.apply(b, cp);
  }
  ASSERT_GT(per_application, 40);  // 600/20 + 300/40... blocks: many checkpoints in one application

  CancellationToken token;
  const ActiveCancelScope active(&token);
  long seen = 0;
  opt.observer = [&](long c) {
    seen = c;
    if (c == 7) token.request_cancel();  // inside the first application
  };
  const Eigen::VectorXd guess = Eigen::VectorXd::Constant(op.size(), 0.25);
  Eigen::VectorXd x = guess;
  try {
    (void)gmres(op, M, b, x, opt);
    ADD_FAILURE() << "GMRES ran to its end";
  } catch (const CancelledError& e) {
    EXPECT_NE(std::string(e.what()).find("bodies GMRES iteration"), std::string::npos) << e.what();
  }
  EXPECT_EQ(seen, 7);                                 // not one block of rows after the cancel
  EXPECT_EQ((x - guess).cwiseAbs().maxCoeff(), 0.0);  // the guess, untouched
}

// A cancel inside the preconditioner's substitutions (the 600 x 600 LU, panels of 8 columns)
// stops them at the next checkpoint.
TEST(BodiesCancel, CancelInsideTheSubstitutionsStopsAtTheNextPanel) {
  const BlockOperator op = test_operator();
  const BlockPreconditioner M(op, kGroups);
  const Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(op.size(), -1.0, 2.0);
  CancellationToken token;
  const ActiveCancelScope active(&token);
  long seen = 0;
  Checkpoints cp;
  cp.multiply_adds = 8.0 * 600.0;  // about one panel of the 600-unknown forward substitution
  cp.checkpoint = [&] {
    ++seen;
    if (seen == 10) token.request_cancel();
    throw_if_cancelled("test substitution");
  };
  EXPECT_THROW((void)M.apply(r, cp), CancelledError);
  EXPECT_EQ(seen, 10);
}

}  // namespace
}  // namespace telltale::bodies
