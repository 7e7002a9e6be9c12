// SPDX-License-Identifier: GPL-3.0-or-later
// The time loop of paper Figure 6: assemble the geometry, solve the lattice, integrate the
// forces, convect the wake, and (from the relaxation step on) update the flying shape.
#include "coupling/runner.h"

#include <cmath>
#include <sstream>

#include "coupling/sail_model.h"
#include "coupling/shape_carry.h"
#include "wind/wind.h"

namespace telltale::coupling {

std::string to_string(Phase p) {
  switch (p) {
    case Phase::kAero:
      return "aero";
    case Phase::kCoupled:
      return "coupled";
    case Phase::kStructure:
      return "structure";
  }
  return "aero";
}

std::string to_string(Termination t) {
  switch (t) {
    case Termination::kConverged:
      return "converged";
    case Termination::kStepLimit:
      return "step_limit";
    case Termination::kCancelled:
      return "cancelled";
    case Termination::kAborted:
      return "aborted";
    case Termination::kDiverged:
      return "diverged";
    case Termination::kStructureFailed:
      return "structure_failed";
  }
  return "step_limit";
}

struct Runner::Impl {
  Case c;
  std::vector<SailModel> sails;
  std::shared_ptr<const wind::OnsetFlow> flow;
  std::unique_ptr<aero::UnsteadySolver> solver;
  std::optional<aero::StepResult> last_aero;
  RunSummary summary;
  int step = 0;
  int relax_start = 0;  // 0: no relaxation in this case
  int converged_run = 0;
  bool converged = false;

  void build_sails() {
    sails.clear();
    for (size_t k = 0; k < c.sails.size(); ++k)
      sails.emplace_back(c.sails[k], c.trims.empty() ? SailTrim{} : c.trims[k], c.attitude);
  }

  void build_aero() {
    flow = wind::make_onset_flow(c.wind);
    aero::Configuration config;
    for (auto& s : sails) s.set_component(config.add_lifting_surface(s.name(), s.flying_aero()));
    solver = std::make_unique<aero::UnsteadySolver>(std::move(config), flow, c.aero);
  }

  // The flying grids of all sails to the solver, each to its component.
  void set_aero_geometry() {
    aero::Configuration next = solver->configuration();
    for (const auto& s : sails) next.set_grid(s.component(), s.flying_aero());
    solver->set_geometry(next);
  }

  const aero::SurfaceSnapshot& surface_of(const SailModel& s) const {
    const aero::SurfaceSnapshot* a = last_aero->surface(s.component());
    if (a == nullptr) throw CouplingError("sail '" + s.name() + "': no aero results for its component");
    return *a;
  }

  double q_Pa() const {
    const double v = solver->reference_speed_mps();
    return 0.5 * c.aero.air_density_kgm3 * v * v;
  }

  std::string criteria() const {
    std::ostringstream os;
    if (c.kind == AnalysisKind::kStructureOnly)
      os << "largest node update < " << c.coupling.shape_tolerance_rel << " x luff length";
    else if (c.kind == AnalysisKind::kAero)
      os << "|F_n - F_n-1| / |F_n| < " << c.aero.force_tolerance << " for " << c.aero.convergence_window
         << " consecutive steps (at least " << c.aero.min_steps << " steps)";
    else
      os << "after relaxation starts (step " << relax_start << "): |F_n - F_n-1| / |F_n| < "
         << c.coupling.force_tolerance_rel << " and largest node move < " << c.coupling.shape_tolerance_rel
         << " x luff length, for " << c.coupling.convergence_window << " consecutive steps";
    return os.str();
  }

  double min_luff() const {
    double l = 1e300;
    for (const auto& s : sails) l = std::min(l, s.luff_length_m());
    return l;
  }

  void fill_structure_stats(StepRecord& r) const {
    for (const auto& s : sails) {
      r.max_deflection_m = std::max(r.max_deflection_m, s.max_deflection_m());
      const structure::Result st = s.membrane().state(s.loads());
      for (const auto& cd : st.cords) r.max_strain = std::max(r.max_strain, cd.strain);
    }
  }

