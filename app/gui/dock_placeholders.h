// SPDX-License-Identifier: GPL-3.0-or-later
// The empty dock layout the editors will fill : Project tree (left),
// Properties (right), Plots (bottom).
#pragma once
class QMainWindow;
class QDockWidget;

namespace telltale::app {

struct DockLayout {
  QDockWidget* project = nullptr;
  QDockWidget* properties = nullptr;
  QDockWidget* plots = nullptr;
};

DockLayout add_placeholder_docks(QMainWindow* window);

}  // namespace telltale::app
