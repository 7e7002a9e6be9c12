// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/best_trim.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "coupling/runner.h"
#include "geometry/centre_of_effort.h"
#include "io/atomic_file.h"
#include "vpp/detail/roots.h"
#include "vpp/orc_sails.h"
#include "vpp/reef.h"
#include "vpp/trim_optimizer.h"

namespace telltale::vpp {
namespace {

// Area of a structured grid's bilinear panels (half the cross product of the diagonals).
double grid_area_m2(const StructuredGrid& g) {
  double a = 0.0;
  for (int j = 0; j + 1 < g.nj; ++j)
    for (int i = 0; i + 1 < g.ni; ++i)
      a += 0.5 * (g.at(i + 1, j + 1) - g.at(i, j)).cross(g.at(i, j + 1) - g.at(i + 1, j)).norm();
  return a;
}

// The sum of the sails' areas: the table's reference area.
double table_reference(const std::vector<double>& areas) {
  double a = 0.0;
  for (double x : areas) a += x;
  return a;
}

struct Evaluation {
  BestTrimRow row;  // forces and coefficients; trims and reef filled
  int steps = 0;
};

class Evaluator {
 public:
  /// `reference` is the table's reference areas, shared by every evaluator of the table
  /// (one per reef as a shorter luff): filled by the first evaluation of the first one.
  Evaluator(coupling::Case base, const BestTrimOptions& o, std::vector<double>& reference)
      : base_(std::move(base)), o_(o), reference_(reference) {}

  size_t sail_count() const { return base_.sails.size(); }

  std::vector<coupling::SailTrim> trims_of(const std::vector<double>& x) const {
    std::vector<coupling::SailTrim> t(sail_count());
    for (size_t k = 0; k < t.size(); ++k) {
      t[k].sheeting_delta_deg = x[3 * k];
      t[k].twist_delta_deg = x[3 * k + 1];
      t[k].camber_scale = x[3 * k + 2];
    }
    return t;
  }
  double reef_of(const std::vector<double>& x) const { return o_.reef_sail >= 0 ? x.back() : 1.0; }

  wind::WindSpec wind_at(double aws, double awa) const {
    wind::WindSpec w = base_.wind;
    w.mode = wind::WindMode::kApparentDirect;
    w.apparent_speed_mps = aws;
    w.apparent_angle_deg = awa;
    return w;
  }

  // A continued run at trim x (the first one builds the Runner and runs from the mould).
  const Evaluation& evaluate(const std::vector<double>& x, double aws, double awa) {
    const auto key = std::make_pair(std::make_pair(aws, awa), x);
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;
    const int before = runner_ ? runner_->steps_taken() : 0;
    if (!runner_) {
      coupling::Case c = base_;
      c.wind = wind_at(aws, awa);
      c.trims = trims_of(x);
      runner_ = std::make_unique<coupling::Runner>(std::move(c));
    } else {
      runner_->apply_trim(trims_of(x), base_.attitude, wind_at(aws, awa));
    }
    const coupling::RunSummary& s = runner_->run();
    if (s.termination != Termination::kConverged && s.termination != Termination::kStepLimit)
      throw RunError(s.termination,
                     "the coupled run at AWA " + std::to_string(awa) + " deg stopped: " + s.message);
    Evaluation e;
    e.steps = runner_->steps_taken() - before;
    e.row = loads_row(s.history.back(), aws, awa, reef_of(x));
    e.row.trims = trims_of(x);
    e.row.reef = reef_of(x);
    return cache_.emplace(key, std::move(e)).first->second;
  }

  const coupling::Runner& runner() const { return *runner_; }
  int steps_taken() const { return runner_ ? runner_->steps_taken() : 0; }
  void forget() { cache_.clear(); }

  /// The table's one reference area: the sails' areas at the first evaluation (the
  /// case's own trim, unreefed when the reef is searched), fixed for the table (the run's
  /// S_R follows the camber scale).
  double reference_area_m2() const { return table_reference(reference_); }
  double dynamic_pressure_Pa(double aws) const { return 0.5 * base_.aero.air_density_kgm3 * aws * aws; }
  const std::vector<double>& sail_areas_m2() const { return reference_; }

  std::vector<double> areas() const {
    std::vector<double> a;
    for (const auto& st : runner_->snapshot().sails) a.push_back(grid_area_m2(st.mould_aero));
    return a;
  }

