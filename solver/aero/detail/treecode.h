// SPDX-License-Identifier: GPL-3.0-or-later
// Velocity of many vortex segments at many points by a treecode with cluster-cluster
// interactions (docs/theory.md §3). A segment's velocity is the curl of a vector potential,
// v = curl A, A_b(x) = (1 / 4 pi) sum Gamma int dl_b / |x - y|: three Laplace potentials.
// Octrees over the segments and over the target points; a pair of clusters far enough apart
// (sum of radii / distance below the opening angle, and the sources' cores far away or their
// bounded effect, weighted by strength and direction, within an allowance of the targets'
// velocity scale) acts through Cartesian Taylor expansions of order p (lower for weak pairs):
// the sources' moments (taken exactly along each segment) are turned into a local expansion
// about the target cluster's centre, passed down the target tree and differentiated at each
// point. Everything else is summed directly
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

// The treecode's costs in direct pairs (one segment at one point by the direct kernel),
// measured by `bench/sloop_wake_bench calibrate` (wake sheets of 1.7k-50k segments, one
// thread, process CPU; docs/theory.md §3): one M2L term (a gathered coefficient times three
// moments) kM2lTermPairs, one expansion coefficient of a point (L2P, its share of the target
// tree and the traversal) or of a segment (its moments at the Gauss points, the source tree)
// kCoefficientPairs; a near pair is a direct pair (the same kernel). The weights of
// aero::tree_cost_pairs, and a pair of leaves whose M2L would cost more than its direct
// pairs is summed directly.
inline constexpr double kM2lTermPairs = 2.7;
inline constexpr double kCoefficientPairs = 4.3;

/// The largest h (1 - K(h)) / delta over h >= x delta, K(h) the regularised kernel over the
/// singular one at a distance h from a segment's line (h^2 / sqrt(h^4 + delta^4) for
/// Vatistas 2, h^2 / (h^2 + delta^2) for Vatistas 1; docs/theory.md §3). The singular velocity
/// of a segment is at most Gamma l h / (4 pi D^3), D the least distance to it, so at a point
/// at least x delta from its line the two kernels differ by at most this x Gamma l delta /
/// (4 pi D^3), in line with the segment (x = 0) or not: the treecode's bound of a far pair's
/// cores.
double core_deviation_bound(CoreModel model, double x);

class SegmentTree {
 public:
  /// Octree node over a contiguous range of (permuted) items.
  struct Node {
    Vec3 centre = Vec3::Zero();
    double radius = 0.0;      ///< bounds every item of the node about centre
    double core_reach = 0.0;  ///< sources: largest core radius x the far-field factor
    double strength = 0.0;    ///< sources: sum |Gamma| l [m^3/s]
    int begin = 0, end = 0;   ///< item range (tree order)
    std::array<int, 8> child{-1, -1, -1, -1, -1, -1, -1, -1};
    int children = 0;
    bool leaf() const { return children == 0; }
  };
  /// A source node's core strength by segment direction (docs/theory.md §3): its segments
  /// binned to the nearest of kCoreBins line directions (the cube's 3 axes, 6 face and 4 body
  /// diagonals), per bin sum |Gamma| l delta and the cosine of its members' largest angle from
  /// the bin's direction (1 if empty).
  static constexpr int kCoreBins = 13;
  struct CoreBins {
    std::array<double, kCoreBins> strength{};  ///< [m^4/s]
    std::array<double, kCoreBins> cos_spread{};
    double core_max = 0.0;  ///< the largest core radius [m]
  };
  /// The interaction lists of one set of target points (their octree, the far pairs taken
  /// by expansions and the near pairs summed directly) and what they will cost, counted
  /// before anything is evaluated: the input of the auto evaluator's choice
  /// (aero/detail/induced_velocity.h).
  struct Plan {
    std::vector<int> order;  ///< target points in tree order
    std::vector<Node> nodes;
    std::vector<std::vector<int>> far, near;  ///< per target node: source nodes
    std::vector<std::vector<int>> far_order;  ///< per target node: each far pair's order
    /// The direct sum at kTreeErrorSamples targets, evenly spread in input order (every
    /// (M / samples)-th, along each wake's rows: kTreeErrorSamples N pairs): their rms is the
    /// targets' velocity scale [m/s], which sets the pairs' error allowance (docs/theory.md
    /// §3), and they are the run-time error check's reference (aero/detail/induced_velocity.h).
    std::vector<size_t> sample_at;
    std::vector<Vec3> sample_velocity;
    double velocity_scale = 0.0;
    int core_weighted_pairs = 0;  ///< far pairs inside the distance margin, accepted by strength
    double near_pairs = 0.0;      ///< segment-point pairs summed directly
    double m2l_terms = 0.0;       ///< multiply-adds of the far pairs' translations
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
  std::vector<CoreBins> bins_;  ///< per node
  /// Per node: 3 x coefficient count (b-major); built on first use (moments()), so that a
  /// plan() alone, the auto evaluator's cost estimate, does not pay for them.
  mutable std::vector<double> moments_;
  mutable std::once_flag moments_once_;
  const std::vector<double>& moments() const;
  /// The plan's samples and velocity scale.
  void sample(const std::vector<Vec3>& points, Plan& plan) const;
  void build_moments() const;
};

}  // namespace telltale::aero
