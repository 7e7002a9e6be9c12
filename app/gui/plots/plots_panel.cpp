// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/plots/plots_panel.h"

#include <QFileDialog>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <iterator>

#include "app/gui/plots/cp_plot.h"
#include "app/gui/plots/force_history_plot.h"
#include "app/gui/plots/plot_csv.h"
#include "app/gui/plots/results_panel.h"
#include "app/gui/plots/stripe_table_view.h"

namespace telltale::gui {

PlotsPanel::PlotsPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("plots.panel"));
  setMinimumHeight(240);  // a chart squeezed below this shows no curve
  tabs_ = new QTabWidget;
  history_ = new ForceHistoryPlot;
  cp_ = new CpPlot;
  stripes_ = new StripeTableView;
  tabs_->addTab(history_, tr("Force history"));
  tabs_->addTab(cp_, tr("Cp"));
  tabs_->addTab(stripes_, tr("Stripes"));
  results_ = new ResultsPanel;
  tabs_->addTab(results_, tr("Results"));
  auto* export_button = new QPushButton(tr("Export CSV…"));
  tabs_->setCornerWidget(export_button, Qt::TopRightCorner);
  connect(export_button, &QPushButton::clicked, this, &PlotsPanel::on_export);
  connect(tabs_, &QTabWidget::currentChanged, this, &PlotsPanel::sync);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(tabs_);
}

CsvSource* PlotsPanel::source(int index) const {
  switch (index) {
    case 0:
      return history_;
    case 1:
      return cp_;
    case 2:
      return stripes_;
    case 3:
      return results_;
    default:
      return nullptr;
  }
}

bool PlotsPanel::export_csv(int index, const QString& path, QString* error) const {
  const CsvSource* s = source(index < 0 ? tabs_->currentIndex() : index);
  if (s == nullptr) {
    if (error != nullptr) *error = tr("no such plot: %1").arg(index);
    return false;
  }
  return gui::export_csv(s->csv_table(), path, error);
}

void PlotsPanel::on_export() {
  const QString name =
      tabs_->tabText(tabs_->currentIndex()).toLower().replace(QLatin1Char(' '), QLatin1Char('_'));
  const QString path = QFileDialog::getSaveFileName(this, tr("Export CSV"), name + QStringLiteral(".csv"),
                                                    tr("CSV tables (*.csv)"));
  if (path.isEmpty()) return;
  QString error;
  if (!export_csv(-1, path, &error)) QMessageBox::warning(this, tr("Export CSV"), error);
}

void PlotsPanel::set_history(const std::vector<coupling::StepRecord>& history) {
  for (bool& stale : history_stale_) stale = false;
  records_.clear();
  history_->set_history(history);
  results_->set_history(history);
}

void PlotsPanel::set_snapshot(std::shared_ptr<const coupling::Snapshot> snapshot) {
  for (bool& stale : snapshot_stale_) stale = false;
  snapshot_.reset();
  cp_->set_snapshot(snapshot);
  results_->set_snapshot(snapshot);
  stripes_->set_snapshot(std::move(snapshot));
}

void PlotsPanel::follow_history(const std::vector<coupling::StepRecord>& history) {
  records_ = history;
  history_stale_[0] = history_stale_[3] = true;  // the force history and the convergence plot
  sync(tabs_->currentIndex());
}

void PlotsPanel::follow_snapshot(std::shared_ptr<const coupling::Snapshot> snapshot, const QString& status) {
  snapshot_ = std::move(snapshot);
  status_ = status;
  snapshot_stale_[1] = snapshot_stale_[2] = snapshot_stale_[3] = true;  // Cp, stripes, results
  sync(tabs_->currentIndex());
}

void PlotsPanel::sync(int index) {
  if (index < 0 || index >= 4 || !shown(index)) return;
  const auto k = static_cast<size_t>(index);
  if (history_stale_[k]) {
    history_stale_[k] = false;
    if (index == 0) history_->set_history(records_);
    if (index == 3) results_->set_history(records_);
  }
  if (snapshot_stale_[k]) {
    snapshot_stale_[k] = false;
    if (index == 1) cp_->set_snapshot(snapshot_);
    if (index == 2) stripes_->set_snapshot(snapshot_);
    if (index == 3) {
      results_->set_status(status_);
      results_->set_snapshot(snapshot_);
    }
  }
}

void PlotsPanel::sync_all() {
  if (std::find(std::begin(history_stale_), std::end(history_stale_), true) != std::end(history_stale_))
    set_history(std::vector<coupling::StepRecord>(records_));
  if (std::find(std::begin(snapshot_stale_), std::end(snapshot_stale_), true) != std::end(snapshot_stale_)) {
    results_->set_status(status_);
    set_snapshot(snapshot_);
  }
}

void PlotsPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  sync(tabs_->currentIndex());  // the dock shown again (View menu, or its tab chosen)
}

void PlotsPanel::clear() {
  for (bool& stale : history_stale_) stale = false;
  for (bool& stale : snapshot_stale_) stale = false;
  records_.clear();
  snapshot_.reset();
  history_->set_history({});
  cp_->clear();
  stripes_->set_snapshot(nullptr);
  results_->set_history({});
  results_->set_snapshot(nullptr);
  results_->set_status({});
}

}  // namespace telltale::gui
