// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/run.h"

namespace telltale {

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

std::string to_string(DivergedQuantity q) {
  switch (q) {
    case DivergedQuantity::kNone:
      return "";
    case DivergedQuantity::kRingStrength:
      return "ring_strength_m2ps";
    case DivergedQuantity::kForce:
      return "force_gff_N";
    case DivergedQuantity::kWakeSpeed:
      return "wake_speed_mps";
  }
  return "";
}

void run_steps(Steppable& a, int step_limit, const CancellationToken* cancel, RunSummary& s) {
  auto finish = [&](Termination t, const std::string& msg) {
    s.termination = t;
    s.message = msg;
  };
  s.divergence = {};
  const ActiveCancelScope active(cancel);  // the loops inside a step see the token too
  while (!a.converged()) {
    if (a.steps_taken() >= step_limit)
      return finish(Termination::kStepLimit,
                    "step limit " + std::to_string(step_limit) + " reached before convergence");
    if (cancel != nullptr && cancel->cancel_requested())
      return finish(Termination::kCancelled, "cancelled after step " + std::to_string(a.steps_taken()));
    try {
      if (a.step() == CallbackResult::kAbort)
        return finish(Termination::kAborted,
                      "stopped by the caller after step " + std::to_string(a.steps_taken()));
    } catch (const DivergenceError& e) {
      s.divergence = e.divergence();
      return finish(Termination::kDiverged, "diverged at step " + std::to_string(e.step()) + " (" +
                                                to_string(e.quantity()) + "): " + e.what());
    } catch (const CancelledError& e) {
      // The step in progress is dropped: the results are those of the last complete step.
      return finish(Termination::kCancelled, std::string(e.what()) + " of step " +
                                                 std::to_string(a.steps_taken() + 1) + "; results of step " +
                                                 std::to_string(a.steps_taken()));
    } catch (const RunError& e) {
      return finish(e.termination(), e.what());
    }
  }
  finish(Termination::kConverged,
         "converged at step " + std::to_string(s.converged_step) + ": " + s.convergence_criteria);
}

}  // namespace telltale
