// SPDX-License-Identifier: GPL-3.0-or-later
// Velocity of many vortex segments at many points by a Barnes-Hut treecode (docs/theory.md
// §3): an octree over the segment midpoints; a cluster far enough from a point (its radius /
// distance below the opening angle, and its cores far away) acts through its multipole
// expansion about its centre, up to the second moments (the vortex moment, its dipole and
// quadrupole: exact for straight segments); everything else is summed directly with the
// same regularised kernel as the direct sum, so near the sheets the two are identical.
#pragma once
#include <vector>

#include "aero/detail/biot_savart.h"

namespace telltale::aero {

struct TreeSettings {
  /// Cluster radius / distance below which the expansion is used. The error of the
  /// second-order expansion falls like theta^3..theta^4 (largest point error / rms speed on
  /// a 5k-segment wake sheet: 9.4e-3 / 4.0e-3 / 9.6e-4 / 3.9e-5 at 0.4 / 0.3 / 0.2 / 0.1):
  /// 0.1 keeps it under 1e-4 at 5k and 20k segments (tests/aero/treecode_test.cpp).
  double opening_angle = 0.1;
  int leaf_size = 32;  ///< segments per leaf (summed directly)
};

class SegmentTree {
 public:
  SegmentTree(const SegmentSet& segments, CoreModel model, const TreeSettings& settings);
  /// Velocity at `points` [m/s], ADDED to `velocity`; OpenMP over points.
  void add_velocity(const std::vector<Vec3>& points, std::vector<Vec3>& velocity, int threads) const;
  Vec3 velocity_at(const Vec3& p) const;
  int node_count() const { return static_cast<int>(nodes_.size()); }

 private:
  struct Node {
    Vec3 centre = Vec3::Zero();
    double radius = 0.0;      ///< bounds every segment of the node about centre
    double core_reach = 0.0;  ///< largest core radius of its segments x the far-field factor
    int begin = 0, end = 0;   ///< segment range (tree order)
    int child[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
    bool leaf = true;
    Vec3 m0 = Vec3::Zero();  ///< sum Gamma l
    Eigen::Matrix3d m1;      ///< sum Gamma l (x) d, d = midpoint - centre
    Eigen::Matrix3d m2[3];   ///< m2[b](j,k) = sum Gamma l_b (d_j d_k + l_j l_k / 12)
  };
  int build(int begin, int end, int depth);
  void moments(Node& n) const;

  SegmentSet s_;  ///< the segments in tree order
  CoreModel model_;
  TreeSettings settings_;
  std::vector<Node> nodes_;
};

}  // namespace telltale::aero
