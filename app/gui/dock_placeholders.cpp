// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/dock_placeholders.h"

#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>
#include <QTreeWidget>

namespace telltale::app {

namespace {

QDockWidget* make_dock(QMainWindow* w, const QString& title, const QString& object_name, QWidget* content,
                       Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, w);
  dock->setObjectName(object_name);  // for saveState / restoreState
  dock->setWidget(content);
  w->addDockWidget(area, dock);
  return dock;
}

QLabel* placeholder(const QString& text) {
  auto* label = new QLabel(text);
  label->setAlignment(Qt::AlignCenter);
  label->setWordWrap(true);
  label->setEnabled(false);  // greyed: nothing to edit yet
  label->setMargin(12);
  return label;
}

QTreeWidget* project_tree() {
  auto* tree = new QTreeWidget;
  tree->setHeaderHidden(true);
  for (const char* item : {"Rig", "Sails", "Fibre layouts", "Battens", "Wind", "Trim", "Solver", "Results"}) {
    new QTreeWidgetItem(tree, QStringList{QString::fromLatin1(item)});
  }
  tree->topLevelItem(1)->addChild(new QTreeWidgetItem(QStringList{QStringLiteral("Test 2 mould")}));
  tree->expandAll();
  return tree;
}

}  // namespace

DockLayout add_placeholder_docks(QMainWindow* w) {
  DockLayout d;
  d.project = make_dock(w, QObject::tr("Project"), QStringLiteral("dock.project"), project_tree(),
                        Qt::LeftDockWidgetArea);
  d.properties = make_dock(w, QObject::tr("Properties"), QStringLiteral("dock.properties"),
                           placeholder(QObject::tr("Select an item in the project tree to edit it.")),
                           Qt::RightDockWidgetArea);
  d.plots = make_dock(w, QObject::tr("Plots"), QStringLiteral("dock.plots"),
                      placeholder(QObject::tr("Force history and Cp plots appear here during a run.")),
                      Qt::BottomDockWidgetArea);
  return d;
}

}  // namespace telltale::app
