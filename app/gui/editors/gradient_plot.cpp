// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/editors/gradient_plot.h"

#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMouseEvent>
#include <QScatterSeries>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "app/gui/document/document.h"
#include "app/gui/editors/property_fields.h"
#include "geometry/sail.h"

namespace telltale::gui {

namespace {

constexpr int kSamples = 60;
constexpr double kGrab_px = 12.0;
/// Points nearer the reference height than this (relative) carry no information about
/// the parameter: every curve has f = 1 there.
constexpr double kNearReference = 0.05;

double top_height_m(const io::Project& p) {
  double top = 1.3 * p.analysis.wind.reference_height_m;  // the reference point always shows
  for (const auto& s : p.analysis.sails) top = std::max(top, 1.1 * s.plan.head_point_gff_m().z());
  if (p.analysis.wind.gradient.kind == wind::GradientKind::kTable)
    for (const auto& row : p.analysis.wind.gradient.table)
      top = std::max(top, 1.1 * row.first);  // every point shows
  return std::clamp(top, 1.0, 1000.0);
}

void sample(QLineSeries* series, const wind::WindGradient& g, double H, double top) {
  QList<QPointF> pts;
  for (int k = 0; k <= kSamples; ++k) {
    const double z = std::max(0.05, top * k / kSamples);
    pts << QPointF(g.factor(z, H), z);
  }
  series->replace(pts);
}

}  // namespace

GradientPlot::GradientPlot(Document* doc, QWidget* parent) : QChartView(parent), doc_(doc) {
  setObjectName(QStringLiteral("wind.gradient_plot"));
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(240);
  auto* c = new QChart;
  c->setTitle(tr("Wind gradient: drag the curve"));
  power_ = new QLineSeries;
  power_->setName(tr("Power law"));
  log_ = new QLineSeries;
  log_->setName(tr("Log law"));
  table_ = new QLineSeries;
  table_->setName(tr("Table"));
  points_ = new QScatterSeries;
  points_->setName(tr("Table points (drag)"));
  points_->setMarkerSize(10.0);
  factor_axis_ = new QValueAxis;
  factor_axis_->setTitleText(tr("Wind speed ratio V(z) / V_T"));
  height_axis_ = new QValueAxis;
  height_axis_->setTitleText(tr("Height [m]"));
  c->addAxis(factor_axis_, Qt::AlignBottom);
  c->addAxis(height_axis_, Qt::AlignLeft);
  for (QXYSeries* s : std::initializer_list<QXYSeries*>{power_, log_, table_, points_}) {
    c->addSeries(s);
    s->attachAxis(factor_axis_);
    s->attachAxis(height_axis_);
  }
  setChart(c);
  connect(doc_, &Document::project_changed, this, &GradientPlot::refresh);
  refresh();
}

void GradientPlot::refresh() {
  const wind::WindSpec& w = doc_->project().analysis.wind;
  const double H = w.reference_height_m, top = top_height_m(doc_->project());
  wind::WindGradient pw = w.gradient, lg = w.gradient;
  pw.kind = wind::GradientKind::kPowerLaw;
  lg.kind = wind::GradientKind::kLogLaw;
  sample(power_, pw, H, top);
  sample(log_, lg, H, top);
  QList<QPointF> table;
  if (w.gradient.kind == wind::GradientKind::kTable)
    for (const auto& [z, f] : w.gradient.table) table << QPointF(f, z);
  table_->replace(table);
  points_->replace(table);
  const auto active = w.gradient.kind;
  const auto style = [](QLineSeries* s, bool on, QColor colour) {
    s->setPen(QPen(colour, on ? 3.0 : 1.5, on ? Qt::SolidLine : Qt::DashLine));
  };
  style(power_, active == wind::GradientKind::kPowerLaw, QColor(30, 110, 200));
  style(log_, active == wind::GradientKind::kLogLaw, QColor(200, 90, 30));
  style(table_, true, QColor(40, 150, 70));
  power_->setName(tr("Power a = %1").arg(pw.power_exponent, 0, 'g', 3));
  log_->setName(tr("Log z0 = %1 m").arg(lg.roughness_z0_m, 0, 'g', 2));
  for (QXYSeries* s : std::initializer_list<QXYSeries*>{table_, points_})
    for (QLegendMarker* m : chart()->legend()->markers(s))
      m->setVisible(active == wind::GradientKind::kTable);
  if (dragging_) return;  // the axes stay put under the mouse
  double f_hi = 1.2;
  for (QLineSeries* s : {power_, log_, table_})
    for (const QPointF& p : s->points()) f_hi = std::max(f_hi, p.x());
  factor_axis_->setRange(0.0, std::min(10.0, std::ceil(f_hi * 11.0) / 10.0));
  height_axis_->setRange(0.0, top);
}

QPointF GradientPlot::to_value(const QPointF& viewport) const {
  return chart()->mapToValue(chart()->mapFromScene(mapToScene(viewport.toPoint())), power_);
}

QPointF GradientPlot::to_viewport(const QPointF& value) const {
  return mapFromScene(chart()->mapToScene(chart()->mapToPosition(value, power_)));
}

double GradientPlot::pixels_per_factor() const {
  return chart()->plotArea().width() / (factor_axis_->max() - factor_axis_->min());
}

std::optional<QPointF> GradientPlot::curve_point(double z_m) const {
  const wind::WindSpec& w = doc_->project().analysis.wind;
  if (w.gradient.kind == wind::GradientKind::kUniform) return std::nullopt;
  if (w.gradient.kind == wind::GradientKind::kTable) {
    if (w.gradient.table.empty()) return std::nullopt;
    const auto near = std::min_element(
        w.gradient.table.begin(), w.gradient.table.end(),
        [z_m](auto& a, auto& b) { return std::abs(a.first - z_m) < std::abs(b.first - z_m); });
    return to_viewport({near->second, near->first});
  }
  return to_viewport({w.gradient.factor(z_m, w.reference_height_m), z_m});
}

void GradientPlot::mousePressEvent(QMouseEvent* e) {
  const wind::WindSpec& w = doc_->project().analysis.wind;
  const QPointF at = e->position();
  dragging_ = false;
  drag_point_ = -1;
  if (w.gradient.kind == wind::GradientKind::kTable) {
    double best = kGrab_px;
    for (size_t k = 0; k < w.gradient.table.size(); ++k) {
      const QPointF p = to_viewport({w.gradient.table[k].second, w.gradient.table[k].first});
      const double d = std::hypot(p.x() - at.x(), p.y() - at.y());
      if (d < best) best = d, drag_point_ = static_cast<int>(k), dragging_ = true;
    }
  } else if (w.gradient.kind != wind::GradientKind::kUniform) {
    const auto p = curve_point(to_value(at).y());
    dragging_ = p && std::abs(p->x() - at.x()) < kGrab_px;
  }
  if (!dragging_ && w.gradient.kind == wind::GradientKind::kUniform) {
    message_ = tr("A uniform gradient has no curve to drag: choose power law, log law or table.");
    emit message_changed(message_);
  }
}

void GradientPlot::mouseMoveEvent(QMouseEvent* e) {
  if (dragging_) drag_to(e->position());
}

void GradientPlot::mouseReleaseEvent(QMouseEvent* e) {
  if (!dragging_) return;
  drag_to(e->position());
  dragging_ = false;
  doc_->end_merge();
  refresh();
}

void GradientPlot::drag_to(const QPointF& viewport) {
  const wind::WindSpec& w = doc_->project().analysis.wind;
  const QPointF v = to_value(viewport);
  const double f = std::max(1e-3, v.x()), z = std::max(1e-3, v.y()), H = w.reference_height_m;
  Document::Mutator change;
  QString field;
  if (drag_point_ >= 0) {
    const size_t k = static_cast<size_t>(drag_point_);
    field = QStringLiteral("gradient.table[%1]").arg(drag_point_);
    change = [k, z, f](io::Project& p) { p.analysis.wind.gradient.table[k] = {z, f}; };
  } else {
    if (std::abs(std::log(z / H)) < kNearReference) return;  // f = 1 at H for every parameter
    if (w.gradient.kind == wind::GradientKind::kPowerLaw) {
      const double a = std::log(f) / std::log(z / H);
      field = QStringLiteral("gradient.power_exponent");
      change = [a](io::Project& p) { p.analysis.wind.gradient.power_exponent = a; };
    } else {
      if (std::abs(1.0 - f) < 1e-3) return;
      const double z0 = std::exp((std::log(z) - f * std::log(H)) / (1.0 - f));
      field = QStringLiteral("gradient.roughness_z0_m");
      change = [z0](io::Project& p) { p.analysis.wind.gradient.roughness_z0_m = z0; };
    }
  }
  QString error;
  const bool ok = doc_->edit(tr("Drag wind gradient"), change, QStringLiteral("drag:wind.") + field, &error);
  message_ = ok ? QString() : refusal_message(doc_->project(), error);
  emit message_changed(message_);
}

}  // namespace telltale::gui
