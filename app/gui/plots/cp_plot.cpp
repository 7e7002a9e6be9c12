// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/plots/cp_plot.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>

#include "app/gui/plots/force_history_plot.h"

namespace telltale::gui {

namespace {

QLineSeries* series(const QString& name, const QColor& colour, Qt::PenStyle style) {
  auto* s = new QLineSeries;
  s->setName(name);
  QPen pen(colour);
  pen.setWidthF(style == Qt::SolidLine ? 2.0 : 1.2);
  pen.setStyle(style);
  s->setPen(pen);
  return s;
}

void fill(QLineSeries* s, const std::vector<double>& x, const std::vector<double>& y) {
  QList<QPointF> pts;
  for (size_t i = 0; i < x.size(); ++i) pts << QPointF(x[i], y[i]);
  s->replace(pts);
}

}  // namespace

CpPlot::CpPlot(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("plot.cp"));
  sail_ = new QComboBox;
  height_ = new QDoubleSpinBox;
  height_->setObjectName(QStringLiteral("plot.cp.height"));
  height_->setRange(0.0, 1.0);
  height_->setSingleStep(0.05);
  height_->setValue(0.5);
  caption_ = new QLabel;
  auto* controls = new QHBoxLayout;
  controls->addWidget(new QLabel(tr("Sail")));
  controls->addWidget(sail_);
  controls->addWidget(new QLabel(tr("Height (luff fraction)")));
  controls->addWidget(height_);
  controls->addWidget(caption_, 1);

  chart_ = new QChart;
  chart_->setTitle(tr("Pressure coefficient along the chord"));
  chart_->setAnimationOptions(QChart::NoAnimation);  // a run redraws it every 0.4 s
  windward_ = series(tr("Cp windward"), QColor(0x1f, 0x77, 0xb4), Qt::SolidLine);
  leeward_ = series(tr("Cp leeward"), QColor(0xd6, 0x27, 0x28), Qt::SolidLine);
  mould_windward_ = series(tr("windward, mould"), QColor(0x1f, 0x77, 0xb4), Qt::DashLine);
  mould_leeward_ = series(tr("leeward, mould"), QColor(0xd6, 0x27, 0x28), Qt::DashLine);
  x_ = new QValueAxis;
  x_->setTitleText(tr("x/c"));
  x_->setRange(0.0, 1.0);
  x_->setTickCount(6);  // 0, 0.2 ... 1
  x_->setLabelFormat(QStringLiteral("%.1f"));
  y_ = new QValueAxis;
  y_->setTitleText(tr("Cp"));
  y_->setReverse(true);  // suction (negative Cp) up
  chart_->addAxis(x_, Qt::AlignBottom);
  chart_->addAxis(y_, Qt::AlignLeft);
  for (QLineSeries* s : {windward_, leeward_, mould_windward_, mould_leeward_}) {
    chart_->addSeries(s);
    s->attachAxis(x_);
    s->attachAxis(y_);
  }
  auto* view = new QChartView(chart_);
  view->setRenderHint(QPainter::Antialiasing);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(controls);
  layout->addWidget(view, 1);
  connect(sail_, &QComboBox::currentIndexChanged, this, &CpPlot::redraw);
  connect(height_, &QDoubleSpinBox::valueChanged, this, &CpPlot::redraw);
  redraw();
}

void CpPlot::set_snapshot(std::shared_ptr<const coupling::Snapshot> snapshot) {
  snapshot_ = std::move(snapshot);
  if (snapshot_ && snapshot_->aero && snapshot_->record.phase == coupling::Phase::kAero) mould_ = snapshot_;
  if (snapshot_ && sail_->count() != static_cast<int>(snapshot_->sails.size())) {
    const QSignalBlocker block(sail_);
    sail_->clear();
    for (const auto& s : snapshot_->sails) sail_->addItem(QString::fromStdString(s.name));
  }
  redraw();
}

void CpPlot::set_height_fraction(double h) {
  height_->setValue(h);
}

void CpPlot::clear() {
  snapshot_.reset();
  mould_.reset();
  redraw();
}

void CpPlot::redraw() {
  const int sail = std::max(0, sail_->currentIndex());
  section_ = snapshot_ ? cp_section(*snapshot_, sail, height_->value()) : CpSection{};
  mould_section_.reset();
  // The mould curve only when the shown step is a later, flying one.
  if (mould_ && mould_ != snapshot_) mould_section_ = cp_section(*mould_, sail, height_->value());
  fill(windward_, section_.x_over_c, section_.cp_windward);
  fill(leeward_, section_.x_over_c, section_.cp_leeward);
  fill(mould_windward_, mould_section_ ? mould_section_->x_over_c : std::vector<double>{},
       mould_section_ ? mould_section_->cp_windward : std::vector<double>{});
  fill(mould_leeward_, mould_section_ ? mould_section_->x_over_c : std::vector<double>{},
       mould_section_ ? mould_section_->cp_leeward : std::vector<double>{});
  mould_windward_->setVisible(mould_section_.has_value());  // no legend entry for an absent curve
  mould_leeward_->setVisible(mould_section_.has_value());
  double lo = 0, hi = 0;
  for (const auto* v : {&section_.cp_windward, &section_.cp_leeward}) {
    for (double c : *v) {
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
  }
  set_round_range(y_, lo, hi);  // ticks on round Cp values (0.5, 1, 2 ... apart)
  caption_->setText(section_.strip < 0 ? tr("no aerodynamic result yet")
                                       : tr("strip %1 at %2 of the luff, step %3")
                                             .arg(section_.strip + 1)
                                             .arg(section_.height_fraction, 0, 'f', 3)
                                             .arg(snapshot_->record.step));
  settle_chart(chart_);  // one window flush with the rest of the turn (force_history_plot.h)
}

io::CsvTable CpPlot::csv_table() const {
  return cp_table(section_, mould_section_ ? &*mould_section_ : nullptr);
}

}  // namespace telltale::gui
