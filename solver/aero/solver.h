// SPDX-License-Identifier: GPL-3.0-or-later
// The time-stepping quadrilateral vortex-ring lattice of the lifting surfaces (paper sections
// "The Flow Problem and Assumptions" to "Force and Moment Evaluation"; docs/theory.md §1, §3).
// Frame: the GFF (X downwind, Y starboard, Z up; the water is the mirror plane Z = 0).
//
// Usage:
//   aero::Configuration config;
//   const aero::ComponentId main = config.add_lifting_surface("main", grid);
//   aero::UnsteadySolver s(config, flow, aero::Options{});
//   RunSummary sum = s.run(60, [](const aero::StepResult& r) { ...; return kContinue; }, token);
// or advance by hand with s.step(). The coupling loop (coupling::Runner) steps it itself and
// calls set_geometry() between steps; the run vocabulary is core/run.h.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "aero/configuration.h"
#include "aero/options.h"
#include "bodies/separation.h"
#include "core/cancel.h"
#include "core/run.h"
#include "core/types.h"
#include "wind/onset_flow.h"

namespace telltale::aero {

/// Integrated loads of one component or of the whole rig. Coefficients always use the rig's
/// reference area and speed (so per-component coefficients add up to the total).
struct Loads {
  Vec3 force_gff_N = Vec3::Zero();
  Vec3 moment_gff_Nm = Vec3::Zero();  ///< about the GFF origin
  double lift_N = 0.0;                ///< horizontal, normal to the reference apparent wind
  double drag_N = 0.0;                ///< along the reference apparent wind
  double CL = 0.0;                    ///< lift / (q_R S_R)
  double CD = 0.0;                    ///< drag / (q_R S_R) (induced drag here: potential flow)
  /// Induced drag in the Trefftz plane (wake straight along the reference wind), a check on
  /// the near-field drag_N [N]; and its coefficient.
  double induced_drag_trefftz_N = 0.0;
  double CDi_trefftz = 0.0;
  double lift_trefftz_N = 0.0;  ///< rho V_R sum Gamma ds in the same plane (steady flow)
  double CL_trefftz = 0.0;
  double thrust_N = 0.0;           ///< -Fx (the course is -X)
  double side_force_N = 0.0;       ///< Fy
  double heeling_moment_Nm = 0.0;  ///< Mx about the X axis through the origin on the water
  double yawing_moment_Nm = 0.0;   ///< Mz
  /// Point of the central axis of the force system in the plane Y = mean sail Y
  /// (r0 = F x M / |F|^2 moved along F); NaN components if |F| is ~0.
  Vec3 centre_of_effort_gff_m = Vec3::Zero();
};

/// Per-panel results of one lifting surface, panel index p = j * (ni-1) + i (i-fastest, as
/// the grid).
struct SurfaceSnapshot {
  ComponentId component;
  int panels_i = 0;                        ///< chordwise panel count (ni-1)
  int panels_j = 0;                        ///< spanwise panel count (nj-1)
  std::vector<double> ring_strength_m2ps;  ///< Gamma of each ring (= doublet mu) [m^2/s]
  std::vector<Vec3> panel_centre_gff_m;    ///< bilinear centre of the grid panel
  std::vector<Vec3> collocation_gff_m;     ///< where the Neumann condition holds
  std::vector<Vec3> normal_gff;            ///< unit normal, to windward
  std::vector<double> panel_area_m2;
  std::vector<Vec3> mean_velocity_gff_mps;      ///< V_m at the collocation point
  std::vector<Vec3> windward_velocity_gff_mps;  ///< V_W = V_m + gamma/2
  std::vector<Vec3> leeward_velocity_gff_mps;   ///< V_L = V_m - gamma/2
  std::vector<double> cp_windward;              ///< 1 - (V_W/V_R)^2 - H(z)
  std::vector<double> cp_leeward;               ///< 1 - (V_L/V_R)^2 - H(z)
  std::vector<double> delta_cp;                 ///< Cp_L - Cp_W = (V_W^2 - V_L^2)/V_R^2 (docs/theory.md §3)
  std::vector<Vec3> panel_force_gff_N;          ///< Kutta-Joukowski share + unsteady term per panel
  std::vector<Vec3> strip_force_gff_N;          ///< force of each spanwise strip j (panels_j entries)
  Loads loads;                                  ///< the integrated loads of this surface
};

/// Per-panel results of one body (docs/bodies.md): flat panels, outward normals, panel
/// order as the body's mesh.
struct BodySnapshot {
  ComponentId component;
  std::string name;                              ///< for labels only: match by component
  std::shared_ptr<const bodies::BodyMesh> mesh;  ///< the panels' corners (for drawing and output)
  std::vector<Vec3> panel_centre_gff_m;          ///< area centroid of the flat panel
  std::vector<Vec3> normal_gff;                  ///< unit, outward
  std::vector<double> panel_area_m2;
  std::vector<double> source_mps;       ///< sigma = V_N - n.V_A(z)
  std::vector<double> doublet_m2ps;     ///< mu = perturbation potential just outside
  std::vector<Vec3> velocity_gff_mps;   ///< surface velocity V_A,t + grad mu
  std::vector<double> cp;               ///< (V_A(z)^2 - V^2) / V_R^2 - 2 (dmu/dt) / V_R^2
  std::vector<Vec3> panel_force_gff_N;  ///< -q_R Cp n dS
  Loads loads;                          ///< pressure force and moment of this body
  /// The separated region a coupling stage keeps on this body (the mast's lee bubble), if any.
  std::optional<bodies::SeparatedRegion> separated;
};

/// One wake for drawing: (rows x points_per_row) points, row 0 at the shed line.
struct WakeSnapshot {
  ComponentId component;                    ///< the component that shed it
  ShedEdge edge = ShedEdge::kTrailingEdge;  ///< the edge of that component it was shed from
  int rows = 0;                             ///< point rows (ring rows + 1), 0 if no wake yet
  int points_per_row = 0;                   ///< points along the shed edge (nj of a surface)
  std::vector<Vec3> points_gff_m;           ///< row-major: row r, point j at r * points_per_row + j
  std::vector<double> ring_strength_m2ps;   ///< (rows-1) x (points_per_row-1), row-major
};

/// How the velocities of many vortex segments at many points were summed in a step or a run
/// (aero.velocity_evaluator, docs/theory.md §3); one evaluation = one set of segments at one
/// set of points (the wake on the collocation points, on the segment midpoints, on the wake).
struct WakeEvaluatorStats {
  int direct_evaluations = 0;
  int tree_evaluations = 0;
  /// The treecode's error measured at run time: at kTreeErrorSamples targets of each tree
  /// evaluation, max |v_tree - v_direct| (the direct sum there) / the rms of the tree's speed
  /// over all the evaluation's points, the largest over the evaluations; 0 when the tree did
  /// not run. Its requirement: below 1e-4
  /// (kTreeErrorTolerance).
  double tree_sampled_error = 0.0;
  /// The largest evaluation: its segment-point pairs N x M, and the treecode's own estimate
  /// of its cost in the same units (direct pairs; 0 if no estimate was made).
  double largest_pairs = 0.0;
  double largest_tree_cost_pairs = 0.0;
  bool largest_by_tree = false;

