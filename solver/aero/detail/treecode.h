// SPDX-License-Identifier: GPL-3.0-or-later
// Velocity of many vortex segments at many points by a treecode with cluster-cluster
// interactions (docs/theory.md §3). A segment's velocity is the curl of a vector potential,
// v = curl A, A_b(x) = (1 / 4 pi) sum Gamma int dl_b / |x - y|: three Laplace potentials.
// Octrees over the segments and over the target points; a pair of clusters far enough apart
// (sum of radii / distance below the opening angle, and the sources' cores far away) acts
// through Cartesian Taylor expansions of order p: the sources' moments (taken exactly along
// each segment) are turned into a local expansion about the target cluster's centre, passed
// down the target tree and differentiated at each point. Everything else is summed directly
// with the same regularised kernel as the direct sum, so near the sheets the two are
// identical.
#pragma once
#include <array>
#include <vector>

#include "aero/detail/biot_savart.h"

namespace telltale::aero {

/// The treecode's settings; their defaults are the aero options' (aero/options.h
/// tree_opening_angle, tree_order, tree_leaf_size), the one place they are written.
struct TreeSettings {
  /// (target cluster radius + source cluster radius) / distance of their centres below
  /// which the expansions are used; each such pair is expanded only to the order that keeps
  /// its truncation error at that of a pair at the opening angle (order p).
  double opening_angle = Options{}.tree_opening_angle;
  int order = Options{}.tree_order;          ///< Taylor order p of the expansions (1 to 15)
  int leaf_size = Options{}.tree_leaf_size;  ///< segments (or points) per leaf, summed directly
};

class SegmentTree {
 public:
  SegmentTree(const SegmentSet& segments, CoreModel model, const TreeSettings& settings);
  /// Velocity at `points` [m/s], ADDED to `velocity`; OpenMP over target clusters.
  void add_velocity(const std::vector<Vec3>& points, std::vector<Vec3>& velocity, int threads) const;
  /// Velocity at one point (cluster-point interactions down the source tree).
  Vec3 velocity_at(const Vec3& p) const;
  int node_count() const { return static_cast<int>(nodes_.size()); }

  /// Octree node over a contiguous range of (permuted) items.
  struct Node {
    Vec3 centre = Vec3::Zero();
    double radius = 0.0;      ///< bounds every item of the node about centre
    double core_reach = 0.0;  ///< sources: largest core radius x the far-field factor
    int begin = 0, end = 0;   ///< item range (tree order)
    std::array<int, 8> child{-1, -1, -1, -1, -1, -1, -1, -1};
    int children = 0;
    bool leaf() const { return children == 0; }
  };

 private:
  SegmentSet s_;  ///< the segments in tree order
  CoreModel model_;
  TreeSettings settings_;
  std::vector<Node> nodes_;
  std::vector<double> moments_;  ///< per node: 3 x coefficient count (b-major)
};

}  // namespace telltale::aero
