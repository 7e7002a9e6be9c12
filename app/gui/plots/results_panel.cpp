// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/plots/results_panel.h"

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QClipboard>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "app/gui/plots/force_history_plot.h"

namespace telltale::gui {

QString ResultsPanel::default_note() {
  return tr(
      "Inviscid unless the boundary layer is on: then C_D is induced drag only and no separation is "
      "modelled.");
}

ResultsPanel::ResultsPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("plot.results"));
  header_ = new QLabel(tr("No run yet: press Run (F5)."));
  header_->setObjectName(QStringLiteral("results.header"));
  note_ = new QLabel(default_note());
  note_->setObjectName(QStringLiteral("results.note"));
  note_->setWordWrap(true);
  copy_ = new QPushButton(tr("Copy as table"));
  copy_->setObjectName(QStringLiteral("results.copy"));
  copy_->setEnabled(false);
  connect(copy_, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(table_text()); });
  table_ = new QTableWidget;
  table_->setObjectName(QStringLiteral("results.table"));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setDefaultSectionSize(20);

  chart_ = new QChart;
  chart_->setTitle(tr("Convergence"));
  chart_->setAnimationOptions(QChart::NoAnimation);
  force_ = new QLineSeries;
  force_->setName(tr("Force change |ΔF|/|F| [-]"));
  shape_ = new QLineSeries;
  shape_->setName(tr("Shape change [m]"));
  steps_ = new QValueAxis;
  steps_->setTitleText(tr("Step"));
  steps_->setLabelFormat(QStringLiteral("%d"));
  residual_ = new QLogValueAxis;
  residual_->setTitleText(tr("Residual (log)"));
  residual_->setLabelFormat(QStringLiteral("%.0e"));
  residual_->setBase(10.0);
  chart_->addSeries(force_);
  chart_->addSeries(shape_);
  chart_->addAxis(steps_, Qt::AlignBottom);
  chart_->addAxis(residual_, Qt::AlignLeft);
  for (QLineSeries* s : {force_, shape_}) {
    s->attachAxis(steps_);
    s->attachAxis(residual_);
  }
  auto* chart_view = new QChartView(chart_);
  chart_view->setRenderHint(QPainter::Antialiasing);
  chart_view->setMinimumWidth(340);  // narrower, the log axis labels and the legend are cut

  auto* left = new QWidget;
  auto* top = new QHBoxLayout;
  top->addWidget(header_, 1);
  top->addWidget(copy_);
  auto* column = new QVBoxLayout(left);
  column->setContentsMargins(0, 0, 0, 0);
  column->addLayout(top);
  column->addWidget(table_, 1);
  column->addWidget(note_);
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(left);
  split->addWidget(chart_view);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(split);
  set_history({});
}

void ResultsPanel::set_snapshot(const std::shared_ptr<const coupling::Snapshot>& snapshot) {
  if (snapshot == nullptr)
    table_data_.reset();
  else
    table_data_ = results_table(*snapshot);
  note_->setText(snapshot == nullptr ? default_note() : QString::fromStdString(physics_note(*snapshot)));
  fill();
}

void ResultsPanel::set_status(const QString& status) {
  status_ = status;
  fill();
}

void ResultsPanel::fill() {
  copy_->setEnabled(table_data_.has_value());
  if (!table_data_) {
    header_->setText(tr("No run yet: press Run (F5)."));
    table_->clear();
    table_->setRowCount(0);
    table_->setColumnCount(0);
    return;
  }
  const ResultsTable& t = *table_data_;
  // The status names the step itself ("step 12, converged"): shown as a sentence.
  QString head = status_.isEmpty() ? tr("step %1").arg(t.step) : status_;
  head[0] = head[0].toUpper();
  header_->setText(head);
  QStringList columns{tr("Unit")};
  for (const auto& c : t.columns) columns << QString::fromStdString(c == "total" ? "Total" : c);
  QStringList rows;
  for (const auto& r : t.rows) rows << QString::fromStdString(r.quantity);
  table_->setColumnCount(columns.size());
  table_->setRowCount(rows.size());
  table_->setHorizontalHeaderLabels(columns);
  table_->setVerticalHeaderLabels(rows);
  for (int i = 0; i < static_cast<int>(t.rows.size()); ++i) {
    const ResultRow& r = t.rows[static_cast<size_t>(i)];
    auto set = [&](int col, const QString& text) {
      QTableWidgetItem* item = table_->item(i, col);
      if (item == nullptr) {
        item = new QTableWidgetItem;
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(i, col, item);
      }
      item->setText(text);
    };
    set(0, QString::fromStdString(r.unit));
    for (int k = 0; k < static_cast<int>(r.values.size()); ++k)
      set(k + 1, QString::fromStdString(format_result(r.values[static_cast<size_t>(k)], r.decimals)));
  }
  table_->resizeColumnsToContents();
}

void ResultsPanel::set_history(const std::vector<coupling::StepRecord>& history) {
  QList<QPointF> f, s;
  double lo = 1.0, hi = 1.0;
  bool any = false;
  for (const auto& r : history) {
    for (auto [value, list] : {std::pair{r.force_change_rel, &f}, std::pair{r.shape_change_m, &s}}) {
      if (!(value > 0.0) || !std::isfinite(value)) continue;  // a log axis has no 0 (step 1, aero only)
      *list << QPointF(r.step, value);
      lo = any ? std::min(lo, value) : value;
      hi = any ? std::max(hi, value) : value;
      any = true;
    }
  }
  force_->replace(f);
  shape_->replace(s);
  const double last = history.empty() ? 10.0 : std::max(10.0, static_cast<double>(history.back().step));
  steps_->setRange(0, last);
  // Whole decades around the curves: the ticks fall on round powers of ten.
  residual_->setRange(std::pow(10.0, std::floor(std::log10(lo))),
                      std::pow(10.0, std::ceil(std::log10(hi)) + (lo == hi ? 1 : 0)));
  settle_chart(chart_);  // one window flush with the rest of the turn (force_history_plot.h)
}

QString ResultsPanel::table_text() const {
  return table_data_ ? QString::fromStdString(results_tsv(*table_data_)) : QString();
}

io::CsvTable ResultsPanel::csv_table() const {
  return table_data_ ? results_csv(*table_data_) : io::CsvTable{{"quantity", "unit", "total"}, {}};
}

}  // namespace telltale::gui
