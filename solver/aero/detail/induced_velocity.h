// SPDX-License-Identifier: GPL-3.0-or-later
// The one entry point for the velocity that a set of vortex segments induces at many points
// (docs/theory.md §3): the wake on its own points (convection), the wake on the collocation
// points (right-hand side), the sails and the wake on off-body points. Summed directly or by
// the treecode (aero/detail/treecode.h), as Options::velocity_evaluator says, or, for "auto",
// by whichever the treecode's own pair counts say is cheaper for these segments at these
// points; the treecode sums every pair near by with the same regularised kernel as the
// direct sum, so the two agree near the sheets. The influence matrix does not go through
// here: it stays direct.
#pragma once
#include <memory>
#include <vector>

#include "aero/detail/biot_savart.h"
#include "aero/detail/treecode.h"
#include "aero/options.h"
#include "aero/solver.h"

namespace telltale::aero {

/// The treecode's cost of one evaluation in direct pairs (one segment at one point by the
/// direct kernel), from the counts of its plan (SegmentTree::Plan): the pairs it sums
/// directly, its M2L terms, and the expansion coefficients of every point (L2P) and, when
/// the moments are still to be built, every segment (docs/theory.md §3, the weights measured
/// by bench/sloop_wake_bench calibrate).
double tree_cost_pairs(double near_pairs, double m2l_terms, double points, double segments_to_expand,
                       int coefficients);

/// The segments' velocity field, ready to be evaluated at any set of points (the tree, if
/// any, is built on the first add() that uses it and reused by every later one). Keeps a
/// reference to `segments` (direct sum): they must outlive it. Not for concurrent use.
class InducedVelocity {
 public:
  /// `stats`, if given, records every evaluation (the evaluator chosen, the tree's sampled
  /// error); it must outlive this.
  InducedVelocity(const SegmentSet& segments, const Options& opt, WakeEvaluatorStats* stats = nullptr);
  ~InducedVelocity();
  InducedVelocity(const InducedVelocity&) = delete;
  InducedVelocity& operator=(const InducedVelocity&) = delete;
  /// Velocity at `points` [m/s], ADDED to `velocity` (same size); honours the active
  /// cancellation token (core/cancel.h) as the direct sum does. Where the direct sum is
  /// chosen the result is the direct sum's, bit for bit.
  void add(const std::vector<Vec3>& points, std::vector<Vec3>& velocity) const;
  /// "treecode" forced (and more segments than a leaf): every add() uses the tree.
  bool uses_tree() const;

 private:
  SegmentTree& tree() const;
  /// The tree's velocity, and at kTreeErrorSamples of the points the direct sum's: the
  /// largest difference / their rms speed into the stats.
  void add_by_tree(const std::vector<Vec3>& points, std::vector<Vec3>& velocity,
                   const SegmentTree::Plan& plan, WakeEvaluatorStats& record) const;

  const SegmentSet& segments_;
  Options opt_;
  WakeEvaluatorStats* stats_;
  mutable std::unique_ptr<SegmentTree> tree_;
};

/// One evaluation: InducedVelocity(segments, opt, stats).add(points, velocity).
void add_induced_velocity(const SegmentSet& segments, const Options& opt, const std::vector<Vec3>& points,
                          std::vector<Vec3>& velocity, WakeEvaluatorStats* stats = nullptr);

}  // namespace telltale::aero
