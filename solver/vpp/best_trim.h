// SPDX-License-Identifier: GPL-3.0-or-later
// Telltale's own best-trim sail-force table, from the flying shape (docs/vpp.md §5): for
// each apparent wind speed and angle, the trim of maximum drive force subject to a
// heeling-moment limit, every evaluation a continued coupled run (coupling::Runner::
// apply_trim, "more cases"), optimised by NLopt's COBYLA (trim_optimizer.h).
//
// Variables: each sail's sheeting, twist and camber scale ("flat"), and a reef of one
// sail (the mainsail). The run is in a uniform apparent wind (wind::WindMode::
// kApparentDirect) at the case's heel: the table's key is the apparent wind, as the ORC
// tables' is. The reef is not a change of the run's geometry: the reefed sail's forces
// are scaled by reef^2 (area) and its centre of effort is lowered towards its tack by
// the factor reef (the rule the ORC model uses, docs/vpp.md §1). A real reef, a shorter
// luff, is the option reef_luff: the reefed sail's geometry for every run of the table;
// or, with reef_search kLuff, a variable of the optimiser: when the heel limit binds at
// the unreefed sail, a golden-section search over the luff factor in [reef_min, reef_max],
// each of its points the trim optimisation of that reef's own geometry.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "coupling/case.h"
#include "io/csv_writer.h"
#include "vpp/sail_table.h"

