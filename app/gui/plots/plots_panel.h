// SPDX-License-Identifier: GPL-3.0-or-later
// The docked 2-D views: force history, Cp along the chord, stripe table, results (numbers
// and convergence); each with
// "Export CSV…". Fed on the GUI thread by whoever runs the case (the main window).
#pragma once
#include <QTabWidget>
#include <memory>
#include <vector>

#include "coupling/runner.h"

namespace telltale::gui {

class ForceHistoryPlot;
class CpPlot;
class StripeTableView;
class CsvSource;
class ResultsPanel;

class PlotsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PlotsPanel(QWidget* parent = nullptr);

  ForceHistoryPlot* force_history() const { return history_; }
  CpPlot* cp() const { return cp_; }
  StripeTableView* stripes() const { return stripes_; }
  ResultsPanel* results() const { return results_; }  ///< the "Results" tab (results_panel.h)
  QTabWidget* tabs() const { return tabs_; }
  /// The table of the tab shown (or of tab `index`), written to `path`.
  bool export_csv(int index, const QString& path, QString* error = nullptr) const;

 public slots:
  void set_history(const std::vector<telltale::coupling::StepRecord>& history);
  void set_snapshot(std::shared_ptr<const telltale::coupling::Snapshot> snapshot);
  /// During a run: the same data, drawn now only on the tab shown (the plots are not
  /// visible otherwise); each other tab takes the newest when it is shown, or at sync_all.
  /// A chart hidden behind another tab still lays itself out on every change, and its
  /// scene's work costs the GUI thread CPU the solver could have had.
  void follow_history(const std::vector<telltale::coupling::StepRecord>& history);
  void follow_snapshot(std::shared_ptr<const telltale::coupling::Snapshot> snapshot, const QString& status);
  /// Every tab brought up to date with the newest data (the end of a run).
  void sync_all();
  /// A new run: forget the previous one's curves.
  void clear();

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void on_export();
  CsvSource* source(int index) const;
  /// Tab `index` given the newest data it lacks.
  void sync(int index);
  bool shown(int index) const { return isVisible() && tabs_->currentIndex() == index; }

  QTabWidget* tabs_ = nullptr;
  ForceHistoryPlot* history_ = nullptr;
  CpPlot* cp_ = nullptr;
  StripeTableView* stripes_ = nullptr;
  ResultsPanel* results_ = nullptr;
  // The newest data of follow_history / follow_snapshot, and which tabs lack it (by index:
  // force history, Cp, stripes, results).
  std::vector<telltale::coupling::StepRecord> records_;
  std::shared_ptr<const telltale::coupling::Snapshot> snapshot_;
  QString status_;
  bool history_stale_[4] = {false, false, false, false};
  bool snapshot_stale_[4] = {false, false, false, false};
};

}  // namespace telltale::gui
