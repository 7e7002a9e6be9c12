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
#include <mutex>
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
  /// The interaction lists of one set of target points (their octree, the far pairs taken
  /// by expansions and the near pairs summed directly) and what they will cost, counted
  /// before anything is evaluated: the input of the auto evaluator's choice
  /// (aero/detail/induced_velocity.h).
  struct Plan {
    std::vector<int> order;  ///< target points in tree order
    std::vector<Node> nodes;
    std::vector<std::vector<int>> far, near;  ///< per target node: source nodes
    double near_pairs = 0.0;                  ///< segment-point pairs summed directly
    double m2l_terms = 0.0;                   ///< multiply-adds of the far pairs' translations
    int points = 0;
  };
  SegmentTree(const SegmentSet& segments, CoreModel model, const TreeSettings& settings);
  /// Velocity at `points` [m/s], ADDED to `velocity`; OpenMP over target clusters.
  void add_velocity(const std::vector<Vec3>& points, std::vector<Vec3>& velocity, int threads) const;
  Plan plan(const std::vector<Vec3>& points) const;
  /// add_velocity with the lists of plan(points).
  void add_velocity(const Plan& plan, const std::vector<Vec3>& points, std::vector<Vec3>& velocity,
                    int threads) const;
  int segment_count() const { return s_.size(); }
  /// Coefficients per expansion (multi-indices of degree <= order): the L2P and M2M cost
  /// per point and segment.
  int coefficient_count() const;
  /// Whether the source moments exist yet (plan() alone does not build them).
  bool moments_built() const { return !moments_.empty(); }
  /// Velocity at one point (cluster-point interactions down the source tree).
  Vec3 velocity_at(const Vec3& p) const;
  int node_count() const { return static_cast<int>(nodes_.size()); }

 private:
  SegmentSet s_;  ///< the segments in tree order
  CoreModel model_;
  TreeSettings settings_;
  std::vector<Node> nodes_;
  /// Per node: 3 x coefficient count (b-major); built on first use (moments()), so that a
  /// plan() alone, the auto evaluator's cost estimate, does not pay for them.
  mutable std::vector<double> moments_;
  mutable std::once_flag moments_once_;
  const std::vector<double>& moments() const;
  void build_moments() const;
};

}  // namespace telltale::aero
