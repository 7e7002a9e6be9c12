// SPDX-License-Identifier: GPL-3.0-or-later
// Internal state of UnsteadySolver (not installed; include only from solver/aero).
#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "aero/detail/body_coupling.h"
#include "aero/detail/induced_velocity.h"
#include "aero/detail/lattice.h"
#include "aero/detail/linear_solver.h"
#include "aero/detail/loads.h"
#include "aero/detail/matrix_free.h"
#include "aero/detail/system.h"
#include "aero/detail/wake.h"
#include "aero/solver.h"

namespace telltale::aero {

class SolverImpl {
 public:
  SolverImpl(Configuration configuration, std::shared_ptr<const wind::OnsetFlow> onset, Options options);

  StepResult step();
  void set_geometry(const Configuration& next);
  void set_onset_flow(std::shared_ptr<const wind::OnsetFlow> onset);
  void set_panel_values(ComponentId id, std::vector<double> values, bool source);

  Options opt;
  Configuration config;
  std::vector<SurfaceLattice>
      surfaces;  ///< surfaces[k]: the lattice of config.components()[k] (bodies follow)
  SystemLayout layout;
  std::shared_ptr<const wind::OnsetFlow> onset;
  std::vector<Wake> wakes;
  SurfaceGuard guard;
  LinearSolver linear;
  /// Above Options::matrix_free_above_unknowns (no bodies): the system without its matrix,
  /// in place of `linear` (rebuilt where the matrix would be).
  std::unique_ptr<MatrixFreeSystem> matrix_free;
  /// The bodies of the configuration in the mixed system (nullptr without bodies: the
  /// sails-only path, dense LU, unchanged).
  std::unique_ptr<BodyCoupling> bodies;
  bool matrix_dirty = true;
  Eigen::VectorXd gamma, gamma_prev;
  std::vector<std::vector<double>> transpiration_mps, source_zeta_mps;
  int steps = 0;
  double dt_s = 0.0, S_R_m2 = 0.0, z_ref_m = 0.0, V_R_mps = 0.0, mean_chord_m = 0.0, y_ref_m = 0.0;
  Vec3 previous_force = Vec3::Zero();
  int wake_rows_limit = 160;         ///< resolved Options::max_wake_rows
  int wake_merge_rows = 0;           ///< resolved Options::wake_merge_after_chords, in rows
  int steady_relaxations_done = 0;   ///< steady mode: wake relaxations since the straight wake
  LoadContext load_context() const;  ///< this step's reference quantities (also UnsteadySolver::loads_of)
  /// UnsteadySolver::velocity_at: off_body_velocity with the current wake, no evaluator record.
  std::vector<Vec3> velocity_at(const std::vector<Vec3>& points) const;
  /// How this step's velocities were summed (filled by every evaluation of the step, const
  /// ones included: a record, not state) and the run's totals.
  mutable WakeEvaluatorStats step_evaluations;
  WakeEvaluatorStats evaluator_totals;

 private:
  void resolve_references();
  /// The matrix-free solve from the last strengths; a GMRES that stalls above 10 x its
  /// tolerance is a DivergenceError (its residual and products in the message).
  Eigen::VectorXd solve_matrix_free(const Eigen::VectorXd& b, SolveInfo& info) const;
  std::vector<Vec3> onset_at(const std::vector<Vec3>& points) const;
  std::vector<Vec3> near_wake_row(const SurfaceLattice& L) const;
  SegmentSet near_wake_segments() const;
  Eigen::VectorXd right_hand_side(const SegmentSet& wake_segs, std::vector<Vec3>& v_colloc) const;
  /// Throws DivergenceError for a non-finite or runaway ring strength of the step being
  /// solved, before its result exists (aero/divergence_check.cpp).
  void check_ring_strengths(const Eigen::VectorXd& g) const;
  /// Throws DivergenceError when a sail's force exceeds Options::divergence_force_coefficient
  /// x its area x the largest onset dynamic pressure on it: a slow drift to absurd but finite
  /// loads, caught at the step where it crosses the bound, before the step is handed out
  /// (aero/divergence_check.cpp).
  void check_forces(const StepResult& r) const;
  /// "likely cause: ..." for divergence messages: two sails on each other, else a wake.
  std::string likely_cause() const;
  /// (`wake`: the wake segments' velocity field, one per step for loads and convection.)
  void evaluate_loads(const SegmentSet& bound, const InducedVelocity& wake, std::vector<Vec3>& v_colloc,
                      StepResult& r) const;
  double advance_wakes(const InducedVelocity& wake);
  /// Every wake point in wake order; first[s] is where wake s starts.
  std::vector<Vec3> wake_points(std::vector<size_t>& first) const;
  /// Velocity at off-body points (wake points): onset, bound segments with the convection
  /// core, the wake segments' field `wake` and the sources.
  std::vector<Vec3> off_body_velocity(const InducedVelocity& wake, const std::vector<Vec3>& points) const;
  // Steady mode (aero/steady.cpp).
  StepResult steady_step();
  void build_steady_wakes();
  void relax_steady_wakes();
  void fill_wake_snapshots(StepResult& r) const;
  void record_evaluations(StepResult& r);  ///< step_evaluations into r and the totals
};

}  // namespace telltale::aero
