// SPDX-License-Identifier: GPL-3.0-or-later
// The dense LU by panels of the lattice and the bodies' block system (bodies/blocked_lu.h): the factors of
// Eigen's PartialPivLU to rounding, and a cancel inside the factorisation seen at the next checkpoint.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <limits>

#include "bodies/blocked_lu.h"
#include "core/cancel.h"
#include "core/run.h"

namespace telltale::aero {
namespace {

using bodies::BlockedLu;

// A diagonally weighted random matrix: pivoting happens (the diagonal is not the largest
// entry of every column) and it is well conditioned.
Eigen::MatrixXd test_matrix(Eigen::Index n) {
  std::srand(7);
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n);
  A.diagonal().array() += 0.5;
  return A;
}

// Tiles of 2^16 multiply-adds: the trailing updates of a 700 x 700 matrix (block 80) split
// into tiles of one block column and 8 block rows, so the tests below see many checkpoints
// without a large matrix.
constexpr double kSmallTile = 65536.0;

// The blocked LU through LAPACK / BLAS against Eigen's PartialPivLU, unblocked in effect
// (n = 10: one panel), one level of blocks (100: block 8), several (700: 80), with the
// trailing update in one piece or in small tiles, on one thread and on several:
// - the same pivots (partial pivoting picks the largest entry of each column; this matrix has
//   no near ties, so another rounding order does not change the choice);
// - P A = L U to rounding: max |P A - L U| <= n eps max |A| (Higham, Accuracy and Stability of
//   Numerical Algorithms, Thm 9.3: |P A - L U| <= gamma_n |L| |U|, here |L| <= 1 and |U| about
//   |A|), and a solve's residual within the same bound times max |x| (its backward error);
//   the factors themselves are not compared entry by entry with Eigen's: a factor's forward
//   error is the backward error amplified by the factorisation's own conditioning (measured
//   5e-12 at n = 700 against a backward error of 2e-13, and both are right);
// - on one thread the tiles change no bit: each entry of a dgemm tile sums the same panel in
//   the same order, however the tiles split the columns and rows (OpenBLAS's threaded panel
//   factorisation rounds differently from its one-thread one: 3e-12 at n = 700).
TEST(BlockedLu, FactorsAreEigensPartialPivLuToRounding) {
  for (const Eigen::Index n : {10, 100, 700}) {
    const Eigen::MatrixXd A = test_matrix(n);
    const Eigen::PartialPivLU<Eigen::MatrixXd> ref(A);
    const double tol = double(n) * std::numeric_limits<double>::epsilon() * A.cwiseAbs().maxCoeff();
    BlockedLu whole;
    Eigen::setNbThreads(1);
    whole.compute(A);
    for (const double tile : {BlockedLu::kMultiplyAddsPerTile, kSmallTile})
      for (const int threads : {1, 2}) {
        SCOPED_TRACE("n = " + std::to_string(n) + ", tile " + std::to_string(tile) + ", threads " +
                     std::to_string(threads));
        Eigen::setNbThreads(threads);
        BlockedLu lu;
        lu.compute(A, {}, tile);
        ASSERT_TRUE(lu.valid());
        Eigen::Transpositions<Eigen::Dynamic> tr(n);
        for (Eigen::Index i = 0; i < n; ++i) tr.indices()(i) = lu.transpositions()[size_t(i)];
        const Eigen::PermutationMatrix<Eigen::Dynamic> P(tr);
        EXPECT_TRUE(P.indices() == ref.permutationP().indices());
        const Eigen::MatrixXd L = lu.matrix_lu().triangularView<Eigen::UnitLower>();
        const Eigen::MatrixXd U = lu.matrix_lu().triangularView<Eigen::Upper>();
        EXPECT_LE((P * A - L * U).cwiseAbs().maxCoeff(), tol);
        const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
        const Eigen::VectorXd x = lu.solve(b);
        EXPECT_LE((A * x - b).cwiseAbs().maxCoeff(), tol * x.cwiseAbs().maxCoeff());
        if (threads == 1) EXPECT_EQ((lu.matrix_lu() - whole.matrix_lu()).cwiseAbs().maxCoeff(), 0.0);
        if (n == 700 && tile == kSmallTile) {
          EXPECT_GT(lu.checkpoints(), 9 * 3);  // 9 panels, and several tiles of each update
        }
      }
  }
  Eigen::setNbThreads(0);
}

// A cancel requested inside the factorisation (at checkpoint 5 of a 700 x 700 matrix's
// dozens) stops it at that checkpoint: no further panel or tile is computed.
TEST(BlockedLu, CancelInsideTheFactorisationStopsAtTheNextCheckpoint) {
  const Eigen::MatrixXd A = test_matrix(700);
  BlockedLu whole;
  whole.compute(A, {}, kSmallTile);
  CancellationToken token;
  const ActiveCancelScope active(&token);
  BlockedLu lu;
  long seen = 0;
  try {
    lu.compute(
        A,
        [&](long c) {
          seen = c;
          if (c == 5) token.request_cancel();
        },
        kSmallTile);
    ADD_FAILURE() << "the factorisation ran to its end (" << lu.checkpoints() << " checkpoints)";
  } catch (const CancelledError& e) {
    EXPECT_NE(std::string(e.what()).find("dense LU"), std::string::npos) << e.what();
  }
  EXPECT_EQ(seen, 5);
  EXPECT_EQ(lu.checkpoints(), 5);
  EXPECT_FALSE(lu.valid());
  EXPECT_GT(whole.checkpoints(), 5 * 4);  // the whole factorisation has many more
}

}  // namespace
}  // namespace telltale::aero
