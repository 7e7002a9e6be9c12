// SPDX-License-Identifier: GPL-3.0-or-later
// Trim: sheeting, twist and camber changes of one sail (coupling::SailTrim, the
// "more cases" of paper Figure 6) and the rig's heel and leeway, each a slider with
// its value and unit. A slider drag is one undo step.
#pragma once
#include <QWidget>
#include <functional>
#include <vector>

#include "io/project.h"

class QComboBox;
class QSlider;
class QDoubleSpinBox;
class QLabel;

namespace telltale::gui {

class Document;

class TrimEditor : public QWidget {
  Q_OBJECT
 public:
  explicit TrimEditor(Document* doc, QWidget* parent = nullptr);
  /// The slider of a row: "sheeting", "twist", "camber", "heel", "leeway".
  QSlider* slider(const QString& name) const;
  /// The value box beside a row's slider (a typed value may pass the slider's range).
  QDoubleSpinBox* value_box(const QString& name) const;
  int current_sail() const;
  /// Shows sail `k`'s trim (the project tree's Trim > sail item selects it).
  void set_current_sail(int k);
  QString message() const;

 private:
  struct Row {
    QString name;
    QSlider* slider = nullptr;
    QDoubleSpinBox* spin = nullptr;
    double step = 0.1;  ///< value of one slider tick (SI)
    std::function<double(const io::Project&, int sail)> get;
    std::function<void(io::Project&, int sail, double)> set;
  };
  void add_row(const QString& name, const QString& label, const QString& unit, double lo, double hi,
               double step, std::function<double(const io::Project&, int)> get,
               std::function<void(io::Project&, int, double)> set);
  void commit(const Row& row, double value);
  void refresh();

  Document* doc_;
  QComboBox* sail_ = nullptr;
  QLabel* message_ = nullptr;
  std::vector<Row> rows_;
  bool updating_ = false;
};

}  // namespace telltale::gui
