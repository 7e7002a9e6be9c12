// SPDX-License-Identifier: GPL-3.0-or-later
// The coupled aero-structures time loop of paper Figure 6 (docs/theory.md §6), plus the
// aero-only and structure-only analyses of the same Case. Usage (CLI or a GUI worker):
//
//   coupling::Runner r(the_case);                       // throws ValidationError
//   progress.set_range(0, r.max_steps());                // the step budget: ask the Runner
//   coupling::RunSummary s = r.run(on_step, &token);     // or: while (...) r.advance();
//   r.apply_trim(...); r.run(on_step, &token);           // "more cases", from the current state
//
// A run is a list of stages (coupling/stage.h: aero, structure; room for a boundary layer
// and bodies) stepped in order, judged by the analysis kind's ConvergencePolicy and driven
// by run_steps (core/run.h: Termination, RunSummary, StepCallback).
//
// Not thread-safe: one thread drives a Runner; the callback runs on that thread and
// may copy snapshot() to hand it to another (the GUI) thread.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aero/flow_survey.h"
#include "aero/solver.h"
#include "boundary_layer/sail_streamlines.h"
#include "core/cancel.h"
#include "core/run.h"
#include "core/validation.h"
#include "coupling/case.h"
#include "structure/membrane.h"

namespace telltale::coupling {

enum class Phase { kAero, kCoupled, kStructure };
std::string to_string(Phase p);  ///< "aero", "coupled", "structure"

/// One row of the history (history.csv).
struct StepRecord {
  int step = 0;
  Phase phase = Phase::kAero;
  aero::Loads total;               ///< rig loads, GFF (zero for structure-only)
  std::vector<aero::Loads> sails;  ///< per sail of the case, in its order
  double max_deflection_m = 0.0;   ///< largest |x - x_mould| over all structures nodes
  double max_strain = 0.0;         ///< largest cord strain (eq. 10 eps)
  double force_change_rel = 0.0;   ///< |F_n - F_{n-1}| / |F_n|
  double shape_change_m = 0.0;     ///< largest node move in this step's structural update
  std::string structure_status;    ///< structure::to_string of the update, empty if none
  /// With the boundary layer on: the wall shear of both faces, which `total` and `sails`
  /// already include (force, moment, drag, thrust, ...), here on its own; drag_N of these
  /// is the viscous drag, the rest of the drag is the lattice's (induced).
  bool viscous = false;
  aero::Loads viscous_total;
  std::vector<aero::Loads> viscous_sails;
  /// With boundary_layer.displacement_feedback: the largest change this step of the
  /// transpiration fed to the lattice [m/s] (0 on steps without a layer update).
  double displacement_change_mps = 0.0;
};

/// Per-sail state for output and drawing.
struct SailState {
  std::string name;
  aero::ComponentId component;  ///< its results in Snapshot::aero (invalid for structure-only)
  StructuredGrid mould_aero;    ///< aero grid on the (trimmed) mould
  StructuredGrid flying_aero;   ///< aero grid on the current flying shape
  StructuredGrid mould_structure;
  structure::Result structure;           ///< positions, cords (strain, tension), reactions
  std::vector<double> node_delta_cp;     ///< ΔCp moved to each structures node
  std::vector<double> node_pressure_Pa;  ///< along the current +normal (windward)
  std::vector<double> node_deflection_m;
  std::vector<double> node_strain;     ///< largest strain of the cords at each node
  std::vector<double> node_tension_N;  ///< largest tension of the cords at each node
};

struct Snapshot {
  StepRecord record;
  std::optional<aero::StepResult> aero;  ///< Cp, ΔCp per panel, wakes (not structure-only)
  std::vector<SailState> sails;
  /// Per sail, the boundary layer of the newest viscous update (empty when it is off).
  std::vector<boundary_layer::SailBoundaryLayer> boundary_layers;
  /// The newest off-body flow survey (aero.flow_survey_every_steps; its `step` says which
  /// step it is of), shared, not copied: null when the survey is off or not taken yet.
  std::shared_ptr<const aero::FlowSurvey> flow_survey;
};

// The run vocabulary of core/run.h, also as coupling::Termination and coupling::to_string.
using telltale::Termination;
using telltale::to_string;

/// The run summary of core/run.h with the coupled loop's rows.
struct RunSummary : telltale::RunSummary {
  int relaxation_start_step = 0;    ///< 0 when the case has no structural relaxation
  std::vector<StepRecord> history;  ///< all steps (all run() calls)
};

class Runner;
/// The step budget a run of `c` starts with (Runner::max_steps() before its first step):
/// the analysis kind's policy (coupling.max_steps, or coupling.structure_iterations for
/// structure-only). Front ends show it before a run.
int step_budget(const Case& c);

/// Called after every step with its row and the runner; return kAbort to stop there.
using StepCallback = telltale::StepCallback<StepRecord, Runner>;

class Runner {
 public:
  /// Builds moulds, grids, solver and membranes; throws ValidationError, SailsTouchError
  /// (below) when two sails' grids touch.
  explicit Runner(Case c);
  ~Runner();
  Runner(Runner&&) noexcept;
  Runner& operator=(Runner&&) noexcept;

