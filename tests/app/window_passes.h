// SPDX-License-Identifier: GPL-3.0-or-later
// The main window's repaint passes: each QEvent::UpdateRequest its top-level widget takes is
// one sync of its raster backing store (the dirty widgets painted, then one flush to the X
// server). The 3-D view is a native GL window apart (viz/vtk_view_widget.h): its frames are
// counted by its own frame_swapped, not here.
#pragma once
#include <QEvent>
#include <QObject>
#include <QPointer>
#include <QWidget>

namespace telltale::app::test {

class RepaintPasses : public QObject {
 public:
  explicit RepaintPasses(QWidget* top) : top_(top) { top->installEventFilter(this); }
  ~RepaintPasses() override {
    if (top_ != nullptr) top_->removeEventFilter(this);
  }
  RepaintPasses(const RepaintPasses&) = delete;
  RepaintPasses& operator=(const RepaintPasses&) = delete;
  int count() const { return passes_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (watched == top_ && event->type() == QEvent::UpdateRequest) ++passes_;
    return false;
  }

 private:
  QPointer<QWidget> top_;
  int passes_ = 0;
};

}  // namespace telltale::app::test
