// SPDX-License-Identifier: GPL-3.0-or-later
// A run's first frames compile no shaders (app/gui/warm_up.h): the window warmed the GL
// programs of a run frame's kinds of content when its view was first shown, so the first
// frames of the default sloop's run add no GL program to the view's context. Also prints the
// time from Run to the first drawn run frame and the first frames' render CPU (a record,
// never asserted: speed is bench/'s). TELLTALE_NO_SHADER_WARMUP=1 gives main's behaviour
// (the warm-up off), under which the program count grows and this test fails.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include <cstdio>

#include "app/gui/main_window.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_panel.h"
#include "core/thread_policy.h"
#include "tests/app/qt_test_app.h"
#include "tests/common/qt_scratch.h"
#include "viz/overlays.h"
#include "viz/vtk_view_widget.h"

TELLTALE_PASSIVE_OMP_WAIT_POLICY();

namespace telltale::app {
namespace {

template <typename F>
void wait_until(F condition) {  // no time limit of our own: qWaitFor's bound is a poll interval
  while (!QTest::qWaitFor(condition)) {
  }
}

TEST(FirstRunFrame, CompilesNoShaderAfterTheWarmUp) {
  test::qt_app();
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  const QDir dir = tests::scratch_qdir("first_frame");
  const QString sloop = dir.filePath(QStringLiteral("default-sloop.json"));
  QFile::copy(
      QString::fromUtf8(TELLTALE_SOURCE_DIR) + QStringLiteral("/resources/examples/default-sloop.json"),
      sloop);
  ASSERT_TRUE(w.open_project(sloop));
  viz::VtkViewWidget* view = w.view();
  const bool warm = !qEnvironmentVariableIsSet("TELLTALE_NO_SHADER_WARMUP");
  wait_until([&] { return view->frames_painted() >= 2 && (!warm || w.shaders_warmed()); });
  QTest::qWait(200);  // the sloop's mould drawn: its own programs are in the count
  const int before = view->shader_programs();
  ASSERT_GT(before, 0) << "the mould view's programs";

  QSignalSpy swapped(view, &viz::VtkViewWidget::frame_swapped);
  QElapsedTimer clock;
  clock.start();
  w.run_panel()->run_button()->click();
  // A run frame is drawn when the overlays carry its force arrows (the mould has none).
  wait_until([&] { return !w.overlays().content().forces.empty(); });
  const int at_draw = static_cast<int>(swapped.count());
  wait_until([&] { return swapped.count() > at_draw; });
  const double first_ms = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
  std::printf("Run -> first run frame on the screen: %.0f ms; its render %.1f ms (%.1f ms CPU)\n", first_ms,
              view->last_render_ms(), view->last_render_cpu_ms());
  // Three more presentations of the run (each a new step's content).
  for (int k = 1; k <= 3; ++k) {
    const int n = static_cast<int>(swapped.count());
    wait_until([&] { return swapped.count() > n; });
    std::printf("  frame %d: render %.1f ms (%.1f ms CPU)\n", k + 1, view->last_render_ms(),
                view->last_render_cpu_ms());
  }
  const int after = view->shader_programs();
  std::printf("GL programs: %d before Run, %d after its first frames (warm-up %s)\n", before, after,
              warm ? "on" : "off");
  EXPECT_EQ(after, before) << "a run frame compiled shaders the warm-up did not";
  w.run_panel()->cancel_button()->click();
  wait_until([&] { return !w.run_controller()->running(); });
}

}  // namespace
}  // namespace telltale::app
