// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/editors/fibre_canvas.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <exception>

#include "app/gui/document/document.h"
#include "app/gui/editors/property_fields.h"

namespace telltale::gui {

namespace {

constexpr double kMargin_px = 26.0;
constexpr double kLegend_px = 92.0;  // right-hand strip for the colour legend
constexpr double kGrab_px = 10.0;
constexpr double kCaption_px = 46.0;  // below the plan: two lines of caption
constexpr int kOutlineSamples = 24;
// A straight (u, v) segment is a curve on the plan: one chord every 0.1 in (u, v) follows
// it to well under a pixel, and a string fibre's 16 short segments need none.
constexpr double kSubdivision_uv = 0.1;

const coupling::SailCase* sail_of(const io::Project& p, int k) {
  const auto& s = p.analysis.sails;
  return k >= 0 && k < static_cast<int>(s.size()) ? &s[static_cast<size_t>(k)] : nullptr;
}

/// The middle fibre of a string fan: its ends o, e and the unit-free sideways vector the
/// bow scales (layouts.cpp: control = mid + 2 bow side, so B(1/2) = mid + bow side).
struct BowFrame {
  Vec2 mid, side;
};
std::optional<BowFrame> bow_frame(const coupling::FibreLayout& l) {
  if (l.kind != coupling::FibreLayoutKind::kString || l.count < 1) return std::nullopt;
  coupling::FibreLayout straight = l;
  straight.bow = 0.0;
  const auto fibres = expand_layout(straight);
  const auto& f = fibres[fibres.size() / 2].points_uv;
  const Vec2 o = f.front(), e = f.back(), d = e - o;
  Vec2 side(-d.y(), d.x());
  if (side.dot(Vec2(0.5, 0.5) - 0.5 * (o + e)) < 0.0) side = -side;
  return BowFrame{0.5 * (o + e), side};
}

structure::SailCorner nearest_corner(const Vec2& q) {
  using C = structure::SailCorner;
  C best = C::kTack;
  for (C c : {C::kTack, C::kClew, C::kHead})
    if ((structure::corner_uv(c) - q).norm() < (structure::corner_uv(best) - q).norm()) best = c;
  return best;
}

}  // namespace

FibreCanvas::FibreCanvas(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setObjectName(QStringLiteral("fibre.canvas"));
  view_.margin_px = kMargin_px;  // until the first fit
  setMinimumSize(300, 260);
  connect(doc_, &Document::project_changed, this, qOverload<>(&QWidget::update));
}

void FibreCanvas::set_sail(int sail) {
  sail_ = sail;
  update();
}

void FibreCanvas::set_selected_layout(int layout) {
  selected_ = layout;
  update();
}

std::vector<FibreCanvas::Handle> FibreCanvas::handles() const {
  std::vector<Handle> out;
  const coupling::SailCase* s = sail_of(doc_->project(), sail_);
  if (s == nullptr) return out;
  if (selected_ >= 0 && selected_ < static_cast<int>(s->fibre_layouts.size())) {
    const auto& l = s->fibre_layouts[static_cast<size_t>(selected_)];
    if (const auto b = bow_frame(l))
      out.push_back({HandleKind::kBow, selected_, -1, b->mid + l.bow * b->side});
    if (l.kind == coupling::FibreLayoutKind::kRadial || l.kind == coupling::FibreLayoutKind::kString)
      out.push_back({HandleKind::kCorner, selected_, -1, structure::corner_uv(l.corner)});
  }
  const auto& free = s->membrane.fibres;
  for (size_t f = 0; f < free.size(); ++f)
    for (size_t p = 0; p < free[f].points_uv.size(); ++p)
      out.push_back({HandleKind::kFreePoint, static_cast<int>(f), static_cast<int>(p), free[f].points_uv[p]});
  return out;
}

std::pair<double, double> FibreCanvas::strength_range() const {
  double lo = 1e300, hi = -1e300;
  if (const coupling::SailCase* s = sail_of(doc_->project(), sail_)) {
    for (const auto& l : s->fibre_layouts)
      lo = std::min(lo, l.strength_N_each), hi = std::max(hi, l.strength_N_each);
    for (const auto& f : s->membrane.fibres) lo = std::min(lo, f.strength_N), hi = std::max(hi, f.strength_N);
  }
  if (lo > hi) return {0.0, 1.0};
  if (hi - lo < 1e-9 * std::max(1.0, hi)) return {lo, lo};  // one strength: one colour
  return {lo, hi};
}

FibreCanvas::View FibreCanvas::fit_view(const Planform& plan) const {
  double x_lo = 1e300, x_hi = -1e300, z_lo = 1e300, z_hi = -1e300;
  for (int k = 0; k <= kOutlineSamples; ++k) {
    const double t = static_cast<double>(k) / kOutlineSamples;
    for (const Vec2& uv : {Vec2(0, t), Vec2(1, t), Vec2(t, 0), Vec2(t, 1)}) {
      const QPointF p = plan.xz(uv);
      x_lo = std::min(x_lo, p.x()), x_hi = std::max(x_hi, p.x());
      z_lo = std::min(z_lo, p.y()), z_hi = std::max(z_hi, p.y());
    }
  }
  return SideView::fit(x_lo, x_hi, z_lo, z_hi, width() - kLegend_px - 2 * kMargin_px,
                       height() - kMargin_px - kCaption_px, kMargin_px);
}

QPointF FibreCanvas::to_widget(const QPointF& xz) const {
  return view_.to_widget(xz.x(), xz.y());
}

QPointF FibreCanvas::to_world(const QPointF& p) const {
  return view_.to_world(p);
}

std::optional<QPointF> FibreCanvas::widget_position(const Vec2& uv) const {
  const coupling::SailCase* s = sail_of(doc_->project(), sail_);
  const auto plan = s != nullptr ? Planform::of(s->plan) : std::nullopt;
  if (!plan) return std::nullopt;
  auto* self = const_cast<FibreCanvas*>(this);
  self->view_ = frozen_ ? *frozen_ : fit_view(*plan);
  return to_widget(plan->xz(uv));
}

void FibreCanvas::paintEvent(QPaintEvent*) {
  QPainter g(this);
  g.setRenderHint(QPainter::Antialiasing);
  g.fillRect(rect(), QColor(250, 250, 246));
  const coupling::SailCase* s = sail_of(doc_->project(), sail_);
  const auto plan = s != nullptr ? Planform::of(s->plan) : std::nullopt;
  if (!plan) {
    g.drawText(rect(), Qt::AlignCenter, tr("The sail plan is not valid: no flat plan to draw."));
    return;
  }
  view_ = frozen_ ? *frozen_ : fit_view(*plan);
  const auto at = [&](const Vec2& uv) { return to_widget(plan->xz(uv)); };
  QPainterPath outline;
  outline.moveTo(at({0, 0}));
  for (int i = 1; i <= kOutlineSamples; ++i)
    outline.lineTo(at({static_cast<double>(i) / kOutlineSamples, 0}));
  for (int i = 1; i <= kOutlineSamples; ++i)
    outline.lineTo(at({1, static_cast<double>(i) / kOutlineSamples}));
  for (int i = kOutlineSamples - 1; i >= 0; --i)
    outline.lineTo(at({static_cast<double>(i) / kOutlineSamples, 1}));
  for (int i = kOutlineSamples - 1; i >= 0; --i)
    outline.lineTo(at({0, static_cast<double>(i) / kOutlineSamples}));
  g.setPen(QPen(QColor(40, 40, 60), 1.5));
  g.setBrush(Qt::white);
  g.drawPath(outline);

  // Plain names, not a structured binding: the lambda below captures them (clang 14, which
  // clang-tidy uses, refuses to capture a structured binding).
  const std::pair<double, double> range = strength_range();
  const double lo = range.first, hi = range.second;
  const auto draw_fibre = [&](const structure::Fibre& f, double width) {
    if (f.points_uv.size() < 2) return;
    QPainterPath path;
    path.moveTo(at(f.points_uv.front()));
    for (size_t k = 1; k < f.points_uv.size(); ++k) {
      const Vec2 a = f.points_uv[k - 1], b = f.points_uv[k];
      const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kSubdivision_uv)));
      for (int i = 1; i <= pieces; ++i) path.lineTo(at(a + (b - a) * (static_cast<double>(i) / pieces)));
    }
    g.setPen(QPen(strength_colour(hi > lo ? (f.strength_N - lo) / (hi - lo) : 0.5), width));
    g.setBrush(Qt::NoBrush);
    g.drawPath(path);
  };
  for (size_t l = 0; l < s->fibre_layouts.size(); ++l)
    for (const auto& f : expand_layout(s->fibre_layouts[l]))
      draw_fibre(f, static_cast<int>(l) == selected_ ? 2.2 : 1.2);
  for (const auto& f : s->membrane.fibres) draw_fibre(f, 2.6);

  for (const Handle& h : handles()) {
    const QPointF p = at(h.uv);
    const bool active = drag_ && drag_->kind == h.kind && drag_->index == h.index && drag_->point == h.point;
    g.setPen(QPen(Qt::white, 1.0));
    g.setBrush(active ? QColor(230, 90, 30) : QColor(30, 110, 200));
    if (h.kind == HandleKind::kBow) {
      g.drawPolygon(
          QPolygonF({p + QPointF(0, -7), p + QPointF(7, 0), p + QPointF(0, 7), p + QPointF(-7, 0)}));
    } else if (h.kind == HandleKind::kCorner) {
      g.drawRect(QRectF(p - QPointF(6, 6), QSizeF(12, 12)));
    } else {
      g.drawEllipse(p, 5.0, 5.0);
    }
  }
  draw_legend(g, lo, hi);
  g.setPen(QColor(60, 60, 60));
  g.drawText(QRectF(8, height() - kCaption_px + 6, width() - 16, kCaption_px - 10),
             Qt::TextWordWrap | Qt::AlignBottom,
             tr("Flat plan, x aft → (1 m = %1 px). Drag: bow ◆, fan corner ■, free-fibre points ●.")
                 .arg(view_.scale, 0, 'f', 1));
  if (!message_.isEmpty()) {
    g.setPen(QColor(176, 0, 32));
    g.drawText(QRectF(8, 4, width() - kLegend_px - 16, 40), Qt::TextWordWrap, message_);
  }
}

