// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/run/run_panel.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>

#include "app/gui/run/live_text.h"

namespace telltale::app {

RunPanel::RunPanel(QWidget* parent)
    : QWidget(parent),
      run_(new QPushButton(tr("&Run"))),
      cancel_(new QPushButton(tr("&Cancel"))),
      pause_(new QPushButton(tr("&Pause"))),
      apply_trim_(new QPushButton(tr("&Apply trim && continue"))),
      progress_(new QProgressBar),
      phase_(new QLabel(tr("idle"))),
      slider_(new QSlider(Qt::Horizontal)),
      slider_label_(new LiveText(tr("step 9999 / 9999"))),
      follow_(new QCheckBox(tr("Follow latest"))),
      marks_(new QLabel),
      forces_(new LiveText(tr("thrust 9999.9 N, side force 9999.9 N, heeling moment 99999 N m"))),
      message_(new QLabel),
      notice_(new QLabel) {
  setObjectName(QStringLiteral("run.panel"));
  slider_label_->set_text(tr("no steps"));
  slider_label_->setObjectName(QStringLiteral("run.slider_text"));
  forces_->setObjectName(QStringLiteral("run.forces"));
  progress_->setFormat(not_run_text());  // "step %v / %m" from the first run on
  progress_->setRange(0, 1);
  progress_->setValue(0);
  cancel_->setEnabled(false);
  pause_->setEnabled(false);
  pause_->setObjectName(QStringLiteral("run.pause"));
  apply_trim_->setEnabled(false);
  apply_trim_->setObjectName(QStringLiteral("run.apply_trim"));
  apply_trim_->setToolTip(
      tr("Applies the trim editor's sheeting, twist, camber, heel, leeway and the wind to the "
         "current state and continues the run (paper Figure 6, \"more cases\")."));
  slider_->setEnabled(false);
  slider_->setRange(0, 0);
  follow_->setChecked(true);
  message_->setWordWrap(true);
  notice_->setWordWrap(true);
  notice_->setObjectName(QStringLiteral("run.notice"));
  notice_->setVisible(false);
  marks_->setWordWrap(true);  // several trims must not widen the dock
  marks_->setObjectName(QStringLiteral("run.trim_marks"));
  auto* grid = new QGridLayout(this);
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {run_, pause_, cancel_}) buttons->addWidget(b);
  grid->addLayout(buttons, 0, 0, 1, 2);
  grid->addWidget(progress_, 0, 2);
  grid->addWidget(phase_, 0, 3, 1, 2);
  grid->addWidget(new QLabel(tr("Time:")), 1, 0);
  grid->addWidget(slider_, 1, 1, 1, 2);
  grid->addWidget(slider_label_, 1, 3);
  grid->addWidget(follow_, 1, 4);
  grid->addWidget(apply_trim_, 2, 0, 1, 2);
  grid->addWidget(marks_, 2, 2, 1, 3);
  grid->addWidget(notice_, 3, 0, 1, 5);
  grid->addWidget(forces_, 4, 0, 1, 5);
  grid->addWidget(message_, 5, 0, 1, 5);
  grid->setColumnStretch(2, 1);
  connect(run_, &QPushButton::clicked, this, &RunPanel::run_requested);
  connect(cancel_, &QPushButton::clicked, this, &RunPanel::cancel_requested);
  connect(pause_, &QPushButton::clicked, this,
          [this] { emit pause_toggled(pause_->text() == tr("&Pause")); });
  connect(apply_trim_, &QPushButton::clicked, this, &RunPanel::apply_trim_requested);
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    slider_label_->set_text(tr("step %1 / %2").arg(v + 1).arg(slider_->maximum() + 1));
    follow_->setChecked(v == slider_->maximum());
    emit frame_selected(v);
  });
}

void RunPanel::set_running(bool running, int max_steps) {
  run_->setEnabled(!running);
  cancel_->setEnabled(running);
  pause_->setEnabled(running);
  apply_trim_->setEnabled(running);
  set_paused(false);
  if (running) set_notice({});
  if (!running) phase_->setText(tr("ended at step %1").arg(progress_->value()));
  if (running) {
    has_run_ = true;
    marks_->clear();
    forces_->set_text({});
    message_->clear();  // the previous run's end
    progress_->setRange(0, max_steps);
    progress_->setValue(0);
    progress_->setFormat(tr("step %v / %m"));
    follow_->setChecked(true);
    phase_->setText(tr("starting"));
  }
  emit controls_changed();
}

