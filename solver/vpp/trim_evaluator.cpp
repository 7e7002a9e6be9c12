// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/detail/trim_evaluator.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>

#include "geometry/centre_of_effort.h"
#include "vpp/reef.h"

namespace telltale::vpp::detail {
namespace {

// Area of a structured grid's bilinear panels (half the cross product of the diagonals).
double grid_area_m2(const StructuredGrid& g) {
  double a = 0.0;
  for (int j = 0; j + 1 < g.nj; ++j)
    for (int i = 0; i + 1 < g.ni; ++i)
      a += 0.5 * (g.at(i + 1, j + 1) - g.at(i, j)).cross(g.at(i, j + 1) - g.at(i + 1, j)).norm();
  return a;
}

}  // namespace

double table_reference(const std::vector<double>& areas) {
  double a = 0.0;
  for (double x : areas) a += x;
  return a;
}

std::vector<coupling::SailTrim> Evaluator::trims_of(const std::vector<double>& x) const {
  std::vector<coupling::SailTrim> t(sail_count());
  for (size_t k = 0; k < t.size(); ++k) {
    t[k].sheeting_delta_deg = x[3 * k];
    t[k].twist_delta_deg = x[3 * k + 1];
    t[k].camber_scale = x[3 * k + 2];
  }
  return t;
}

wind::WindSpec Evaluator::wind_at(double aws, double awa) const {
  wind::WindSpec w = base_.wind;
  w.mode = wind::WindMode::kApparentDirect;
  w.apparent_speed_mps = aws;
  w.apparent_angle_deg = awa;
  return w;
}

std::vector<geometry::SailPlan> Evaluator::plans_of(const std::vector<double>& x) const {
  std::vector<geometry::SailPlan> plans;
  for (const auto& s : base_.sails) plans.push_back(s.plan);
  if (luff_sail_ >= 0 && x.back() < 1.0) {
    auto& p = plans[static_cast<size_t>(luff_sail_)];
    p = reefed_plan(p, x.back());
  }
  return plans;
}

const Evaluation& Evaluator::evaluate(const std::vector<double>& x, double aws, double awa) {
  const auto key = std::make_pair(std::make_pair(aws, awa), x);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  const int before = runner_ ? runner_->steps_taken() : 0;
  const double luff = luff_sail_ >= 0 ? x.back() : 1.0;
  if (!runner_) {
    // The first run of this geometry: a refusal here (its sails touch) ends the table, as
    // any invalid case does; there is no run yet to measure the table's areas on.
    coupling::Case c = base_;
    const auto plans = plans_of(x);
    for (size_t k = 0; k < plans.size(); ++k) c.sails[k].plan = plans[k];
    c.wind = wind_at(aws, awa);
    c.trims = trims_of(x);
    runner_ = std::make_unique<coupling::Runner>(std::move(c));
  } else {
    try {
      // Not carried after a creep (carries_shape(): a backed main's luff creeping to
      // windward, docs/vpp.md §5.1d, would pass its drift on to every later trim).
      const auto start =
          carry_shape_ ? coupling::Runner::TrimStart::kCarryShape : coupling::Runner::TrimStart::kFromMould;
      if (luff_sail_ >= 0)
        runner_->apply_plans(plans_of(x), trims_of(x), base_.attitude, wind_at(aws, awa), 1, start);
      else
        runner_->apply_trim(trims_of(x), base_.attitude, wind_at(aws, awa), 1, start);
    } catch (const coupling::SailsTouchError& e) {  // the runner is left at the last trim run
      return cache_.emplace(key, refused(x, aws, awa, e.gap_panels())).first->second;
    }
  }
  if (luff != areas_luff_) areas_.clear();  // a new luff: its own areas (loads_row)
  areas_luff_ = luff;
  const coupling::RunSummary& s = runner_->run();
  if (s.termination != Termination::kConverged && s.termination != Termination::kStepLimit)
    throw RunError(s.termination,
                   "the coupled run at AWA " + std::to_string(awa) + " deg stopped: " + s.message);
  // Restart from the mould only after a run that began from a converged shape and ended at
  // its budget: that trim has no equilibrium within reach (a creep). A run that continued
  // an unconverged one (the relaxation from the mould still going) is carried on.
  const bool converged = s.termination == Termination::kConverged;
  const bool creep = !converged && last_converged_;
  carry_shape_ = converged || !last_converged_;
  last_converged_ = converged;
  if (!converged) ++runs_at_budget_;
  Evaluation e;
  e.converged = converged;
  e.no_equilibrium = creep;
  e.steps = runner_->steps_taken() - before;
  e.row = loads_row(s.history.back(), aws, awa, reef_of(x));
  e.row.trims = trims_of(x);
  e.row.reef = reef_of(x);
  return cache_.emplace(key, std::move(e)).first->second;
}

// A trim whose sails come within aero.wake_standoff_fraction of a panel of each other (a
// genoa's leech laid onto an eased main), refused by the Runner (aero/sail_gap.h): no room
// for the wake between them, its near-wake ring (in the influence matrix) on the other
// sail, and the run would diverge (docs/vpp.md §5.1c). Not run: no drive, and a heeling moment of 1 to 2 x
// the limit as the gap closes, so that COBYLA moves away from it and the feasibility step never ends on it.
Evaluation Evaluator::refused(const std::vector<double>& x, double aws, double awa, double gap_panels) {
  if (areas_.empty()) areas_ = areas();
  if (reference_->empty()) *reference_ = areas_;
  Evaluation e;
  e.refused = true;
  e.row.aws_mps = aws;
  e.row.awa_deg = awa;
  e.row.status = kSailsTouch;
  e.row.heeling_moment_Nm =
      o_.heeling_moment_limit_Nm * (2.0 - std::max(0.0, gap_panels) / base_.aero.wake_standoff_fraction);
  e.row.trims = trims_of(x);
  e.row.reef = reef_of(x);
  e.row.sail_cl.assign(sail_count(), 0.0);
  e.row.sail_cd.assign(sail_count(), 0.0);
  e.row.sail_cd_viscous.assign(sail_count(), 0.0);
  return e;
}

std::vector<double> Evaluator::areas() const {
  std::vector<double> a;
  for (const auto& st : runner_->snapshot().sails) a.push_back(grid_area_m2(st.mould_aero));
  return a;
}

BestTrimRow Evaluator::loads_row(const coupling::StepRecord& rec, double aws, double awa, double reef) {
  if (areas_.empty()) areas_ = areas();  // this geometry's own (a reef's: smaller)
  if (reference_->empty()) *reference_ = areas_;
  const double q = dynamic_pressure_Pa(aws);
  const double s_ref = reference_area_m2();
  Vec3 f = Vec3::Zero(), m = Vec3::Zero();
  double lift = 0.0, drag = 0.0, viscous = 0.0;
  BestTrimRow row;
  row.aws_mps = aws;
  row.awa_deg = awa;
  for (size_t k = 0; k < rec.sails.size(); ++k) {
    const aero::Loads& l = rec.sails[k];
    double scale = 1.0;
    Vec3 shift = Vec3::Zero();  // the reefed sail's CE moves towards its tack by the factor reef
    if (static_cast<int>(k) == o_.reef_sail) {
      scale = reef * reef;
      const double z_tack = base_.sails[k].plan.tack_gff_m.z();
      if (std::isfinite(l.centre_of_effort_gff_m.z()))
        shift.z() = (reef - 1.0) * (l.centre_of_effort_gff_m.z() - z_tack);
    }
    f += scale * l.force_gff_N;
    m += scale * (l.moment_gff_Nm + shift.cross(l.force_gff_N));
    // With the boundary layer on, the loads include the wall shear; its drag is the
    // viscous part (coupling/runner.h StepRecord::viscous_sails), the rest the lattice's.
    const double dv = rec.viscous && k < rec.viscous_sails.size() ? rec.viscous_sails[k].drag_N : 0.0;
    lift += scale * l.lift_N;
    drag += scale * l.drag_N;
    viscous += scale * dv;
    // Per sail on its own area: reef^2 scales lift and area alike, so these are unscaled.
    row.sail_cl.push_back(l.lift_N / (q * areas_[k]));
    row.sail_cd.push_back(l.drag_N / (q * areas_[k]));
    row.sail_cd_viscous.push_back(dv / (q * areas_[k]));
  }
  row.cl = lift / (q * s_ref);
  row.cd_induced = (drag - viscous) / (q * s_ref);
  row.cd_viscous = viscous / (q * s_ref);
  row.drive_N = -f.x();
  row.side_N = std::abs(f.y());
  row.heeling_moment_Nm = std::abs(m.x()) + row.side_N * o_.clr_depth_m;
  // The one centre of effort (geometry/centre_of_effort.h), in the rig's plane: the
  // run's total CE lies in it.
  const Vec3 ce = geometry::centre_of_effort_gff_m(f, m, rec.total.centre_of_effort_gff_m.y());
  row.ce_height_m = std::isfinite(ce.z()) ? ce.z() : 0.0;
  return row;
}

namespace {

std::string status_name(TrimOptimizerStatus s) {
  switch (s) {
    case TrimOptimizerStatus::kConverged:
      return "converged";
    case TrimOptimizerStatus::kMaxEvaluations:
      return "max_evaluations";
    case TrimOptimizerStatus::kInfeasible:
      return "infeasible";
    case TrimOptimizerStatus::kFailed:
      return "failed";
  }
  return "failed";
}

// The feasibility step after the optimiser (docs/vpp.md §5): COBYLA may end a hair over
// the heeling-moment limit (its constraint tolerance, and a continued run's moment moves
// by the run's own convergence from one path to the next). Along the straight line from
// x0 (over the limit, g0 > 0) to the de-powered end x1, the smallest step t in [0, 1]
// whose run is within the limit, by regula falsi with the Illinois halving, always
// keeping the feasible end. It stops when -kFeasibilityBand <= g <= 0 or after
// kFeasibilityRuns runs, and returns the feasible end; nullopt when no feasible end is found.
// When x1's run has no equilibrium within reach (`unsettled`: a backed sail creeping,
// docs/vpp.md §5.1f) the feasible end is looked for by bisection between the last point
// over the limit and the nearest unsettled one, at most kFeasibleEndRuns runs.
constexpr int kFeasibilityRuns = 8;
constexpr int kFeasibleEndRuns = 3;

std::optional<std::vector<double>> feasible_on_line(
    const std::vector<double>& x0, double g0, const std::vector<double>& x1, const TrimFunction& g,
    const std::function<bool(const std::vector<double>&)>& unsettled, int& runs) {
  auto at = [&](double t) {
    std::vector<double> y(x0.size());
    for (size_t i = 0; i < y.size(); ++i) y[i] = x0[i] + t * (x1[i] - x0[i]);
    return y;
  };
  double t_bad = 0.0, g_bad = g0;
  double t_ok = 1.0;
  double g_ok = g(x1);
  ++runs;
  if (g_ok > 0.0) {
    if (!unsettled(x1)) return std::nullopt;  // settled over the limit: the line cannot reach it
    double t_unsettled = 1.0;
    bool found = false;
    for (int k = 0; k < kFeasibleEndRuns && !found; ++k) {
      const double t = 0.5 * (t_bad + t_unsettled);
      const std::vector<double> y = at(t);
      const double gt = g(y);
      ++runs;
      if (unsettled(y))
        t_unsettled = t;
      else if (gt > 0.0)
        t_bad = t, g_bad = gt;
      else
        t_ok = t, g_ok = gt, found = true;
    }
    if (!found) return std::nullopt;
  }
  int side = 0;  // which end the last two steps kept (Illinois: halve the stale end's g)
  for (int k = 0; k < kFeasibilityRuns && g_ok < -kFeasibilityBand; ++k) {
    const double t = t_bad + (t_ok - t_bad) * g_bad / (g_bad - g_ok);
    const std::vector<double> y = at(t);
    const double gt = g(y);
    ++runs;
    if (gt <= 0.0 && !unsettled(y)) {
      t_ok = t;
      g_ok = gt;
      if (side == -1) g_bad *= 0.5;
      side = -1;
    } else {
      t_bad = t;
      g_bad = gt;
      if (side == 1) g_ok *= 0.5;
      side = 1;
    }
  }
  return at(t_ok);
}

}  // namespace

// One AWA's trim optimisation (detail/trim_evaluator.h).
AwaOptimum optimise_trim(Evaluator& ev, const std::vector<TrimVariable>& vars, const BestTrimOptions& o,
                         const TrimOptimizerOptions& topt, double aws, double awa) {
  const int steps0 = ev.steps_taken();
  const int budget0 = ev.runs_at_budget();
  // Objective and constraint non-dimensional (drive / (q S) and M / M_limit - 1), so
  // that COBYLA's merit function weighs them alike.
  const double q = ev.dynamic_pressure_Pa(aws);
  const TrimOptimizer optimizer(vars, topt);
  const TrimFunction g = [&](const std::vector<double>& y) {
    return optimiser_moment_Nm(ev.evaluate(y, aws, awa), o.heeling_moment_limit_Nm) /
               o.heeling_moment_limit_Nm -
           1.0;
  };
  const auto r = optimizer.maximise(
      [&](const std::vector<double>& x) {
        return optimiser_drive_N(ev.evaluate(x, aws, awa)) / (q * ev.reference_area_m2());
      },
      g);
  if (r.status == TrimOptimizerStatus::kFailed && r.x.empty())
    throw RunError(Termination::kAborted, r.message);
  if (r.status == TrimOptimizerStatus::kFailed && r.message.rfind("objective or constraint threw", 0) == 0)
    throw RunError(Termination::kAborted, r.message);
  AwaOptimum out = feasible_optimum(ev, r, o, aws, awa);
  out.row.steps = ev.steps_taken() - steps0;
  out.row.runs_at_budget = ev.runs_at_budget() - budget0;
  return out;
}

// The feasibility step and the row after COBYLA (detail/trim_evaluator.h).
AwaOptimum feasible_optimum(Evaluator& ev, const TrimOptimizerResult& r, const BestTrimOptions& o, double aws,
                            double awa) {
  const int n_sails = static_cast<int>(ev.sail_count());
  const auto& b = o.bounds;
  const TrimFunction g = [&](const std::vector<double>& y) {
    return optimiser_moment_Nm(ev.evaluate(y, aws, awa), o.heeling_moment_limit_Nm) /
               o.heeling_moment_limit_Nm -
           1.0;
  };
  // The feasibility step: the row never exceeds the limit. First de-power along sheet,
  // twist and flat together (each sail eased to its sheeting upper bound, twist to
  // its upper bound, flat to its lower one: + sheeting and twist move the leech to
  // leeward, the trimmer's easing of sheet and leech; flat is the ORC model's FLAT),
  // then, if that is not enough, along the reef. When even the fully de-powered trim
  // is over the limit (the limit is below what the bounds allow at this AWA), the row
  // is that trim, the least heeling one tried, marked "infeasible".
  std::vector<double> x = r.x;
  std::string status = status_name(r.status);
  int extra_runs = 0;
  if (const double g0 = g(x); g0 > 0.0) {
    std::vector<double> eased = x;
    for (size_t k = 0; k < static_cast<size_t>(n_sails); ++k) {
      eased[3 * k] = b.sheeting_max_deg;
      eased[3 * k + 1] = b.twist_max_deg;
      eased[3 * k + 2] = b.flat_min;
    }
    std::vector<double> last = eased;
    const auto unsettled = [&](const std::vector<double>& y) {
      return ev.evaluate(y, aws, awa).no_equilibrium;
    };
    auto y = feasible_on_line(x, g0, eased, g, unsettled, extra_runs);
    if (!y && ev.has_reef_variable()) {
      last.back() = b.reef_min;
      y = feasible_on_line(eased, g(eased), last, g, unsettled, extra_runs);
    }
    if (y) {
      x = *y;
      status += "+depowered";  // e.g. "infeasible+depowered": COBYLA ended over, the step fixed it
    } else {
      x = last;
      status = "infeasible";
    }
  }
  const Evaluation& chosen = ev.evaluate(x, aws, awa);  // cached: the chosen trim's own run
  AwaOptimum out{chosen.row, x};
  out.row.status = chosen.refused ? kSailsTouch : chosen.no_equilibrium ? kNoEquilibrium : status;
  out.row.run_end = run_end(chosen);
  out.row.evaluations = r.evaluations + extra_runs;
  out.row.reef_evaluations = 1;
  return out;
}

}  // namespace telltale::vpp::detail