void FibreCanvas::draw_legend(QPainter& g, double lo, double hi) const {
  const QRectF bar(width() - kLegend_px + 12, kMargin_px + 22, 14,
                   std::max(40.0, height() - 3.5 * kMargin_px - 22));
  QLinearGradient grad(bar.bottomLeft(), bar.topLeft());
  for (int k = 0; k <= 8; ++k) grad.setColorAt(k / 8.0, strength_colour(hi > lo ? k / 8.0 : 0.5));
  g.setPen(QPen(QColor(60, 60, 60), 1.0));
  g.setBrush(grad);
  g.drawRect(bar);
  g.drawText(QPointF(width() - kLegend_px + 4, kMargin_px + 8), tr("AE [N]"));
  const int ticks = hi > lo ? 4 : 0;
  for (int k = 0; k <= ticks; ++k) {
    const double t = ticks > 0 ? static_cast<double>(k) / ticks : 0.5;
    const double y = bar.bottom() - t * bar.height();
    g.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 4, y));
    g.drawText(QPointF(bar.right() + 7, y + 4), QString::number(lo + t * (hi - lo), 'g', 3));
  }
}

void FibreCanvas::mousePressEvent(QMouseEvent* e) {
  drag_.reset();
  double best = kGrab_px;
  for (const Handle& h : handles()) {
    const auto p = widget_position(h.uv);
    if (!p) continue;
    const double d = std::hypot(p->x() - e->position().x(), p->y() - e->position().y());
    if (d < best) best = d, drag_ = h;
  }
  if (drag_) frozen_ = view_;
  update();
}

