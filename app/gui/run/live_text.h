// SPDX-License-Identifier: GPL-3.0-or-later
// One line of text that changes often (a run's step and forces), drawn without asking for a
// new layout. A QLabel's setText always calls updateGeometry: in the run dock that relaid the
// dock, then the main window, whose dock separators were repainted in a later event-loop turn,
// a whole window flush (an OpenGL composition on llvmpipe) per step shown. The size hint here
// comes from a template text given once; a longer text is elided at the right.
#pragma once
#include <QString>
#include <QWidget>

namespace telltale::app {

class LiveText : public QWidget {
  Q_OBJECT
 public:
  /// `widest`: the text the size hint is made for (e.g. "step 9999 / 9999").
  explicit LiveText(const QString& widest, QWidget* parent = nullptr);
  void set_text(const QString& text);
  QString text() const { return text_; }
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QString text_;
  QString widest_;
};

}  // namespace telltale::app
