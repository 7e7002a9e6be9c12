// SPDX-License-Identifier: GPL-3.0-or-later
// Fibre layout editor: the sail's flat plan with its fibres coloured by strength
// (fibre_canvas.h), the list of presets (cross_cut, radial, string, tri_radial) and
// free-form fibres of the selected sail, add / remove buttons, and the selected preset's
// fields (kind, corner, count, strength, bow) or the free fibre's strength. Every change
// is a document edit; refused values keep the document as it was and show the limit.
#pragma once
#include <QWidget>
#include <functional>

#include "app/gui/editors/item_ref.h"
#include "io/project.h"

class QBoxLayout;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace telltale::gui {

class Document;
class FibreCanvas;
class PropertyEditor;

class FibreEditor : public QWidget {
  Q_OBJECT
 public:
  explicit FibreEditor(Document* doc, QWidget* parent = nullptr);

  /// Shows the sail of `item` (kFibreLayouts, kFibreLayout, kSail) and selects the layout.
  void set_item(const ItemRef& item);
  /// Selects list row `row`: presets first, then the free-form fibres.
  void select_row(int row);
  int selected_row() const { return row_; }

  FibreCanvas* canvas() const { return canvas_; }
  PropertyEditor* fields() const { return fields_; }
  QListWidget* list() const { return list_; }
  QDoubleSpinBox* free_strength() const { return free_strength_; }
  /// The last refusal of a button or the free-fibre strength (empty if accepted).
  QString message() const;

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void refresh();
  void connect_controls(QPushButton* add_preset, QPushButton* add_free);
  void show_selection();
  bool edit(const QString& text, const std::function<void(io::Project&)>& change, const QString& key = {});
  int layout_count() const;
  int free_count() const;

  Document* doc_;
  int sail_ = 0;
  int row_ = 0;
  QComboBox* sails_ = nullptr;
  QListWidget* list_ = nullptr;
  QPushButton* remove_ = nullptr;
  PropertyEditor* fields_ = nullptr;
  QWidget* free_box_ = nullptr;
  QDoubleSpinBox* free_strength_ = nullptr;
  QLabel* message_ = nullptr;
  FibreCanvas* canvas_ = nullptr;
  QBoxLayout* layout_ = nullptr;
  bool updating_ = false;
};

}  // namespace telltale::gui
