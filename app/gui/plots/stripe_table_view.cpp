// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/plots/stripe_table_view.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>
#include <exception>

#include "app/gui/plots/plot_data.h"

namespace telltale::gui {

namespace {

QString cell_text(const io::CsvCell& c) {
  if (const auto* s = std::get_if<std::string>(&c)) return QString::fromStdString(*s);
  if (const auto* d = std::get_if<double>(&c)) return QString::number(*d, 'f', 2);
  return QString::number(std::get<long long>(c));
}

}  // namespace

StripeTableView::StripeTableView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("plot.stripes"));
  sail_ = new QComboBox;
  view_ = new QTableWidget;
  view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view_->verticalHeader()->setVisible(false);
  view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  auto* controls = new QHBoxLayout;
  controls->addWidget(new QLabel(tr("Sail")));
  controls->addWidget(sail_);
  controls->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(controls);
  layout->addWidget(view_, 1);
  connect(sail_, &QComboBox::currentIndexChanged, this, &StripeTableView::refresh);
  refresh();
}

void StripeTableView::set_snapshot(std::shared_ptr<const coupling::Snapshot> snapshot) {
  snapshot_ = std::move(snapshot);
  if (snapshot_ && sail_->count() != static_cast<int>(snapshot_->sails.size())) {
    const QSignalBlocker block(sail_);
    sail_->clear();
    for (const auto& s : snapshot_->sails) sail_->addItem(QString::fromStdString(s.name));
  }
  refresh();
}

void StripeTableView::set_heights(std::vector<double> heights) {
  heights_ = std::move(heights);
  refresh();
}

void StripeTableView::refresh() {
  const int k = sail_->currentIndex();
  table_ = io::CsvTable{};
  if (snapshot_ && k >= 0 && k < static_cast<int>(snapshot_->sails.size())) {
    try {
      table_ = stripe_table(snapshot_->sails[static_cast<size_t>(k)], heights_);
    } catch (const std::exception&) {
      table_ = io::CsvTable{};  // a degenerate grid: an empty table, never a crash
    }
  }
  if (table_.header.empty()) table_ = stripe_table(coupling::SailState{}, {});
  view_->clear();
  view_->setColumnCount(static_cast<int>(table_.header.size()));
  QStringList header;
  for (const auto& h : table_.header) header << QString::fromStdString(h);
  view_->setHorizontalHeaderLabels(header);
  view_->setRowCount(static_cast<int>(table_.rows.size()));
  for (int r = 0; r < view_->rowCount(); ++r)
    for (int c = 0; c < view_->columnCount(); ++c)
      view_->setItem(
          r, c, new QTableWidgetItem(cell_text(table_.rows[static_cast<size_t>(r)][static_cast<size_t>(c)])));
}

}  // namespace telltale::gui
