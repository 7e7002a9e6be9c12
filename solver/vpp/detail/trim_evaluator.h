// SPDX-License-Identifier: GPL-3.0-or-later
// The best-trim table's evaluations (docs/vpp.md §5): one continued coupled run per trim
// (coupling::Runner::apply_trim), its loads as a table row, and one AWA's trim
// optimisation on one geometry (COBYLA, then the feasibility step). Internal to
// best_trim.cpp and reef_search.cpp.
#pragma once
#include <algorithm>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "coupling/runner.h"
#include "vpp/best_trim.h"
#include "vpp/trim_optimizer.h"

namespace telltale::vpp::detail {

/// The sum of the sails' areas: the table's reference area.
double table_reference(const std::vector<double>& areas);

struct Evaluation {
  BestTrimRow row;  // forces and coefficients; trims and reef filled
  int steps = 0;
  bool refused = false;    // not run: the sails touch (Evaluator::refused)
  bool converged = false;  // the run met the coupled criteria (not its step budget)
  /// The run began from a converged flying shape and ended at its step budget: that trim
  /// has no equilibrium within reach (a backed sail creeping to windward, docs/vpp.md
  /// §5.1d, §5.1f). Its forces are a drifting state's, not the trim's: the optimiser sees it
  /// as infeasible (optimiser_drive, optimiser_moment) and a row of it is kNoEquilibrium.
  bool no_equilibrium = false;
};

/// BestTrimRow::run_end of an evaluation.
inline const char* run_end(const Evaluation& e) {
  return e.refused ? "refused" : e.converged ? "converged" : "step_limit";
}

/// The status of a row whose trim was refused because its sails touch.
inline constexpr const char* kSailsTouch = "infeasible:sails_touch";
/// The status of a row whose trim's run has no equilibrium within reach (every trim tried
/// over the limit or creeping): Evaluation::no_equilibrium.
inline constexpr const char* kNoEquilibrium = "infeasible:no_equilibrium";
/// A row no trim within the bounds made feasible: "infeasible" (the fully de-powered trim,
/// over the limit) or kSailsTouch.
inline bool row_infeasible(const BestTrimRow& r) {
  return r.status == "infeasible" || r.status == kSailsTouch || r.status == kNoEquilibrium;
}

/// What the optimiser (COBYLA's objective and constraint, the feasibility step) sees of an
/// evaluation: its drive and heeling moment, except for a trim with no equilibrium within
/// reach (Evaluation::no_equilibrium), which is infeasible as a refused one is: no drive, and
/// at least twice the limit, so that COBYLA moves away from it and the feasibility step never
/// ends on it. The row itself keeps the run's measured forces.
inline double optimiser_drive_N(const Evaluation& e) {
  return e.no_equilibrium ? 0.0 : e.row.drive_N;
}
inline double optimiser_moment_Nm(const Evaluation& e, double limit_Nm) {
  return e.no_equilibrium ? std::max(e.row.heeling_moment_Nm, 2.0 * limit_Nm) : e.row.heeling_moment_Nm;
}

/// The table's reference areas, shared by every evaluator of one table (one per reef as a
/// shorter luff) and owned by all of them: filled by the first evaluation of the first one.
using SharedAreas = std::shared_ptr<std::vector<double>>;

/// One Runner continued from trim to trim and from AWA to AWA; the runs of the current AWA
/// cached by trim. One geometry, or with `luff_sail` >= 0 the reef of that sail as a shorter
/// luff whose factor is the trim's last variable (reef_search joint): each run continues
/// from the previous one's flying shape, carried onto the new luff's mould
/// (coupling::Runner::apply_plans).
class Evaluator {
 public:
  /// The evaluator owns what it reads: a copy of the options (a reference to them dangled
  /// when a caller passed a temporary) and a share of `reference` (null: its own, the
  /// evaluator then the table's only one).
  Evaluator(coupling::Case base, BestTrimOptions o, SharedAreas reference = nullptr, int luff_sail = -1)
      : base_(std::move(base)),
        o_(std::move(o)),
        reference_(reference ? std::move(reference) : std::make_shared<std::vector<double>>()),
        luff_sail_(luff_sail) {
    base_.coupling.force_tolerance_rel = o_.run_force_tolerance_rel;  // the table's own (best_trim.h)
  }

