// SPDX-License-Identifier: GPL-3.0-or-later
// The one entry point for the velocity that a set of vortex segments induces at many points
// (docs/theory.md §3): the wake on its own points (convection), the wake on the collocation
// points (right-hand side), the sails and the wake on off-body points. Summed directly or by
// the treecode (aero/detail/treecode.h), as Options::velocity_evaluator says; the treecode
// sums every pair near by with the same regularised kernel as the direct sum, so the two
// agree near the sheets. The influence matrix does not go through here: it stays direct.
#pragma once
#include <memory>
#include <vector>

#include "aero/detail/biot_savart.h"
#include "aero/options.h"

namespace telltale::aero {

class SegmentTree;

/// The segments' velocity field, ready to be evaluated at any set of points (the tree, if
/// any, is built once here and reused by every add()). Keeps a reference to `segments`
/// (direct sum): they must outlive it.
class InducedVelocity {
 public:
  InducedVelocity(const SegmentSet& segments, const Options& opt);
  ~InducedVelocity();
  InducedVelocity(const InducedVelocity&) = delete;
  InducedVelocity& operator=(const InducedVelocity&) = delete;
  /// Velocity at `points` [m/s], ADDED to `velocity` (same size); honours the active
  /// cancellation token (core/cancel.h) as the direct sum does.
  void add(const std::vector<Vec3>& points, std::vector<Vec3>& velocity) const;
  bool uses_tree() const { return tree_ != nullptr; }

 private:
  const SegmentSet& segments_;
  CoreModel model_;
  int threads_;
  std::unique_ptr<SegmentTree> tree_;
};

/// One evaluation: InducedVelocity(segments, opt).add(points, velocity).
void add_induced_velocity(const SegmentSet& segments, const Options& opt, const std::vector<Vec3>& points,
                          std::vector<Vec3>& velocity);

}  // namespace telltale::aero