  StepRecord aero_step() {
    ++step;
    StepRecord r;
    r.step = step;
    last_aero = solver->step();
    r.total = last_aero->total;
    for (const auto& s : sails) r.sails.push_back(surface_of(s).loads);
    r.force_change_rel = last_aero->relative_force_change;
    const bool relax = relax_start > 0 && step >= relax_start;
    r.phase = relax ? Phase::kCoupled : Phase::kAero;
    if (relax) {
      for (size_t k = 0; k < sails.size(); ++k) {
        sails[k].load_from_aero(surface_of(sails[k]), q_Pa());
        double move = 0.0;
        const structure::StepReport rep = sails[k].relax(c.coupling.damping, move);
        check_structure(rep, sails[k].name());
        r.structure_status = structure::to_string(rep.status);
        r.shape_change_m = std::max(r.shape_change_m, move);
      }
      set_aero_geometry();  // influence matrix rebuilt, wake kept
    }
    fill_structure_stats(r);
    update_convergence(r);
    return r;
  }

  StepRecord structure_step() {
    ++step;
    StepRecord r;
    r.step = step;
    r.phase = Phase::kStructure;
    for (auto& s : sails) {
      s.load_prescribed(c.pressure);
      double move = 0.0;
      const structure::StepReport rep = s.relax(1.0, move);  // full Newton: the load is given
      check_structure(rep, s.name());
      r.structure_status = structure::to_string(rep.status);
      r.shape_change_m = std::max(r.shape_change_m, move);
    }
    fill_structure_stats(r);
    update_convergence(r);
    return r;
  }

  static void check_structure(const structure::StepReport& rep, const std::string& sail) {
    using structure::Termination;
    if (rep.status == Termination::kConverged || rep.status == Termination::kMaxIterations) return;
    throw CouplingError("sail '" + sail + "': structural update failed (" + structure::to_string(rep.status) +
                        "): " + rep.message);
  }

