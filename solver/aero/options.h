// SPDX-License-Identifier: GPL-3.0-or-later
// Options of the sail lattice solver; they validate themselves (Ceres style).
#pragma once
#include <algorithm>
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
/// Unknowns per diagonal block of the matrix-free solve's preconditioner, at most (whole
/// strips, at least one; Options::matrix_free_above_unknowns): a block's LU costs block^2 of
/// memory, so n x this in all.
inline constexpr int kMatrixFreeBlockUnknowns = 600;

enum class LinearSolverPolicy {
  /// LU (Eigen PartialPivLU) factorised once, reused while the geometry is unchanged;
  /// after a geometry change: refactor if unknowns <= gmres_threshold_unknowns, else GMRES
  /// preconditioned by the previous LU, warm-started (refactor if it stalls).
  kAuto,
  kDirectOnly,  ///< always refactor after a geometry change
  kGmresOnly,   ///< GMRES after every geometry change (preconditioned by the first LU)
};

/// How the velocity that many vortex segments induce at many points is summed: the wake on
/// itself (convection), the wake on the collocation points (right-hand side), the wake and
/// the sails on off-body points (docs/theory.md §3). The influence matrix is always direct.
enum class VelocityEvaluator {
  kDirect,    ///< every segment at every point
  kTreecode,  ///< octree with multipole expansions far away, the same cores near by
  /// Per evaluation, whichever the treecode's own pair counts say is cheaper
  /// (aero/detail/induced_velocity.h, docs/theory.md §3): direct, bit for bit, on small
  /// wakes and where grown cores keep the pairs near; the treecode on large wakes.
  kAuto,
};

/// How the flow is solved (docs/theory.md §3).
enum class AeroMode {
  /// The paper's method: time steps from an impulsive start, a free wake shed and
  /// convected every step. The default, and the only mode for unsteady flying shapes.
  kTimeStepping,
  /// One solve with a fixed wake leaving each trailing edge along the local onset flow
  /// (as AVL and flow5 do), optionally relaxed (steady_wake_relaxations): steady forces
  /// and induced drag in one factorisation, for quick studies and sweeps.
  kSteady,
};

/// Where a panel's collocation point sits across the span (docs/theory.md §3).
enum class SpanCollocation {
  /// Halfway between the panel's two spanwise grid lines (the strip's geometric middle):
  /// first-order lift convergence on cosine spacing (a flat AR-8 wing 4.7 % high at 10
  /// strips). The default (see kParameterMiddle).
  kStripMiddle,
  /// At the middle of the spanwise spacing parameter, as the classical lattice codes put it
  /// (a cubic through the neighbouring grid lines): second-order lift convergence on cosine
  /// spacing on a flat wing. Opt-in: on coarse cambered sail grids the point can leave its
  /// own ring and the coupled run diverged, and after a geometry change GMRES preconditioned
  /// by the previous LU no longer reached its tolerance (docs/theory.md §3).
  kParameterMiddle,
};

/// The default reference area S_R (docs/theory.md §1).
enum class ReferenceArea {
  /// The sail-plan area: the straight chords from luff to leech at every grid line, the
  /// area a sailmaker or a rating rule measures (from girths / chord widths) and that
  /// published sail coefficients use. Equal to the curved area on a flat wing.
  kPlanform,
  kCurved,  ///< the curved (mould) surface area, a few % larger on a cambered sail
};

struct Options {
  AeroMode mode = AeroMode::kTimeStepping;
  /// Steady mode: wake relaxations after the first (straight-wake) solve. Each one moves
  /// the wake points along the local velocity and costs one more factorisation.
  int steady_wake_relaxations = 0;
  /// Steady mode: point rows of each trailing line after the shed line, spaced
  /// geometrically from one near-wake row (as in time stepping) to the wake length
  /// (steady_wake_length_m()); only a relaxed wake needs more than one.
  int steady_wake_rows = 24;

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
  /// Far-wake truncation: the oldest rows beyond this count are dropped. 0 = tied to the
  /// force tolerance (wake_rows_for_tolerance(), at least 160): dropping rows acts like a
  /// starting vortex at the wake's end, which leaves c b / (4 L^2) of the lift.
  int max_wake_rows = 0;
  /// Far-wake agglomeration: ring rows further downstream than this many mean chords are
  /// merged in pairs into coarser rows with the same circulation (merge_far_rows), again at
  /// twice the distance, and so on, so that a long run's wake stops growing: about
  /// n_a (1 + log2(rows / n_a) / 2) rows instead of rows, n_a = the rows in this distance.
  /// 0 = off.
  double wake_merge_after_chords = 30.0;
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
  /// Above this many unknowns (sails without bodies, either mode) the influence matrix
  /// is never formed: GMRES with its products by the wake velocity evaluator (the treecode on
  /// large lattices) and a block preconditioner (docs/theory.md §3, "Matrix-free solve"):
  /// memory n x 600 instead of 2 n^2 (matrix and LU; 25.6 GB for one 200 x 200 sail).
  int matrix_free_above_unknowns = 8000;