  void add(const WakeEvaluatorStats& other);
  /// "direct", "treecode", "direct and treecode" (some of each), or "none".
  std::string evaluators() const;
};
inline constexpr int kTreeErrorSamples = 16;         ///< targets per tree evaluation, checked directly
inline constexpr double kTreeErrorTolerance = 1e-4;  ///< of the rms speed (tests/aero/treecode_test.cpp)

/// Everything one time step produced (streamed to the GUI, read by the coupling).
struct StepResult {
  int step = 0;  ///< 1 for the first solved step
  double time_s = 0.0;
  double wake_length_chords = 0.0;        ///< V_R * time / mean chord
  std::vector<SurfaceSnapshot> surfaces;  ///< one per lifting surface
  std::vector<BodySnapshot> bodies;       ///< one per body (none without bodies)
  std::vector<WakeSnapshot> wakes;        ///< one per shedding edge
  Loads total;                            ///< the lifting surfaces' and the bodies' loads together
  double relative_force_change = 0.0;     ///< |F_n - F_{n-1}| / |F_n| (total)
  int linear_iterations = 0;              ///< 0 for a direct (LU) solve; GMRES iterations with bodies
  bool matrix_refactorised = false;
  double max_wake_speed_mps = 0.0;    ///< largest convection speed this step
  WakeEvaluatorStats wake_evaluator;  ///< how this step's wake velocities were summed

  /// q_R = rho V_R^2 / 2 [Pa], the reference dynamic pressure of this step's coefficients:
  /// the one the coupling turns ΔCp into node pressure with (docs/theory.md §1, §6).
  double reference_dynamic_pressure_Pa = 0.0;