  void update_convergence(const StepRecord& r) {
    bool ok = false;
    const double shape_tol = c.coupling.shape_tolerance_rel * min_luff();
    switch (c.kind) {
      case AnalysisKind::kStructureOnly:
        ok = r.shape_change_m < shape_tol;
        break;
      case AnalysisKind::kAero:
        ok = r.force_change_rel < c.aero.force_tolerance && step >= c.aero.min_steps;
        break;
      case AnalysisKind::kCoupled:
        ok = step >= relax_start && r.force_change_rel < c.coupling.force_tolerance_rel &&
             r.shape_change_m < shape_tol;
        break;
    }
    converged_run = ok ? converged_run + 1 : 0;
    const int window = c.kind == AnalysisKind::kAero            ? c.aero.convergence_window
                       : c.kind == AnalysisKind::kStructureOnly ? 1
                                                                : c.coupling.convergence_window;
    if (converged_run >= window && !converged) {
      converged = true;
      summary.converged_step = step;
    }
  }
};

Runner::Runner(Case c) : impl_(std::make_unique<Impl>()) {
  c.validate().throw_if_any();
  impl_->c = std::move(c);
  impl_->build_sails();
  if (impl_->c.kind != AnalysisKind::kStructureOnly) impl_->build_aero();
  impl_->relax_start = impl_->c.kind == AnalysisKind::kCoupled ? impl_->c.coupling.relaxation_start_step : 0;
  impl_->summary.relaxation_start_step = impl_->relax_start;
  impl_->summary.convergence_criteria = impl_->criteria();
}

Runner::~Runner() = default;
Runner::Runner(Runner&&) noexcept = default;
Runner& Runner::operator=(Runner&&) noexcept = default;

StepRecord Runner::advance() {
  StepRecord r = impl_->c.kind == AnalysisKind::kStructureOnly ? impl_->structure_step() : impl_->aero_step();
  impl_->summary.history.push_back(r);
  impl_->summary.steps = impl_->step;
  return r;
}

RunSummary Runner::run(const StepCallback& callback, const CancellationToken* cancel) {
  Impl& m = *impl_;
  const int limit =
      m.c.kind == AnalysisKind::kStructureOnly ? m.c.coupling.structure_iterations : m.c.coupling.max_steps;
  auto finish = [&](Termination t, const std::string& msg) {
    m.summary.termination = t;
    m.summary.message = msg;
    return m.summary;
  };
  while (!m.converged) {
    if (m.step >= limit)
      return finish(Termination::kStepLimit,
                    "step limit " + std::to_string(limit) + " reached before convergence");
    if (cancel && cancel->cancel_requested())
      return finish(Termination::kCancelled, "cancelled after step " + std::to_string(m.step));
    try {
      const StepRecord r = advance();
      if (callback && callback(r, *this) == CallbackResult::kAbort)
        return finish(Termination::kAborted, "stopped by the caller after step " + std::to_string(r.step));
    } catch (const aero::DivergenceError& e) {
      return finish(Termination::kDiverged, std::string("aerodynamics diverged: ") + e.what());
    } catch (const CouplingError& e) {
      return finish(Termination::kStructureFailed, e.what());
    }
  }
  return finish(Termination::kConverged, "converged at step " + std::to_string(m.summary.converged_step) +
                                             ": " + m.summary.convergence_criteria);
}

void Runner::apply_trim(const std::vector<SailTrim>& trims, const geometry::RigAttitude& attitude,
                        const wind::WindSpec& wind, int restart_relaxation_after, TrimStart start) {
  Impl& m = *impl_;
  Case next = m.c;
  next.trims = trims;
  next.attitude = attitude;
  next.wind = wind;
  next.validate().throw_if_any();
  // A failure below (a carried shape refused) leaves the runner as it was.
  std::vector<SailModel> old = std::move(m.sails);
  Case previous = m.c;
  m.c = std::move(next);
  try {
    m.build_sails();  // new moulds, membranes on them
    for (size_t k = 0; k < m.sails.size(); ++k) m.sails[k].set_component(old[k].component());
    if (start == TrimStart::kCarryShape)
      for (size_t k = 0; k < m.sails.size(); ++k)
        m.sails[k].set_flying_shape(carry_deflection(
            old[k].structures_grid().grid, old[k].membrane().current(), m.sails[k].structures_grid().grid));
  } catch (...) {
    m.c = std::move(previous);
    m.sails = std::move(old);
    throw;
  }
  if (m.solver) {
    m.set_aero_geometry();  // the wake is kept
    m.flow = wind::make_onset_flow(m.c.wind);
    m.solver->set_onset_flow(m.flow);
  }
  if (m.c.kind == AnalysisKind::kCoupled)
    m.relax_start =
        std::max(m.c.coupling.relaxation_start_step, m.step + 1 + std::max(0, restart_relaxation_after));
  m.summary.relaxation_start_step = m.relax_start;
  m.summary.convergence_criteria = m.criteria();
  m.converged = false;
  m.converged_run = 0;
  m.summary.converged_step = -1;
  m.c.coupling.max_steps = m.step + m.c.coupling.max_steps;  // a fresh step budget for this case
}

Snapshot Runner::snapshot() const {
  const Impl& m = *impl_;
  Snapshot s;
  if (!m.summary.history.empty()) s.record = m.summary.history.back();
  s.aero = m.last_aero;
  for (const auto& sm : m.sails) {
    SailState st;
    st.name = sm.name();
    st.component = sm.component();
    st.mould_aero = sm.mould_aero();
    st.flying_aero = sm.flying_aero();
    st.mould_structure = sm.structures_grid().grid;
    st.structure = sm.membrane().state(sm.loads());
    st.node_delta_cp = sm.node_delta_cp();
    st.node_pressure_Pa = sm.loads().pressure_Pa;
    const size_t n = st.mould_structure.points_gff_m.size();
    st.node_deflection_m.resize(n);
    for (size_t k = 0; k < n; ++k) st.node_deflection_m[k] = st.structure.displacement_gff_m[k].norm();
    st.node_strain.assign(n, 0.0);
    st.node_tension_N.assign(n, 0.0);
    for (const auto& cd : st.structure.cords)
      for (int node : {cd.node_a, cd.node_b}) {
        st.node_strain[static_cast<size_t>(node)] =
            std::max(st.node_strain[static_cast<size_t>(node)], cd.strain);
        st.node_tension_N[static_cast<size_t>(node)] =
            std::max(st.node_tension_N[static_cast<size_t>(node)], cd.tension_N);
      }
    s.sails.push_back(std::move(st));
  }
  return s;
}

const Case& Runner::current_case() const {
  return impl_->c;
}
int Runner::steps_taken() const {
  return impl_->step;
}
const RunSummary& Runner::summary() const {
  return impl_->summary;
}
const aero::UnsteadySolver* Runner::aero_solver() const {
  return impl_->solver.get();
}
bool Runner::converged() const {
  return impl_->converged;
}

}  // namespace telltale::coupling