  int threads = 0;  ///< OpenMP threads; 0 = the OpenMP default

  /// Wake velocities (VelocityEvaluator): auto by default (the direct sum, bit for bit, on
  /// the default sloop; the treecode where its own estimate says it pays). The treecode's settings below
  /// (aero/detail/treecode.h): their defaults keep the largest point error below 1e-4 of the
  /// rms speed on the wake sheets of 5k, 20k and 50k segments of tests/aero/treecode_test.cpp
  /// (measured there and in docs/theory.md §3).
  VelocityEvaluator velocity_evaluator = VelocityEvaluator::kAuto;
  double tree_opening_angle = 0.4;  ///< (r_target + r_source) / distance below which expanded
  int tree_order = 8;               ///< Taylor order of the expansions
  int tree_leaf_size = 128;         ///< segments or points per leaf, summed directly

  /// The off-body flow survey (aero/flow_survey.h: 3-D streamlines upstream of the rig and
  /// through its slots, a horizontal slice of the speed), taken every this many steps and at
  /// the step a run converges or ends its budget; 0 = off. One survey evaluates about 10^4
  /// points, a few aero steps' cost on the default sloop (docs/theory.md §3).
  int flow_survey_every_steps = 0;
  int flow_survey_seeds_per_height = 8;            ///< upstream rake seeds at each of 3 heights
  double flow_survey_slice_height_fraction = 0.4;  ///< slice height / the rig's top height
  /// Node layers of the survey's velocity volume over its box's height (the slice's grid at
  /// each), from which the GUI cuts a slice plane the designer moves (horizontal at any
  /// height, vertical at any X) without the solver; 0 = none (the slice stays fixed).
  /// 12 layers of 24 x 13 nodes on the default sloop: 3,744 points, 3/4 of the lines' and
  /// the slice's (docs/theory.md §3).
  int flow_survey_volume_levels = 12;

  /// Converged when the estimated remaining force change is below force_tolerance for
  /// convergence_window consecutive steps, and at least min_steps have run: the lift
  /// approaches its steady value as the starting vortex recedes, like 1 / n^2 after n
  /// steps, so what is left is (n / 2) |F_n - F_{n-1}| / |F_n| (force_settled).
  double force_tolerance = 1e-4;
  int convergence_window = 3;
  int min_steps = 5;
  /// Diverged when a wake point moves faster than this multiple of V_R.
  double divergence_speed_ratio = 50.0;
  /// Diverged when a sail's force exceeds this multiple of its area times the largest onset
  /// dynamic pressure on it (aero/divergence_check.cpp): a sail's is at most ~3, the impulsive
  /// start's first step included.
  double divergence_force_coefficient = 10.0;

  /// Reference quantities (docs/theory.md §1). Unset = default: S_R = the sails' total
  /// area of kind reference_area, z_ref = area centroid height of the sails (curved
  /// panels), V_R = |V_A(z_ref)|.
  ReferenceArea reference_area = ReferenceArea::kPlanform;
  SpanCollocation spanwise_collocation = SpanCollocation::kStripMiddle;
  std::optional<double> reference_area_m2;
  std::optional<double> reference_height_m;
  std::optional<double> reference_speed_mps;
  double air_density_kgm3 = constants::kRhoAir_kgm3;

  /// Every field checked against options_table() (aero/options_table.h); messages name
  /// field, value and limit.
  Validator validate(const std::string& prefix = "aero.") const;
};

/// Whether a lattice of `unknowns` sail unknowns is solved matrix-free: sails without bodies
/// (their mixed system keeps its matrix), above Options::matrix_free_above_unknowns, in either
/// mode (the steady mode's fixed wake rings are its trailing-edge rings' as the time step's
/// near-wake row is). The one rule of the solver and of the memory estimate made before a run
/// (coupling/memory.h).
inline bool uses_matrix_free(const Options& opt, long long unknowns, bool with_bodies) {
  return !with_bodies && unknowns > opt.matrix_free_above_unknowns;
}

/// Strips per block of the matrix-free preconditioner for a sail of `chord_panels` panels a
/// strip: as many whole strips as fit kMatrixFreeBlockUnknowns, at least one.
inline int matrix_free_block_strips(int chord_panels) {
  return std::max(1, kMatrixFreeBlockUnknowns / std::max(chord_panels, 1));
}

}  // namespace telltale::aero
