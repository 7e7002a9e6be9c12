// SPDX-License-Identifier: GPL-3.0-or-later
// A shown MainWindow with the default sloop open (coupled, ~80 steps: long enough to
// pause, trim, cancel and export in), for the run-control and export tests.
#pragma once
#include <gtest/gtest.h>

#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include "app/gui/document/document.h"
#include "app/gui/main_window.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_panel.h"
#include "tests/app/qt_test_app.h"
#include "tests/common/qt_scratch.h"

namespace telltale::app::test {

// No time limit of our own (common.md): qWaitFor's bound is only a poll interval.
template <typename F>
void wait_until(F condition) {
  while (!QTest::qWaitFor(condition)) {
  }
}

struct RunningWindow {
  QApplication& app = qt_app();  // before any widget
  // A copy of the example: an autosave left beside the example by a killed app (another
  // session's), or written by a test's trim edit, would stop a test with its recovery dialog.
  QDir project_dir = tests::scratch_qdir("project");
  MainWindow w;
  RunController* run = nullptr;
  RunPanel* panel = nullptr;
  RunningWindow() {
    w.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&w));
    const QString copy = project_dir.filePath(QStringLiteral("default-sloop.json"));
    EXPECT_TRUE(QFile::copy(
        QString::fromUtf8(TELLTALE_SOURCE_DIR) + QStringLiteral("/resources/examples/default-sloop.json"),
        copy));
    EXPECT_TRUE(w.open_project(copy));
    run = w.run_controller();
    panel = w.run_panel();
  }
  // A dirty Document crashes in its destructor (~QUndoStack emits cleanChanged while the
  // stack is half gone and MainWindow's title slot reads it): leave the stack clean.
  ~RunningWindow() { w.document()->undo_stack()->clear(); }
};

}  // namespace telltale::app::test
