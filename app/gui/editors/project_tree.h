// SPDX-License-Identifier: GPL-3.0-or-later
// The project tree: Rig (with its sails), fibre layouts and battens per sail, Wind,
// Trim per sail, Solver, Results. Rebuilt when the document's structure changes; the
// selection survives a rebuild when its item still exists.
#pragma once
#include <QTreeWidget>

#include "app/gui/editors/item_ref.h"

namespace telltale::gui {

class Document;

class ProjectTree : public QTreeWidget {
  Q_OBJECT
 public:
  explicit ProjectTree(Document* doc, QWidget* parent = nullptr);
  ItemRef current_item() const;
  /// Selects the item (no-op if it does not exist).
  void select(const ItemRef& item);

 signals:
  void item_selected(const telltale::gui::ItemRef& item);

 private:
  void rebuild();
  QTreeWidgetItem* add(QTreeWidgetItem* parent, const QString& text, const ItemRef& ref);

  Document* doc_;
  QString structure_key_;  // sail / layout / batten counts and names: rebuild only when it changes
};

}  // namespace telltale::gui
