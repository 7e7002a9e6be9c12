// SPDX-License-Identifier: GPL-3.0-or-later
// The run strip: Run / Cancel, a progress bar with the step and phase, and the time
// slider over the kept steps ("follow" = show the newest step as it arrives).
#pragma once
#include <QWidget>

class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;

namespace telltale::app {

class RunPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RunPanel(QWidget* parent = nullptr);

  void set_running(bool running, int max_steps);
  /// A new step arrived: progress to `step`, slider range to `frame_count` frames.
  void set_progress(int step, const QString& phase, int frame_count, const QString& forces);
  void set_message(const QString& text);
  /// Index the slider shows; follow_latest() is true while it sits at the newest frame.
  int slider_index() const;
  bool follow_latest() const;
  void set_slider_index(int index);

  QPushButton* run_button() const { return run_; }
  QPushButton* cancel_button() const { return cancel_; }
  QSlider* slider() const { return slider_; }
  QProgressBar* progress() const { return progress_; }

 signals:
  void run_requested();
  void cancel_requested();
  /// The user moved the time slider to frame `index`.
  void frame_selected(int index);

 private:
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* phase_;
  QSlider* slider_;
  QLabel* slider_label_;
  QCheckBox* follow_;
  QLabel* message_;
};

}  // namespace telltale::app
