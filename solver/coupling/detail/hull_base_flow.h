// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the hull's base flow over a run (docs/bodies.md "The hull's base flow"). After
// the lattice's step `from_step` the transom's panels (bodies::transom_panels) carry a
// source outflow, not net-zero, that holds the run's static pressure constant over them:
// |V|^2 - (V_A(z)^2 - V_A(z_ref)^2) = q_b^2, z_ref the transom's mean height, with q_b
// from the wall flow on the panels just upstream of the transom's edge in each step's flow
// (or a set base Cp). Each step's hull velocities update the outflow (bodies::CoupledBubble,
// the hull alone's sensitivities), applied to the next step through
// UnsteadySolver::set_transpiration. The region is written into the hull's snapshot.
#pragma once
#include <memory>
#include <optional>

#include "aero/solver.h"
#include "bodies/base_flow.h"
#include "wind/onset_flow.h"

namespace telltale::coupling {

class HullBaseFlow {
 public:
  HullBaseFlow(const bodies::BaseFlowOptions& options, aero::ComponentId hull, bool mirror, double rho_kgm3);
  /// After a solved step: the outflow for the next step from `r`'s hull velocities; `r`'s
  /// hull snapshot gets the region (the outflow this step's flow was solved with).
  void after_step(aero::StepResult& r, aero::UnsteadySolver& solver, const wind::OnsetFlow& flow);
  const std::optional<bodies::SeparatedRegion>& region() const { return region_; }

 private:
  void start(const aero::BodySnapshot& h, const aero::UnsteadySolver& solver, const wind::OnsetFlow& flow);
  double base_speed2(const aero::BodySnapshot& h, const aero::StepResult& r,
                     const wind::OnsetFlow& flow) const;
  bodies::BaseFlowOptions options_;
  aero::ComponentId hull_;
  bool mirror_ = true;
  double rho_ = 1.225;
  double z_ref_ = 0.0, speed_ref_ = 0.0;
  double q_ = 0.0;         ///< the base speed q_b held
  std::vector<int> edge_;  ///< the separation edge's upstream panels
  std::unique_ptr<bodies::CoupledBubble> base_;
  std::vector<double> applied_;  ///< V_N per hull panel in the flow just solved
  std::optional<bodies::SeparatedRegion> region_;
};

}  // namespace telltale::coupling
