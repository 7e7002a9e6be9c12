// SPDX-License-Identifier: GPL-3.0-or-later
// Cp windward and leeward along the chord at a chosen height (axis reversed: suction
// up, as sail aerodynamicists draw it). The last aero-only step (the mould, before the
// structure relaxes) is kept and drawn dashed beside the flying shape's.
#pragma once
#include <QWidget>
#include <memory>
#include <optional>

#include "app/gui/plots/plot_csv.h"
#include "app/gui/plots/plot_data.h"

class QChart;
class QLineSeries;
class QValueAxis;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace telltale::gui {

class CpPlot : public QWidget, public CsvSource {
  Q_OBJECT
 public:
  explicit CpPlot(QWidget* parent = nullptr);
  void set_snapshot(std::shared_ptr<const coupling::Snapshot> snapshot);
  void set_height_fraction(double h);
  void clear();
  io::CsvTable csv_table() const override;
  const CpSection& section() const { return section_; }

 private:
  void redraw();

  std::shared_ptr<const coupling::Snapshot> snapshot_;
  std::shared_ptr<const coupling::Snapshot> mould_;  // last aero-phase snapshot
  CpSection section_;
  std::optional<CpSection> mould_section_;
  QComboBox* sail_ = nullptr;
  QDoubleSpinBox* height_ = nullptr;
  QLabel* caption_ = nullptr;
  QChart* chart_ = nullptr;
  QLineSeries* windward_ = nullptr;
  QLineSeries* leeward_ = nullptr;
  QLineSeries* mould_windward_ = nullptr;
  QLineSeries* mould_leeward_ = nullptr;
  QValueAxis* x_ = nullptr;
  QValueAxis* y_ = nullptr;
};

}  // namespace telltale::gui