void RunPanel::reset() {
  set_running(false, 0);
  apply_trim_->setEnabled(false);
  {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, 0);
    slider_->setValue(0);
  }
  slider_->setEnabled(false);
  slider_label_->set_text(tr("no steps"));
  progress_->setRange(0, 1);
  progress_->setValue(0);
  has_run_ = false;
  progress_->setFormat(not_run_text());
  phase_->setText(tr("idle"));
  marks_->clear();
  forces_->set_text({});
  message_->clear();
  set_notice({});
  emit controls_changed();
}

void RunPanel::set_planned_steps(int steps) {
  planned_steps_ = steps;
  if (!has_run_) progress_->setFormat(not_run_text());
}

// It read "step 0 / 1" once: the step count of a run that never was.
QString RunPanel::not_run_text() const {
  return planned_steps_ > 0 ? tr("not run (up to %1 steps)").arg(planned_steps_) : tr("not run");
}

void RunPanel::set_progress(int step, const QString& phase, int frame_count, const QString& forces) {
  // QProgressBar::setValue repaints at once (a window flush of its own): defer it to the turn's flush.
  setUpdatesEnabled(false);
  progress_->setValue(std::min(step, progress_->maximum()));
  if (!paused_) phase_->setText(phase);
  const bool follow = follow_->isChecked();
  {
    const QSignalBlocker block(slider_);  // range growth is not a user selection
    slider_->setRange(0, std::max(0, frame_count - 1));
    if (follow) slider_->setValue(slider_->maximum());
  }
  slider_->setEnabled(frame_count > 0);
  slider_label_->set_text(tr("step %1 / %2").arg(slider_->value() + 1).arg(frame_count));
  forces_->set_text(forces);
  setUpdatesEnabled(true);
}

void RunPanel::set_paused(bool paused, int step) {
  paused_ = paused;
  pause_->setText(paused ? tr("C&ontinue") : tr("&Pause"));
  if (!paused) set_notice({});  // the run goes on: a refusal's notice is over
  if (paused)
    phase_->setText(tr("paused at step %1").arg(step));
  else if (run_->isEnabled() == false)
    phase_->setText(tr("running"));
  emit controls_changed();
}

void RunPanel::set_pause_pending() {
  pause_->setText(tr("C&ontinue"));
  phase_->setText(tr("pausing at the end of the step…"));
  emit controls_changed();
}

void RunPanel::set_can_continue(bool can) {
  apply_trim_->setEnabled(can);
  emit controls_changed();
}

void RunPanel::set_continued(int max_steps) {
  run_->setEnabled(false);
  cancel_->setEnabled(true);
  pause_->setEnabled(true);
  set_paused(false);
  progress_->setMaximum(max_steps);
  follow_->setChecked(true);  // the new case's steps are what the user wants to see
  phase_->setText(tr("trim applied, continuing"));
  emit controls_changed();
}

void RunPanel::set_trim_marks(const QString& text) {
  marks_->setText(text);
}
QString RunPanel::phase_text() const {
  return phase_->text();
}
QString RunPanel::trim_marks_text() const {
  return marks_->text();
}
QString RunPanel::slider_text() const {
  return slider_label_->text();
}
QString RunPanel::forces_text() const {
  return forces_->text();
}

void RunPanel::set_message(const QString& text) {
  message_->setText(text);
}
void RunPanel::set_notice(const QString& text) {
  notice_->setText(text);
  notice_->setVisible(!text.isEmpty());
}
QString RunPanel::notice_text() const {
  return notice_->text();
}
int RunPanel::slider_index() const {
  return slider_->value();
}
bool RunPanel::follow_latest() const {
  return follow_->isChecked();
}
void RunPanel::set_slider_index(int index) {
  slider_->setValue(index);
}

}  // namespace telltale::app
