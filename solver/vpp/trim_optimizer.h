// SPDX-License-Identifier: GPL-3.0-or-later
// Bounded derivative-free optimiser for "maximise drive subject to a heeling-moment
// limit" over the trim (sheeting, twist, flat, reef): NLopt's COBYLA (Powell 1994), which
// takes inequality constraints (BOBYQA takes bounds only). The objective and the
// constraint are callables, so that each evaluation can later be a continued coupled
// run (docs/theory.md §7); NLopt stays out of this header.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace telltale::vpp {

struct TrimVariable {
  std::string name;  ///< "sheeting_deg", "twist", "flat", "reef", ...
  double lower = 0.0;
  double upper = 1.0;
  double initial = 0.5;
  double initial_step = 0.0;  ///< 0 = a quarter of (upper - lower)
};

struct TrimOptimizerOptions {
  int max_evaluations = 200;
  double xtol_rel = 1e-6;              ///< stop when no variable moves by more than this, relatively
  double constraint_tolerance = 1e-8;  ///< allowed constraint violation at the optimum
};

enum class TrimOptimizerStatus { kConverged, kMaxEvaluations, kInfeasible, kFailed };

struct TrimOptimizerResult {
  TrimOptimizerStatus status = TrimOptimizerStatus::kFailed;
  std::string message;  ///< NLopt's result code in words
  std::vector<double> x;
  double objective = 0.0;
  double constraint = 0.0;  ///< <= tolerance when feasible
  int evaluations = 0;
};

/// objective(x) to maximise; constraint(x) <= 0 required (e.g. heeling moment - limit).
using TrimFunction = std::function<double(const std::vector<double>&)>;

class TrimOptimizer {
 public:
  TrimOptimizer(std::vector<TrimVariable> variables, TrimOptimizerOptions options = {});
  TrimOptimizerResult maximise(const TrimFunction& objective, const TrimFunction& constraint) const;
  const std::vector<TrimVariable>& variables() const { return vars_; }

 private:
  std::vector<TrimVariable> vars_;
  TrimOptimizerOptions opt_;
};

}  // namespace telltale::vpp
