// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the stages of a Runner step and the convergence policy of each analysis kind.
//
// One Runner step (paper Figure 6, docs/theory.md §6) runs the case's stages in order on
// one StepContext, then the Runner records the structure statistics and asks the policy
// whether the step meets the criteria. Today's stages, in order:
//   AeroStage            solve the lattice, forces, wake (aero and coupled kinds)
//   RelaxationStage      from the relaxation step: ΔCp -> node loads, one damped update,
//                        flying shape -> aero grids (coupled kind)
//   PrescribedLoadStage  the prescribed pressure, one full Newton update (structure-only)
//
// A new stage implements Stage::step (and retrim if it keeps state that depends on the
// trim or the onset flow) and is listed by the policy's stages() at its place:
//   - a boundary-layer (viscous) stage runs after AeroStage: it reads ctx.aero (surface
//     velocities per panel in SailSnapshot) and ctx.q_Pa, writes the displacement effect
//     to the aero solver for the next step (run.solver->set_transpiration / set_source_strength,
//     paper eq. 1) and leaves its wall shear per panel in run.layers, which
//     RelaxationStage moves to the nodes with the ΔCp (SailModel::load_from_aero, the
//     sail's structure::NodeLoads::friction_traction_gff_Pa), and may add to ctx.record's
//     loads; it must run before the stage that moves the loads to the nodes.
//   - a body stage (hull, mast) runs before AeroStage: it adds its onset-flow or geometry
//     change through run.solver, and its loads into ctx.record.total.
// A stage reads and writes only the context and the RunState it is given; it never
// recomputes q (ctx.q_Pa comes with the aero result) and throws RunError (core/run.h:
// DivergenceError, CouplingError) to end the run.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aero/flow_survey.h"
#include "aero/solver.h"
#include "boundary_layer/sail_options.h"
#include "boundary_layer/sail_streamlines.h"
#include "coupling/case.h"
#include "coupling/detail/sail_model.h"
#include "coupling/runner.h"
#include "wind/onset_flow.h"

namespace telltale::coupling {

/// What the stages of one case share across steps (owned by the Runner).
struct RunState {
  Case c;
  std::vector<SailModel> sails;                  ///< per sail: mould, grids, membrane, node loads
  std::shared_ptr<const wind::OnsetFlow> flow;   ///< set by the aero stage
  std::unique_ptr<aero::UnsteadySolver> solver;  ///< nullptr without an aero stage
  std::optional<aero::StepResult> last_aero;     ///< the newest aero result (snapshots)
  /// The newest off-body flow survey (aero.flow_survey_every_steps; null when off or before it).
  std::shared_ptr<const aero::FlowSurvey> flow_survey;
  int step = 0;                                           ///< steps taken (all run() calls)
  int relaxation_start_step = 0;                          ///< 0: no structural relaxation
  std::vector<boundary_layer::SailBoundaryLayer> layers;  ///< per sail, from the viscous stage
  void build_sails();                                     ///< sails on the case's moulds and trims
  void set_aero_geometry();                               ///< the sails' flying grids to their components
};

/// One step as the stages see it, filled in stage order.
struct StepContext {
  RunState& run;
  StepRecord& record;                     ///< the history row of this step
  std::optional<aero::StepResult>& aero;  ///< this step's aero result once AeroStage ran
  double q_Pa = 0.0;                      ///< reference dynamic pressure of that result
};

class Stage {
 public:
  virtual ~Stage() = default;
  /// This stage's part of one step.
  virtual void step(StepContext& ctx) = 0;
  /// After apply_trim rebuilt run.sails (new moulds, trims, onset flow): follow them.
  virtual void retrim(RunState& run) { (void)run; }
};

/// What differs between the analysis kinds: stages, budget, relaxation schedule, criteria.
class ConvergencePolicy {
 public:
  virtual ~ConvergencePolicy() = default;
  /// The stages of a step, in order (they may build run.solver).
  virtual std::vector<std::unique_ptr<Stage>> stages(RunState& run) const = 0;
  /// Steps one case may take (the Runner's budget, fresh after each apply_trim).
  virtual int step_budget(const Case& c) const = 0;
  /// The first step with a structural update (0: none), at the start and after a trim
  /// applied after `step` steps with `restart_after` aero steps before relaxing again.
  virtual int relaxation_start(const Case&) const { return 0; }
  virtual int relaxation_after_trim(const Case& c, int /*step*/, int /*restart_after*/) const {
    return relaxation_start(c);
  }
  /// The step meets the criteria; `shape_tolerance_m` = shape_tolerance_rel x smallest luff.
  virtual bool step_met(const Case& c, const StepRecord& r, int relaxation_start,
                        double shape_tolerance_m) const = 0;
  virtual int window(const Case& c) const = 0;  ///< consecutive steps that must meet them
  virtual std::string criteria(const Case& c, int relaxation_start) const = 0;
};

std::unique_ptr<ConvergencePolicy> make_policy(AnalysisKind kind);

/// The aero results of `sail`'s component in `r`; throws CouplingError if it has none.
const aero::SurfaceSnapshot& surface_of(const aero::StepResult& r, const SailModel& sail);

/// The case's mast and hull, as bodies after the sails (bodies_setup.cpp), named
/// kMastBodyName and kHullBodyName.
void add_bodies(const Case& c, aero::Configuration& config);
inline constexpr std::string_view kMastBodyName = "mast";
inline constexpr std::string_view kHullBodyName = "hull";
/// The run's lattice component of the body `name` (one of the two above); nullopt when the
/// run has no aero solver or no such body.
std::optional<aero::ComponentId> body_component(const RunState& run, std::string_view name);

/// The stages (stages.cpp).
std::unique_ptr<Stage> make_aero_stage(RunState& run);
std::unique_ptr<Stage> make_relaxation_stage();
std::unique_ptr<Stage> make_prescribed_load_stage();
/// The mast's lee bubble (mast_bubble.cpp), after the aero stage: nullptr unless the
/// case's mast has its bubble on.
std::unique_ptr<Stage> make_mast_bubble_stage(const RunState& run);
/// The hull's base flow (hull_base_flow.cpp), after the aero stage: nullptr unless the
/// case's hull has its base flow on.
std::unique_ptr<Stage> make_hull_base_flow_stage(const RunState& run);
/// The boundary layer on both faces of every sail (viscous_stage.cpp); the aero and
/// coupled policies list it after the aero stage when the case's boundary_layer.enabled.
std::unique_ptr<Stage> make_viscous_stage(const boundary_layer::SailOptions& options);
/// The aero stage and what follows each aero solve, in order: the mast's bubble, the hull's
/// base flow, the boundary layer, each where the case has it on (the aero and coupled
/// policies, convergence.cpp).
std::vector<std::unique_ptr<Stage>> aero_stages(RunState& run);

}  // namespace telltale::coupling
