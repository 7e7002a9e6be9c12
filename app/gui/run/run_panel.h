// SPDX-License-Identifier: GPL-3.0-or-later
// The run strip: Run / Pause-Continue / Cancel / Apply trim & continue, a progress bar
// with the step and phase ("paused at step N"), the time slider over the kept steps
// ("follow" = show the newest step as it arrives) and where trims were applied.
#pragma once
#include <QWidget>

class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;

namespace telltale::app {

class LiveText;

class RunPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RunPanel(QWidget* parent = nullptr);

  void set_running(bool running, int max_steps);
  /// No run: another project was opened (buttons idle, no steps on the slider, no messages).
  void reset();
  /// Before any run, the progress bar says so and gives the step budget a run of the project
  /// would start with (coupling::step_budget): "not run (up to 120 steps)".
  void set_planned_steps(int steps);
  /// A new step arrived: progress to `step`, slider range to `frame_count` frames.
  void set_progress(int step, const QString& phase, int frame_count, const QString& forces);
  /// Paused: the pause button reads "Continue" and the phase "paused at step N".
  void set_paused(bool paused, int step = 0);
  /// Pause was asked for; the worker stops at the end of the step in progress.
  void set_pause_pending();
  /// "Apply trim & continue" is possible (running, paused, or a run ended with its runner kept).
  void set_can_continue(bool can);
  /// A trim was applied: the run goes on up to `max_steps` (progress keeps its value).
  void set_continued(int max_steps);
  /// Where trims were applied ("trim 1 after step 12 (frames 13-)"), empty for none.
  void set_trim_marks(const QString& text);
  void set_message(const QString& text);
  /// A notice that the steps' force lines do not overwrite (a refused trim): shown until the
  /// run goes on (continued, resumed, trimmed, a new run) or reset().
  void set_notice(const QString& text);
  QString notice_text() const;
  /// Index the slider shows; follow_latest() is true while it sits at the newest frame.
  int slider_index() const;
  bool follow_latest() const;
  void set_slider_index(int index);

  QPushButton* run_button() const { return run_; }
  QPushButton* cancel_button() const { return cancel_; }
  QPushButton* pause_button() const { return pause_; }
  QPushButton* apply_trim_button() const { return apply_trim_; }
  QString phase_text() const;
  QString trim_marks_text() const;
  /// The shown step's slider text ("step 12 / 40") and the latest step's forces.
  QString slider_text() const;
  QString forces_text() const;
  QSlider* slider() const { return slider_; }
  QProgressBar* progress() const { return progress_; }

 signals:
  void run_requested();
  void cancel_requested();
  /// The pause button was pressed: `pause` true = pause, false = continue.
  void pause_toggled(bool pause);
  void apply_trim_requested();
  /// A button was enabled or disabled or the pause button's text changed (the Run menu follows).
  void controls_changed();
  /// The user moved the time slider to frame `index`.
  void frame_selected(int index);

 private:
  QPushButton* run_;
  QPushButton* cancel_;
  QPushButton* pause_;
  QPushButton* apply_trim_;
  bool paused_ = false;
  bool has_run_ = false;  ///< a run started since the last reset()
  int planned_steps_ = 0;
  QString not_run_text() const;
  QProgressBar* progress_;
  QLabel* phase_;
  QSlider* slider_;
  LiveText* slider_label_;  ///< changes every step: no relayout (live_text.h)
  QCheckBox* follow_;
  QLabel* marks_;
  LiveText* forces_;  ///< the latest step's forces, every step
  QLabel* message_;
  QLabel* notice_;
};

}  // namespace telltale::app
