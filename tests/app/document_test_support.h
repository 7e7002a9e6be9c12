// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the document_/editors_/plots_ GUI tests: one QApplication whose QSettings and
// QStandardPaths folders are this process's own (tests/common/qt_scratch.h: nothing
// touches the user's files or another test process's), and a default project file.
#pragma once
#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QTest>
#include <fstream>
#include <string>

#include "app/gui/document/default_project.h"
#include "io/project.h"
#include "tests/common/qt_scratch.h"

namespace telltale::gui::test {

inline QApplication& qt_app() {
  static int argc = 1;
  static char name[] = "telltale-gui-test";
  static char* argv[] = {name, nullptr};
  static QApplication* app = [] {
    tests::use_scratch_user_folders();  // Qt's test mode would share ~/.qttest between processes
    QApplication::setOrganizationName(QStringLiteral("TelltaleTest"));
    QApplication::setApplicationName(QStringLiteral("telltale-gui-test"));
    auto* a = new QApplication(argc, argv);  // lives until exit: Qt objects may outlive the tests
    return a;
  }();
  return *app;
}

/// Types `text` into a spin box as a user would, then Enter.
inline void type_into(QDoubleSpinBox* spin, const QString& text) {
  spin->setFocus();
  spin->selectAll();
  QTest::keyClicks(spin, text);
  QTest::keyClick(spin, Qt::Key_Return);
}

/// Writes `text` to `path` as it is (for corrupt files).
inline void write_text(const QString& path, const std::string& text) {
  std::ofstream(path.toStdString(), std::ios::binary) << text;
}

/// A valid project file: the default project, saved by the io layer.
inline QString write_default_project(const QDir& dir, const QString& name = QStringLiteral("rig.json")) {
  const QString path = dir.filePath(name);
  io::save_project(path.toStdString(), default_project());
  return path;
}

}  // namespace telltale::gui::test
