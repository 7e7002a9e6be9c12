// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/run/run_panel.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>

namespace telltale::app {

RunPanel::RunPanel(QWidget* parent)
    : QWidget(parent),
      run_(new QPushButton(tr("&Run"))),
      cancel_(new QPushButton(tr("&Cancel"))),
      progress_(new QProgressBar),
      phase_(new QLabel(tr("idle"))),
      slider_(new QSlider(Qt::Horizontal)),
      slider_label_(new QLabel(tr("no steps"))),
      follow_(new QCheckBox(tr("Follow latest"))),
      message_(new QLabel) {
  setObjectName(QStringLiteral("run.panel"));
  progress_->setFormat(tr("step %v / %m"));
  progress_->setRange(0, 1);
  progress_->setValue(0);
  cancel_->setEnabled(false);
  slider_->setEnabled(false);
  slider_->setRange(0, 0);
  follow_->setChecked(true);
  message_->setWordWrap(true);
  auto* grid = new QGridLayout(this);
  grid->addWidget(run_, 0, 0);
  grid->addWidget(cancel_, 0, 1);
  grid->addWidget(progress_, 0, 2);
  grid->addWidget(phase_, 0, 3);
  grid->addWidget(new QLabel(tr("Time:")), 1, 0);
  grid->addWidget(slider_, 1, 1, 1, 2);
  grid->addWidget(slider_label_, 1, 3);
  grid->addWidget(follow_, 1, 4);
  grid->addWidget(message_, 2, 0, 1, 5);
  grid->setColumnStretch(2, 1);
  connect(run_, &QPushButton::clicked, this, &RunPanel::run_requested);
  connect(cancel_, &QPushButton::clicked, this, &RunPanel::cancel_requested);
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    slider_label_->setText(tr("step %1 / %2").arg(v + 1).arg(slider_->maximum() + 1));
    follow_->setChecked(v == slider_->maximum());
    emit frame_selected(v);
  });
}

void RunPanel::set_running(bool running, int max_steps) {
  run_->setEnabled(!running);
  cancel_->setEnabled(running);
  if (running) {
    progress_->setRange(0, max_steps);
    progress_->setValue(0);
    follow_->setChecked(true);
    phase_->setText(tr("starting"));
  }
}

void RunPanel::set_progress(int step, const QString& phase, int frame_count, const QString& forces) {
  progress_->setValue(std::min(step, progress_->maximum()));
  phase_->setText(phase);
  const bool follow = follow_->isChecked();
  {
    const QSignalBlocker block(slider_);  // range growth is not a user selection
    slider_->setRange(0, std::max(0, frame_count - 1));
    if (follow) slider_->setValue(slider_->maximum());
  }
  slider_->setEnabled(frame_count > 0);
  slider_label_->setText(tr("step %1 / %2").arg(slider_->value() + 1).arg(frame_count));
  message_->setText(forces);
}

void RunPanel::set_message(const QString& text) { message_->setText(text); }
int RunPanel::slider_index() const { return slider_->value(); }
bool RunPanel::follow_latest() const { return follow_->isChecked(); }
void RunPanel::set_slider_index(int index) { slider_->setValue(index); }

}  // namespace telltale::app