  /// The results of component `id`; nullptr if it is not a lifting surface of this step.
  const SurfaceSnapshot* surface(ComponentId id) const;
  /// The results of body `id`; nullptr if it is not a body of this step.
  const BodySnapshot* body(ComponentId id) const;
  /// The wake shed by `edge` of component `id`; nullptr if there is none.
  const WakeSnapshot* wake(ComponentId id, ShedEdge edge = ShedEdge::kTrailingEdge) const;
};

using StepCallback = telltale::StepCallback<StepResult>;

/// The aero-only convergence rule (direct runs and coupling::Runner's aero-only analysis):
/// step `step` counts when |F_n - F_{n-1}| / |F_n| < force_tolerance and step >= min_steps;
/// converged after convergence_window such steps in a row.
/// step `step` counts when (n / 2) |F_n - F_{n-1}| / |F_n| < force_tolerance (the
/// remaining change of a 1/n^2 approach) and step >= min_steps.
/// In the steady mode a step counts once its wake relaxations are done, window 1.
bool force_settled(const Options& o, double relative_force_change, int step);
int settle_window(const Options& o);  ///< consecutive settled steps needed
/// Options::max_wake_rows, or for 0 the rows (of row_m) that keep the truncated wake's
/// effect c b / (4 L^2) under force_tolerance / 2 (b: the span with its mirror image), at
/// least 160.
int wake_rows_for_tolerance(const Options& o, double mean_chord_m, double span_m, double row_m);
std::string convergence_criteria(const Options& o);  ///< that rule in words, with its values

class SolverImpl;

/// The unsteady lattice solver. Not thread-safe; one instance per case. Constructors and
/// setters throw ValidationError on bad input (message names field, value, limit).
class UnsteadySolver {
 public:
  /// Non-owning: `onset` must outlive the solver.
  UnsteadySolver(Configuration configuration, const wind::OnsetFlow& onset, Options options);
  UnsteadySolver(Configuration configuration, std::shared_ptr<const wind::OnsetFlow> onset, Options options);
  ~UnsteadySolver();
  UnsteadySolver(UnsteadySolver&&) noexcept;
  UnsteadySolver& operator=(UnsteadySolver&&) noexcept;

  /// Advance one time step (solve, forces, shed and convect the wake). Throws
  /// DivergenceError (core/run.h) naming the step and the quantity.
  StepResult step();
  /// Step until converged (force_settled), `max_steps` taken in this call, the callback
  /// aborts or the token is cancelled (run_steps of core/run.h). Never throws on
  /// divergence: reports kDiverged with RunSummary::divergence.
  RunSummary run(int max_steps, const StepCallback& callback = {}, const CancellationToken* cancel = nullptr);
  RunSummary run(int max_steps, const StepCallback& callback, const CancellationToken& cancel) {
    return run(max_steps, callback, &cancel);
  }

  /// Replace the grids: `next` has the same components (ids, kinds, grid dimensions) as
  /// configuration(), with new grids. The wakes are KEPT and new rows shed from the new
  /// edges; the influence matrix is rebuilt (GMRES / refactor per options).
  void set_geometry(const Configuration& next);
  /// New onset flow ("more cases"); continue from the current state.
  void set_onset_flow(std::shared_ptr<const wind::OnsetFlow> onset);
  /// Prescribed normal velocity V_N per panel of component `id` (paper eq. 1; zero by
  /// default; the boundary-layer normal-velocity term). Size = panel count.
  void set_transpiration(ComponentId id, std::vector<double> normal_velocity_mps);
  /// Net source strength zeta per panel of component `id` (paper eq. 1; zero by default;
  /// the boundary-layer displacement). Size = panel count.
  void set_source_strength(ComponentId id, std::vector<double> zeta_mps);

  const Options& options() const;
  /// The onset flow the lattice solves in (the apparent wind at every height): what a
  /// front end shows as the apparent wind, never recomputed from the wind inputs.
  const wind::OnsetFlow& onset_flow() const;
  /// The components and their current grids.
  const Configuration& configuration() const;
  /// Reference quantities actually used (resolved defaults, docs/theory.md §1).
  double reference_area_m2() const;
  /// Which area reference_area_m2() is: "given" (Options::reference_area_m2), "planform"
  /// or "curved" (Options::reference_area).
  std::string reference_area_basis() const;
  double reference_speed_mps() const;
  double reference_height_m() const;
  double time_step_s() const;
  double mean_chord_m() const;
  /// The loads (coefficients, axes, centre of effort) of a force and moment about the GFF
  /// origin, with this step's reference quantities: the one definition the lattice's own
  /// loads use, for a force added to them (the boundary layer's wall shear).
  Loads loads_of(const Vec3& force_gff_N, const Vec3& moment_gff_Nm) const;
  int steps_taken() const;
  int unknown_count() const;
  /// The flow velocity at off-body points [m/s] for the current solution: the onset flow,
  /// the sails' bound rings with the convection core (Options::convection_core_fraction, as
  /// the wake's own points see them), the wakes, the sources and the bodies, summed by the
  /// wake velocity evaluator (Options::velocity_evaluator). What the wake is convected
  /// with, at any points (the off-body survey, aero/flow_survey.h); it adds nothing to the
  /// step's evaluator record. Before the first step: the onset flow (no strengths yet).
  std::vector<Vec3> velocity_at(const std::vector<Vec3>& points_gff_m) const;
  /// How the wake velocities were summed over all steps so far (the run summary's record).
  const WakeEvaluatorStats& wake_evaluator_totals() const;

 private:
  std::unique_ptr<SolverImpl> impl_;
};

}  // namespace telltale::aero
