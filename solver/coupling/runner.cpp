// SPDX-License-Identifier: GPL-3.0-or-later
// The time loop of paper Figure 6 (docs/theory.md §6): every step runs the case's stages
// (coupling/stage.h), records the structure statistics and checks the kind's criteria;
// run() is run_steps (core/run.h) over these steps.
#include <algorithm>

#include "coupling/detail/runner_impl.h"
#include "coupling/detail/shape_carry.h"

namespace telltale::coupling {
namespace {

// The Runner's steps and the caller's callback, for run_steps.
class CoupledRun final : public Steppable {
 public:
  CoupledRun(Runner& r, const StepCallback& cb) : r_(r), cb_(cb) {}
  int steps_taken() const override { return r_.steps_taken(); }
  bool converged() const override { return r_.converged(); }
  CallbackResult step() override {
    const StepRecord rec = r_.advance();
    return cb_ ? cb_(rec, r_) : CallbackResult::kContinue;
  }

 private:
  Runner& r_;
  const StepCallback& cb_;
};

}  // namespace

double Runner::Impl::shape_tolerance_m() const {
  double luff = 1e300;
  for (const auto& s : run.sails) luff = std::min(luff, s.luff_length_m());
  return run.c.coupling.shape_tolerance_rel * luff;
}

void Runner::Impl::fill_structure_stats(StepRecord& r) const {
  for (const auto& s : run.sails) {
    r.max_deflection_m = std::max(r.max_deflection_m, s.max_deflection_m());
    const structure::Result st = s.membrane().state(s.loads());
    for (const auto& cd : st.cords) r.max_strain = std::max(r.max_strain, cd.strain);
  }
}

// The lattice's limit on how close two sails' flying grids come (aero/sail_gap.h): a
// structure-only run has no lattice, so no limit.
void Runner::Impl::check_sails_gap() const {
  if (run.c.kind != AnalysisKind::kStructureOnly)
    coupling::check_sails_gap(run.sails, run.c.aero.wake_standoff_fraction);
}

void Runner::Impl::reset_convergence() {
  summary.relaxation_start_step = run.relaxation_start_step;
  summary.convergence_criteria = policy->criteria(run.c, run.relaxation_start_step);
  summary.converged_step = -1;
  window = ConvergenceWindow(policy->window(run.c));
  converged = false;
  step_limit = run.step + policy->step_budget(run.c);
}

StepRecord Runner::Impl::advance() {
  ++run.step;
  StepRecord r;
  r.step = run.step;
  StepContext ctx{run, r, run.last_aero};
  try {
    for (auto& stage : stages) stage->step(ctx);
  } catch (const CancelledError&) {
    --run.step;  // the step in progress is dropped: the record is that of the last complete step
    throw;
  }
  fill_structure_stats(r);
  const bool met = policy->step_met(run.c, r, run.relaxation_start_step, shape_tolerance_m());
  if (window.update(met) && !converged) {
    converged = true;
    summary.converged_step = run.step;
  }
  summary.history.push_back(r);
  summary.steps = run.step;
  // The off-body survey of this step's solution, every N steps and at the run's last step
  // (converged or at its budget), after the step is recorded: a cancel inside it keeps the step.
  const int every = run.c.aero.flow_survey_every_steps;
  if (every > 0 && run.solver && (run.step % every == 0 || converged || run.step >= step_limit))
    run.flow_survey = std::make_shared<const aero::FlowSurvey>(
        aero::survey_flow(*run.solver, aero::FlowSurveySettings::from(run.c.aero), run.step));
  return r;
}

Runner::Runner(Case c) : impl_(std::make_unique<Impl>()) {
  c.validate().throw_if_any();
  Impl& m = *impl_;
  m.run.c = std::move(c);
  m.policy = make_policy(m.run.c.kind);
  m.run.build_sails();
  m.check_sails_gap();  // before the solver is built: a refused case costs no lattice
  m.stages = m.policy->stages(m.run);
  m.run.relaxation_start_step = m.policy->relaxation_start(m.run.c);
  m.reset_convergence();
}

Runner::~Runner() = default;
Runner::Runner(Runner&&) noexcept = default;
Runner& Runner::operator=(Runner&&) noexcept = default;

StepRecord Runner::advance() {
  return impl_->advance();
}

RunSummary Runner::run(const StepCallback& callback, const CancellationToken* cancel) {
  CoupledRun steps(*this, callback);
  run_steps(steps, impl_->step_limit, cancel, impl_->summary);
  return impl_->summary;
}

void Runner::apply_trim(const std::vector<SailTrim>& trims, const geometry::RigAttitude& attitude,
                        const wind::WindSpec& wind, int restart_relaxation_after, TrimStart start) {
  std::vector<geometry::SailPlan> plans;
  for (const auto& s : impl_->run.c.sails) plans.push_back(s.plan);
  apply_plans(plans, trims, attitude, wind, restart_relaxation_after, start);
}

void Runner::apply_plans(const std::vector<geometry::SailPlan>& plans, const std::vector<SailTrim>& trims,
                         const geometry::RigAttitude& attitude, const wind::WindSpec& wind,
                         int restart_relaxation_after, TrimStart start) {
  RunState& m = impl_->run;
  if (plans.size() != m.c.sails.size())
    throw ValidationError({"apply_plans: " + std::to_string(plans.size()) +
                           " sail plans, violated constraint: one per sail of the case (" +
                           std::to_string(m.c.sails.size()) + ")"});
  Case next = m.c;
  for (size_t k = 0; k < plans.size(); ++k) next.sails[k].plan = plans[k];
  next.trims = trims;
  next.attitude = attitude;
  next.wind = wind;
  next.validate().throw_if_any();
  // A failure below (a carried shape refused, sails that touch) leaves the runner as it was.
  std::vector<SailModel> old = std::move(m.sails);
  Case previous = m.c;
  m.c = std::move(next);
  try {
    m.build_sails();  // new moulds, membranes on them
    for (size_t k = 0; k < m.sails.size(); ++k) m.sails[k].set_component(old[k].component());
    if (start == TrimStart::kCarryShape)
      for (size_t k = 0; k < m.sails.size(); ++k) {
        const StructuredGrid &from = old[k].structures_grid().grid, &to = m.sails[k].structures_grid().grid;
        if (from.ni != to.ni || from.nj != to.nj) continue;  // a plan of another grid: from its mould
        m.sails[k].set_flying_shape(carry_deflection(from, old[k].membrane().current(), to));
      }
    impl_->check_sails_gap();  // on the carried flying shapes, the ones the next step runs
  } catch (...) {
    m.c = std::move(previous);
    m.sails = std::move(old);
    throw;
  }
  for (auto& stage : impl_->stages) stage->retrim(m);
  m.relaxation_start_step = impl_->policy->relaxation_after_trim(m.c, m.step, restart_relaxation_after);
  impl_->reset_convergence();  // and a fresh step budget for this case
}

const Case& Runner::current_case() const {
  return impl_->run.c;
}
int Runner::steps_taken() const {
  return impl_->run.step;
}
int step_budget(const Case& c) {
  return make_policy(c.kind)->step_budget(c);
}

int Runner::max_steps() const {
  return impl_->step_limit;
}
const RunSummary& Runner::summary() const {
  return impl_->summary;
}
const aero::UnsteadySolver* Runner::aero_solver() const {
  return impl_->run.solver.get();
}
bool Runner::converged() const {
  return impl_->converged;
}

}  // namespace telltale::coupling
