// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the mast's lee bubble over a run (docs/bodies.md "The mast's lee bubble in a
// run"). After the lattice's step `from_step` the stagnation line (where the run's flow
// meets the mast at mid-height: the highest Cp on its front half) and the separation lines
// (a set angle, or Stratford's laminar criterion on that ring's surface speed) fix the
// bubble's panels, and its pressure is set to the wall flow's next to the separation lines
// (the free-streamline bubble's pressure is the separation point's), as the run's
// constant static pressure: |V|^2 - (V_A(z)^2 - V_A(z_mid)^2) = q_b^2. From then on each
// step's mast velocities update the outflow (bodies::CoupledBubble, the mast alone's
// sensitivities), net sum V_N dS = 0, applied to the next step through
// UnsteadySolver::set_transpiration. The region is written into the mast's snapshot.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "aero/solver.h"
#include "bodies/bubble.h"
#include "bodies/separation.h"
#include "wind/onset_flow.h"

namespace telltale::coupling {

class MastBubble {
 public:
  /// `mirror`: the lattice's reflection in Z = 0 (aero::Options::mirror); `rho`: the air
  /// density of the run's Cp.
  MastBubble(const bodies::LeeBubbleOptions& options, aero::ComponentId mast, bool mirror, double rho_kgm3);
  /// After a solved step: the lines at from_step, then the outflow for the next step; `r`'s
  /// mast snapshot gets the region (the outflow this step's flow was solved with).
  void after_step(aero::StepResult& r, aero::UnsteadySolver& solver, const wind::OnsetFlow& flow);
  /// The lines again from the next step's flow (after a trim turned the wind); the outflow
  /// is kept until then.
  void restart() { restart_ = true; }
  const std::optional<bodies::SeparatedRegion>& region() const { return region_; }

 private:
  void start(const aero::BodySnapshot& m, const aero::UnsteadySolver& solver, const wind::OnsetFlow& flow);
  /// The bubble and the region on lines `sep` (port, starboard) [rad].
  void build(const aero::BodySnapshot& m, const wind::OnsetFlow& flow, const std::array<double, 2>& sep);
  /// With line_fixed_point: the layer again on this step's flow; true if the lines moved.
  bool follow_lines(const aero::BodySnapshot& m);
  /// The mean tangential speed at the two lines on the mid-height ring (the open wake's q_b).
  double line_speed(const aero::BodySnapshot& m) const;
  bodies::LeeBubbleOptions options_;
  aero::ComponentId mast_;
  bool mirror_ = true;
  double rho_ = 1.225;
  bool restart_ = false;
  double z_mid_ = 0.0, speed_mid_ = 0.0, z_lo_ = 0.0, z_top_ = 0.0;
  Vec3 along_ = Vec3::UnitX();                 ///< the flow's direction onto the mast at mid-height
  std::unique_ptr<bodies::BodySolver> alone_;  ///< the mast alone: the outflow's sensitivities
  std::array<double, 2> sep_{0.0, 0.0}, potential_{0.0, 0.0};  ///< the lines now, and as first taken
  std::array<double, 2> lo_{0.0, 0.0}, hi_{0.0, 0.0};          ///< the fixed point's bracket
  bool following_ = false;  ///< the lines still iterated on the bubble's flow
  bool settled_ = false;    ///< the outflow's last change below 1 % of its largest value
  int line_iterations_ = 0;
  std::string criterion_, line_state_;
  std::unique_ptr<bodies::CoupledBubble> bubble_;
  std::vector<double> applied_;  ///< V_N per mast panel in the flow just solved
  std::vector<double> offset_;   ///< the condition's wind-gradient offset per bubble panel
  std::optional<bodies::SeparatedRegion> region_;
};

}  // namespace telltale::coupling
