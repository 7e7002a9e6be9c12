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
  /// Steps after which a trim was applied ("apply trim & continue"): a dashed vertical line
  /// half-way to the next step, over the force axis. An empty history (a new run) drops them.
  void set_trim_steps(const std::vector<int>& after_steps);
  const std::vector<int>& trim_steps() const { return trim_steps_; }

 private:
  void draw_trim_marks();
  std::vector<coupling::StepRecord> history_;
  std::vector<int> trim_steps_;
  std::vector<QLineSeries*> trim_lines_;  ///< one two-point series per mark
  QChart* chart_ = nullptr;
  QLineSeries* thrust_ = nullptr;
  QLineSeries* side_ = nullptr;
  QLineSeries* heel_ = nullptr;
  QValueAxis* steps_ = nullptr;
  QValueAxis* force_ = nullptr;
  QValueAxis* moment_ = nullptr;
};

/// Sets `axis` to the padded range of [lo, hi] (padded_range) widened to round ticks
/// (round_axis of plot_data.h: 1, 2 or 5 x 10^k apart), with labels that show them exactly.
void set_round_range(QValueAxis* axis, double lo, double hi, int max_intervals = 8);

/// Lays `chart` out now rather than in the next event-loop turn (QtCharts posts the chart a
/// layout request after a change of its data or axes): the chart's repaint then joins the
/// one window flush of the turn that changed it (with the 3-D view's, during a run) instead
/// of flushing the whole window again a turn later (an OpenGL composition, about as dear as
/// a render on llvmpipe). Only the chart's own layout request is delivered.
void settle_chart(QChart* chart);

/// Axis range [lo, hi] padded by 5% (and widened when flat) so curves never touch the frame.
void padded_range(double lo, double hi, double& out_lo, double& out_hi);

}  // namespace telltale::gui
