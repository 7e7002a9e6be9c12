// SPDX-License-Identifier: GPL-3.0-or-later
// Options of the sail lattice solver; they validate themselves (Ceres style).
#pragma once
#include <optional>
#include <string>

#include "core/constants.h"
#include "core/validation.h"

namespace telltale::aero {

/// Where the ring edges and collocation points sit on each panel (docs/theory.md §3).
enum class LatticeLayout {
  /// Standard VLM: leading ring segment 1/4 into each panel, collocation at 3/4, the
  /// last ring reaching 1/4 panel past the leech (where the wake starts). Default:
  /// second-order lift on cambered sections.
  kQuarterChordShift,
  /// The paper's layout: ring edges on panel edges, collocation at panel centres.
  /// First-order lift deficit ~ 4 pi f / n on cambered sections; kept to reproduce it.
  kUnshifted,
};

/// Velocity regularisation of a vortex segment at perpendicular distance h, core delta.
enum class CoreModel {
  kVatistas2,  ///< v ~ h / sqrt(h^4 + delta^4): exact to 0.1% beyond h = 5 delta (default)
  kVatistas1,  ///< v ~ h / (h^2 + delta^2) (Scully / Kaufmann core)
  kSingular,   ///< no regularisation (tests only; a passing wake can blow up)
};

/// How the ring strengths are solved each step.
enum class LinearSolverPolicy {
  /// LU (Eigen PartialPivLU) factorised once, reused while the geometry is unchanged;
  /// after a geometry change: refactor if unknowns <= gmres_threshold_unknowns, else GMRES
  /// preconditioned by the previous LU, warm-started (refactor if it stalls).
  kAuto,
  kDirectOnly,  ///< always refactor after a geometry change
  kGmresOnly,   ///< GMRES after every geometry change (preconditioned by the first LU)
};

struct Options {
  LatticeLayout layout = LatticeLayout::kQuarterChordShift;
  bool mirror = true;  ///< reflection plane Z = 0 for every singularity (sails and wakes)

  /// Time step as wake-row length in mean chords: V_R dt = wake_row_chords * c_mean.
  /// Default 1: on the paper's Test 2 sail the steady forces change by 0.3% between 0.5
  /// and 2 (a 4x range; tests/aero), the forces are within 1% of converged after about
  /// 5 steps (the paper: "converged in the first 10 steps"), and 40 steps leave 40
  /// chords of wake behind a forward sail. Smaller steps resolve the start-up transient.
  double wake_row_chords = 1.0;
  std::optional<double> time_step_s;  ///< overrides wake_row_chords when set [s]

  /// Wake: free (force-free, convected with the local velocity) until this many steps,
  /// then frozen (points move with the onset flow only). Default: never frozen.
  int freeze_wake_after_steps = 1000000;
  /// Far-wake truncation: the oldest rows beyond this count are dropped.
  int max_wake_rows = 160;
  /// Convection: 2nd-order Adams-Bashforth (Euler for a point's first move).
  /// Non-penetration: a point that crossed a sail panel is put back on its side at
  /// this fraction of the panel size from the surface.
  double wake_standoff_fraction = 0.1;

  CoreModel core_model = CoreModel::kVatistas2;
  /// Core radius of bound segments = fraction x the smaller side of the owning panel.
  double bound_core_fraction = 0.05;
  /// Core radius of wake segments = fraction x the smaller side of the shedding leech panel.
  double wake_core_fraction = 0.25;
  /// Core of the bound segments when convecting wake points (off-body velocities): the
  /// substitute for the paper's distributed singularities near a sheet (docs/theory.md §3),
  /// so a wake passing close to a sail sees the sheet, not its discrete vortices.
  double convection_core_fraction = 0.5;
  /// Wake cores grow by this fraction of the mean chord per chord travelled (diffusion of
  /// the shed vorticity; regularises the rolled-up far wake, negligible near the sails).
  double wake_core_growth_per_chord = 0.02;

  LinearSolverPolicy linear_solver = LinearSolverPolicy::kAuto;
  int gmres_threshold_unknowns = 2500;
  double gmres_tolerance = 1e-10;  ///< relative residual
  int gmres_max_iterations = 60;

  int threads = 0;  ///< OpenMP threads; 0 = the OpenMP default

  /// Converged when |F_n - F_{n-1}| / |F_n| < force_tolerance for convergence_window
  /// consecutive steps, and at least min_steps have run.
  double force_tolerance = 1e-4;
  int convergence_window = 3;
  int min_steps = 5;
  /// Diverged when a wake point moves faster than this multiple of V_R.
  double divergence_speed_ratio = 50.0;

  /// Reference quantities (docs/theory.md §1). Unset = default: S_R = total sail area,
  /// z_ref = area centroid height of the sails, V_R = |V_A(z_ref)|.
  std::optional<double> reference_area_m2;
  std::optional<double> reference_height_m;
  std::optional<double> reference_speed_mps;
  double air_density_kgm3 = constants::kRhoAir_kgm3;

  /// Every field checked against options_table() (aero/options_table.h); messages name
  /// field, value and limit.
  Validator validate(const std::string& prefix = "aero.") const;
};

}  // namespace telltale::aero
