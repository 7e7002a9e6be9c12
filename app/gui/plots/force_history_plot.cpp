// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/plots/force_history_plot.h"

#include <QChart>
#include <QChartView>
#include <QCoreApplication>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "app/gui/plots/plot_data.h"

namespace telltale::gui {

void padded_range(double lo, double hi, double& out_lo, double& out_hi) {
  if (!(hi > lo)) {
    const double half = std::max(1.0, std::abs(lo) * 0.1);
    lo -= half;
    hi += half;
  }
  const double pad = 0.05 * (hi - lo);
  out_lo = lo - pad;
  out_hi = hi + pad;
}

void set_round_range(QValueAxis* axis, double lo, double hi, int max_intervals) {
  double a = 0, b = 0;
  padded_range(lo, hi, a, b);
  const RoundAxis r = round_axis(a, b, max_intervals);
  axis->setRange(r.lo, r.hi);
  axis->setTickCount(r.ticks);
  axis->setLabelFormat(QStringLiteral("%.") + QString::number(r.decimals) + QStringLiteral("f"));
}

void settle_chart(QChart* chart) {
  // The scene's queued update of its views then runs before the window's (low-priority)
  // update request. Delivering that queued call here too made the view repaint and flush the
  // window at once, before the 3-D view had its new frame.
  QCoreApplication::sendPostedEvents(chart, QEvent::LayoutRequest);
}

ForceHistoryPlot::ForceHistoryPlot(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("plot.force_history"));
  chart_ = new QChart;
  chart_->setTitle(tr("Force history"));
  chart_->setAnimationOptions(QChart::NoAnimation);  // a run redraws it every 0.5 s
  thrust_ = new QLineSeries;
  thrust_->setName(tr("Thrust [N]"));
  side_ = new QLineSeries;
  side_->setName(tr("Side force [N]"));
  heel_ = new QLineSeries;
  heel_->setName(tr("Heeling moment [N m]"));
  for (QLineSeries* s : {thrust_, side_, heel_}) chart_->addSeries(s);
  steps_ = new QValueAxis;
  steps_->setTitleText(tr("Step"));
  steps_->setLabelFormat(QStringLiteral("%d"));
  force_ = new QValueAxis;
  force_->setTitleText(tr("Force [N]"));
  moment_ = new QValueAxis;
  moment_->setTitleText(tr("Moment [N m]"));
  chart_->addAxis(steps_, Qt::AlignBottom);
  chart_->addAxis(force_, Qt::AlignLeft);
  chart_->addAxis(moment_, Qt::AlignRight);
  for (QLineSeries* s : {thrust_, side_, heel_}) s->attachAxis(steps_);
  thrust_->attachAxis(force_);
  side_->attachAxis(force_);
  heel_->attachAxis(moment_);
  auto* view = new QChartView(chart_);
  view->setRenderHint(QPainter::Antialiasing);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view);
  set_history({});
}

void ForceHistoryPlot::set_history(const std::vector<coupling::StepRecord>& history) {
  history_ = history;
  QList<QPointF> t, s, h;
  double f_lo = 0, f_hi = 0, m_lo = 0, m_hi = 0;
  for (const auto& r : history_) {
    t << QPointF(r.step, r.total.thrust_N);
    s << QPointF(r.step, r.total.side_force_N);
    h << QPointF(r.step, r.total.heeling_moment_Nm);
    f_lo = std::min({f_lo, r.total.thrust_N, r.total.side_force_N});
    f_hi = std::max({f_hi, r.total.thrust_N, r.total.side_force_N});
    m_lo = std::min(m_lo, r.total.heeling_moment_Nm);
    m_hi = std::max(m_hi, r.total.heeling_moment_Nm);
  }
  thrust_->replace(t);
  side_->replace(s);
  heel_->replace(h);
  const double last = history_.empty() ? 10.0 : std::max(10.0, static_cast<double>(history_.back().step));
  const RoundAxis steps = round_axis(0.0, last, 10);  // steps 0, 10, 20 ... (or 25, 50 ...)
  steps_->setRange(steps.lo, steps.hi);
  steps_->setTickCount(steps.ticks);
  steps_->setLabelFormat(QStringLiteral("%.0f"));
  set_round_range(force_, f_lo, f_hi);  // round forces and moments on the two axes
  set_round_range(moment_, m_lo, m_hi);
  if (history_.empty()) trim_steps_.clear();  // a new run
  draw_trim_marks();
  settle_chart(chart_);
}

void ForceHistoryPlot::set_trim_steps(const std::vector<int>& after_steps) {
  trim_steps_ = after_steps;
  draw_trim_marks();
  settle_chart(chart_);
}

void ForceHistoryPlot::draw_trim_marks() {
  while (trim_lines_.size() > trim_steps_.size()) {
    chart_->removeSeries(trim_lines_.back());
    delete trim_lines_.back();
    trim_lines_.pop_back();
  }
  while (trim_lines_.size() < trim_steps_.size()) {
    auto* line = new QLineSeries;
    line->setName(tr("Trim applied"));
    line->setPen(QPen(QColor(90, 90, 90), 1.5, Qt::DashLine));
    chart_->addSeries(line);
    line->attachAxis(steps_);
    line->attachAxis(force_);
    if (!trim_lines_.empty())  // one legend entry for all marks
      for (QLegendMarker* m : chart_->legend()->markers(line)) m->setVisible(false);
    trim_lines_.push_back(line);
  }
  for (size_t k = 0; k < trim_steps_.size(); ++k) {
    const double x = trim_steps_[k] + 0.5;  // between the last step of the old trim and the first of the new
    trim_lines_[k]->replace(QList<QPointF>{{x, force_->min()}, {x, force_->max()}});
  }
}

io::CsvTable ForceHistoryPlot::csv_table() const {
  return force_history_table(history_);
}

}  // namespace telltale::gui
