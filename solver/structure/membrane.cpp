// SPDX-License-Identifier: GPL-3.0-or-later
// Membrane: the state holder and the two entry points (solve_equilibrium, relax_step).
#include "structure/membrane.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "structure/detail/model.h"
#include "structure/detail/newton.h"
#include "structure/detail/results.h"

namespace telltale::structure {

const char* to_string(SolveStatus t) {
  switch (t) {
    case SolveStatus::kConverged:
      return "converged";
    case SolveStatus::kMaxIterations:
      return "maximum iterations";
    case SolveStatus::kStrengthExceeded:
      return "strength exceeded (no equilibrium)";
    case SolveStatus::kMechanism:
      return "mechanism (singular)";
    case SolveStatus::kDiverged:
      return "diverged";
    case SolveStatus::kNonFinite:
      return "non-finite";
    case SolveStatus::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

Validator SolveOptions::validate() const {
  Validator v;
  v.in_range("max_iterations", max_iterations, 1, 100000);
  v.positive("residual_tolerance_rel", residual_tolerance_rel);
  v.positive("displacement_tolerance_rel", displacement_tolerance_rel);
  v.positive("max_step_rel", max_step_rel);
  v.in_range("load_steps", load_steps, 1, 10000);
  v.in_range("slack_stiffness_fraction", slack_stiffness_fraction, 0.0, 1.0);
  return v;
}

NodeLoads NodeLoads::uniform(const StructuredGrid& grid, double pressure_Pa) {
  NodeLoads l;
  l.pressure_Pa.assign(static_cast<size_t>(grid.ni * grid.nj), pressure_Pa);
  return l;
}

Membrane::Membrane(const StructuredGrid& mould, const MembraneSpec& spec)
    : model_(std::make_unique<Model>(mould, spec)), current_(mould) {}
Membrane::~Membrane() = default;
Membrane::Membrane(Membrane&&) noexcept = default;
Membrane& Membrane::operator=(Membrane&&) noexcept = default;

const StructuredGrid& Membrane::mould() const {
  return model_->mould;
}
const StructuredGrid& Membrane::current() const {
  return current_;
}
const Model& Membrane::model() const {
  return *model_;
}

void Membrane::reset() {
  current_ = model_->mould;
  started_ = false;
}

void Membrane::set_positions(const std::vector<Vec3>& positions) {
  const size_t n = static_cast<size_t>(model_->node_count());
  Validator v;
  v.require(positions.size() == n, "set_positions: positions_gff_m has " + std::to_string(positions.size()) +
                                       " entries, violated constraint: one per node = " + std::to_string(n) +
                                       " (" + std::to_string(model_->mould.ni) + " x " +
                                       std::to_string(model_->mould.nj) + ")");
  for (size_t k = 0; k < positions.size() && v.ok(); ++k)
    if (!positions[k].allFinite()) {
      std::ostringstream os;
      os << "set_positions: positions_gff_m[" << k << "] = (" << positions[k].x() << ", " << positions[k].y()
         << ", " << positions[k].z() << "), violated constraint: finite coordinates";
      v.require(false, os.str());
    }
  v.throw_if_any();
  current_.points_gff_m = positions;
  place_fixed_nodes(*model_, current_.points_gff_m);
  started_ = true;
}

void Membrane::set_prescribed_displacements(const std::vector<PrescribedDisplacement>& prescribed) {
  for (const auto& p : prescribed) {
    const int k = p.node.j * model_->mould.ni + p.node.i;
    if (p.node.i < 0 || p.node.i >= model_->mould.ni || p.node.j < 0 || p.node.j >= model_->mould.nj ||
        !model_->is_fixed(k) || !p.displacement_gff_m.allFinite())
      throw ValidationError({"set_prescribed_displacements: node (" + std::to_string(p.node.i) + ", " +
                             std::to_string(p.node.j) +
                             ") is not a fixed node or the displacement is not finite"});
    model_->prescribed_disp_gff_m[static_cast<size_t>(k)] = p.displacement_gff_m;
  }
  place_fixed_nodes(*model_, current_.points_gff_m);
}

namespace {

Validator check_loads(const NodeLoads& l, int n) {
  Validator v;
  auto size_ok = [&](const char* f, size_t s) {
    v.require(s == 0 || s == static_cast<size_t>(n), std::string(f) + " has " + std::to_string(s) +
                                                         " entries, violated constraint: 0 or " +
                                                         std::to_string(n));
  };
  size_ok("loads.pressure_Pa", l.pressure_Pa.size());
  size_ok("loads.friction_traction_gff_Pa", l.friction_traction_gff_Pa.size());
  for (size_t k = 0; k < l.pressure_Pa.size(); ++k)
    v.require(std::isfinite(l.pressure_Pa[k]), "loads.pressure_Pa[" + std::to_string(k) + "] is not finite");
  for (size_t k = 0; k < l.friction_traction_gff_Pa.size(); ++k)
    v.require(l.friction_traction_gff_Pa[k].allFinite(),
              "loads.friction_traction_gff_Pa[" + std::to_string(k) + "] is not finite");
  return v;
}

// Fraction of the eq. 10 peak tension AE/(4 PR) (at strain 1/(2 PR)) reached at `strain`.
double peak_fraction(double pr, double strain) {
  if (pr <= 0.0 || strain <= 0.0) return 0.0;
  if (strain >= 1.0 / (2.0 * pr)) return 1.0;
  return 4.0 * pr * (1.0 - pr * strain) * strain;
}

// Why Newton stopped without converging: a cord at (or near) the eq. 10 peak means the load
// is too high for the strength (no equilibrium, or one too close to the peak to reach).
SolveStatus classify_failure(const Model& m, double max_strain, std::string& msg) {
  const double pr = m.spec.poisson_ratio;
  const double frac = peak_fraction(pr, max_strain);
  // Working sails stay below ~10% of the peak; 90% means the load is near the limit.
  if (frac >= 0.9) {
    std::ostringstream os;
    os << "no equilibrium: a cord reached strain " << max_strain << ", " << 100.0 * frac
       << "% of the eq. 10 peak tension AE/(4 PR) at strain 1/(2 PR) = " << 1.0 / (2.0 * pr)
       << " (strongest cord: peak " << m.max_strength_N / (4.0 * pr)
       << " N): the load is too high for the strength";
    msg = os.str();
    return SolveStatus::kStrengthExceeded;
  }
  return SolveStatus::kMaxIterations;
}

}  // namespace

Result Membrane::solve_equilibrium(const NodeLoads& loads, const SolveOptions& opt) {
  opt.validate().throw_if_any();
  check_loads(loads, model_->node_count()).throw_if_any();
  auto& x = current_.points_gff_m;
  if (!started_) apply_initial_shape(*model_, loads, x);
  started_ = true;
  place_fixed_nodes(*model_, x);
  Result res;
  res.termination = SolveStatus::kMaxIterations;
  const double dtol = opt.displacement_tolerance_rel * model_->size_m;
  int it = 0;
  bool last_singular = false;
  double max_strain_seen = 0.0;
  std::string singular_message;
  for (int ls = 1; ls <= opt.load_steps; ++ls) {
    const double lf = static_cast<double>(ls) / opt.load_steps;
    res.termination = SolveStatus::kMaxIterations;
    double last_update = HUGE_VAL, last_scale = 0.0;
    last_singular = false;
    for (; it < opt.max_iterations; ++it) {
      if (opt.cancel && opt.cancel->cancel_requested()) {
        res.termination = SolveStatus::kCancelled;
        res.message = "cancelled by the caller";
        break;
      }
      const std::vector<Vec3> before = x;
      const NewtonUpdate u = newton_update(*model_, x, loads, opt, lf, 1.0);
      const double ftol =
          opt.residual_tolerance_rel * std::max(u.external_scale_N, 1e-12 * model_->max_strength_N);
      if (u.status != SolveStatus::kConverged) {
        x = before;
        res.termination = u.status;
        res.message = u.message;
        break;
      }
      const bool converged_before = u.residual_before_N <= ftol || (last_update <= dtol && last_scale == 1.0);
      if (converged_before) {  // nothing to do: undo a needless update
        x = before;
        res.termination = SolveStatus::kConverged;
        break;
      }
      res.history.push_back({it + 1, lf, u.residual_before_N, u.max_update_m, u.step_scale});
      last_singular = u.singular;
      max_strain_seen = std::max(max_strain_seen, u.max_strain);
      if (u.singular) singular_message = u.message;
      last_update = u.max_update_m;
      last_scale = u.step_scale;
      if (u.residual_after_N <= ftol) {
        ++it;
        res.termination = SolveStatus::kConverged;
        break;
      }
      // Divergence: the residual has grown a millionfold over the load scale.
      if (u.residual_after_N > 1e6 * std::max(u.external_scale_N, u.residual_before_N)) {
        ++it;
        res.termination = SolveStatus::kDiverged;
        res.message = "residual grew without bound";
        break;
      }
    }
    if (res.termination != SolveStatus::kConverged) break;
  }
  res.iterations = it;
  if (res.termination == SolveStatus::kMaxIterations && last_singular) {
    res.termination = SolveStatus::kMechanism;
    res.message = singular_message + "; not converged in " + std::to_string(it) + " iterations";
  }
  if (res.termination == SolveStatus::kMaxIterations) {
    const NewtonUpdate e = evaluate(*model_, x, loads, 1.0);
    res.termination = classify_failure(*model_, std::max(max_strain_seen, e.max_strain), res.message);
    if (res.message.empty())
      res.message =
          "not converged in " + std::to_string(opt.max_iterations) + " iterations, residual " +
          std::to_string(e.residual_before_N) +
          " N (check the supports: a free edge or corner with no stiffness cannot balance the load)";
  }
  if (res.termination == SolveStatus::kConverged)
    res.message = "converged in " + std::to_string(res.iterations) + " iterations";
  auto history = std::move(res.history);
  const SolveStatus term = res.termination;
  const std::string msg = res.message;
  res = state(loads);
  res.history = std::move(history);
  res.termination = term;
  res.message = msg;
  res.iterations = it;
  return res;
}

StepReport Membrane::relax_step(const NodeLoads& loads, double damping, const SolveOptions& opt) {
  StepReport rep;
  Validator v = opt.validate();
  v.in_range("damping", damping, 1e-6, 1.0);
  v.merge(check_loads(loads, model_->node_count()));
  v.throw_if_any();
  auto& x = current_.points_gff_m;
  if (!started_) apply_initial_shape(*model_, loads, x);
  started_ = true;
  place_fixed_nodes(*model_, x);
  const std::vector<Vec3> before = x;
  const NewtonUpdate u = newton_update(*model_, x, loads, opt, 1.0, damping);
  if (u.status != SolveStatus::kConverged) x = before;
  rep.status = u.status;
  rep.message = u.message;
  rep.residual_before_N = u.residual_before_N;
  rep.residual_after_N = u.residual_after_N;
  rep.max_update_m = u.max_update_m;
  rep.step_scale = u.step_scale;
  if (u.singular && u.status == SolveStatus::kConverged) rep.message = u.message;  // warn, step applied
  if (u.status == SolveStatus::kConverged && peak_fraction(model_->spec.poisson_ratio, u.max_strain) >= 0.9)
    rep.status = classify_failure(*model_, u.max_strain, rep.message);
  return rep;
}

Result Membrane::state(const NodeLoads& loads) const {
  check_loads(loads, model_->node_count()).throw_if_any();
  return make_state(*model_, current_, loads);
}

}  // namespace telltale::structure
