// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/detail/reef_search.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "vpp/detail/roots.h"
#include "vpp/reef.h"

namespace telltale::vpp::detail {
namespace {

// The heel limit binds at the unreefed sail when its optimum is infeasible or within
// twice the feasibility step's band of the limit (1 %): only then is a reef searched.
constexpr double kBindingBand = 2.0 * kFeasibilityBand;
// The golden-section score of an infeasible reef: below every feasible one (|drive / (q S)|
// is far below 10), less so the less it heels, so that the search moves towards more reef.
constexpr double kInfeasibleScore = -10.0;

}  // namespace

Evaluator& ReefEvaluators::at(double f) {
  auto& e = evaluators_[reef_sail_ >= 0 ? f : 1.0];
  if (!e) {
    coupling::Case c = base_;
    if (reef_sail_ >= 0 && f < 1.0) {
      auto& plan = c.sails[static_cast<size_t>(reef_sail_)].plan;
      plan = reefed_plan(plan, f);
    }
    e = std::make_unique<Evaluator>(std::move(c), o_, reference_areas_);
  }
  return *e;
}

void ReefEvaluators::forget() {
  for (auto& [f, e] : evaluators_) e->forget();
  if (joint_) joint_->forget();
}

int ReefEvaluators::steps_taken() const {
  int n = 0;
  for (const auto& [f, e] : evaluators_) n += e->steps_taken();
  return n + (joint_ ? joint_->steps_taken() : 0);
}

Evaluator& ReefEvaluators::joint() {
  if (!joint_) joint_ = std::make_unique<Evaluator>(base_, o_, reference_areas_, reef_sail_);
  return *joint_;
}

ReefSearchResult joint_reef(ReefEvaluators& evaluators, const std::vector<TrimVariable>& vars,
                            const BestTrimOptions& o, const TrimOptimizerOptions& topt, double aws,
                            double awa, double start_luff) {
  const auto& b = o.bounds;
  const size_t n = vars.size();
  Evaluator& ev = evaluators.joint();
  const int steps0 = ev.steps_taken();
  const int budget0 = ev.runs_at_budget();
  std::set<double> factors;
  const TrimFunction g = [&](const std::vector<double>& x) {
    factors.insert(x[n]);
    return optimiser_moment_Nm(ev.evaluate(x, aws, awa), o.heeling_moment_limit_Nm) /
               o.heeling_moment_limit_Nm -
           1.0;
  };
  // The first simplex's reef step: the same fraction of its range as the trim's steps.
  std::vector<TrimVariable> jv = vars;
  const double frac = vars[0].initial_step / (vars[0].upper - vars[0].lower);
  jv.push_back({"reef_luff", b.reef_min, b.reef_max, std::clamp(start_luff, b.reef_min, b.reef_max),
                frac * (b.reef_max - b.reef_min)});
  const double q = evaluators.dynamic_pressure_Pa(aws);
  const TrimOptimizer optimizer(jv, topt);
  const auto r = optimizer.maximise(
      [&](const std::vector<double>& x) {
        factors.insert(x[n]);
        return optimiser_drive_N(ev.evaluate(x, aws, awa)) / (q * ev.reference_area_m2());
      },
      g);
  if (r.status == TrimOptimizerStatus::kFailed &&
      (r.x.empty() || r.message.rfind("objective or constraint threw", 0) == 0))
    throw RunError(Termination::kAborted, r.message);
  AwaOptimum a = feasible_optimum(ev, r, o, aws, awa);  // eased, then reefed to reef_min if still over
  factors.insert(a.x[n]);
  a.row.reef_evaluations = static_cast<int>(factors.size());
  a.row.steps = ev.steps_taken() - steps0;
  a.row.runs_at_budget = ev.runs_at_budget() - budget0;
  ReefSearchResult out;
  out.best_luff = a.row.reef;
  out.tried.emplace(out.best_luff, std::move(a));
  return out;
}

ReefSearchResult search_reef(ReefEvaluators& evaluators, const std::vector<TrimVariable>& vars,
                             const BestTrimOptions& o, const TrimOptimizerOptions& topt, double aws,
                             double awa, bool search, double luff_tolerance) {
  const auto& b = o.bounds;
  const double q = evaluators.dynamic_pressure_Pa(aws);
  ReefSearchResult out;
  auto at_reef = [&](double f) -> const AwaOptimum& {
    if (auto it = out.tried.find(f); it != out.tried.end()) return it->second;
    AwaOptimum a = optimise_trim(evaluators.at(f), vars, o, topt, aws, awa);
    if (search) a.row.reef = f;
    return out.tried.emplace(f, std::move(a)).first->second;
  };
  auto score = [&](double f) {
    const BestTrimRow& r = at_reef(f).row;
    if (row_infeasible(r)) return kInfeasibleScore - r.heeling_moment_Nm / o.heeling_moment_limit_Nm;
    return r.drive_N / (q * table_reference(evaluators.reference_areas()));
  };
  out.best_luff = search ? b.reef_max : 1.0;
  const BestTrimRow& top = at_reef(out.best_luff).row;
  if (!search ||
      (!row_infeasible(top) && top.heeling_moment_Nm < (1.0 - kBindingBand) * o.heeling_moment_limit_Nm))
    return out;
  // The limit binds: the luff factor of maximum drive, by golden section (a reef changes
  // the geometry, so each point is a trim optimisation of its own Runner). The unreefed
  // point stays a candidate; if every point tried is infeasible, the deepest reef is
  // tried too (the least heeling).
  (void)golden_max(score, b.reef_min, b.reef_max, luff_tolerance);
  auto best_of = [&] {
    double f_best = b.reef_max, s_best = -1e300;
    for (const auto& [f, a] : out.tried)
      if (const double sc = score(f); sc > s_best) s_best = sc, f_best = f;
    return f_best;
  };
  out.best_luff = best_of();
  if (score(out.best_luff) <= kInfeasibleScore) {
    (void)at_reef(b.reef_min);
    out.best_luff = best_of();
  }
  return out;
}

}  // namespace telltale::vpp::detail
