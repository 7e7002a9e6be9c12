// SPDX-License-Identifier: GPL-3.0-or-later
// The convergence policy of each analysis kind (coupling/stage.h): its stages, step budget,
// relaxation schedule and criteria (docs/theory.md §6).
#include <algorithm>
#include <sstream>

#include "coupling/detail/stage.h"

namespace telltale::coupling {
namespace {

// Rigid mould: the aero-only rule of aero::force_settled, over coupling.max_steps.
class AeroPolicy final : public ConvergencePolicy {
 public:
  std::vector<std::unique_ptr<Stage>> stages(RunState& run) const override { return aero_stages(run); }
  int step_budget(const Case& c) const override { return c.coupling.max_steps; }
  bool step_met(const Case& c, const StepRecord& r, int, double) const override {
    return aero::force_settled(c.aero, r.force_change_rel, r.step);
  }
  int window(const Case& c) const override { return aero::settle_window(c.aero); }
  std::string criteria(const Case& c, int) const override { return aero::convergence_criteria(c.aero); }
};

// Membrane under a prescribed pressure: one full Newton update per step, converged when
// the largest node update is below the shape tolerance (one step suffices).
class StructurePolicy final : public ConvergencePolicy {
 public:
  std::vector<std::unique_ptr<Stage>> stages(RunState&) const override {
    std::vector<std::unique_ptr<Stage>> s;
    s.push_back(make_prescribed_load_stage());
    return s;
  }
  int step_budget(const Case& c) const override { return c.coupling.structure_iterations; }
  bool step_met(const Case&, const StepRecord& r, int, double shape_tolerance_m) const override {
    return r.shape_change_m < shape_tolerance_m;
  }
  int window(const Case&) const override { return 1; }
  std::string criteria(const Case& c, int) const override {
    std::ostringstream os;
    os << "largest node update < " << c.coupling.shape_tolerance_rel << " x luff length";
    return os.str();
  }
};

// Paper Figure 6: aero steps, then from the relaxation step one damped update per step;
// converged when forces and shape both settle after relaxation started.
class CoupledPolicy final : public ConvergencePolicy {
 public:
  std::vector<std::unique_ptr<Stage>> stages(RunState& run) const override {
    std::vector<std::unique_ptr<Stage>> s = aero_stages(run);
    s.push_back(make_relaxation_stage());
    return s;
  }
  int step_budget(const Case& c) const override { return c.coupling.max_steps; }
  int relaxation_start(const Case& c) const override { return c.coupling.relaxation_start_step; }
  int relaxation_after_trim(const Case& c, int step, int restart_after) const override {
    return std::max(c.coupling.relaxation_start_step, step + 1 + std::max(0, restart_after));
  }
  bool step_met(const Case& c, const StepRecord& r, int relaxation_start,
                double shape_tolerance_m) const override {
    return r.step >= relaxation_start && r.force_change_rel < c.coupling.force_tolerance_rel &&
           r.shape_change_m < shape_tolerance_m;
  }
  int window(const Case& c) const override { return c.coupling.convergence_window; }
  std::string criteria(const Case& c, int relaxation_start) const override {
    std::ostringstream os;
    os << "after relaxation starts (step " << relaxation_start << "): |F_n - F_n-1| / |F_n| < "
       << c.coupling.force_tolerance_rel << " and largest node move < " << c.coupling.shape_tolerance_rel
       << " x luff length, for " << c.coupling.convergence_window << " consecutive steps";
    return os.str();
  }
};

}  // namespace

std::vector<std::unique_ptr<Stage>> aero_stages(RunState& run) {
  std::vector<std::unique_ptr<Stage>> s;
  s.push_back(make_aero_stage(run));
  if (auto b = make_mast_bubble_stage(run)) s.push_back(std::move(b));
  if (auto b = make_hull_base_flow_stage(run)) s.push_back(std::move(b));
  if (run.c.boundary_layer.enabled) s.push_back(make_viscous_stage(run.c.boundary_layer));
  return s;
}

std::unique_ptr<ConvergencePolicy> make_policy(AnalysisKind kind) {
  switch (kind) {
    case AnalysisKind::kAero:
      return std::make_unique<AeroPolicy>();
    case AnalysisKind::kStructureOnly:
      return std::make_unique<StructurePolicy>();
    case AnalysisKind::kCoupled:
      return std::make_unique<CoupledPolicy>();
  }
  return std::make_unique<CoupledPolicy>();
}

}  // namespace telltale::coupling
