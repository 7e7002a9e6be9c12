// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/best_trim.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "io/atomic_file.h"
#include "vpp/detail/reef_search.h"
#include "vpp/detail/trim_evaluator.h"
#include "vpp/orc_sails.h"
#include "vpp/reef.h"

namespace telltale::vpp {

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
  if (reef_search != ReefSearch::kScale) {
    const std::string name = reef_search == ReefSearch::kLuff ? "luff" : "joint";
    v.require(reef_sail >= 0,
              "vpp.reef_search = " + name + ", violated constraint: needs vpp.reef_sail >= 0");
    v.require(reef_luff == 1.0,
              "vpp.reef_search = " + name + " with vpp.reef_luff = " + std::to_string(reef_luff) +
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
  v.in_range("vpp.run_force_tolerance_rel", run_force_tolerance_rel, 1e-6, 1e-2);
  return v;
}

Validator BestTrimOptions::validate(const coupling::Case& drawn) const {
  Validator v = validate(static_cast<int>(drawn.sails.size()));
  for (size_t k = 0; k < drawn.sails.size(); ++k)
    coupling::check_camber_scale(drawn, k, bounds.flat_max, "vpp.flat_max", v);
  return v;
}

coupling::Case reefed_case(const coupling::Case& drawn, const BestTrimOptions& o) {
  o.validate(drawn).throw_if_any();
  coupling::Case c = drawn;
  if (o.reef_luff < 1.0) {
    auto& plan = c.sails[static_cast<size_t>(o.reef_sail)].plan;
    plan = reefed_plan(plan, o.reef_luff);
  }
  return c;
}

namespace {

using detail::ReefEvaluators;
using detail::ReefSearchResult;

constexpr double kWarmStartStep = 0.1;  // of each range: the first simplex at a warm-started AWA

double clamp(double x, double lo, double hi) {
  return std::min(hi, std::max(lo, x));
}

// The variables, with the first AWA's start: the plans as drawn (deltas 0, camber 1),
// clamped into the bounds, and no reef. Initial steps: a third of each range, so the
// first simplex spans the trims a trimmer would try.
std::vector<TrimVariable> drawn_variables(const coupling::Case& base, const BestTrimOptions& o) {
  const auto& b = o.bounds;
  std::vector<TrimVariable> vars;
  for (const auto& sail : base.sails) {
    const std::string s = sail.plan.name + ".";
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
  return vars;
}

// Continuation: the next AWA starts from this optimum, with a first simplex a tenth of
// each range wide (a third at the first AWA): the neighbour's optimum is close, and a
// wide simplex would leave its basin for a trim that is no better by more than the runs'
// noise, which is what made the trims jump from one AWA to the next.
void warm_start(std::vector<TrimVariable>& vars, const std::vector<double>& x) {
  for (size_t i = 0; i < vars.size(); ++i) {
    vars[i].initial = clamp(x[i], vars[i].lower, vars[i].upper);
    vars[i].initial_step = kWarmStartStep * (vars[i].upper - vars[i].lower);
  }
}

TrimOptimizerOptions optimizer_options(const BestTrimOptions& o) {
  TrimOptimizerOptions topt;
  topt.max_evaluations = o.max_evaluations;
  topt.xtol_rel = o.xtol_rel;
  topt.constraint_tolerance = 1e-3;  // relative to the limit: the runs' own force tolerance
  return topt;
}

// The AWA's row: the chosen reef's optimum, with the runs and steps of every reef tried.
BestTrimRow awa_row(const ReefSearchResult& s, const BestTrimOptions& given, double wall_s) {
  BestTrimRow row = s.best().row;
  if (given.reef_luff < 1.0) row.reef = given.reef_luff;
  row.evaluations = row.steps = row.reef_evaluations = row.runs_at_budget = 0;
  for (const auto& [f, a] : s.tried) {
    row.evaluations += a.row.evaluations;
    row.steps += a.row.steps;
    row.runs_at_budget += a.row.runs_at_budget;
    row.reef_evaluations += a.row.reef_evaluations;
  }
  row.wall_s = wall_s;
  return row;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

BestTrimTable best_trim_table(const coupling::Case& as_drawn, const BestTrimOptions& given,
                              const BestTrimProgress& progress) {
  // A reef as a shorter luff is the runs' geometry, in place of the force-scaling reef
  // variable: fixed for the table (reef_luff < 1), or searched (reef_search kLuff).
  const coupling::Case base = reefed_case(as_drawn, given);
  const bool luff_search = given.reef_search != ReefSearch::kScale && given.reef_sail >= 0;
  double luff0 = given.bounds.reef_max;  // the joint search's start: the previous AWA's reef
  BestTrimOptions o = given;
  if (given.reef_luff < 1.0 || luff_search) o.reef_sail = -1;
  const std::vector<TrimVariable> drawn = drawn_variables(base, o);
  std::vector<TrimVariable> vars = drawn;
  ReefEvaluators evaluators(base, o, luff_search ? given.reef_sail : -1);
  const TrimOptimizerOptions topt = optimizer_options(o);
  BestTrimTable table;
  table.heeling_moment_limit_Nm = o.heeling_moment_limit_Nm;
  for (const auto& s : base.sails) table.sail_names.push_back(s.plan.name);
  const int total = static_cast<int>(o.aws_mps.size() * o.awa_deg.size());
  for (double aws : o.aws_mps) {
    for (double awa : o.awa_deg) {
      if (o.awa_start == AwaStart::kDrawn && !table.rows.empty()) {
        // Each AWA on its own, as a sweep case runs it: a fresh run from the mould at the
        // drawn trim, the first AWA's simplex.
        evaluators.clear();
        vars = drawn;
        luff0 = given.bounds.reef_max;
      }
      const auto t0 = std::chrono::steady_clock::now();
      const ReefSearchResult s =
          given.reef_search == ReefSearch::kJoint && luff_search
              ? detail::joint_reef(evaluators, vars, o, topt, aws, awa, luff0)
              : detail::search_reef(evaluators, vars, o, topt, aws, awa, luff_search, o.reef_luff_tolerance);
      luff0 = s.best_luff;
      table.rows.push_back(awa_row(s, given, seconds_since(t0)));
      if (table.sail_area_m2.empty()) {
        table.sail_area_m2 = evaluators.reference_areas();
        table.reference_area_m2 = detail::table_reference(table.sail_area_m2);
      }
      evaluators.forget();
      warm_start(vars, s.best().x);
      if (progress) progress(static_cast<int>(table.rows.size()), total, table.rows.back());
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
              "reef_evaluations",
              "run_end",
              "runs_at_budget"};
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
                                    static_cast<long long>(r.reef_evaluations),
                                    r.run_end,
                                    static_cast<long long>(r.runs_at_budget)};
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