  /// One time step (aero solve, forces, wake; a structural update once relaxation started).
  /// Structure-only: the whole Newton solve, recorded as one row per iteration.
  /// Throws DivergenceError or CouplingError (core/run.h RunError); run() reports them.
  StepRecord advance();
  /// Steps until converged, max_steps(), the callback's kAbort or the token's cancel.
  RunSummary run(const StepCallback& callback = {}, const CancellationToken* cancel = nullptr);
  /// The step budget: run() stops when steps_taken() reaches it (counted over all run()
  /// calls). The analysis kind's policy sets it (coupling.max_steps, or
  /// coupling.structure_iterations for structure-only); apply_trim() moves it to
  /// steps_taken() + that budget. Front ends show progress against it.
  int max_steps() const;

  /// "More cases" (paper Figure 6): new trim / wind / heel, continue from the current
  /// state. The wake is kept. With TrimStart::kCarryShape (default) each membrane keeps its
  /// flying shape: the deflection from the old mould is carried into the new mould's local
  /// frame (coupling/shape_carry.h; the new mould is the strain-free reference, so a camber
  /// change takes the carried shape as its initial guess). With kFromMould the membranes
  /// restart from the new mould. Relaxation resumes `restart_relaxation_after` aero steps
  /// later (but not before the case's relaxation_start_step, which lets the wake develop
  /// first). Resets convergence and gives a fresh step budget (max_steps()). Throws
  /// ValidationError (SailsTouchError when the trimmed sails' flying grids touch) and then
  /// leaves the runner as it was.
  enum class TrimStart { kCarryShape, kFromMould };
  void apply_trim(const std::vector<SailTrim>& trims, const geometry::RigAttitude& attitude,
                  const wind::WindSpec& wind, int restart_relaxation_after = 1,
                  TrimStart start = TrimStart::kCarryShape);
  /// apply_trim with new sail plans as well (one per sail, e.g. a reef as a shorter luff:
  /// vpp/reef.h), the grids' panel and node counts those of the case: each membrane's
  /// flying shape is carried onto its new mould as apply_trim carries it (node by node in
  /// each mould's local frame), the wake kept. A sail whose new structures grid differs in
  /// size restarts from its mould. Throws as apply_trim, and then leaves the runner as it was.
  void apply_plans(const std::vector<geometry::SailPlan>& plans, const std::vector<SailTrim>& trims,
                   const geometry::RigAttitude& attitude, const wind::WindSpec& wind,
                   int restart_relaxation_after = 1, TrimStart start = TrimStart::kCarryShape);

  Snapshot snapshot() const;
  const Case& current_case() const;
  int steps_taken() const;
  const RunSummary& summary() const;
  /// The aero solver (nullptr for structure-only cases), e.g. for reference quantities.
  const aero::UnsteadySolver* aero_solver() const;
  bool converged() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Thrown when the structural update fails (no equilibrium, mechanism, NaN); run()
/// reports it as Termination::kStructureFailed.
class CouplingError : public RunError {
 public:
  explicit CouplingError(const std::string& what) : RunError(Termination::kStructureFailed, what) {}
};

/// Thrown by the Runner, at its construction and by apply_trim (which then leaves it as it
/// was), when two sails' flying grids come closer than aero.wake_standoff_fraction of a
/// panel (aero/sail_gap.h): the lattice cannot run the case, so it is refused before its
/// first step. A ValidationError (the message names both sails, the gap in m and in
/// panels, and the limit) that also carries the gap in panels, for the best-trim table's
/// optimiser (docs/vpp.md §5.1c).
class SailsTouchError : public ValidationError {
 public:
  SailsTouchError(const std::string& what, double gap_panels)
      : ValidationError({what}), gap_panels_(gap_panels) {}
  double gap_panels() const { return gap_panels_; }

 private:
  double gap_panels_;
};

}  // namespace telltale::coupling
