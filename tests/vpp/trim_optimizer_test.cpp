// SPDX-License-Identifier: GPL-3.0-or-later
// The trim optimiser (NLopt COBYLA) on analytic problems with known optima.
#include "vpp/trim_optimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/validation.h"

namespace telltale::vpp {
namespace {

TEST(TrimOptimizer, ConstrainedQuadratic) {
  // max -(x-1)^2 - (y-2)^2 subject to x + y <= 2: the constraint is active and the
  // optimum is the projection of (1, 2) on x + y = 2, i.e. (0.5, 1.5), value -0.5.
  // Tolerance 1e-5: COBYLA's linear models, run to xtol_rel 1e-10.
  const TrimOptimizer opt({{"x", -5, 5, 0, 0}, {"y", -5, 5, 0, 0}}, {500, 1e-10, 1e-10});
  const auto r = opt.maximise(
      [](const std::vector<double>& v) { return -std::pow(v[0] - 1, 2) - std::pow(v[1] - 2, 2); },
      [](const std::vector<double>& v) { return v[0] + v[1] - 2.0; });
  ASSERT_EQ(r.status, TrimOptimizerStatus::kConverged) << r.message;
  EXPECT_NEAR(r.x[0], 0.5, 1e-5);
  EXPECT_NEAR(r.x[1], 1.5, 1e-5);
  EXPECT_NEAR(r.objective, -0.5, 1e-5);
  EXPECT_LE(r.constraint, 1e-10);
}

TEST(TrimOptimizer, FourTrimVariablesUnderAHeelLimit) {
  // Stand-in for "maximise drive subject to a heeling-moment limit" over (sheeting,
  // twist, flat, reef), scaled to [0, 1]: drive = sum x_i, heeling = sum x_i^2 <= 1.
  // Optimum by symmetry and Lagrange: every x_i = 1/2, drive 2. Bounds inactive.
  const TrimOptimizer opt(
      {{"sheeting", 0, 1, 0.2}, {"twist", 0, 1, 0.2}, {"flat", 0, 1, 0.2}, {"reef", 0, 1, 0.2}},
      {2000, 1e-10, 1e-10});
  const auto r = opt.maximise([](const std::vector<double>& x) { return x[0] + x[1] + x[2] + x[3]; },
                              [](const std::vector<double>& x) {
                                return x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3] - 1.0;
                              });
  ASSERT_EQ(r.status, TrimOptimizerStatus::kConverged) << r.message;
  for (double xi : r.x) EXPECT_NEAR(xi, 0.5, 1e-4);  // 1e-4: four variables, same xtol
  EXPECT_NEAR(r.objective, 2.0, 1e-6);
}

TEST(TrimOptimizer, BoundActiveOptimum) {
  // max x subject to x <= 10 inside the bounds [0, 3]: the bound wins, x = 3.
  const TrimOptimizer opt({{"flat", 0, 3, 1}});
  const auto r = opt.maximise([](const std::vector<double>& x) { return x[0]; },
                              [](const std::vector<double>& x) { return x[0] - 10.0; });
  EXPECT_NEAR(r.x[0], 3.0, 1e-6);  // xtol_rel 1e-6 of the default options
}

TEST(TrimOptimizer, ThrowingObjectiveIsReportedNotPropagated) {
  const TrimOptimizer opt({{"flat", 0, 1, 0.5}});
  const auto r =
      opt.maximise([](const std::vector<double>&) -> double { throw std::runtime_error("run diverged"); },
                   [](const std::vector<double>&) { return -1.0; });
  EXPECT_EQ(r.status, TrimOptimizerStatus::kFailed);
  EXPECT_NE(r.message.find("run diverged"), std::string::npos) << r.message;
}

TEST(TrimOptimizer, BadOptionsNameTheField) {
  try {
    [[maybe_unused]] const TrimOptimizer refused({{"flat", 1, 0, 0.5}});  // throws
    FAIL();
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("trim_optimizer.flat"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace telltale::vpp
