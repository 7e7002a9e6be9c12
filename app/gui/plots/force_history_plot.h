// SPDX-License-Identifier: GPL-3.0-or-later
// Force history of a run: thrust and side force [N] (left axis) and heeling moment
// [N m] (right axis) against the step, from the runner's StepRecords.
#pragma once
#include <QWidget>
#include <vector>

#include "app/gui/plots/plot_csv.h"
#include "coupling/runner.h"

class QChart;
class QLineSeries;
class QValueAxis;

namespace telltale::gui {

class ForceHistoryPlot : public QWidget, public CsvSource {
  Q_OBJECT
 public:
  explicit ForceHistoryPlot(QWidget* parent = nullptr);
  /// Every step so far (the plot redraws from scratch: a run has at most a few hundred).
  void set_history(const std::vector<coupling::StepRecord>& history);
  io::CsvTable csv_table() const override;
  int point_count() const { return static_cast<int>(history_.size()); }

 private:
  std::vector<coupling::StepRecord> history_;
  QChart* chart_ = nullptr;
  QLineSeries* thrust_ = nullptr;
  QLineSeries* side_ = nullptr;
  QLineSeries* heel_ = nullptr;
  QValueAxis* steps_ = nullptr;
  QValueAxis* force_ = nullptr;
  QValueAxis* moment_ = nullptr;
};

/// Axis range [lo, hi] padded by 5% (and widened when flat) so curves never touch the frame.
void padded_range(double lo, double hi, double& out_lo, double& out_hi);

}  // namespace telltale::gui
