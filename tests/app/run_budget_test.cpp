// SPDX-License-Identifier: GPL-3.0-or-later
// The RunController's step budget is the Runner's (coupling::Runner::max_steps): for a
// structure-only case it is coupling.structure_iterations, not coupling.max_steps, at the
// start and after "apply trim & continue". Runs under Xvfb (the controller's signals need
// the Qt event loop).
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>

#include "app/gui/run/run_controller.h"
#include "io/project.h"
#include "tests/app/qt_test_app.h"

namespace telltale::app {
namespace {

// No time limit of our own: qWaitFor's bound is only a poll interval.
template <typename F>
void wait_until(F condition) {
  while (!QTest::qWaitFor(condition)) {
  }
}

TEST(RunBudget, StructureOnlyCaseUsesTheStructureIterations) {
  test::qt_app();
  coupling::Case c =
      io::load_project(std::string(TELLTALE_SOURCE_DIR) + "/resources/examples/test1-membrane.json")
          .project.analysis;
  ASSERT_EQ(c.kind, coupling::AnalysisKind::kStructureOnly);
  c.coupling.structure_iterations = 45;
  c.coupling.max_steps = 120;  // a different number: the wrong budget would show
  RunController run;
  QSignalSpy finished(&run, &RunController::finished);
  QSignalSpy trimmed(&run, &RunController::trim_applied);
  ASSERT_TRUE(run.start(c));
  EXPECT_EQ(run.max_steps(), 45);
  wait_until([&] { return finished.count() == 1; });
  ASSERT_EQ(finished.at(0).at(0).value<coupling::Termination>(), coupling::Termination::kConverged);
  const int steps = run.frame_count();
  EXPECT_LE(steps, 45);

  // Continue with the same trim: a fresh budget of 45 steps from the current step.
  ASSERT_TRUE(run.apply_trim({coupling::SailTrim{}}, c.attitude, c.wind));
  wait_until([&] { return finished.count() == 2; });
  ASSERT_EQ(trimmed.count(), 1);
  EXPECT_EQ(trimmed.at(0).at(1).toInt(), steps + 45);
  EXPECT_EQ(run.max_steps(), steps + 45);
}

}  // namespace
}  // namespace telltale::app
