// SPDX-License-Identifier: GPL-3.0-or-later
// A dense linear system cut in blocks (docs/theory.md §3: the mixed Neumann/Dirichlet
// system of sails and bodies, solved by GMRES). Today one block (body-body); the sails'
// vortex rings join as more blocks (sail-sail, body-sail, sail-body) without changing
// the solver. The preconditioner is block diagonal: each diagonal block brings its own
// inverse (block-Jacobi groups for a body, a dense LU for a sail). A cancellation
// (core/cancel.h) is seen inside the solve: inside each group's LU (bodies/blocked_lu.h,
// by panels and tiles) and inside every GMRES iteration, by blocks of rows of the operator's
// product and panels of the preconditioner's substitutions (bodies/checked_product.h).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "bodies/blocked_lu.h"
#include "bodies/checked_product.h"
#include "core/validation.h"

namespace telltale::bodies {

class BlockOperator {
 public:
  explicit BlockOperator(std::vector<int> block_sizes);
  /// Sets block (row, col), of size sizes[row] x sizes[col]; a missing block is zero.
  void set_block(int row, int col, Eigen::MatrixXd m);
  const Eigen::MatrixXd* block(int row, int col) const;
  int blocks() const { return int(sizes_.size()); }
  int block_size(int b) const { return sizes_[size_t(b)]; }
  int offset(int b) const { return offsets_[size_t(b)]; }
  int size() const { return offsets_.back(); }
  /// y = A x; with cp.checkpoint, by blocks of rows of each block, the checkpoint after each
  /// (bodies/checked_product.h): the same arithmetic either way.
  Eigen::VectorXd apply(const Eigen::VectorXd& x, const Checkpoints& cp = {}) const;

 private:
  std::vector<int> sizes_, offsets_;
  std::vector<Eigen::MatrixXd> blocks_;  // row-major over (row, col); empty = zero
};

/// Block-diagonal preconditioner M^-1 of a BlockOperator.
class BlockPreconditioner {
 public:
  /// For every diagonal block: LU of groups of `group` consecutive unknowns (block
  /// Jacobi; group >= block size gives the full LU). The factors are Eigen's PartialPivLU
  /// to the last bit. Throws CancelledError (core/run.h) at the first checkpoint (inside a
  /// group's LU, or after a group) once the active token asks to stop. `observer` is called
  /// at every checkpoint with the count so far (a test's hook); `tile_multiply_adds` is the
  /// LU's work between two checkpoints (BlockedLu).
  BlockPreconditioner(const BlockOperator& op, const std::vector<int>& group_per_block,
                      const BlockedLu::Observer& observer = {},
                      double tile_multiply_adds = BlockedLu::kMultiplyAddsPerTile);
  /// z = M^-1 r; with cp.checkpoint, between the panels of each group's substitutions.
  Eigen::VectorXd apply(const Eigen::VectorXd& r, const Checkpoints& cp = {}) const;

 private:
  struct Group {
    int begin = 0;
    BlockedLu lu;
  };
  std::vector<Group> groups_;
  int size_ = 0;
};

struct GmresOptions {
  int restart = 60;           ///< Krylov vectors per cycle
  int max_iterations = 1000;  ///< total, over all cycles
  double tolerance = 1e-10;   ///< on |b - A x| / |b|
  /// Called at every checkpoint, where the active token is read, with the count so far (a
  /// test's hook): inside every operator and preconditioner application, after each block of
  /// about `multiply_adds_per_checkpoint`, and after each application.
  std::function<void(long checkpoint)> observer;
  double multiply_adds_per_checkpoint = Checkpoints::kMultiplyAdds;
  void validate(Validator& v) const;
};

struct GmresSummary {
  enum class Termination { kConverged, kIterationLimit, kBreakdown };
  Termination termination = Termination::kIterationLimit;
  int iterations = 0;
  double relative_residual = 0.0;
  std::string message;
  bool converged() const { return termination == Termination::kConverged; }
};

/// Restarted right-preconditioned GMRES (Saad, "Iterative Methods for Sparse Linear
/// Systems", 2nd ed., alg. 9.5 with restarts, modified Gram-Schmidt, Givens rotations).
/// x holds the initial guess on entry. Throws CancelledError at the checkpoint after the active
/// token asked to stop (at most one block of rows or of panels of work more); x then holds the
/// guess of the last completed restart cycle, never a partial update.
GmresSummary gmres(const BlockOperator& A, const BlockPreconditioner& M, const Eigen::VectorXd& b,
                   Eigen::VectorXd& x, const GmresOptions& opt);

}  // namespace telltale::bodies
