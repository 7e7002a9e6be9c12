// SPDX-License-Identifier: GPL-3.0-or-later
// The dense LU with partial pivoting of the lattice system (aero's sails) and of the
// diagonal blocks of the mixed sail-body system (bodies/block_system.h), factorised by
// panels so that a cancellation (core/cancel.h) is seen inside it: the blocked right-looking
// algorithm of Eigen's PartialPivLU (the same block size), each panel by LAPACK's dgetrf, the
// row swaps by dlaswp, A12 by dtrsm and the trailing update A22 -= A21 A12 by dgemm tiles,
// all through OpenBLAS (its kernels chosen for the processor at run time, its threads
// OpenMP's: the caller's Eigen::nbThreads()), the token checked after every panel and every
// tile. The factors are Eigen's to rounding, with the same pivots on a matrix without ties
// (tests/aero/blocked_lu_test.cpp; docs/theory.md §3, "Dense LU").
#pragma once
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "bodies/checked_product.h"

namespace telltale::bodies {

class BlockedLu {
 public:
  /// Called at every checkpoint (after a panel, after a tile of its trailing update) with the
  /// checkpoints passed so far, before the token is checked: a test's hook.
  using Observer = std::function<void(long checkpoint)>;

  /// Factorises a copy of A (square). Throws CancelledError (core/run.h) at the first
  /// checkpoint after the active token asks to stop; the factorisation is then invalid.
  /// `tile_multiply_adds`: the work between two checkpoints (tests make it small); `where`
  /// names the factorisation in the CancelledError's message.
  void compute(const Eigen::MatrixXd& A, const Observer& observer = {},
               double tile_multiply_adds = kMultiplyAddsPerTile,
               const char* where = "aero dense LU factorisation");
  bool valid() const { return valid_; }
  Eigen::Index rows() const { return lu_.rows(); }
  /// x with A x = b (as PartialPivLU::solve: P b, then the unit-lower and upper solves).
  Eigen::VectorXd solve(const Eigen::Ref<const Eigen::VectorXd>& b) const;
  /// The same solve, bit for bit, with cp.checkpoint between its panels (bodies/checked_product.h).
  Eigen::VectorXd solve(const Eigen::Ref<const Eigen::VectorXd>& b, const Checkpoints& cp) const;
  /// The packed factors (L below the diagonal, unit diagonal implied; U on and above) and
  /// the row transpositions, as PartialPivLU::matrixLU() and transpositionsP().
  const Eigen::MatrixXd& matrix_lu() const { return lu_; }
  const std::vector<int>& transpositions() const { return transpositions_; }
  /// Checkpoints of the last compute (panels plus tiles).
  long checkpoints() const { return checkpoints_; }

  /// Multiply-adds of the trailing update between two checkpoints (at most, for tiles of
  /// more than one block column or row): 2^27 is ~0.03-0.1 s on one core, the largest
  /// panel (256 columns) alone at 40000 unknowns ~1 s.
  static constexpr double kMultiplyAddsPerTile = 134217728.0;

 private:
  Eigen::MatrixXd lu_;
  std::vector<int> transpositions_;
  bool valid_ = false;
  long checkpoints_ = 0;
};

}  // namespace telltale::bodies
