// SPDX-License-Identifier: GPL-3.0-or-later
// The smoke-test harness behind `telltale --screenshot PATH [--quit-after-first-frame]`:
// waits for the 3-D view's first painted frame, saves it as PNG, optionally quits.
#pragma once
#include <QObject>
#include <QString>
#include <QTimer>

namespace telltale::viz {
class VtkViewWidget;
}

namespace telltale::app {

class FirstFrameCapture : public QObject {
  Q_OBJECT
 public:
  /// A watchdog quits with exit code 2 if no frame arrives in `timeout_ms`, so a broken
  /// GL set-up fails instead of hanging.
  FirstFrameCapture(viz::VtkViewWidget* view, QString png_path, bool quit_after, int timeout_ms,
                    QObject* parent = nullptr);

 private:
  void on_frame();
  void capture();

  viz::VtkViewWidget* view_;
  QString path_;
  bool quit_after_;
  bool done_ = false;
  QTimer watchdog_;
};

}  // namespace telltale::app