  size_t sail_count() const { return base_.sails.size(); }
  std::vector<coupling::SailTrim> trims_of(const std::vector<double>& x) const;
  /// The trim's last variable is a reef: the force-scaling one (o.reef_sail) or the luff's.
  bool has_reef_variable() const { return o_.reef_sail >= 0 || luff_sail_ >= 0; }
  double reef_of(const std::vector<double>& x) const { return has_reef_variable() ? x.back() : 1.0; }
  wind::WindSpec wind_at(double aws, double awa) const;

  /// A continued run at trim x (the first one builds the Runner and runs from the mould).
  const Evaluation& evaluate(const std::vector<double>& x, double aws, double awa);

  const coupling::Runner& runner() const { return *runner_; }
  int steps_taken() const { return runner_ ? runner_->steps_taken() : 0; }
  /// Runs (over the evaluator's life) that ended at their step budget, not converged.
  int runs_at_budget() const { return runs_at_budget_; }
  void forget() { cache_.clear(); }
  /// Whether the next run continues the last one's flying shape: a converged run's, or one
  /// that continued an unconverged run (the relaxation from the mould still under way). A
  /// run that began from a converged shape and ended at its step budget (a creep,
  /// docs/vpp.md §5.1d) is not carried: the next run restarts the membranes from the mould.
  bool carries_shape() const { return carry_shape_; }

  /// The table's one reference area: the sails' areas at the first evaluation (the
  /// case's own trim, unreefed when the reef is searched), fixed for the table (the run's
  /// S_R follows the camber scale).
  double reference_area_m2() const { return table_reference(*reference_); }
  double dynamic_pressure_Pa(double aws) const { return 0.5 * base_.aero.air_density_kgm3 * aws * aws; }
  const std::vector<double>& sail_areas_m2() const { return *reference_; }
  std::vector<double> areas() const;

 private:
  Evaluation refused(const std::vector<double>& x, double aws, double awa, double gap_panels);
  BestTrimRow loads_row(const coupling::StepRecord& rec, double aws, double awa, double reef);
  /// The sails' plans at trim x: the drawn ones, luff_sail's reefed to x's luff factor.
  std::vector<geometry::SailPlan> plans_of(const std::vector<double>& x) const;

  coupling::Case base_;
  BestTrimOptions o_;
  SharedAreas reference_;
  int luff_sail_ = -1;
  double areas_luff_ = 1.0;      // the luff factor areas_ were measured at
  bool carry_shape_ = true;      // the next run continues the last one's flying shape
  bool last_converged_ = false;  // the last run converged (none yet: the mould's start)
  int runs_at_budget_ = 0;
  std::unique_ptr<coupling::Runner> runner_;
  std::vector<double> areas_;
  std::map<std::pair<std::pair<double, double>, std::vector<double>>, Evaluation> cache_;
};

/// One AWA's trim optimisation on one evaluator: the row is the chosen trim's own run,
/// with the status, the runs and the coupled steps spent; x its trim.
struct AwaOptimum {
  BestTrimRow row;
  std::vector<double> x;
};

/// COBYLA from `vars`, then the feasibility step (docs/vpp.md §5): the row never exceeds
/// the limit, or is the fully de-powered trim marked "infeasible".
AwaOptimum optimise_trim(Evaluator& ev, const std::vector<TrimVariable>& vars, const BestTrimOptions& o,
                         const TrimOptimizerOptions& topt, double aws, double awa);

/// The feasibility step after an optimiser's result `r` (a trim of ev's geometry), then
/// the chosen trim's row, its status and runs (its steps are the caller's to count).
AwaOptimum feasible_optimum(Evaluator& ev, const TrimOptimizerResult& r, const BestTrimOptions& o, double aws,
                            double awa);

/// The feasibility step's band below the limit: 5x the runs' force convergence (1e-3).
constexpr double kFeasibilityBand = 5e-3;

}  // namespace telltale::vpp::detail
