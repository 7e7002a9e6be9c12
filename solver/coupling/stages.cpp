// SPDX-License-Identifier: GPL-3.0-or-later
// The stages of a Runner step (coupling/stage.h): the lattice step and the two structural
// updates of paper Figure 6 (docs/theory.md §6).
#include <algorithm>

#include "coupling/detail/stage.h"
#include "wind/wind.h"

namespace telltale::coupling {

void RunState::build_sails() {
  sails.clear();
  for (size_t k = 0; k < c.sails.size(); ++k)
    sails.emplace_back(c.sails[k], c.trims.empty() ? SailTrim{} : c.trims[k], c.attitude,
                       "sails[" + std::to_string(k) + "]", c.kind == AnalysisKind::kAero);
  check_sails_apart(sails);
}

void RunState::set_aero_geometry() {
  aero::Configuration next = solver->configuration();
  for (const auto& s : sails) next.set_grid(s.component(), s.flying_aero());
  solver->set_geometry(next);
}

const aero::SurfaceSnapshot& surface_of(const aero::StepResult& r, const SailModel& s) {
  const aero::SurfaceSnapshot* a = r.surface(s.component());
  if (a == nullptr) throw CouplingError("sail '" + s.name() + "': no aero results for its component");
  return *a;
}

namespace {

// The update's status: a Newton update that was applied (converged or not yet) goes on,
// anything else (no equilibrium, mechanism, NaN) ends the run.
void check_structure(const structure::StepReport& rep, const std::string& sail) {
  using structure::SolveStatus;
  if (rep.status == SolveStatus::kConverged || rep.status == SolveStatus::kMaxIterations) return;
  throw CouplingError("sail '" + sail + "': structural update failed (" + structure::to_string(rep.status) +
                      "): " + rep.message);
}

// One damped update of `sail` under its current loads, recorded in `r`.
void relax_sail(SailModel& sail, double damping, StepRecord& r) {
  double move = 0.0;
  const structure::StepReport rep = sail.relax(damping, move);
  check_structure(rep, sail.name());
  r.structure_status = structure::to_string(rep.status);
  r.shape_change_m = std::max(r.shape_change_m, move);
}

// The unsteady lattice: one solve, the forces, the wake convected (docs/theory.md §3).
class AeroStage final : public Stage {
 public:
  explicit AeroStage(RunState& run) {
    run.flow = wind::make_onset_flow(run.c.wind);
    aero::Configuration config;
    for (auto& s : run.sails) s.set_component(config.add_lifting_surface(s.name(), s.flying_aero()));
    add_bodies(run.c, config);
    run.solver = std::make_unique<aero::UnsteadySolver>(std::move(config), run.flow, run.c.aero);
  }
  void step(StepContext& ctx) override {
    ctx.aero = ctx.run.solver->step();
    ctx.q_Pa = ctx.aero->reference_dynamic_pressure_Pa;
    ctx.record.total = ctx.aero->total;
    ctx.record.sails.clear();
    for (const auto& s : ctx.run.sails) ctx.record.sails.push_back(surface_of(*ctx.aero, s).loads);
    ctx.record.force_change_rel = ctx.aero->relative_force_change;
    ctx.record.phase = Phase::kAero;
  }
  void retrim(RunState& run) override {
    run.set_aero_geometry();  // the wake is kept
    run.flow = wind::make_onset_flow(run.c.wind);
    run.solver->set_onset_flow(run.flow);
  }
};

// From the relaxation step on: ΔCp (and the wall shear) to the nodes, one damped update per sail, the flying
// shape back to the lattice (influence matrix rebuilt, wake kept).
class RelaxationStage final : public Stage {
 public:
  void step(StepContext& ctx) override {
    RunState& run = ctx.run;
    if (run.relaxation_start_step <= 0 || run.step < run.relaxation_start_step) return;
    ctx.record.phase = Phase::kCoupled;
    for (size_t k = 0; k < run.sails.size(); ++k) {
      // With the boundary layer, its wall shear of both faces goes to the same nodes
      // (docs/boundary-layer.md, "Wall shear on the structure").
      const std::vector<Vec3>* shear = k < run.layers.size() ? &run.layers[k].panel_friction_gff_N : nullptr;
      run.sails[k].load_from_aero(surface_of(*ctx.aero, run.sails[k]), ctx.q_Pa, shear);
      relax_sail(run.sails[k], run.c.coupling.damping, ctx.record);
    }
    run.set_aero_geometry();  // influence matrix rebuilt, wake kept
  }
};

// Structure-only: the prescribed pressure and a full Newton update (the load is given).
class PrescribedLoadStage final : public Stage {
 public:
  void step(StepContext& ctx) override {
    ctx.record.phase = Phase::kStructure;
    for (auto& s : ctx.run.sails) {
      s.load_prescribed(ctx.run.c.pressure);
      relax_sail(s, 1.0, ctx.record);
    }
  }
};

}  // namespace

std::unique_ptr<Stage> make_aero_stage(RunState& run) {
  return std::make_unique<AeroStage>(run);
}
std::unique_ptr<Stage> make_relaxation_stage() {
  return std::make_unique<RelaxationStage>();
}
std::unique_ptr<Stage> make_prescribed_load_stage() {
  return std::make_unique<PrescribedLoadStage>();
}

}  // namespace telltale::coupling
