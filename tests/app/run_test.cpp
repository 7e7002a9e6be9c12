// SPDX-License-Identifier: GPL-3.0-or-later
// A run of the default project (Test 2 mould, aero) in the window under Xvfb: frames
// reach the 3-D view while the GUI thread stays free, cancel stops the run, and the time
// slider replays a kept step.
#include <gtest/gtest.h>

#include <time.h>
#include <QAction>
#include <QElapsedTimer>
#include <QFile>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <optional>

#include "app/gui/main_window.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_panel.h"
#include "core/thread_policy.h"
#include "tests/app/event_profile.h"
#include "tests/app/qt_test_app.h"
#include "tests/app/thread_cpu.h"
#include "tests/app/window_passes.h"
#include "tests/common/qt_scratch.h"
#include "viz/colour_range.h"
#include "viz/scene.h"
#include "viz/vtk_view_widget.h"

// The solver's idle OpenMP threads sleep, as in the application (app/gui/main.cpp): the
// whole-run measurement below is then the application's.
TELLTALE_PASSIVE_OMP_WAIT_POLICY();

namespace telltale::app {
namespace {

// No time limit of our own (common.md): qWaitFor's bound is only a poll interval.
template <typename F>
void wait_until(F condition) {
  while (!QTest::qWaitFor(condition)) {
  }
}

// A copy of the default example in `dir`: an autosave left beside the example by a killed
// app (another session's) would stop a test with its recovery dialog.
QString sloop_copy(const QDir& dir) {
  const QString copy = dir.filePath(QStringLiteral("default-sloop.json"));
  QFile::copy(
      QString::fromUtf8(TELLTALE_SOURCE_DIR) + QStringLiteral("/resources/examples/default-sloop.json"),
      copy);
  return copy;
}

TEST(RunInWindow, FramesArriveCancelStopsSliderReplays) {
  test::qt_app();
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  RunController* run = w.run_controller();
  QSignalSpy finished(run, &RunController::finished);
  const long frames_before = w.view()->frames_painted();
  // On an idle machine the built-in aero case converges at step 23 within about a second,
  // before the GUI thread gets to press Cancel: run the default sloop (coupled, ~80 steps).
  const QDir dir = tests::scratch_qdir("files");
  ASSERT_TRUE(w.open_project(sloop_copy(dir)));

  w.run_panel()->run_button()->click();
  ASSERT_TRUE(run->running());
  EXPECT_FALSE(w.run_panel()->run_button()->isEnabled());
  wait_until([&] { return run->frame_count() >= 4; });
  w.run_panel()->cancel_button()->click();
  wait_until([&] { return finished.count() == 1; });

  EXPECT_FALSE(run->running());
  EXPECT_EQ(finished.at(0).at(0).value<coupling::Termination>(), coupling::Termination::kCancelled);
  const int kept = run->frame_count();
  // Cancel is honoured at the end of the step in progress: far fewer than max_steps.
  EXPECT_GE(kept, 4);
  EXPECT_LT(kept, run->max_steps());
  EXPECT_GT(w.view()->frames_painted(), frames_before);  // frames were painted during the run
  EXPECT_TRUE(w.run_panel()->run_button()->isEnabled());

  // What is drawn is a run frame: ΔCp on the sail and a wake sheet.
  wait_until([&] { return w.run_panel()->slider()->maximum() == kept - 1; });
  ASSERT_FALSE(w.scene().content().sails.empty());
  EXPECT_EQ(w.scene().content().sails[0].scalar.title, "Delta Cp [-]");
  ASSERT_FALSE(w.scene().content().wakes.empty());
  // The whole wake (View > Whole wake; by default only the near wake is drawn, which a few
  // steps already fill), so that the shown step's wake length tells the steps apart.
  auto* whole = w.findChild<QAction*>(QStringLiteral("action.view.whole_wake"));
  ASSERT_NE(whole, nullptr);
  whole->setChecked(true);
  const int last_rows = w.scene().content().wakes[0].grid.nj;

  // Slider back to step 2: the scene shows that step's shorter wake.
  w.run_panel()->slider()->setValue(1);
  EXPECT_FALSE(w.run_panel()->follow_latest());
  ASSERT_FALSE(w.scene().content().wakes.empty());
  const auto frame1 = run->frame(1);
  ASSERT_TRUE(frame1 != nullptr);
  ASSERT_TRUE(frame1->snapshot->aero.has_value());
  EXPECT_EQ(w.scene().content().wakes[0].grid.nj, frame1->snapshot->aero->wakes.at(0).rows);
  EXPECT_LT(w.scene().content().wakes[0].grid.nj, last_rows);
  std::cout << kept << " steps kept; wake rows at step 2: " << frame1->snapshot->aero->wakes.at(0).rows
            << ", at the last " << last_rows << "\n";

  // View > Colour scale > ΔCp limit: the symmetric scale runs from -limit to +limit, the
  // shown step redrawn on it at once, and kept in the app settings for the next window.
  ASSERT_TRUE(w.set_delta_cp_limit(2.5));
  ASSERT_TRUE(w.scene().colour_range().has_value());
  EXPECT_EQ(w.scene().colour_range()->min, -2.5);
  EXPECT_EQ(w.scene().colour_range()->max, 2.5);
  EXPECT_EQ(w.scene().content().range_note, "fixed, symmetric");
  EXPECT_FALSE(w.set_delta_cp_limit(0.0));  // refused: 0.1 <= limit <= 100
  EXPECT_EQ(w.delta_cp_limit(), 2.5);
  {
    MainWindow second;
    EXPECT_EQ(second.delta_cp_limit(), 2.5);
  }
  ASSERT_TRUE(w.set_delta_cp_limit(viz::kSymmetricDeltaCpLimit));  // the default again, for the tests after
}

// The GUI must to stay responsive during a run (target: event-loop delay
// under 50 ms at the 95th percentile). Measured here over the default example's whole
// run (the sloop, ~80 coupled steps) and printed, not asserted: a wall-clock bound would
// make the test depend on the machine's load (common.md).
TEST(RunInWindow, WholeDefaultRunWithEventLoopDelayMeasured) {
  test::qt_app();
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  const QDir dir = tests::scratch_qdir("files");
  ASSERT_TRUE(w.open_project(sloop_copy(dir)));
  RunController* run = w.run_controller();
  QSignalSpy finished(run, &RunController::finished);
  std::vector<double> delays_ms;
  QElapsedTimer clock;
  QTimer probe;
  constexpr int kPeriod_ms = 10;
  probe.setTimerType(Qt::PreciseTimer);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const double elapsed = clock.nsecsElapsed() * 1e-6;
    delays_ms.push_back(std::max(0.0, elapsed - kPeriod_ms));  // lateness of this tick
    clock.restart();
  });
  const long painted_before = w.view()->frames_painted();
  // The 3-D view's frames (its native GL window's swaps) and the window's repaint passes (each
  // one flush of its raster backing store): one of each per presentation is the least a run
  // can cost; a plot or a label redrawn in a later event-loop turn adds a pass.
  long swaps = 0;
  const bool trace = qEnvironmentVariableIsSet("TELLTALE_TRACE_EVENTS");
  QObject::connect(w.view(), &viz::VtkViewWidget::frame_swapped, [&] {
    ++swaps;
    if (trace) std::fprintf(stderr, "3-D frame swapped (%ld)\n", swaps);
  });
  test::RepaintPasses passes(&w);
  std::optional<telltale::test::EventProfile>
      events;  // TELLTALE_PROFILE_EVENTS=1: where the GUI thread's time goes
  if (qEnvironmentVariableIsSet("TELLTALE_PROFILE_EVENTS")) events.emplace();
  const auto process_cpu_s = [] {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);  // every thread: the solver's, the GUI's, llvmpipe's
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  const double cpu_before_s = process_cpu_s();
  const auto threads_before = telltale::test::thread_cpu_s();
  ASSERT_TRUE(w.start_run());
  QElapsedTimer run_clock;
  run_clock.start();
  clock.start();
  probe.start(kPeriod_ms);
  wait_until([&] { return finished.count() == 1; });
  probe.stop();
  const double run_s = run_clock.nsecsElapsed() * 1e-9;
  const double run_cpu_s = process_cpu_s() - cpu_before_s;
  const long painted =
      w.view()->frames_painted() - painted_before;  // during the run, not the profile's below
  const long run_swaps = swaps;
  const int run_passes = passes.count();
  if (events) events->print();
  if (qEnvironmentVariableIsSet("TELLTALE_PROFILE_FRAMES")) {
    telltale::test::print_thread_cpu_since(threads_before, run_cpu_s);
    // The last step's picture rendered again and again: what one frame costs, all threads.
    constexpr int kRenders = 20;
    const double before_s = process_cpu_s();
    QElapsedTimer wall;
    wall.start();
    for (int k = 0; k < kRenders; ++k) {
      const long before = w.view()->frames_painted();
      w.view()->request_render();
      wait_until([&] { return w.view()->frames_painted() > before; });
    }
    std::fprintf(stderr, "one frame of the last step: %.1f ms CPU, %.1f ms wall (mean of %d)\n",
                 1e3 * (process_cpu_s() - before_s) / kRenders, wall.nsecsElapsed() * 1e-6 / kRenders,
                 kRenders);
  }
  const auto termination = finished.at(0).at(0).value<coupling::Termination>();
  EXPECT_TRUE(termination == coupling::Termination::kConverged ||
              termination == coupling::Termination::kStepLimit)
      << finished.at(0).at(1).toString().toStdString();
  EXPECT_EQ(run->frame_count(), run->records().size() > 0 ? static_cast<int>(run->records().size()) : -1);
  // The ΔCp scale by default: fixed and symmetric (viz/colour_range.h), said on the bar.
  const auto& content = w.scene().content();
  ASSERT_FALSE(content.sails.empty());
  EXPECT_EQ(content.range_note, "fixed, symmetric");
  ASSERT_TRUE(w.scene().colour_range().has_value());
  EXPECT_EQ(w.scene().colour_range()->min, -viz::kSymmetricDeltaCpLimit);
  EXPECT_EQ(w.scene().colour_range()->max, viz::kSymmetricDeltaCpLimit);
  // The last step is what the view shows once the run has ended.
  EXPECT_EQ(content.sails[0].scalar.values, run->frame(run->frame_count() - 1)->scene.sails[0].scalar.values);
  if (delays_ms.size() < 2) {  // the run ended before the probe ticked twice: nothing to report
    std::cout << "event-loop delay: fewer than 2 probe ticks during the run\n";
    return;
  }
  std::sort(delays_ms.begin(), delays_ms.end());
  const auto pct = [&](double p) { return delays_ms[static_cast<size_t>(p * (delays_ms.size() - 1))]; };
  const auto late = std::count_if(delays_ms.begin(), delays_ms.end(), [](double d) { return d > 50.0; });
  std::cout << "run: " << run->frame_count() << " steps in " << run_s << " s (process CPU " << run_cpu_s
            << " s), " << finished.at(0).at(1).toString().toStdString() << "\n3-D view painted " << painted
            << " times (" << painted / run_s << " a second; " << run_swaps
            << " frames swapped), the window repainted " << run_passes << " times\nevent-loop delay over "
            << delays_ms.size() << " ticks of " << kPeriod_ms << " ms: median " << pct(0.5) << " ms, p95 "
            << pct(0.95) << " ms, max " << delays_ms.back() << " ms; " << late << " ticks later than 50 ms\n";
}

TEST(RunInWindow, InvalidCaseIsRefusedWithTheReason) {
  test::qt_app();
  RunController run;
  coupling::Case c;  // no sails
  QString error;
  EXPECT_FALSE(run.start(c, &error));
  EXPECT_FALSE(error.isEmpty());
  EXPECT_FALSE(run.running());
  std::cout << "refused: " << error.toStdString() << "\n";
}

}  // namespace
}  // namespace telltale::app
