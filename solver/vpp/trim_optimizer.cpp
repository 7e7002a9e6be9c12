// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/trim_optimizer.h"

#include <nlopt.h>

#include <memory>
#include <stdexcept>

#include "core/validation.h"

namespace telltale::vpp {
namespace {

struct Callbacks {
  const TrimFunction* objective;
  const TrimFunction* constraint;
  nlopt_opt opt;
  int evaluations = 0;
  std::string error;  // what a callable threw; NLopt is stopped, the run reports it
};

// No exception may cross NLopt's C frames: catch, stop the run, report afterwards.
double call(const TrimFunction& f, unsigned n, const double* x, Callbacks& cb) {
  try {
    return f(std::vector<double>(x, x + n));
  } catch (const std::exception& e) {
    cb.error = e.what();
    nlopt_force_stop(cb.opt);
    return 0.0;
  }
}

double objective_thunk(unsigned n, const double* x, double* grad, void* data) {
  auto& cb = *static_cast<Callbacks*>(data);
  (void)grad;  // derivative-free: NLopt passes nullptr
  ++cb.evaluations;
  return call(*cb.objective, n, x, cb);
}

double constraint_thunk(unsigned n, const double* x, double* grad, void* data) {
  auto& cb = *static_cast<Callbacks*>(data);
  (void)grad;
  return call(*cb.constraint, n, x, cb);
}

}  // namespace

TrimOptimizer::TrimOptimizer(std::vector<TrimVariable> variables, TrimOptimizerOptions options)
    : vars_(std::move(variables)), opt_(options) {
  Validator v;
  v.require(!vars_.empty(), "trim_optimizer.variables is empty, violated constraint: at least 1");
  for (const auto& var : vars_) {
    v.require(var.lower < var.upper, "trim_optimizer." + var.name + ": lower < upper violated");
    v.in_range("trim_optimizer." + var.name + ".initial", var.initial, var.lower, var.upper);
  }
  v.in_range("trim_optimizer.max_evaluations", opt_.max_evaluations, 2, 1e6);
  v.positive("trim_optimizer.xtol_rel", opt_.xtol_rel);
  v.throw_if_any();
}

TrimOptimizerResult TrimOptimizer::maximise(const TrimFunction& objective,
                                            const TrimFunction& constraint) const {
  const unsigned n = static_cast<unsigned>(vars_.size());
  std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> opt(nlopt_create(NLOPT_LN_COBYLA, n), nlopt_destroy);
  std::vector<double> lo, hi, x, step;
  for (const auto& v : vars_) {
    lo.push_back(v.lower);
    hi.push_back(v.upper);
    x.push_back(v.initial);
    step.push_back(v.initial_step > 0.0 ? v.initial_step : 0.25 * (v.upper - v.lower));
  }
  Callbacks cb{&objective, &constraint, opt.get(), 0, {}};
  nlopt_set_lower_bounds(opt.get(), lo.data());
  nlopt_set_upper_bounds(opt.get(), hi.data());
  nlopt_set_initial_step(opt.get(), step.data());
  nlopt_set_max_objective(opt.get(), objective_thunk, &cb);
  nlopt_add_inequality_constraint(opt.get(), constraint_thunk, &cb, opt_.constraint_tolerance);
  nlopt_set_xtol_rel(opt.get(), opt_.xtol_rel);
  nlopt_set_maxeval(opt.get(), opt_.max_evaluations);

  TrimOptimizerResult r;
  double best = 0.0;
  const nlopt_result code = nlopt_optimize(opt.get(), x.data(), &best);
  r.x = x;
  r.objective = best;
  r.evaluations = cb.evaluations;
  r.message = nlopt_result_to_string(code);
  if (!cb.error.empty()) {
    r.message = "objective or constraint threw: " + cb.error;
    return r;
  }
  if (code < 0) return r;
  r.constraint = constraint(x);
  if (r.constraint > opt_.constraint_tolerance)
    r.status = TrimOptimizerStatus::kInfeasible;
  else if (code == NLOPT_MAXEVAL_REACHED)
    r.status = TrimOptimizerStatus::kMaxEvaluations;
  else
    r.status = TrimOptimizerStatus::kConverged;
  return r;
}

}  // namespace telltale::vpp
