// SPDX-License-Identifier: GPL-3.0-or-later
// The one entry point the main window calls: docks for the project tree, the property
// editor, the editors (sail plan, mould, trim, wind, fibres) and the plots, plus an Edit menu
// (undo / redo, speed unit) appended to the window's menu bar. Every dock and the menu are
// returned in Panels: the caller places them by pointer, never by name or by text.
//
//   auto* doc = new telltale::gui::Document(window);
//   telltale::gui::Panels panels = telltale::gui::install_panels(window, doc);
//   // while a run goes on (GUI thread):
//   panels.plots->set_history(records);     // every StepRecord so far
//   panels.plots->set_snapshot(snapshot);   // the step shown (time slider / latest)
#pragma once

class QMainWindow;
class QDockWidget;
class QMenu;
class QTabWidget;

namespace telltale::gui {

class Document;
class FibreEditor;
class ProjectTree;
class PropertyEditor;
class PlotsPanel;

struct Panels {
  ProjectTree* tree = nullptr;
  PropertyEditor* properties = nullptr;
  QTabWidget* editors = nullptr;  ///< Sail plan, Mould, Trim, Wind, Fibres
  FibreEditor* fibres = nullptr;  ///< shown when the tree selects a sail's fibre layouts
  PlotsPanel* plots = nullptr;
  QDockWidget* tree_dock = nullptr;        ///< "Project", left
  QDockWidget* properties_dock = nullptr;  ///< "Properties", right
  QDockWidget* editors_dock = nullptr;     ///< "Editors", right, below Properties
  QDockWidget* plots_dock = nullptr;       ///< "Plots", bottom
  QMenu* edit_menu = nullptr;              ///< Edit, last in the menu bar when installed
};

/// Installs the docks and the Edit menu; sets the document's recovery prompt (a
/// message box). `window` keeps ownership of everything created.
Panels install_panels(QMainWindow* window, Document* doc);

}  // namespace telltale::gui
