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
  /// A new run: forget the previous one's curves.
  void clear();

 private:
  void on_export();
  CsvSource* source(int index) const;

  QTabWidget* tabs_ = nullptr;
  ForceHistoryPlot* history_ = nullptr;
  CpPlot* cp_ = nullptr;
  StripeTableView* stripes_ = nullptr;
  ResultsPanel* results_ = nullptr;
};

}  // namespace telltale::gui
