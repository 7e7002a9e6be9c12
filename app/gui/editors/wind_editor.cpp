// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/editors/wind_editor.h"

#include <QChart>
#include <QChartView>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <exception>

#include "app/gui/document/document.h"
#include "app/gui/document/units.h"
#include "app/gui/editors/gradient_plot.h"
#include "app/gui/editors/property_editor.h"
#include "geometry/sail.h"

namespace telltale::gui {

ApparentProfile apparent_profile(const wind::WindSpec& spec, double top_m, int samples) {
  ApparentProfile out;
  std::unique_ptr<wind::OnsetFlow> flow;
  try {
    flow = wind::make_onset_flow(spec);
  } catch (const std::exception&) {
    return out;
  }
  constexpr double kLowest_m = 0.5;  // the power and log laws are singular at the water
  for (int k = 0; k < samples; ++k) {
    const double z = kLowest_m + (top_m - kLowest_m) * k / (samples - 1);
    const Vec3 v = flow->apparent_velocity_gff_mps(z);
    // wind.h: the wind blows along (cos, sin, 0) of its angle from the course (-X).
    out.z_m.push_back(z);
    out.awa_deg.push_back(std::atan2(v.y(), v.x()) * 180.0 / M_PI);
    out.aws_mps.push_back(v.norm());
  }
  return out;
}

namespace {

double rig_top_m(const io::Project& p) {
  double top = 5.0;
  for (const auto& s : p.analysis.sails) top = std::max(top, s.plan.head_point_gff_m().z());
  return top * 1.1;
}

}  // namespace

WindEditor::WindEditor(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setObjectName(QStringLiteral("editor.wind"));
  fields_ = new PropertyEditor(doc_);
  fields_->set_item({ItemRef::Kind::kWind});
  chart_ = new QChart;
  chart_->setTitle(tr("Apparent wind against height"));
  awa_ = new QLineSeries;
  awa_->setName(tr("Apparent wind angle"));
  aws_ = new QLineSeries;
  aws_->setName(tr("Apparent wind speed"));
  angle_axis_ = new QValueAxis;
  speed_axis_ = new QValueAxis;
  height_axis_ = new QValueAxis;
  height_axis_->setTitleText(tr("Height [m]"));
  chart_->addSeries(awa_);
  chart_->addSeries(aws_);
  chart_->addAxis(angle_axis_, Qt::AlignBottom);
  chart_->addAxis(speed_axis_, Qt::AlignTop);
  chart_->addAxis(height_axis_, Qt::AlignLeft);
  awa_->attachAxis(angle_axis_);
  awa_->attachAxis(height_axis_);
  aws_->attachAxis(speed_axis_);
  aws_->attachAxis(height_axis_);
  auto* view = new QChartView(chart_);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumHeight(260);
  gradient_ = new GradientPlot(doc_);
  gradient_message_ = new QLabel;
  gradient_message_->setObjectName(QStringLiteral("wind.gradient_message"));
  gradient_message_->setWordWrap(true);
  gradient_message_->setStyleSheet(QStringLiteral("color: #b00020"));
  connect(gradient_, &GradientPlot::message_changed, gradient_message_, &QLabel::setText);
  // An accepted edit, an undo or a redo: an older refusal no longer describes what is shown.
  connect(doc_->undo_stack(), &QUndoStack::indexChanged, gradient_message_, &QLabel::clear);
  auto* plots = new QHBoxLayout;
  plots->addWidget(gradient_, 1);
  plots->addWidget(view, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(fields_);
  layout->addLayout(plots, 1);
  layout->addWidget(gradient_message_);
  connect(doc_, &Document::project_changed, this, &WindEditor::refresh);
  refresh();
}

void WindEditor::refresh() {
  const double top = rig_top_m(doc_->project());
  profile_ = apparent_profile(doc_->project().analysis.wind, top);
  QList<QPointF> a, s;
  double a_lo = 1e9, a_hi = -1e9, s_hi = 0;
  for (size_t k = 0; k < profile_.z_m.size(); ++k) {
    const double shown = to_display(Quantity::kSpeed_mps, profile_.aws_mps[k]);
    a << QPointF(profile_.awa_deg[k], profile_.z_m[k]);
    s << QPointF(shown, profile_.z_m[k]);
    a_lo = std::min(a_lo, profile_.awa_deg[k]);
    a_hi = std::max(a_hi, profile_.awa_deg[k]);
    s_hi = std::max(s_hi, shown);
  }
  awa_->replace(a);
  aws_->replace(s);
  if (profile_.z_m.empty()) return;
  angle_axis_->setTitleText(tr("Apparent wind angle [deg]"));
  angle_axis_->setRange(std::floor(a_lo - 1.0), std::ceil(a_hi + 1.0));
  speed_axis_->setTitleText(tr("Apparent wind speed [%1]").arg(unit_label(Quantity::kSpeed_mps)));
  speed_axis_->setRange(0.0, std::ceil(s_hi * 1.1));
  height_axis_->setRange(0.0, top);
}

}  // namespace telltale::gui
