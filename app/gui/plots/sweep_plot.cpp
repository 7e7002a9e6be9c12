// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/plots/sweep_plot.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QMessageBox>
#include <QScatterSeries>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>

#include "app/gui/plots/force_history_plot.h"

namespace telltale::gui {
namespace {

// Beyond this many curves the legend is unreadable: the points are shown as one scatter.
constexpr size_t kMaxCurves = 12;

}  // namespace

SweepPlot::SweepPlot(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("plot.sweep"));
  axis_box_ = new QComboBox;
  axis_box_->setObjectName(QStringLiteral("sweep.axis"));
  figure_box_ = new QComboBox;
  figure_box_->setObjectName(QStringLiteral("sweep.figure"));
  note_ = new QLabel;
  chart_ = new QChart;
  chart_->setAnimationOptions(QChart::NoAnimation);
  auto* view = new QChartView(chart_);
  view->setRenderHint(QPainter::Antialiasing);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Plot")));
  row->addWidget(figure_box_, 1);
  row->addWidget(new QLabel(tr("against")));
  row->addWidget(axis_box_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(view, 1);
  layout->addWidget(note_);
  connect(axis_box_, &QComboBox::currentIndexChanged, this, [this] { redraw(); });
  connect(figure_box_, &QComboBox::currentIndexChanged, this, [this] { redraw(); });
}

bool SweepPlot::load(const QString& path, QString* error) {
  try {
    set_table(sweep::read_table(path.toStdString()));
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

void SweepPlot::set_table(sweep::TableData table) {
  table_ = std::move(table);
  const QSignalBlocker a(axis_box_), f(figure_box_);
  axis_box_->clear();
  figure_box_->clear();
  for (const auto& s : table_.axes) axis_box_->addItem(QString::fromStdString(s));
  for (const auto& s : table_.figures) figure_box_->addItem(QString::fromStdString(s));
  // An axis with one value (a fixed setting) is a poor default for the horizontal axis.
  int best = 0;
  size_t most = 0;
  for (size_t a = 0; a < table_.axes.size(); ++a) {
    std::vector<double> v;
    for (const auto& r : table_.rows) v.push_back(r.inputs[a]);
    std::sort(v.begin(), v.end());
    const auto n = static_cast<size_t>(std::unique(v.begin(), v.end()) - v.begin());
    if (n > most) {
      most = n;
      best = static_cast<int>(a);
    }
  }
  axis_box_->setCurrentIndex(table_.axes.empty() ? -1 : best);
  figure_box_->setCurrentIndex(table_.figures.empty() ? -1 : 0);
  redraw();
}

void SweepPlot::select(int axis, int figure) {
  const QSignalBlocker a(axis_box_), f(figure_box_);
  axis_box_->setCurrentIndex(axis);
  figure_box_->setCurrentIndex(figure);
  redraw();
}

void SweepPlot::redraw() {
  chart_->removeAllSeries();
  for (QAbstractAxis* ax : chart_->axes()) chart_->removeAxis(ax);
  curves_.clear();
  const int axis = axis_box_->currentIndex(), figure = figure_box_->currentIndex();
  if (axis < 0 || figure < 0) {
    note_->setText(tr("No axis or no figure in this table."));
    return;
  }
  curves_ = sweep::curves(table_, static_cast<size_t>(axis), static_cast<size_t>(figure));
  auto* x = new QValueAxis;
  x->setTitleText(axis_box_->currentText());
  auto* y = new QValueAxis;
  y->setTitleText(figure_box_->currentText());
  chart_->addAxis(x, Qt::AlignBottom);
  chart_->addAxis(y, Qt::AlignLeft);
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
  bool first = true;
  size_t points = 0;
  auto add = [&](QXYSeries* s) {
    chart_->addSeries(s);
    s->attachAxis(x);
    s->attachAxis(y);
  };
  QScatterSeries* all = curves_.size() > kMaxCurves ? new QScatterSeries : nullptr;
  if (all) all->setName(tr("%1 curves: points only").arg(curves_.size()));
  for (const auto& c : curves_) {
    QXYSeries* s = all;
    if (!all) {
      s = new QLineSeries;
      s->setName(c.label.empty() ? figure_box_->currentText() : QString::fromStdString(c.label));
      s->setPointsVisible(true);
    }
    for (const auto& [px, py] : c.points) {
      s->append(px, py);
      ++points;
      x_lo = first ? px : std::min(x_lo, px);
      x_hi = first ? px : std::max(x_hi, px);
      y_lo = first ? py : std::min(y_lo, py);
      y_hi = first ? py : std::max(y_hi, py);
      first = false;
    }
    if (!all) add(s);
  }
  if (all) add(all);
  double lo = 0, hi = 0;
  padded_range(x_lo, x_hi, lo, hi);
  x->setRange(lo, hi);
  padded_range(y_lo, y_hi, lo, hi);
  y->setRange(lo, hi);
  size_t without = 0;
  for (const auto& r : table_.rows) without += r.figures[static_cast<size_t>(figure)] ? 0 : 1;
  note_->setText(
      tr("%1 of %2 cases plotted; %3 without this figure (failed or incomplete: see their reason in "
         "sweep.csv).")
          .arg(points)
          .arg(table_.rows.size())
          .arg(without));
}

io::CsvTable SweepPlot::csv_table() const {
  io::CsvTable t;
  t.header = {"curve", axis_box_->currentText().toStdString(), figure_box_->currentText().toStdString()};
  for (const auto& c : curves_)
    for (const auto& [px, py] : c.points) t.rows.push_back({c.label, px, py});
  return t;
}

void open_sweep_table(QWidget* parent) {
  const QString path = QFileDialog::getOpenFileName(parent, QObject::tr("Open sweep table"), QString(),
                                                    QObject::tr("Sweep table (sweep.json);;JSON (*.json)"));
  if (path.isEmpty()) return;
  auto* plot = new SweepPlot;
  QString error;
  if (!plot->load(path, &error)) {
    delete plot;
    QMessageBox::warning(parent, QObject::tr("Open sweep table"), error);
    return;
  }
  auto* window = new QWidget(parent, Qt::Window);
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->setWindowTitle(QObject::tr("Sweep: %1").arg(path));
  auto* layout = new QVBoxLayout(window);
  layout->addWidget(plot);
  window->resize(800, 560);
  window->show();
}

}  // namespace telltale::gui
