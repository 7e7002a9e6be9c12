// SPDX-License-Identifier: GPL-3.0-or-later
// Direct sum or treecode behind one entry point (aero/detail/induced_velocity.h).
#include "aero/detail/induced_velocity.h"

#include "aero/detail/treecode.h"

namespace telltale::aero {

InducedVelocity::InducedVelocity(const SegmentSet& segments, const Options& opt)
    : segments_(segments), model_(opt.core_model), threads_(opt.threads) {
  // A set that fits in one leaf would be summed directly by the tree as well.
  if (opt.velocity_evaluator == VelocityEvaluator::kTreecode && segments.size() > opt.tree_leaf_size) {
    TreeSettings s;
    s.opening_angle = opt.tree_opening_angle;
    s.order = opt.tree_order;
    s.leaf_size = opt.tree_leaf_size;
    tree_ = std::make_unique<SegmentTree>(segments, opt.core_model, s);
  }
}

InducedVelocity::~InducedVelocity() = default;

void InducedVelocity::add(const std::vector<Vec3>& points, std::vector<Vec3>& velocity) const {
  if (tree_)
    tree_->add_velocity(points, velocity, threads_);
  else
    add_induced_velocity(segments_, model_, points, velocity, threads_);
}

void add_induced_velocity(const SegmentSet& segments, const Options& opt, const std::vector<Vec3>& points,
                          std::vector<Vec3>& velocity) {
  InducedVelocity(segments, opt).add(points, velocity);
}

}  // namespace telltale::aero
