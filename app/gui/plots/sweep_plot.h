// SPDX-License-Identifier: GPL-3.0-or-later
// A finished sweep's table (DIR/sweep.json, docs/sweep-format.md): any figure against any
// axis, one curve per combination of the other axes' values (sweep::curves). Opened from
// File > Open sweep table… in a window of its own.
#pragma once
#include <QString>
#include <QWidget>

#include "app/gui/plots/plot_csv.h"
#include "sweep/sweep_table.h"

class QChart;
class QComboBox;
class QLabel;

namespace telltale::gui {

class SweepPlot : public QWidget, public CsvSource {
  Q_OBJECT
 public:
  explicit SweepPlot(QWidget* parent = nullptr);
  /// Reads the table; false with the reason in `error` (the plot keeps what it showed).
  bool load(const QString& path, QString* error = nullptr);
  void set_table(sweep::TableData table);
  /// Plots figure `figure` against axis `axis` (indices into the table's lists).
  void select(int axis, int figure);
  const sweep::TableData& table() const { return table_; }
  QComboBox* axis_box() const { return axis_box_; }
  QComboBox* figure_box() const { return figure_box_; }
  QChart* chart() const { return chart_; }
  /// The points shown, one row per point: curve label, axis value, figure value.
  io::CsvTable csv_table() const override;

 private:
  void redraw();
  sweep::TableData table_;
  std::vector<sweep::Curve> curves_;
  QComboBox* axis_box_ = nullptr;
  QComboBox* figure_box_ = nullptr;
  QLabel* note_ = nullptr;
  QChart* chart_ = nullptr;
};

/// File > Open sweep table…: asks for a sweep.json and shows it in a window of its own.
void open_sweep_table(QWidget* parent);

}  // namespace telltale::gui
