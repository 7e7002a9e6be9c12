// SPDX-License-Identifier: GPL-3.0-or-later
// One QApplication for a GUI test executable, created on first use with the surface
// format VTK needs (it must be installed before QApplication exists) and with Qt's
// per-user folders in this process's scratch folder (tests/common/qt_scratch.h).
#pragma once
#include <QApplication>

#include "tests/common/qt_scratch.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app::test {

inline QApplication& qt_app() {
  static int argc = 1;
  static char name[] = "telltale-test";
  static char* argv[] = {name, nullptr};
  static QApplication* app = [] {
    tests::use_scratch_user_folders();
    viz::install_vtk_surface_format();
    return new QApplication(argc, argv);  // lives until exit: Qt objects may outlive the tests
  }();
  return *app;
}

}  // namespace telltale::app::test
