// SPDX-License-Identifier: GPL-3.0-or-later
// The linear system of one time step, assembled in blocks: one block of unknowns per
// component (today: the ring strengths of each sail). Mast and hull (source + doublet,
// internal Dirichlet condition, VSAERO) join later as further blocks with their own rows
// and columns; the boundary-layer sources enter the right-hand side through
// add_source_velocity() and the transpiration term.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "aero/detail/biot_savart.h"
#include "aero/detail/lattice.h"
#include "aero/detail/wake.h"
#include "aero/options.h"

namespace telltale::aero {

struct SystemLayout {
  enum class BlockKind { kSurfaceRings };
  struct Block {
    BlockKind kind = BlockKind::kSurfaceRings;
    int component = 0;  ///< index of the component in the Configuration
    int offset = 0;     ///< first unknown (and row)
    int size = 0;
  };
  std::vector<Block> blocks;
  int unknowns = 0;
};

SystemLayout make_layout(const std::vector<SurfaceLattice>& surfaces);

/// Influence matrix A(p, q): normal velocity at collocation p per unit strength of ring q,
/// mirror images included (Neumann rows for the sail blocks); the near-wake ring of each
/// strip (wake ring row 0) is added to the column of its trailing-edge ring (implicit
/// Kutta condition). OpenMP over rows.
Eigen::MatrixXd assemble_matrix(const SystemLayout& layout, const std::vector<SurfaceLattice>& surfaces,
                                const std::vector<Wake>& wakes, const Options& opt);

/// Every unique bound segment with its net strength for ring strengths `gamma` (all
/// unknowns), sail after sail, mirror images appended when opt.mirror.
/// core_fraction < 0: the lattice's bound cores; else cores = fraction x segment size
/// (the larger off-body core used to convect the wake).
SegmentSet bound_segments(const SystemLayout& layout, const std::vector<SurfaceLattice>& surfaces,
                          const Eigen::VectorXd& gamma, const Options& opt, double core_fraction = -1.0);

/// Wake segments of the ring rows from first_ring_row on (1: the known part, for the
/// right-hand side; 0: all), mirror images appended when opt.mirror.
SegmentSet wake_segments(const std::vector<Wake>& wakes, const Options& opt, int first_ring_row);

/// Velocity of the panel sources zeta (paper eq. 1: v = zeta dS r / |r|^3) lumped at the
/// panel centres with a core of the panel size, mirror included; ADDED to velocity.
/// Skips surfaces whose sources are all zero.
void add_source_velocity(const std::vector<SurfaceLattice>& surfaces,
                         const std::vector<std::vector<double>>& zeta, const Options& opt,
                         const std::vector<Vec3>& points, std::vector<Vec3>& velocity);

}  // namespace telltale::aero