namespace telltale::vpp {

struct BestTrimBounds {
  double sheeting_min_deg = -4.0, sheeting_max_deg = 8.0;  ///< added to the plan's sheeting
  double twist_min_deg = -4.0, twist_max_deg = 12.0;       ///< added to the head twist
  double flat_min = 0.5, flat_max = 1.0;                   ///< camber scale
  double reef_min = 0.6, reef_max = 1.0;                   ///< reefed sail's luff factor
};

/// How the reef of reef_sail is varied (docs/vpp.md §5, "Reef").
enum class ReefSearch {
  kScale,  ///< a force-scaling reef, one of COBYLA's variables (reef^2 area, lowered CE)
  kLuff,   ///< a shorter luff (vpp/reef.h), searched over [reef_min, reef_max] when the limit binds
  kJoint,  ///< a shorter luff, its factor one of COBYLA's variables beside the trim's (one
           ///< Runner, each run's flying shape carried onto the next one's luff)
};

/// Where each AWA's optimisation starts (docs/vpp.md §5).
enum class AwaStart {
  kNeighbour,  ///< from the previous AWA's optimum and flying shape (one continued run)
  kDrawn,      ///< from the drawn trim and a fresh run from the mould: AWAs independent,
               ///< so that they can run as sweep cases (vpp/best_trim_cases.h)
};

struct BestTrimOptions {
  std::vector<double> awa_deg = {20, 25, 30, 35, 40, 45, 50, 55, 60};  ///< each 10..90 deg
  std::vector<double> aws_mps = {8.0};                                 ///< apparent wind speeds
  /// Heeling-moment limit about the centre of lateral resistance [N m]: the boat's
  /// righting moment at its heel limit (the caller's), or a value the user gives.
  double heeling_moment_limit_Nm = 4e4;
  double clr_depth_m = 0.9;  ///< lever below the water for the heeling moment
  int reef_sail = 0;         ///< index of the sail the reef applies to; -1 = no reef variable
  /// < 1: a fixed reef of reef_sail as a shorter luff (vpp/reef.h), the runs' own geometry,
  /// in place of the force-scaling reef variable; 1: no such reef.
  double reef_luff = 1.0;
  ReefSearch reef_search = ReefSearch::kScale;
  /// kLuff: the golden-section search stops when its bracket of the luff factor is below this.
  double reef_luff_tolerance = 0.05;
  BestTrimBounds bounds;
  AwaStart awa_start = AwaStart::kNeighbour;
  int max_evaluations = 40;  ///< per AWA
  /// COBYLA's final trust radius, relative to each variable's range: the coupled run
  /// converges to a force change of coupling.force_tolerance_rel, so a finer radius
  /// only chases that noise.
  double xtol_rel = 2e-2;
  /// The force convergence of the table's coupled runs (in place of the case's
  /// coupling.force_tolerance_rel): a continued run stopped at a force change of 1e-3 a
  /// step leaves its drive 1-2 % apart between two paths to the same trim (slow modes),
  /// more than a genoa twist of several degrees moves it; 2e-4 leaves 0.05 % (docs/vpp.md
  /// §5.1c, measured with bench/vpp_trim_scan).
  double run_force_tolerance_rel = 2e-4;
  Validator validate(int sail_count) const;
  /// validate(drawn.sails.size()), and bounds.flat_max (the project's vpp.flat_max) within every sail's
  /// camber limit (coupling::check_camber_scale: the deepest station scaled by it stays within
  /// geometry::kMaxCamberRatio), so that no evaluation of the table is refused mid-run.
  Validator validate(const coupling::Case& drawn) const;
};

/// The trim and forces at one apparent wind. Coefficients on the table's reference area
/// (the sails' full areas at the case's own trim, BestTrimTable::reference_area_m2) and
/// the apparent wind's dynamic pressure.
struct BestTrimRow {
  double aws_mps = 0.0;
  double awa_deg = 0.0;
  std::string status;        ///< trim_optimizer status in words ("converged", "max_evaluations", ...;
                             ///< "infeasible:sails_touch": docs/vpp.md §5)
  int evaluations = 0;       ///< coupled runs spent on this AWA (every reef tried)
  int reef_evaluations = 0;  ///< reefs tried (reef_search kLuff; else 1)
  int steps = 0;             ///< coupled steps spent on this AWA
  /// How the chosen trim's own run ended: "converged" (the coupled criteria held),
  /// "step_limit" (its step budget ended first: its forces are not an equilibrium's) or
  /// "refused" (not run: its sails touch). docs/vpp.md §5.1f.
  std::string run_end;
  int runs_at_budget = 0;                 ///< of this AWA's runs, those that ended at their step budget
  double wall_s = 0.0;                    ///< wall time of this AWA's optimisation
  double cl = 0.0;                        ///< lift (normal to the apparent wind, horizontal) / (q S_R)
  double cd_induced = 0.0;                ///< lattice drag along the apparent wind / (q S_R): potential flow
  double cd_viscous = 0.0;                ///< wall-shear drag / (q S_R); 0 with the boundary layer off
  double drive_N = 0.0;                   ///< along the course
  double side_N = 0.0;                    ///< |Fy|
  double heeling_moment_Nm = 0.0;         ///< |Mx| + |Fy| clr_depth, about the centre of lateral resistance
  double ce_height_m = 0.0;               ///< geometry/centre_of_effort.h, of the whole rig
  double reef = 1.0;                      ///< the force-scaling reef, or the luff factor
  std::vector<coupling::SailTrim> trims;  ///< per sail
  std::vector<double> sail_cl, sail_cd;   ///< per sail, on its own (reefed) area; cd all drag
  std::vector<double> sail_cd_viscous;    ///< per sail, its wall-shear part (the parasitic drag)
};

struct BestTrimTable {
  std::vector<std::string> sail_names;
  std::vector<double> sail_area_m2;  ///< full (unreefed) areas of the aero grids, case's trim
  double reference_area_m2 = 0.0;    ///< their sum: the coefficients' area
  double heeling_moment_limit_Nm = 0.0;
  std::vector<BestTrimRow> rows;  ///< aws-major, awa increasing
};

/// progress(done, total, row) after each AWA.
using BestTrimProgress = std::function<void(int, int, const BestTrimRow&)>;

/// The case the table's runs start from: `base` with reef_sail's plan reefed to reef_luff
/// (vpp/reef.h) when reef_luff < 1, else `base`. Throws ValidationError for bad options.
coupling::Case reefed_case(const coupling::Case& base, const BestTrimOptions& options);

/// Runs the case (its analysis kind; coupled for the flying shape) in the apparent wind
/// of every (aws, awa), optimising the trim at each. Throws ValidationError for bad
/// options, coupling::CouplingError / RunError when a run fails.
BestTrimTable best_trim_table(const coupling::Case& base, const BestTrimOptions& options,
                              const BestTrimProgress& progress = {});

/// The table as the VPP's sail-force source: per apparent wind speed, CL, CD (induced,
/// viscous) and CE height against AWA, on the reference area.
SailTable to_sail_table(const BestTrimTable& table);

io::CsvTable best_trim_csv(const BestTrimTable& table);
/// ORC sail-coefficient convention (docs/vpp.md §1): per sail, lift and parasitic drag
/// against AWA on the sail's own area; parasitic = viscous, zero with the boundary layer
/// off (the induced drag, apart, is the ORC model's own from its effective span when the
/// table is substituted). Beside them the ORC 2013 "high" main and jib C_l and C_d at the
/// same AWA (vpp/orc_sails.h), for the comparison.
io::CsvTable orc_coefficients_csv(const BestTrimTable& table);
/// The sail-force source of one or more best_trim.csv files written before (e.g. one per
/// wind speed, run apart), their slices merged by wind speed. Throws ValidationError
/// (missing column, not a number, areas that differ, the table's own checks) or IoError.
SailTable read_best_trim_tables(const std::vector<std::filesystem::path>& paths);
/// best_trim.csv and orc_coefficients.csv in dir (atomic).
void write_best_trim(const std::filesystem::path& dir, const BestTrimTable& table);

}  // namespace telltale::vpp
