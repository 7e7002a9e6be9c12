// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/editors/sail_plan_editor.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <exception>

#include "app/gui/document/document.h"
#include "app/gui/editors/property_fields.h"
#include "geometry/sail.h"

namespace telltale::gui {

namespace {

constexpr double kMargin_px = 30.0;
constexpr double kGrab_px = 10.0;  // how near the mouse must be to pick a handle
constexpr int kOutlineSamples = 24;

/// The planform: the plan with no sheeting and no twist, upright. Its chords run along
/// +X and the camber goes to Y only, so (x, z) of the surface is the sail's side view.
std::optional<geometry::MouldSurface> flat_mould(const geometry::SailPlan& plan) {
  geometry::SailPlan flat = plan;
  flat.sheeting_angle_deg = 0.0;
  for (auto& st : flat.stations) st.twist_deg = 0.0;
  try {
    return geometry::MouldSurface(flat);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

Vec3 handle_point(const geometry::MouldSurface& m, SailPlanEditor::Handle h) {
  using H = SailPlanEditor::Handle;
  switch (h) {
    case H::kTack:
      return m.point(0, 0);
    case H::kHead:
      return m.point(0, 1);
    case H::kClew:
      return m.point(1, 0);
    case H::kHeadLeech:
      return m.point(1, 1);
    case H::kRoach:
      return m.point(1, 0.5);  // the roach offset peaks at mid-leech (4 v (1-v), sin(pi v))
  }
  return m.point(0, 0);
}

constexpr SailPlanEditor::Handle kHandles[] = {
    SailPlanEditor::Handle::kTack, SailPlanEditor::Handle::kHead, SailPlanEditor::Handle::kClew,
    SailPlanEditor::Handle::kHeadLeech, SailPlanEditor::Handle::kRoach};

const char* handle_name(SailPlanEditor::Handle h) {
  switch (h) {
    case SailPlanEditor::Handle::kTack:
      return "tack";
    case SailPlanEditor::Handle::kHead:
      return "head";
    case SailPlanEditor::Handle::kClew:
      return "clew";
    case SailPlanEditor::Handle::kHeadLeech:
      return "head_chord";
    case SailPlanEditor::Handle::kRoach:
      return "roach";
  }
  return "";
}

/// Moves one handle of `plan` to world point q (Y ignored).
void move_handle(geometry::SailPlan& plan, SailPlanEditor::Handle h, const Vec3& q,
                 const geometry::MouldSurface& m) {
  using H = SailPlanEditor::Handle;
  switch (h) {
    case H::kTack: {
      const Vec3 shift(q.x() - plan.tack_gff_m.x(), 0.0, q.z() - plan.tack_gff_m.z());
      plan.tack_gff_m += shift;  // the head stays: the luff tilts and stretches
      break;
    }
    case H::kHead:
      if (plan.luff_input == geometry::LuffInput::kHeadPoint) {
        plan.head_gff_m.x() = q.x();
        plan.head_gff_m.z() = q.z();
      } else {
        const double dx = q.x() - plan.tack_gff_m.x(), dz = q.z() - plan.tack_gff_m.z();
        plan.luff_length_m = std::hypot(dx, dz);
        plan.luff_rake_deg = std::atan2(dx, dz) * 180.0 / M_PI;
      }
      break;
    case H::kClew:
      plan.foot_chord_m = q.x() - m.point(0, 0).x();
      break;
    case H::kHeadLeech:
      plan.head_chord_m = q.x() - m.point(0, 1).x();
      break;
    case H::kRoach: {
      // Signed distance from the straight clew-to-head-leech line, + aft (sail.h roach_m).
      const Vec3 c = m.point(1, 0), hl = m.point(1, 1);
      const double lx = hl.x() - c.x(), lz = hl.z() - c.z(), len = std::hypot(lx, lz);
      if (len > 0) plan.roach_m = ((q.x() - c.x()) * lz - (q.z() - c.z()) * lx) / len;
      break;
    }
  }
}

}  // namespace

SailPlanEditor::SailPlanEditor(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setObjectName(QStringLiteral("editor.sail_plan"));
  view_.margin_px = kMargin_px;  // until the first fit
  setMouseTracking(false);
  setMinimumSize(240, 240);
  connect(doc_, &Document::project_changed, this, qOverload<>(&QWidget::update));
}

SailPlanEditor::View SailPlanEditor::fit_view() const {
  double x_lo = 0, x_hi = 1, z_hi = 1;
  for (const auto& s : doc_->project().analysis.sails) {
    const auto m = flat_mould(s.plan);
    if (!m) continue;
    for (int k = 0; k <= kOutlineSamples; ++k) {
      const double t = static_cast<double>(k) / kOutlineSamples;
      for (const Vec3& p : {m->point(0, t), m->point(1, t), m->point(t, 0), m->point(t, 1)}) {
        x_lo = std::min(x_lo, p.x());
        x_hi = std::max(x_hi, p.x());
        z_hi = std::max(z_hi, p.z());
      }
    }
  }
  const double pad = 0.08 * std::max(x_hi - x_lo, z_hi);
  x_lo -= pad;
  x_hi += pad;
  z_hi += pad;
  const double z_lo = -pad;  // show the water below Z = 0
  return SideView::fit(x_lo, x_hi, z_lo, z_hi, width() - 2 * kMargin_px, height() - 2 * kMargin_px,
                       kMargin_px);
}

QPointF SailPlanEditor::to_widget(double x_m, double z_m) const {
  return view_.to_widget(x_m, z_m);
}

Vec3 SailPlanEditor::to_world(const QPointF& p) const {
  const QPointF xz = view_.to_world(p);
  return {xz.x(), 0.0, xz.y()};
}

std::optional<QPointF> SailPlanEditor::handle_position(int sail, Handle h) const {
  const auto& sails = doc_->project().analysis.sails;
  if (sail < 0 || sail >= static_cast<int>(sails.size())) return std::nullopt;
  const auto m = flat_mould(sails[static_cast<size_t>(sail)].plan);
  if (!m) return std::nullopt;
  const Vec3 p = handle_point(*m, h);
  return to_widget(p.x(), p.z());
}

void SailPlanEditor::paintEvent(QPaintEvent*) {
  view_ = frozen_ ? *frozen_ : fit_view();
  QPainter g(this);
  g.setRenderHint(QPainter::Antialiasing);
  g.fillRect(rect(), QColor(250, 250, 246));
  const QPointF w0 = to_widget(view_.x0_m, 0.0);
  g.fillRect(QRectF(0, w0.y(), width(), height() - w0.y()), QColor(205, 225, 240));  // water below Z = 0
  g.setPen(QPen(QColor(90, 120, 150), 1.0));
  g.drawLine(QPointF(0, w0.y()), QPointF(width(), w0.y()));
  const auto& sails = doc_->project().analysis.sails;
  for (size_t k = 0; k < sails.size(); ++k) {
    const auto m = flat_mould(sails[k].plan);
    if (!m) continue;
    QPainterPath outline;
    const auto at = [&](double u, double v) {
      const Vec3 p = m->point(u, v);
      return to_widget(p.x(), p.z());
    };
    outline.moveTo(at(0, 0));
    for (int i = 1; i <= kOutlineSamples; ++i)
      outline.lineTo(at(static_cast<double>(i) / kOutlineSamples, 0));
    for (int i = 1; i <= kOutlineSamples; ++i)
      outline.lineTo(at(1, static_cast<double>(i) / kOutlineSamples));
    for (int i = kOutlineSamples - 1; i >= 0; --i)
      outline.lineTo(at(static_cast<double>(i) / kOutlineSamples, 1));
    for (int i = kOutlineSamples - 1; i >= 0; --i)
      outline.lineTo(at(0, static_cast<double>(i) / kOutlineSamples));
    g.setPen(QPen(QColor(40, 40, 60), 1.5));
    g.setBrush(QColor(255, 255, 255, 220));
    g.drawPath(outline);
    g.setPen(QPen(QColor(150, 150, 170), 0.8, Qt::DashLine));  // stripes at 1/4, 1/2, 3/4
    for (double v : {0.25, 0.5, 0.75}) g.drawLine(at(0, v), at(1, v));
    g.setPen(QColor(40, 40, 60));
    g.drawText(at(0.35, 0.3), QString::fromStdString(sails[k].plan.name));
    for (Handle h : kHandles) {
      const Vec3 p = handle_point(*m, h);
      const bool active = drag_sail_ == static_cast<int>(k) && drag_handle_ == h;
      g.setBrush(active ? QColor(230, 90, 30) : QColor(30, 110, 200));
      g.setPen(Qt::NoPen);
      g.drawEllipse(to_widget(p.x(), p.z()), 5.0, 5.0);
    }
  }
  g.setPen(QColor(60, 60, 60));
  g.drawText(QRectF(8, height() - 44, width() - 16, 38), Qt::TextWordWrap | Qt::AlignBottom,
             tr("Side view, X aft → (1 m = %1 px). Drag tack, head, clew, head of leech, roach.")
                 .arg(view_.scale, 0, 'f', 1));
  if (!message_.isEmpty()) {
    g.setPen(QColor(176, 0, 32));
    g.drawText(QRectF(8, 4, width() - 16, 40), Qt::TextWordWrap, message_);
  }
}

void SailPlanEditor::mousePressEvent(QMouseEvent* e) {
  view_ = fit_view();
  drag_sail_ = -1;
  double best = kGrab_px;
  const int n = static_cast<int>(doc_->project().analysis.sails.size());
  for (int k = 0; k < n; ++k) {
    for (Handle h : kHandles) {
      const auto p = handle_position(k, h);
      if (!p) continue;
      const double d = std::hypot(p->x() - e->position().x(), p->y() - e->position().y());
      if (d < best) {
        best = d;
        drag_sail_ = k;
        drag_handle_ = h;
      }
    }
  }
  if (drag_sail_ >= 0) frozen_ = view_;
  update();
}

void SailPlanEditor::mouseMoveEvent(QMouseEvent* e) {
  if (drag_sail_ >= 0) drag_to(e->position());
}

void SailPlanEditor::mouseReleaseEvent(QMouseEvent* e) {
  if (drag_sail_ < 0) return;
  drag_to(e->position());
  drag_sail_ = -1;
  frozen_.reset();
  doc_->end_merge();
  update();
}

void SailPlanEditor::drag_to(const QPointF& p) {
  const int k = drag_sail_;
  const Handle h = drag_handle_;
  const auto m = flat_mould(doc_->project().analysis.sails[static_cast<size_t>(k)].plan);
  if (!m) return;
  const Vec3 q = to_world(p);
  const QString key = QStringLiteral("drag:sails[%1].%2").arg(k).arg(QString::fromLatin1(handle_name(h)));
  QString error;
  const bool ok = doc_->edit(
      tr("Drag %1").arg(QString::fromLatin1(handle_name(h))),
      [&](io::Project& pr) { move_handle(pr.analysis.sails[static_cast<size_t>(k)].plan, h, q, *m); }, key,
      &error);
  message_ = ok ? QString() : refusal_message(doc_->project(), error);
  update();
}

}  // namespace telltale::gui
