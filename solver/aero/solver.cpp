// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/solver.h"

#include "aero/detail/solver_impl.h"
#include "aero/detail/steady_wake.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace telltale::aero {

bool force_settled(const Options& o, double relative_force_change, int step) {
  if (o.mode == AeroMode::kSteady) return step >= 1 + o.steady_wake_relaxations;
  // What is left of an algebraic 1/n^2 approach after the change d_n of step n: n d_n / 2.
  return relative_force_change * std::max(1.0, 0.5 * step) < o.force_tolerance && step >= o.min_steps;
}

int wake_rows_for_tolerance(const Options& o, double mean_chord_m, double span_m, double row_m) {
  if (o.max_wake_rows > 0) return o.max_wake_rows;
  // c b / (4 L^2) < tol / 2: L = sqrt(c b / (2 tol)) behind the sails.
  const double L = std::sqrt(mean_chord_m * span_m / (2.0 * o.force_tolerance));
  return static_cast<int>(std::clamp(std::ceil(L / row_m), 160.0, 100000.0));
}

int settle_window(const Options& o) {
  return o.mode == AeroMode::kSteady ? 1 : o.convergence_window;
}

std::string convergence_criteria(const Options& o) {
  std::ostringstream os;
  if (o.mode == AeroMode::kSteady) {
    os << "steady mode: one solve with a fixed wake of " << steady_wake_length_chords(o.force_tolerance)
       << " mean chords, " << o.steady_wake_relaxations << " wake relaxation(s)";
    return os.str();
  }
  os << "(n / 2) |F_n - F_n-1| / |F_n| < " << o.force_tolerance << " for " << o.convergence_window
     << " consecutive steps (at least " << o.min_steps << " steps)";
  return os.str();
}

namespace {

// A direct aero run: the solver's steps under the aero-only rule (force_settled).
class AeroRun final : public Steppable {
 public:
  AeroRun(SolverImpl& s, const StepCallback& cb, RunSummary& sum)
      : s_(s), cb_(cb), sum_(sum), window_(settle_window(s.opt)) {}
  int steps_taken() const override { return s_.steps; }
  bool converged() const override { return converged_; }
  CallbackResult step() override {
    const StepResult r = s_.step();
    sum_.steps = s_.steps;
    if (window_.update(force_settled(s_.opt, r.relative_force_change, r.step)) && !converged_) {
      converged_ = true;
      sum_.converged_step = r.step;
    }
    return cb_ ? cb_(r) : CallbackResult::kContinue;
  }

 private:
  SolverImpl& s_;
  const StepCallback& cb_;
  RunSummary& sum_;
  ConvergenceWindow window_;
  bool converged_ = false;
};

}  // namespace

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

RunSummary UnsteadySolver::run(int max_steps, const StepCallback& callback, const CancellationToken* cancel) {
  RunSummary sum;
  sum.steps = impl_->steps;
  sum.convergence_criteria = convergence_criteria(impl_->opt);
  AeroRun a(*impl_, callback, sum);
  run_steps(a, impl_->steps + max_steps, cancel, sum);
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
const wind::OnsetFlow& UnsteadySolver::onset_flow() const {
  return *impl_->onset;
}
const Configuration& UnsteadySolver::configuration() const {
  return impl_->config;
}
Loads UnsteadySolver::loads_of(const Vec3& force_gff_N, const Vec3& moment_gff_Nm) const {
  return make_loads(force_gff_N, moment_gff_Nm, impl_->load_context());
}
double UnsteadySolver::reference_area_m2() const {
  return impl_->S_R_m2;
}
std::string UnsteadySolver::reference_area_basis() const {
  if (impl_->opt.reference_area_m2) return "given";
  return impl_->opt.reference_area == ReferenceArea::kPlanform ? "planform" : "curved";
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
std::vector<Vec3> UnsteadySolver::velocity_at(const std::vector<Vec3>& points_gff_m) const {
  return impl_->velocity_at(points_gff_m);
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
const WakeEvaluatorStats& UnsteadySolver::wake_evaluator_totals() const {
  return impl_->evaluator_totals;
}

}  // namespace telltale::aero
