// SPDX-License-Identifier: GPL-3.0-or-later
// Direct sum or treecode behind one entry point (aero/detail/induced_velocity.h).
#include "aero/detail/induced_velocity.h"

#include <algorithm>
#include <cmath>

namespace telltale::aero {
namespace {

/// The treecode runs only where its estimate is below this fraction of N x M: the model is
/// 10 % off at the small end of its fit, and the plan's own cost (a few % of a direct sum,
/// paid whichever runs) is not in it; with 1.0 one of the default sloop's smaller evaluations
/// went to the tree from step 171 (forces 6e-10 from the direct run's, no gain measurable).
constexpr double kTreeMustCost = 0.8;

TreeSettings tree_settings(const Options& o) {
  TreeSettings s;
  s.opening_angle = o.tree_opening_angle;
  s.order = o.tree_order;
  s.leaf_size = o.tree_leaf_size;
  return s;
}

}  // namespace

double tree_cost_pairs(double near_pairs, double m2l_terms, double points, double segments_to_expand,
                       int coefficients) {
  return near_pairs + kM2lTermPairs * m2l_terms +
         kCoefficientPairs * coefficients * (points + segments_to_expand);
}

void WakeEvaluatorStats::add(const WakeEvaluatorStats& o) {
  direct_evaluations += o.direct_evaluations;
  tree_evaluations += o.tree_evaluations;
  tree_sampled_error = std::max(tree_sampled_error, o.tree_sampled_error);
  if (o.largest_pairs > largest_pairs) {
    largest_pairs = o.largest_pairs;
    largest_tree_cost_pairs = o.largest_tree_cost_pairs;
    largest_by_tree = o.largest_by_tree;
  }
}

std::string WakeEvaluatorStats::evaluators() const {
  if (direct_evaluations > 0 && tree_evaluations > 0) return "direct and treecode";
  if (tree_evaluations > 0) return "treecode";
  return direct_evaluations > 0 ? "direct" : "none";
}

InducedVelocity::InducedVelocity(const SegmentSet& segments, const Options& opt, WakeEvaluatorStats* stats)
    : segments_(segments), opt_(opt), stats_(stats) {}

InducedVelocity::~InducedVelocity() = default;

bool InducedVelocity::uses_tree() const {
  // A set that fits in one leaf would be summed directly by the tree as well.
  return opt_.velocity_evaluator == VelocityEvaluator::kTreecode && segments_.size() > opt_.tree_leaf_size;
}

SegmentTree& InducedVelocity::tree() const {
  if (!tree_) tree_ = std::make_unique<SegmentTree>(segments_, opt_.core_model, tree_settings(opt_));
  return *tree_;
}

void InducedVelocity::add(const std::vector<Vec3>& points, std::vector<Vec3>& velocity) const {
  if (points.empty() || segments_.size() == 0) return;
  WakeEvaluatorStats record;
  record.largest_pairs = double(segments_.size()) * double(points.size());
  const bool may_tree = opt_.velocity_evaluator != VelocityEvaluator::kDirect &&
                        segments_.size() > opt_.tree_leaf_size && int(points.size()) > opt_.tree_leaf_size;
  bool by_tree = false;
  if (may_tree || uses_tree()) {
    const bool expanded = tree_ != nullptr && tree_->moments_built();
    const SegmentTree::Plan plan = tree().plan(points);
    record.largest_tree_cost_pairs =
        tree_cost_pairs(plan.near_pairs, plan.m2l_terms, double(points.size()),
                        expanded ? 0.0 : double(segments_.size()), tree_->coefficient_count());
    by_tree = uses_tree() || record.largest_tree_cost_pairs < kTreeMustCost * record.largest_pairs;
    if (by_tree) add_by_tree(points, velocity, plan, record);
  }
  if (!by_tree) add_induced_velocity(segments_, opt_.core_model, points, velocity, opt_.threads);
  record.largest_by_tree = by_tree;
  (by_tree ? record.tree_evaluations : record.direct_evaluations) = 1;
  if (stats_) stats_->add(record);
}

void InducedVelocity::add_by_tree(const std::vector<Vec3>& points, std::vector<Vec3>& velocity,
                                  const SegmentTree::Plan& plan, WakeEvaluatorStats& record) const {
  const std::vector<Vec3> before = velocity;  // the tree's share at every point: velocity - before
  tree_->add_velocity(plan, points, velocity, opt_.threads);
  // The plan's samples: evenly spread targets summed directly (16 N pairs, cheap).
  const std::vector<size_t>& at = plan.sample_at;
  const std::vector<Vec3>& direct = plan.sample_velocity;
  const size_t n = at.size();
  // The error in units of the rms speed over ALL the points (the tolerance's definition,
  // tests/aero/treecode_test.cpp), from the tree's own result: 16 samples would make a noisy
  // denominator.
  double rms = 0.0, worst = 0.0;
  for (size_t k = 0; k < points.size(); ++k) rms += (velocity[k] - before[k]).squaredNorm();
  rms = std::sqrt(rms / double(points.size()));
  for (size_t k = 0; k < n; ++k)
    worst = std::max(worst, (velocity[at[k]] - before[at[k]] - direct[k]).norm());
  record.tree_sampled_error = rms > 0.0 ? worst / rms : 0.0;
}

void add_induced_velocity(const SegmentSet& segments, const Options& opt, const std::vector<Vec3>& points,
                          std::vector<Vec3>& velocity, WakeEvaluatorStats* stats) {
  InducedVelocity(segments, opt, stats).add(points, velocity);
}

}  // namespace telltale::aero
