// SPDX-License-Identifier: GPL-3.0-or-later
// The one entry point the main window calls: docks for the project tree, the property
// editor, the editors (sail plan, mould, trim, wind, fibres) and the plots, plus an Edit menu
// (undo / redo, speed unit). Existing docks named "dock.project", "dock.properties" and
// "dock.plots" (the main window's placeholders) are reused, others are created.
//
//   auto* doc = new telltale::gui::Document(window);
//   telltale::gui::Panels panels = telltale::gui::install_panels(window, doc);
//   // while a run goes on (GUI thread):
//   panels.plots->set_history(records);     // every StepRecord so far
//   panels.plots->set_snapshot(snapshot);   // the step shown (time slider / latest)
#pragma once

class QMainWindow;
class QDockWidget;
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
  QDockWidget* editors_dock = nullptr;
};

/// Installs the docks and the Edit menu; sets the document's recovery prompt (a
/// message box). `window` keeps ownership of everything created.
Panels install_panels(QMainWindow* window, Document* doc);

}  // namespace telltale::gui
