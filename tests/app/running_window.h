// SPDX-License-Identifier: GPL-3.0-or-later
// A shown MainWindow with the default sloop open (coupled, ~80 steps: long enough to
// pause, trim, cancel and export in), for the run-control and export tests.
#pragma once
#include <gtest/gtest.h>

#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include "app/gui/document/document.h"
#include "app/gui/main_window.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_panel.h"
#include "tests/app/qt_test_app.h"

namespace telltale::app::test {

// No time limit of our own (common.md): qWaitFor's bound is only a poll interval.
template <typename F>
void wait_until(F condition) {
  while (!QTest::qWaitFor(condition)) {
  }
}

struct RunningWindow {
  QApplication& app = qt_app();  // before any widget
  MainWindow w;
  RunController* run = nullptr;
  RunPanel* panel = nullptr;
  RunningWindow() {
    w.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&w));
    EXPECT_TRUE(w.open_project(QStringLiteral(TELLTALE_SOURCE_DIR "/resources/examples/default-sloop.json")));
    run = w.run_controller();
    panel = w.run_panel();
  }
  // A dirty Document crashes in its destructor (~QUndoStack emits cleanChanged while the
  // stack is half gone and MainWindow's title slot reads it): leave the stack clean.
  ~RunningWindow() { w.document()->undo_stack()->clear(); }
};

}  // namespace telltale::app::test
