// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/first_frame_capture.h"

#include <QCoreApplication>
#include <QImage>
#include <cstdio>

#include "viz/vtk_view_widget.h"

namespace telltale::app {

FirstFrameCapture::FirstFrameCapture(viz::VtkViewWidget* view, QString png_path, bool quit_after,
                                     int timeout_ms, QObject* parent)
    : QObject(parent), view_(view), path_(std::move(png_path)), quit_after_(quit_after) {
  connect(view_, &viz::VtkViewWidget::frame_rendered, this, &FirstFrameCapture::on_frame);
  watchdog_.setSingleShot(true);
  connect(&watchdog_, &QTimer::timeout, this, [this] {
    std::fprintf(stderr, "telltale: no frame painted within the watchdog time (%s)\n",
                 qPrintable(view_->gl_problem().isEmpty() ? QStringLiteral("no GL error reported")
                                                          : view_->gl_problem()));
    QCoreApplication::exit(2);
  });
  watchdog_.start(timeout_ms);
}

void FirstFrameCapture::on_frame() {
  if (done_) return;
  done_ = true;
  watchdog_.stop();
  // Leave paintGL first: grabbing re-enters the paint path.
  QMetaObject::invokeMethod(this, &FirstFrameCapture::capture, Qt::QueuedConnection);
}

void FirstFrameCapture::capture() {
  const QImage frame = view_->grabFramebuffer();
  const bool saved = !path_.isEmpty() && frame.save(path_, "PNG");
  if (!path_.isEmpty()) {
    std::fprintf(saved ? stdout : stderr, "telltale: %s first frame (%dx%d) to %s\n",
                 saved ? "saved" : "could not save", frame.width(), frame.height(), qPrintable(path_));
  }
  if (quit_after_) QCoreApplication::exit(saved || path_.isEmpty() ? 0 : 1);
}

}  // namespace telltale::app
