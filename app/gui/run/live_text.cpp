// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/run/live_text.h"

#include <QFontMetrics>
#include <QPainter>
#include <QStyle>

namespace telltale::app {

LiveText::LiveText(const QString& widest, QWidget* parent) : QWidget(parent), widest_(widest) {
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
}

void LiveText::set_text(const QString& text) {
  if (text == text_) return;
  text_ = text;
  update();  // no updateGeometry: the size hint does not depend on the text
}

QSize LiveText::sizeHint() const {
  const QFontMetrics fm(font());
  return {fm.horizontalAdvance(widest_) + 4, fm.height() + 2};
}

QSize LiveText::minimumSizeHint() const {
  const QFontMetrics fm(font());
  return {fm.horizontalAdvance(QStringLiteral("0000000000")), fm.height() + 2};  // narrower: elided
}

void LiveText::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setPen(palette().color(isEnabled() ? QPalette::Active : QPalette::Disabled, QPalette::WindowText));
  const QRect r = contentsRect().adjusted(1, 0, -1, 0);
  p.drawText(r, Qt::AlignLeft | Qt::AlignVCenter, fontMetrics().elidedText(text_, Qt::ElideRight, r.width()));
}

}  // namespace telltale::app
