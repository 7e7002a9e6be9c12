// SPDX-License-Identifier: GPL-3.0-or-later
// A run's presentation costs one 3-D frame and one repaint pass of the rest of the window
// (under Xvfb). The 3-D view is a native GL window: its frames swap only its own surface,
// counted by its frame_swapped; the docks, plots and labels are the main window's raster
// backing store, whose repaint passes (tests/app/window_passes.h) each flush it once. A plot
// or a label that repaints a turn later than the rest costs a second pass (when the view was a
// QOpenGLWidget, a second composition of the whole window with OpenGL). Counted after the
// event loop has gone idle: no time is measured or bounded.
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
#include "tests/app/window_passes.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {
namespace {

// What a change cost: the 3-D view's frames and the window's repaint passes.
struct Flushes {
  int frames = 0;
  int passes = 0;
};

// Lets every posted event, and those they post in turn, be delivered: the event loop turns
// until the view has swapped at least `frames_at_least` frames and then neither it nor the
// window has flushed for 10 turns of 20 ms. A fixed wait is not enough on a loaded machine: a
// flush owed to an earlier change could land late, inside the next change's count (seen once
// in a fresh clone's suite). The cap (10 s) only ends the loop; nothing is timed or bounded.
Flushes settle(MainWindow& w, int frames_at_least = 0) {
  QSignalSpy swapped(w.view(), &viz::VtkViewWidget::frame_swapped);
  test::RepaintPasses passes(&w);
  int quiet = 0;
  for (int k = 0; k < 500 && (quiet < 10 || swapped.count() < frames_at_least); ++k) {
    const qsizetype frames_before = swapped.count();
    const int passes_before = passes.count();
    QTest::qWait(20);
    quiet = swapped.count() == frames_before && passes.count() == passes_before ? quiet + 1 : 0;
  }
  return {static_cast<int>(swapped.count()), passes.count()};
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
    settle(*w_);
  }
  void TearDown() override { w_.reset(); }
  // Frames and repaint passes caused by `change` (made in one event-loop turn with a 3-D render).
  template <typename F>
  Flushes flushes_of(F change) {
    settle(*w_);  // nothing still owed to an earlier change
    QSignalSpy swapped(w_->view(), &viz::VtkViewWidget::frame_swapped);
    test::RepaintPasses passes(w_.get());
    change();
    w_->view()->request_render();
    settle(*w_, 1 - static_cast<int>(swapped.count()));  // the render's frame, then quiet
    return {static_cast<int>(swapped.count()), passes.count()};
  }
  std::unique_ptr<MainWindow> w_;
};

// The force history redrawn with the 3-D view: QtCharts laid the chart out a turn later,
// and its repaint flushed the window again.
TEST_F(WindowFlush, ForceHistoryRedrawJoinsTheViewsFlush) {
  gui::PlotsPanel* plots = w_->panels().plots;
  for (int steps : {3, 12, 40}) {
    const Flushes f = flushes_of([&] { plots->follow_history(records(steps)); });
    EXPECT_EQ(f.frames, 1) << steps << " steps";
    EXPECT_EQ(f.passes, 1) << steps << " steps";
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
  settle(*w_);
  for (int step : {2, 9, 10, 99, 100}) {
    const QString forces = QStringLiteral("thrust %1 N, side force %2 N, heeling moment %3 N m")
                               .arg(1.5 * step, 0, 'f', 1)
                               .arg(-20.25 * step, 0, 'f', 1)
                               .arg(1e3 * step, 0, 'f', 0);
    const Flushes f = flushes_of([&] { run->set_progress(step, QStringLiteral("relaxing"), step, forces); });
    EXPECT_EQ(f.frames, 1) << "step " << step;
    EXPECT_EQ(f.passes, 1) << "step " << step;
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
