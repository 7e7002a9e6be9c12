// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/solver.h"

#include "aero/solver_impl.h"

namespace telltale::aero {

std::string to_string(TerminationType t) {
  switch (t) {
    case TerminationType::kConverged:
      return "converged";
    case TerminationType::kStepLimit:
      return "step_limit";
    case TerminationType::kCancelled:
      return "cancelled";
    case TerminationType::kAborted:
      return "aborted";
    case TerminationType::kDiverged:
      return "diverged";
  }
  return "unknown";
}

const SurfaceSnapshot* StepResult::surface(ComponentId id) const {
  for (const SurfaceSnapshot& s : surfaces)
    if (s.component == id) return &s;
  return nullptr;
}

const WakeSnapshot* StepResult::wake(ComponentId id, ShedEdge edge) const {
  for (const WakeSnapshot& w : wakes)
    if (w.component == id && w.edge == edge) return &w;
  return nullptr;
}

UnsteadySolver::UnsteadySolver(Configuration configuration, const wind::OnsetFlow& onset, Options options)
    : UnsteadySolver(std::move(configuration),
                     std::shared_ptr<const wind::OnsetFlow>(&onset, [](const wind::OnsetFlow*) {}),
                     std::move(options)) {}

UnsteadySolver::UnsteadySolver(Configuration configuration, std::shared_ptr<const wind::OnsetFlow> onset,
                               Options options)
    : impl_(std::make_unique<SolverImpl>(std::move(configuration), std::move(onset), std::move(options))) {}

UnsteadySolver::~UnsteadySolver() = default;
UnsteadySolver::UnsteadySolver(UnsteadySolver&&) noexcept = default;
UnsteadySolver& UnsteadySolver::operator=(UnsteadySolver&&) noexcept = default;

StepResult UnsteadySolver::step() {
  return impl_->step();
}

RunSummary UnsteadySolver::run(const StepCallback& callback, const CancellationToken* cancel) {
  RunSummary sum;
  const Options& o = impl_->opt;
  int quiet = 0;  // consecutive steps below the force tolerance
  for (int k = 0; k < o.max_steps; ++k) {
    if (cancel != nullptr && cancel->cancel_requested()) {
      sum.termination = TerminationType::kCancelled;
      sum.message = "cancelled before step " + std::to_string(impl_->steps + 1);
      return sum;
    }
    try {
      sum.last = impl_->step();
    } catch (const DivergenceError& e) {
      sum.termination = TerminationType::kDiverged;
      sum.diverged_step = e.step();
      sum.diverged_quantity = e.quantity();
      sum.message = e.what();
      return sum;
    }
    ++sum.steps;
    if (callback && callback(*sum.last) == CallbackResult::kAbort) {
      sum.termination = TerminationType::kAborted;
      sum.message = "aborted by the callback after step " + std::to_string(impl_->steps);
      return sum;
    }
    quiet = sum.last->relative_force_change < o.force_tolerance ? quiet + 1 : 0;
    if (impl_->steps >= o.min_steps && quiet >= o.convergence_window) {
      sum.termination = TerminationType::kConverged;
      sum.message = "force change below " + std::to_string(o.force_tolerance) + " for " +
                    std::to_string(o.convergence_window) + " steps at step " + std::to_string(impl_->steps);
      return sum;
    }
  }
  sum.termination = TerminationType::kStepLimit;
  sum.message = "step limit " + std::to_string(o.max_steps) + " reached";
  return sum;
}

void UnsteadySolver::set_geometry(const Configuration& next) {
  impl_->set_geometry(next);
}
void UnsteadySolver::set_onset_flow(std::shared_ptr<const wind::OnsetFlow> onset) {
  impl_->set_onset_flow(std::move(onset));
}
void UnsteadySolver::set_transpiration(ComponentId id, std::vector<double> v) {
  impl_->set_panel_values(id, std::move(v), false);
}
void UnsteadySolver::set_source_strength(ComponentId id, std::vector<double> z) {
  impl_->set_panel_values(id, std::move(z), true);
}

const Options& UnsteadySolver::options() const {
  return impl_->opt;
}
const Configuration& UnsteadySolver::configuration() const {
  return impl_->config;
}
double UnsteadySolver::reference_area_m2() const {
  return impl_->S_R_m2;
}
double UnsteadySolver::reference_speed_mps() const {
  return impl_->V_R_mps;
}
double UnsteadySolver::reference_height_m() const {
  return impl_->z_ref_m;
}
double UnsteadySolver::time_step_s() const {
  return impl_->dt_s;
}
double UnsteadySolver::mean_chord_m() const {
  return impl_->mean_chord_m;
}
int UnsteadySolver::steps_taken() const {
  return impl_->steps;
}
int UnsteadySolver::unknown_count() const {
  return impl_->layout.unknowns;
}

}  // namespace telltale::aero
