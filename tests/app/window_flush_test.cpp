// SPDX-License-Identifier: GPL-3.0-or-later
// A run's presentation costs one flush of the window (under Xvfb). The 3-D view makes Qt
// compose the whole window with OpenGL on every flush, as dear as a render on llvmpipe, so a
// plot or a label that repaints a turn later costs a second one. Counted by the view's
// frameSwapped (emitted once per composition of the window), after the event loop has gone
// idle: no time is measured or bounded.
#include <gtest/gtest.h>

#include <QLineSeries>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>
#include <vector>

#include "app/gui/main_window.h"
#include "app/gui/plots/force_history_plot.h"
#include "app/gui/plots/plots_panel.h"
#include "app/gui/plots/results_panel.h"
#include "app/gui/run/run_panel.h"
#include "coupling/runner.h"
#include "tests/app/qt_test_app.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {
namespace {

// Lets every posted event, and those they post in turn, be delivered: the event loop turns
// until the window has flushed at least `at_least` times and then not again for 10 turns of
// 20 ms. A fixed wait is not enough on a loaded machine: a flush owed to an earlier change
// could land late, inside the next change's count (seen once in a fresh clone's suite). The
// cap (10 s) only ends the loop; nothing is timed or bounded.
int settle(QOpenGLWidget* view, int at_least = 0) {
  QSignalSpy swapped(view, &QOpenGLWidget::frameSwapped);
  int quiet = 0;
  for (int k = 0; k < 500 && (quiet < 10 || swapped.count() < at_least); ++k) {
    const qsizetype before = swapped.count();
    QTest::qWait(20);
    quiet = swapped.count() == before ? quiet + 1 : 0;
  }
  return static_cast<int>(swapped.count());
}

std::vector<coupling::StepRecord> records(int steps) {
  std::vector<coupling::StepRecord> out;
  for (int k = 1; k <= steps; ++k) {
    coupling::StepRecord r;
    r.step = k;
    r.phase = k < 3 ? coupling::Phase::kAero : coupling::Phase::kCoupled;
    r.total.thrust_N = 100.0 + 10.0 * k;  // growing: the axes' ranges and labels change
    r.total.side_force_N = 300.0 + 45.0 * k;
    r.total.heeling_moment_Nm = 1000.0 + 200.0 * k;
    r.force_change_rel = 1.0 / (k * k);
    r.shape_change_m = 0.1 / k;
    out.push_back(r);
  }
  return out;
}

class WindowFlush : public ::testing::Test {
 protected:
  void SetUp() override {
    test::qt_app();
    w_ = std::make_unique<MainWindow>();
    w_->resize(1280, 860);
    w_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(w_.get()));
    w_->panels().plots->tabs()->setCurrentIndex(0);  // the force history, as a new window shows it
    // The focus in the 3-D view: a text field's blinking cursor would flush the window too.
    w_->view()->setFocus();
    settle(w_->view());
  }
  void TearDown() override { w_.reset(); }
  // Flushes of the window caused by `change` (made in one event-loop turn with a 3-D render).
  template <typename F>
  int flushes_of(F change) {
    settle(w_->view());  // nothing still owed to an earlier change
    QSignalSpy swapped(w_->view(), &QOpenGLWidget::frameSwapped);
    change();
    w_->view()->request_render();
    settle(w_->view(), 1 - static_cast<int>(swapped.count()));  // the render's flush, then quiet
    return static_cast<int>(swapped.count());
  }
  std::unique_ptr<MainWindow> w_;
};

// The force history redrawn with the 3-D view: QtCharts laid the chart out a turn later,
// and its repaint flushed the window again.
TEST_F(WindowFlush, ForceHistoryRedrawJoinsTheViewsFlush) {
  gui::PlotsPanel* plots = w_->panels().plots;
  for (int steps : {3, 12, 40}) {
    EXPECT_EQ(flushes_of([&] { plots->follow_history(records(steps)); }), 1) << steps << " steps";
    EXPECT_EQ(plots->force_history()->point_count(), steps);
  }
}

// A step's progress (the step, the slider's text, the forces): a label's new text relaid the
// run dock and then the main window, which repainted its dock separators a turn later.
TEST_F(WindowFlush, StepProgressJoinsTheViewsFlush) {
  RunPanel* run = w_->run_panel();
  run->set_running(true, 120);
  // The first step enables the slider and changes the phase ("starting" to "relaxing"): a
  // relayout once per phase, not per step.
  run->set_progress(1, QStringLiteral("relaxing"), 1, {});
  settle(w_->view());
  for (int step : {2, 9, 10, 99, 100}) {
    const QString forces = QStringLiteral("thrust %1 N, side force %2 N, heeling moment %3 N m")
                               .arg(1.5 * step, 0, 'f', 1)
                               .arg(-20.25 * step, 0, 'f', 1)
                               .arg(1e3 * step, 0, 'f', 0);
    EXPECT_EQ(flushes_of([&] { run->set_progress(step, QStringLiteral("relaxing"), step, forces); }), 1)
        << "step " << step;
    EXPECT_EQ(run->forces_text(), forces);
    EXPECT_EQ(run->slider_text(), QStringLiteral("step %1 / %1").arg(step));
  }
  run->set_running(false, 120);
}

// During a run only the tab shown is redrawn; another tab takes the newest data when it is
// chosen, and every tab at the end of the run (sync_all).
TEST_F(WindowFlush, HiddenTabsTakeTheNewestDataWhenShownOrAtTheEnd) {
  gui::PlotsPanel* plots = w_->panels().plots;
  plots->clear();
  plots->tabs()->setCurrentIndex(1);  // Cp
  plots->follow_history(records(8));
  EXPECT_EQ(plots->force_history()->point_count(), 0);  // hidden: not redrawn
  EXPECT_EQ(plots->results()->force_residual()->count(), 0);
  plots->tabs()->setCurrentIndex(0);
  EXPECT_EQ(plots->force_history()->point_count(), 8);  // shown: the newest
  plots->follow_history(records(11));
  EXPECT_EQ(plots->force_history()->point_count(), 11);
  EXPECT_EQ(plots->results()->force_residual()->count(), 0);
  plots->sync_all();  // the end of a run
  EXPECT_EQ(plots->results()->force_residual()->count(), 11);
  plots->clear();
}

}  // namespace
}  // namespace telltale::app
