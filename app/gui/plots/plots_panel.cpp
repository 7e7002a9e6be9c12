// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/plots/plots_panel.h"

#include <QFileDialog>
#include <QMessageBox>
#include <QPushButton>
#include <QVBoxLayout>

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
  history_->set_history(history);
  results_->set_history(history);
}

void PlotsPanel::set_snapshot(std::shared_ptr<const coupling::Snapshot> snapshot) {
  cp_->set_snapshot(snapshot);
  results_->set_snapshot(snapshot);
  stripes_->set_snapshot(std::move(snapshot));
}

void PlotsPanel::clear() {
  history_->set_history({});
  cp_->clear();
  stripes_->set_snapshot(nullptr);
  results_->set_history({});
  results_->set_snapshot(nullptr);
  results_->set_status({});
}

}  // namespace telltale::gui