 private:
  BestTrimRow loads_row(const coupling::StepRecord& rec, double aws, double awa, double reef) {
    if (areas_.empty()) areas_ = areas();  // this geometry's own (a reef's: smaller)
    if (reference_.empty()) reference_ = areas_;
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

  coupling::Case base_;
  const BestTrimOptions& o_;
  std::vector<double>& reference_;
  std::unique_ptr<coupling::Runner> runner_;
  std::vector<double> areas_;
  std::map<std::pair<std::pair<double, double>, std::vector<double>>, Evaluation> cache_;
};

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
// kFeasibilityRuns runs, and returns the feasible end; nullopt when x1 itself is over.
constexpr double kFeasibilityBand = 5e-3;  // of the limit: 5x the runs' force convergence (1e-3)
constexpr int kFeasibilityRuns = 8;
constexpr double kWarmStartStep = 0.1;  // of each range: the first simplex at a warm-started AWA

std::optional<std::vector<double>> feasible_on_line(const std::vector<double>& x0, double g0,
                                                    const std::vector<double>& x1, const TrimFunction& g,
                                                    int& runs) {
  auto at = [&](double t) {
    std::vector<double> y(x0.size());
    for (size_t i = 0; i < y.size(); ++i) y[i] = x0[i] + t * (x1[i] - x0[i]);
    return y;
  };
  double t_bad = 0.0, g_bad = g0;
  double t_ok = 1.0;
  double g_ok = g(x1);
  ++runs;
  if (g_ok > 0.0) return std::nullopt;
  int side = 0;  // which end the last two steps kept (Illinois: halve the stale end's g)
  for (int k = 0; k < kFeasibilityRuns && g_ok < -kFeasibilityBand; ++k) {
    const double t = t_bad + (t_ok - t_bad) * g_bad / (g_bad - g_ok);
    const double gt = g(at(t));
    ++runs;
    if (gt <= 0.0) {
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

Validator BestTrimOptions::validate(int sail_count) const {
  Validator v;
  v.require(!awa_deg.empty(), "vpp.awa_deg is empty, violated constraint: at least 1 angle");
  v.require(!aws_mps.empty(), "vpp.aws_mps is empty, violated constraint: at least 1 speed");
  for (size_t i = 0; i < awa_deg.size(); ++i) {
    v.in_range("vpp.awa_deg[" + std::to_string(i) + "]", awa_deg[i], 10.0, 90.0, " deg");
    if (i > 0)
      v.require(awa_deg[i] > awa_deg[i - 1],
                "vpp.awa_deg[" + std::to_string(i) + "], violated constraint: increasing");
  }
  for (size_t i = 0; i < aws_mps.size(); ++i) {
    v.in_range("vpp.aws_mps[" + std::to_string(i) + "]", aws_mps[i], 0.5, 40.0, " m/s");
    if (i > 0)
      v.require(aws_mps[i] > aws_mps[i - 1],
                "vpp.aws_mps[" + std::to_string(i) + "], violated constraint: increasing");
  }
  v.positive("vpp.heeling_moment_limit_Nm", heeling_moment_limit_Nm, " N m");
  v.in_range("vpp.clr_depth_m", clr_depth_m, 0.0, 20.0, " m");
  v.in_range("vpp.reef_sail", reef_sail, -1, sail_count - 1);
  v.in_range("vpp.reef_luff", reef_luff, 0.3, 1.0);
  if (reef_luff < 1.0)
    v.require(reef_sail >= 0, "vpp.reef_luff = " + std::to_string(reef_luff) +
                                  ", violated constraint: a reef as a shorter luff needs vpp.reef_sail >= 0");
  if (reef_search == ReefSearch::kLuff) {
    v.require(reef_sail >= 0, "vpp.reef_search = luff, violated constraint: needs vpp.reef_sail >= 0");
    v.require(reef_luff == 1.0,
              "vpp.reef_search = luff with vpp.reef_luff = " + std::to_string(reef_luff) +
                  ", violated constraint: a searched reef and a fixed one exclude each other "
                  "(vpp.reef_luff = 1)");
  }
  v.in_range("vpp.reef_luff_tolerance", reef_luff_tolerance, 1e-3, 0.5);
  const auto& b = bounds;
  v.require(b.sheeting_min_deg < b.sheeting_max_deg, "vpp.bounds.sheeting: min < max violated");
  v.require(b.twist_min_deg < b.twist_max_deg, "vpp.bounds.twist: min < max violated");
  v.require(b.flat_min < b.flat_max && b.flat_min > 0.0, "vpp.bounds.flat: 0 < min < max violated");
  v.require(b.reef_min < b.reef_max && b.reef_min > 0.0 && b.reef_max <= 1.0,
            "vpp.bounds.reef: 0 < min < max <= 1 violated");
  v.in_range("vpp.max_evaluations", max_evaluations, 2, 100000);
  v.in_range("vpp.xtol_rel", xtol_rel, 1e-8, 0.5);
  return v;
}

coupling::Case reefed_case(const coupling::Case& drawn, const BestTrimOptions& o) {
  o.validate(static_cast<int>(drawn.sails.size())).throw_if_any();
  coupling::Case c = drawn;
  if (o.reef_luff < 1.0) {
    auto& plan = c.sails[static_cast<size_t>(o.reef_sail)].plan;
    plan = reefed_plan(plan, o.reef_luff);
  }
  return c;
}

namespace {

// One AWA's trim optimisation on one evaluator (one geometry): COBYLA from `vars`, then
// the feasibility step. The row is the chosen trim's own run, with the status, the runs
// and the coupled steps spent; x its trim.
struct AwaOptimum {
  BestTrimRow row;
  std::vector<double> x;
};

AwaOptimum optimise_trim(Evaluator& ev, const std::vector<TrimVariable>& vars, const BestTrimOptions& o,
                         const TrimOptimizerOptions& topt, double aws, double awa) {
  const int n_sails = static_cast<int>(ev.sail_count());
  const auto& b = o.bounds;
  const int steps0 = ev.steps_taken();
  // Objective and constraint non-dimensional (drive / (q S) and M / M_limit - 1), so
  // that COBYLA's merit function weighs them alike.
  const double q = ev.dynamic_pressure_Pa(aws);
  const TrimOptimizer optimizer(vars, topt);
  const TrimFunction g = [&](const std::vector<double>& y) {
    return ev.evaluate(y, aws, awa).row.heeling_moment_Nm / o.heeling_moment_limit_Nm - 1.0;
  };
  const auto r = optimizer.maximise(
      [&](const std::vector<double>& x) {
        const auto& e = ev.evaluate(x, aws, awa);
        return e.row.drive_N / (q * ev.reference_area_m2());
      },
      g);
  if (r.status == TrimOptimizerStatus::kFailed && r.x.empty())
    throw RunError(Termination::kAborted, r.message);
  if (r.status == TrimOptimizerStatus::kFailed && r.message.rfind("objective or constraint threw", 0) == 0)
    throw RunError(Termination::kAborted, r.message);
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
    auto y = feasible_on_line(x, g0, eased, g, extra_runs);
    if (!y && o.reef_sail >= 0) {
      last.back() = b.reef_min;
      y = feasible_on_line(eased, g(eased), last, g, extra_runs);
    }
    if (y) {
      x = *y;
      status += "+depowered";  // e.g. "infeasible+depowered": COBYLA ended over, the step fixed it
    } else {
      x = last;
      status = "infeasible";
    }
  }
  AwaOptimum out{ev.evaluate(x, aws, awa).row, x};  // cached: the chosen trim's own run
  out.row.status = status;
  out.row.evaluations = r.evaluations + extra_runs;
  out.row.reef_evaluations = 1;
  out.row.steps = ev.steps_taken() - steps0;
  return out;
}

// The heel limit binds at the unreefed sail when its optimum is infeasible or within
// twice the feasibility step's band of the limit (1 %): only then is a reef searched.
constexpr double kBindingBand = 2.0 * kFeasibilityBand;
// The golden-section score of an infeasible reef: below every feasible one (|drive / (q S)|
// is far below 10), less so the less it heels, so that the search moves towards more reef.
constexpr double kInfeasibleScore = -10.0;

}  // namespace

BestTrimTable best_trim_table(const coupling::Case& as_drawn, const BestTrimOptions& given,
                              const BestTrimProgress& progress) {
  // A reef as a shorter luff is the runs' geometry, in place of the force-scaling reef
  // variable: fixed for the table (reef_luff < 1), or searched (reef_search kLuff).
  const coupling::Case base = reefed_case(as_drawn, given);
  const bool luff_reef = given.reef_luff < 1.0;
  const bool luff_search = given.reef_search == ReefSearch::kLuff && given.reef_sail >= 0;
  BestTrimOptions o = given;
  if (luff_reef || luff_search) o.reef_sail = -1;
  const int n_sails = static_cast<int>(base.sails.size());
  const auto& b = o.bounds;
  // The variables, with the first AWA's start: the plans as drawn (deltas 0, camber 1),
  // clamped into the bounds, and no reef. Initial steps: a third of each range, so the
  // first simplex spans the trims a trimmer would try.
  std::vector<TrimVariable> vars;
  auto clamp = [](double x, double lo, double hi) { return std::min(hi, std::max(lo, x)); };
  for (int k = 0; k < n_sails; ++k) {
    const std::string s = base.sails[static_cast<size_t>(k)].plan.name + ".";
    vars.push_back({s + "sheeting_deg", b.sheeting_min_deg, b.sheeting_max_deg,
                    clamp(0.0, b.sheeting_min_deg, b.sheeting_max_deg),
                    (b.sheeting_max_deg - b.sheeting_min_deg) / 3});
    vars.push_back({s + "twist_deg", b.twist_min_deg, b.twist_max_deg,
                    clamp(0.0, b.twist_min_deg, b.twist_max_deg), (b.twist_max_deg - b.twist_min_deg) / 3});
    vars.push_back({s + "flat", b.flat_min, b.flat_max, clamp(1.0, b.flat_min, b.flat_max),
                    (b.flat_max - b.flat_min) / 3});
  }
  if (o.reef_sail >= 0)
    vars.push_back({"reef", b.reef_min, b.reef_max, b.reef_max, (b.reef_max - b.reef_min) / 3});

  const std::vector<TrimVariable> drawn = vars;
  std::vector<double> reference_areas;  // the table's, from its first evaluation
  // One evaluator (one Runner, one geometry) per reef: the one fixed reef (or none), or,
  // with the luff search, every luff factor tried, each continuing across the AWAs.
  std::map<double, std::unique_ptr<Evaluator>> evaluators;
  auto evaluator_at = [&](double f) -> Evaluator& {
    auto& e = evaluators[luff_search ? f : 1.0];
    if (!e) {
      coupling::Case c = base;
      if (luff_search && f < 1.0) {
        auto& plan = c.sails[static_cast<size_t>(given.reef_sail)].plan;
        plan = reefed_plan(plan, f);
      }
      e = std::make_unique<Evaluator>(std::move(c), o, reference_areas);
    }
    return *e;
  };
  BestTrimTable table;
  table.heeling_moment_limit_Nm = o.heeling_moment_limit_Nm;
  for (const auto& s : base.sails) table.sail_names.push_back(s.plan.name);
  const int total = static_cast<int>(o.aws_mps.size() * o.awa_deg.size());
  int done = 0;
  TrimOptimizerOptions topt;
  topt.max_evaluations = o.max_evaluations;
  topt.xtol_rel = o.xtol_rel;
  topt.constraint_tolerance = 1e-3;  // relative to the limit: the runs' own force tolerance
  for (double aws : o.aws_mps) {
    for (double awa : o.awa_deg) {
      if (o.awa_start == AwaStart::kDrawn && done > 0) {
        // Each AWA on its own, as a sweep case runs it: a fresh run from the mould at the
        // drawn trim, the first AWA's simplex.
        evaluators.clear();
        vars = drawn;
      }
      const auto t0 = std::chrono::steady_clock::now();
      const double q = 0.5 * base.aero.air_density_kgm3 * aws * aws;
      // Each reef tried at this AWA: its trim optimisation, from the same start.
      std::map<double, AwaOptimum> tried;
      auto at_reef = [&](double f) -> const AwaOptimum& {
        if (auto it = tried.find(f); it != tried.end()) return it->second;
        AwaOptimum a = optimise_trim(evaluator_at(f), vars, o, topt, aws, awa);
        if (luff_search) a.row.reef = f;
        return tried.emplace(f, std::move(a)).first->second;
      };
      auto score = [&](double f) {
        const BestTrimRow& r = at_reef(f).row;
        if (r.status == "infeasible")
          return kInfeasibleScore - r.heeling_moment_Nm / o.heeling_moment_limit_Nm;
        return r.drive_N / (q * table_reference(reference_areas));
      };
      double best_f = luff_search ? b.reef_max : 1.0;
      const BestTrimRow& top = at_reef(best_f).row;
      if (luff_search && (top.status == "infeasible" ||
                          top.heeling_moment_Nm >= (1.0 - kBindingBand) * o.heeling_moment_limit_Nm)) {
        // The limit binds: the luff factor of maximum drive, by golden section (a reef
        // changes the geometry, so each point is a trim optimisation of its own Runner).
        // The unreefed point stays a candidate; if every point tried is infeasible, the
        // deepest reef is tried too (the least heeling).
        (void)golden_max(score, b.reef_min, b.reef_max, o.reef_luff_tolerance);
        auto best_of = [&] {
          double f_best = b.reef_max, s_best = -1e300;
          for (const auto& [f, a] : tried)
            if (const double sc = score(f); sc > s_best) s_best = sc, f_best = f;
          return f_best;
        };
        best_f = best_of();
        if (score(best_f) <= kInfeasibleScore) {
          (void)at_reef(b.reef_min);
          best_f = best_of();
        }
      }
      const AwaOptimum& best = tried.at(best_f);
      BestTrimRow row = best.row;
      if (luff_reef) row.reef = given.reef_luff;
      row.evaluations = row.steps = row.reef_evaluations = 0;
      for (const auto& [f, a] : tried) {
        row.evaluations += a.row.evaluations;
        row.steps += a.row.steps;
        ++row.reef_evaluations;
      }
      row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (table.sail_area_m2.empty()) {
        table.sail_area_m2 = reference_areas;
        table.reference_area_m2 = table_reference(reference_areas);
      }
      table.rows.push_back(row);
      for (auto& [f, e] : evaluators) e->forget();
      // Continuation: the next AWA starts from this optimum, with a first simplex a tenth
      // of each range wide (a third at the first AWA): the neighbour's optimum is close,
      // and a wide simplex would leave its basin for a trim that is no better by more
      // than the runs' noise, which is what made the trims jump from one AWA to the next.
      for (size_t i = 0; i < vars.size(); ++i) {
        vars[i].initial = clamp(best.x[i], vars[i].lower, vars[i].upper);
        vars[i].initial_step = kWarmStartStep * (vars[i].upper - vars[i].lower);
      }
      if (progress) progress(++done, total, table.rows.back());
    }
  }
  return table;
}

SailTable to_sail_table(const BestTrimTable& table) {
  std::vector<SailTableSlice> slices;
  for (const auto& r : table.rows) {
    if (slices.empty() || slices.back().tws_mps != r.aws_mps) slices.push_back({r.aws_mps, {}});
    slices.back().rows.push_back({r.awa_deg, r.cl, r.cd_viscous, r.cd_induced, r.ce_height_m});
  }
  return SailTable(std::move(slices), table.reference_area_m2, SailTable::SliceWind::kApparent);
}

io::CsvTable best_trim_csv(const BestTrimTable& table) {
  io::CsvTable t;
  t.header = {"aws_mps",
              "awa_deg",
              "status",
              "evaluations",
              "steps",
              "wall_s",
              "cl",
              "cd_induced",
              "cd_viscous",
              "drive_N",
              "side_N",
              "heeling_moment_Nm",
              "ce_height_m",
              "reef",
              "reference_area_m2",
              "reef_evaluations"};
  for (const auto& n : table.sail_names)
    for (const char* c : {"_sheeting_deg", "_twist_deg", "_flat"}) t.header.push_back(n + c);
  for (const auto& r : table.rows) {
    std::vector<io::CsvCell> row = {r.aws_mps,
                                    r.awa_deg,
                                    r.status,
                                    static_cast<long long>(r.evaluations),
                                    static_cast<long long>(r.steps),
                                    r.wall_s,
                                    r.cl,
                                    r.cd_induced,
                                    r.cd_viscous,
                                    r.drive_N,
                                    r.side_N,
                                    r.heeling_moment_Nm,
                                    r.ce_height_m,
                                    r.reef,
                                    table.reference_area_m2,
                                    static_cast<long long>(r.reef_evaluations)};
    for (const auto& tr : r.trims) {
      row.emplace_back(tr.sheeting_delta_deg);
      row.emplace_back(tr.twist_delta_deg);
      row.emplace_back(tr.camber_scale);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

io::CsvTable orc_coefficients_csv(const BestTrimTable& table) {
  io::CsvTable t;
  t.header = {"aws_mps", "awa_deg"};
  for (const auto& n : table.sail_names) {
    t.header.push_back(n + "_cl");
    t.header.push_back(n + "_cd_parasitic");
    t.header.push_back(n + "_cd_induced");
  }
  for (const char* c : {"orc_main_cl", "orc_main_cd_parasitic", "orc_jib_cl", "orc_jib_cd_parasitic"})
    t.header.push_back(c);
  Rig rig;  // the curves do not depend on the rig's letters
  rig.high_curves = true;
  const OrcSailModel orc(rig);
  for (const auto& r : table.rows) {
    std::vector<io::CsvCell> row = {r.aws_mps, r.awa_deg};
    for (size_t k = 0; k < r.sail_cl.size(); ++k) {
      const double cdv = k < r.sail_cd_viscous.size() ? r.sail_cd_viscous[k] : 0.0;
      row.emplace_back(r.sail_cl[k]);
      row.emplace_back(cdv);  // parasitic = the wall shear's drag: 0 with the boundary layer off
      row.emplace_back(r.sail_cd[k] - cdv);
    }
    row.emplace_back(orc.main_cl(r.awa_deg));
    row.emplace_back(orc.main_cd(r.awa_deg));
    row.emplace_back(orc.jib_cl(r.awa_deg));
    row.emplace_back(orc.jib_cd(r.awa_deg));
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::vector<SailTableSlice> read_best_trim_slices(const std::filesystem::path& path, double& area_m2) {
  std::istringstream in(io::read_file(path));
  std::string line;
  auto cells = [](const std::string& l) {
    std::vector<std::string> c;
    std::stringstream ls(l);
    for (std::string x; std::getline(ls, x, ',');) c.push_back(x);
    return c;
  };
  std::getline(in, line);
  const auto head = cells(line);
  auto col = [&](const std::string& name) {
    const auto it = std::find(head.begin(), head.end(), name);
    if (it == head.end())
      throw ValidationError(
          {path.string() + ": no column '" + name + "', violated constraint: a best_trim.csv"});
    return static_cast<size_t>(it - head.begin());
  };
  const size_t c_aws = col("aws_mps"), c_awa = col("awa_deg"), c_cl = col("cl"), c_cdi = col("cd_induced"),
               c_cdv = col("cd_viscous"), c_ce = col("ce_height_m"), c_area = col("reference_area_m2");
  std::vector<SailTableSlice> slices;
  area_m2 = 0.0;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    const auto c = cells(line);
    auto num = [&](size_t k) {
      try {
        if (k < c.size()) return std::stod(c[k]);
      } catch (const std::exception&) {
      }
      throw ValidationError({path.string() + ":" + std::to_string(row) + ": column '" + head[k] +
                             "' is not a number, violated constraint: a best_trim.csv"});
    };
    const double aws = num(c_aws);
    if (slices.empty() || slices.back().tws_mps != aws) slices.push_back({aws, {}});
    slices.back().rows.push_back({num(c_awa), num(c_cl), num(c_cdv), num(c_cdi), num(c_ce)});
    area_m2 = num(c_area);
  }
  SailTable::validate(slices, area_m2).throw_if_any();
  return slices;
}

SailTable read_best_trim_tables(const std::vector<std::filesystem::path>& paths) {
  std::vector<SailTableSlice> all;
  double area = 0.0;
  for (const auto& p : paths) {
    double a = 0.0;
    auto s = read_best_trim_slices(p, a);
    if (area > 0.0 && std::abs(a - area) > 1e-9 * area)
      throw ValidationError({p.string() + ": reference_area_m2 = " + std::to_string(a) +
                             ", violated constraint: the same as the other tables' " + std::to_string(area)});
    area = a;
    all.insert(all.end(), s.begin(), s.end());
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.tws_mps < b.tws_mps; });
  return SailTable(std::move(all), area, SailTable::SliceWind::kApparent);
}

void write_best_trim(const std::filesystem::path& dir, const BestTrimTable& table) {
  io::write_csv(dir / "best_trim.csv", best_trim_csv(table));
  io::write_csv(dir / "orc_coefficients.csv", orc_coefficients_csv(table));
}

}  // namespace telltale::vpp
