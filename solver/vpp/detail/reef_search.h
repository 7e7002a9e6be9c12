// SPDX-License-Identifier: GPL-3.0-or-later
// The reef as a shorter luff searched at one AWA (vpp.reef_search "luff", docs/vpp.md §5
// "Reef"): when the heel limit binds at the unreefed sail, a golden section over the luff
// factor in [reef_min, reef_max], each of its points the trim optimisation of that reef's
// own geometry (one Evaluator, one Runner, per luff factor tried, each continuing across
// the AWAs). Internal to best_trim.cpp.
#pragma once
#include <map>
#include <memory>
#include <vector>

#include "vpp/detail/trim_evaluator.h"

namespace telltale::vpp::detail {

/// The table's evaluators: one per reef geometry (the one fixed reef or none, or with the
/// luff search every luff factor tried), sharing the table's reference areas.
class ReefEvaluators {
 public:
  /// `o` is copied, as each evaluator copies it; reef_sail >= 0 makes each luff factor its
  /// own geometry (vpp/reef.h), -1 one evaluator for every factor.
  ReefEvaluators(coupling::Case base, BestTrimOptions o, int reef_sail)
      : base_(std::move(base)), o_(std::move(o)), reef_sail_(reef_sail) {}

  Evaluator& at(double luff_factor);
  /// The joint search's one evaluator (reef_search joint): the luff factor of reef_sail its
  /// trims' last variable, every run continued from the previous one's flying shape.
  Evaluator& joint();
  void clear() {  ///< fresh runs from the mould
    evaluators_.clear();
    joint_.reset();
  }
  void forget();            ///< the cached runs of the AWA just done
  int steps_taken() const;  ///< the coupled steps of every geometry's Runner
  size_t size() const { return evaluators_.size(); }
  const std::vector<double>& reference_areas() const { return *reference_areas_; }
  double dynamic_pressure_Pa(double aws) const { return 0.5 * base_.aero.air_density_kgm3 * aws * aws; }

 private:
  coupling::Case base_;
  BestTrimOptions o_;
  int reef_sail_;
  // The table's, from its first evaluation; each evaluator holds a share.
  SharedAreas reference_areas_ = std::make_shared<std::vector<double>>();
  std::map<double, std::unique_ptr<Evaluator>> evaluators_;
  std::unique_ptr<Evaluator> joint_;
};

/// Every reef tried at one AWA (its trim optimisation, each from the same start) and the
/// one chosen.
struct ReefSearchResult {
  std::map<double, AwaOptimum> tried;
  double best_luff = 1.0;
  const AwaOptimum& best() const { return tried.at(best_luff); }
};

/// The luff factor as one of COBYLA's variables (reef_search joint), from `start_luff`, on
/// the one joint() evaluator: every run, whatever its factor, continues the previous one's
/// flying shape carried onto its luff's mould; then the feasibility step, eased and then
/// reefed along its line to reef_min as the force-scaling reef's. `tried` holds the chosen
/// factor only, its row's reef_evaluations the distinct factors run.
ReefSearchResult joint_reef(ReefEvaluators& evaluators, const std::vector<TrimVariable>& vars,
                            const BestTrimOptions& o, const TrimOptimizerOptions& topt, double aws,
                            double awa, double start_luff);

/// The unreefed trim optimisation (reef_max with the search, else 1); with `search` and
/// the limit binding there, the golden section over the luff factor.
ReefSearchResult search_reef(ReefEvaluators& evaluators, const std::vector<TrimVariable>& vars,
                             const BestTrimOptions& o, const TrimOptimizerOptions& topt, double aws,
                             double awa, bool search, double luff_tolerance);

}  // namespace telltale::vpp::detail
