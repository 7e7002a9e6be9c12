// SPDX-License-Identifier: GPL-3.0-or-later
// The lattice's linear system without its dense matrix (docs/theory.md §3, "Matrix-free
// solve"): A gamma, the normal velocity at every collocation point of the rings of strengths
// gamma (their near-wake rings at the trailing-edge ring's strength, mirror images
// included), is evaluated by the wake velocity evaluator (aero/detail/induced_velocity.h:
// the treecode on large lattices), and GMRES is preconditioned by the dense LU of diagonal
// blocks of whole strips (each block's own rings on its own collocation points). Memory:
// the blocks (n x block size) and the Krylov basis (n x (iterations + 1)), not n^2.
#pragma once
#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

#include "aero/detail/lattice.h"
#include "aero/detail/linear_solver.h"
#include "aero/detail/system.h"
#include "aero/detail/wake.h"
#include "aero/options.h"

namespace telltale::aero {

/// The relative residual the matrix-free GMRES stops at: the larger of the options'
/// gmres_tolerance and this floor. A treecode product is exact only to its tolerance (1e-4
/// of the targets' rms speed, aero/solver.h kTreeErrorTolerance), and its plan follows the
/// strengths (the allowance of each pair), so the operator is linear only to that order: below
/// about 1e-6 the Krylov relation no longer holds and GMRES stalls.
inline constexpr double kMatrixFreeResidualFloor = 1e-7;

class MatrixFreeSystem {
 public:
  /// The geometry of this step (kept by pointer: the system lives inside one solve).
  MatrixFreeSystem(const SystemLayout& layout, const std::vector<SurfaceLattice>& surfaces,
                   const std::vector<Wake>& wakes, const Options& opt);
  /// A gamma [m/s]: the normal velocity at every collocation point.
  Eigen::VectorXd apply(const Eigen::VectorXd& gamma) const;
  /// The block preconditioner: each block's LU applied to its part of r.
  Eigen::VectorXd precondition(const Eigen::VectorXd& r) const;
  /// Restarted right-preconditioned GMRES from x0 (empty or of another size: the
  /// preconditioner's solution of b): restarts of opt.gmres_max_iterations, at most
  /// kRestarts of them; info.iterations counts every product, info.relative_residual is the
  /// last true residual (b - A x, by apply()).
  Eigen::VectorXd solve(const Eigen::VectorXd& b, const Eigen::VectorXd& x0, SolveInfo& info) const;
  /// What the system keeps: the blocks' LUs [bytes].
  double stored_bytes() const;
  int block_count() const { return static_cast<int>(blocks_.size()); }
  static constexpr int kRestarts = 8;

 private:
  struct Block {
    int sail = 0, offset = 0, size = 0;  ///< unknowns [offset, offset + size), of one sail
    Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  };
  Eigen::MatrixXd block_matrix(const Block& b) const;
  const SystemLayout* layout_;
  const std::vector<SurfaceLattice>* surfaces_;
  Options opt_;
  std::vector<RingGrid> near_;  ///< per sail: its near-wake rings (wake rows in the matrix)
  std::vector<std::vector<double>> near_core_;
  std::vector<Vec3> colloc_, normal_;  ///< per unknown
  std::vector<Block> blocks_;
};

}  // namespace telltale::aero
