// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/run/flow_slice_controls.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <algorithm>
#include <cmath>

namespace telltale::app {
namespace {
constexpr int kSliderSteps = 1000;  // a slider step is 0.1 % of the box: finer than a volume cell
}  // namespace

FlowSliceControls::FlowSliceControls(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("flow_slice.controls"));
  auto* form = new QFormLayout(this);
  axis_ = new QComboBox(this);
  axis_->setObjectName(QStringLiteral("flow_slice.axis"));
  axis_->addItem(tr("Horizontal (at a height Z)"), 2);
  axis_->addItem(tr("Vertical, across the wind (at an X)"), 0);
  axis_->setToolTip(
      tr("The slice's plane: horizontal, or vertical across the apparent wind through the "
         "rig and its slot (X downwind)"));
  position_ = new QDoubleSpinBox(this);
  position_->setObjectName(QStringLiteral("flow_slice.position"));
  position_->setSuffix(tr(" m"));
  position_->setDecimals(2);
  position_->setSingleStep(0.1);
  position_->setToolTip(
      tr("The plane's Z (horizontal) or X (vertical) in the ground frame, m; within the "
         "survey's box"));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("flow_slice.slider"));
  slider_->setRange(0, kSliderSteps);
  note_ = new QLabel(this);
  note_->setObjectName(QStringLiteral("flow_slice.note"));
  note_->setWordWrap(true);
  form->addRow(tr("Plane"), axis_);
  form->addRow(tr("Position"), position_);
  form->addRow(QString(), slider_);
  form->addRow(note_);
  connect(axis_, &QComboBox::currentIndexChanged, this, [this] {
    plane_.normal_axis = axis_->currentData().toInt();
    const int a = plane_.normal_axis;
    update_range();
    set_position(0.5 * (lo_[a] + hi_[a]), false);  // a new plane starts in the box's middle
  });
  connect(position_, &QDoubleSpinBox::valueChanged, this, [this](double v) { set_position(v, false); });
  connect(slider_, &QSlider::valueChanged, this, [this](int s) {
    const int a = plane_.normal_axis;
    set_position(lo_[a] + (hi_[a] - lo_[a]) * s / kSliderSteps, true);
  });
  set_survey(nullptr);
}

void FlowSliceControls::set_survey(const aero::FlowSurvey* survey) {
  have_volume_ = survey != nullptr && !survey->volume.empty();
  if (have_volume_) {
    for (int a = 0; a < 3; ++a) {
      lo_[a] = survey->volume.lo[a];
      hi_[a] = survey->volume.hi[a];
    }
    if (!plane_.moved) plane_.position_m = survey->slice.height_m;  // the survey's own slice
  }
  update_range();
  for (QWidget* w :
       {static_cast<QWidget*>(axis_), static_cast<QWidget*>(position_), static_cast<QWidget*>(slider_)})
    w->setEnabled(have_volume_);
  if (survey == nullptr)
    note_->setText(tr("No off-body survey in the shown step: set Aero > Flow survey every (steps) and run."));
  else if (!have_volume_)
    note_->setText(
        tr("This survey has no volume (Flow survey volume levels = 0): its slice stays at its "
           "height."));
  else
    note_->setText(tr("Cut from the survey's %1 x %2 x %3 velocity volume of step %4 (linear between its "
                      "layers); the export writes this plane.")
                       .arg(survey->volume.nx)
                       .arg(survey->volume.ny)
                       .arg(survey->volume.nz)
                       .arg(survey->step));
}

void FlowSliceControls::update_range() {
  const QSignalBlocker b1(position_), b2(slider_);
  const int a = plane_.normal_axis;
  position_->setRange(lo_[a], hi_[a]);
  position_->setValue(plane_.position_m);
  const double span = hi_[a] - lo_[a];
  slider_->setValue(
      span > 0.0 ? static_cast<int>(std::lround((plane_.position_m - lo_[a]) / span * kSliderSteps)) : 0);
}

void FlowSliceControls::set_position(double position_m, bool from_slider) {
  if (updating_ || !have_volume_) return;
  const int a = plane_.normal_axis;
  plane_.position_m = std::clamp(position_m, lo_[a], hi_[a]);
  plane_.moved = true;
  updating_ = true;
  if (from_slider) {
    const QSignalBlocker b(position_);
    position_->setValue(plane_.position_m);
  } else {
    update_range();
  }
  updating_ = false;
  emit plane_changed();
}

}  // namespace telltale::app
