// SPDX-License-Identifier: GPL-3.0-or-later
// Internal state of UnsteadySolver (not installed; include only from solver/aero).
#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "aero/detail/lattice.h"
#include "aero/detail/linear_solver.h"
#include "aero/detail/loads.h"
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
  std::vector<SurfaceLattice> surfaces;  ///< surfaces[k]: the lattice of config.components()[k]
  SystemLayout layout;
  std::shared_ptr<const wind::OnsetFlow> onset;
  std::vector<Wake> wakes;
  SurfaceGuard guard;
  LinearSolver linear;
  bool matrix_dirty = true;
  Eigen::VectorXd gamma, gamma_prev;
  std::vector<std::vector<double>> transpiration_mps, source_zeta_mps;
  int steps = 0;
  double dt_s = 0.0, S_R_m2 = 0.0, z_ref_m = 0.0, V_R_mps = 0.0, mean_chord_m = 0.0, y_ref_m = 0.0;
  Vec3 previous_force = Vec3::Zero();
  LoadContext load_context() const;  ///< this step's reference quantities (also UnsteadySolver::loads_of)

 private:
  void resolve_references();
  std::vector<Vec3> onset_at(const std::vector<Vec3>& points) const;
  std::vector<Vec3> near_wake_row(const SurfaceLattice& L) const;
  SegmentSet near_wake_segments() const;
  Eigen::VectorXd right_hand_side(const SegmentSet& wake_segs, std::vector<Vec3>& v_colloc) const;
  void check_finite(const Eigen::VectorXd& g) const;
  void evaluate_loads(const SegmentSet& bound, const SegmentSet& wake_segs, std::vector<Vec3>& v_colloc,
                      StepResult& r) const;
  double advance_wakes(const SegmentSet& wake_segs);
  void fill_wake_snapshots(StepResult& r) const;
};

}  // namespace telltale::aero