void FibreCanvas::mouseMoveEvent(QMouseEvent* e) {
  if (drag_) drag_to(e->position());
}

void FibreCanvas::mouseReleaseEvent(QMouseEvent* e) {
  if (!drag_) return;
  drag_to(e->position());
  drag_.reset();
  frozen_.reset();
  doc_->end_merge();
  update();
}

void FibreCanvas::drag_to(const QPointF& p) {
  const coupling::SailCase* s = sail_of(doc_->project(), sail_);
  const auto plan = s != nullptr ? Planform::of(s->plan) : std::nullopt;
  if (!plan || !drag_) return;
  const Vec2 q = plan->uv(to_world(p));
  const Handle h = *drag_;
  const size_t k = static_cast<size_t>(sail_), i = static_cast<size_t>(h.index);
  const QString sail = QStringLiteral("sails[%1].").arg(sail_);
  QString key, text;
  Document::Mutator change;
  switch (h.kind) {
    case HandleKind::kBow: {
      const auto b = bow_frame(s->fibre_layouts[i]);
      if (!b) return;
      // The handle B(1/2) = mid + bow side runs along a line in (u, v), a gentle curve on
      // the plan: put it where that curve passes nearest the mouse on screen (Gauss-Newton
      // on the plan map, started from the projection in (u, v)).
      const QPointF target = to_world(p);
      double bow = (q - b->mid).dot(b->side) / b->side.squaredNorm();
      for (int it = 0; it < 6; ++it) {
        constexpr double e = 1e-4;
        const QPointF at = plan->xz(b->mid + bow * b->side), ahead = plan->xz(b->mid + (bow + e) * b->side);
        const QPointF t = (ahead - at) / e, r = target - at;
        const double tt = QPointF::dotProduct(t, t);
        if (tt <= 0.0) break;
        bow += QPointF::dotProduct(r, t) / tt;
      }
      key = sail + QStringLiteral("fibre_layouts[%1].bow").arg(h.index);
      text = tr("Drag string bow");
      change = [k, i, bow](io::Project& pr) { pr.analysis.sails[k].fibre_layouts[i].bow = bow; };
      break;
    }
    case HandleKind::kCorner: {
      const structure::SailCorner c = nearest_corner(q);
      key = sail + QStringLiteral("fibre_layouts[%1].corner").arg(h.index);
      text = tr("Drag fan corner");
      change = [k, i, c](io::Project& pr) { pr.analysis.sails[k].fibre_layouts[i].corner = c; };
      drag_->uv = structure::corner_uv(c);
      break;
    }
    case HandleKind::kFreePoint: {
      const size_t pt = static_cast<size_t>(h.point);
      key = sail + QStringLiteral("membrane.fibres[%1].points_uv[%2]").arg(h.index).arg(h.point);
      text = tr("Drag fibre point");
      change = [k, i, pt, q](io::Project& pr) { pr.analysis.sails[k].membrane.fibres[i].points_uv[pt] = q; };
      break;
    }
  }
  QString error;
  const bool ok = doc_->edit(text, change, QStringLiteral("drag:") + key, &error);
  message_ = ok ? QString() : refusal_message(doc_->project(), error);
  update();
}

}  // namespace telltale::gui
