// SPDX-License-Identifier: GPL-3.0-or-later
// The off-body slice plane a designer moves (View > Off-body slice plane): horizontal at a
// height, or vertical across the wind at an X, cut from the survey's velocity volume
// (aero::cut_slice) on the GUI thread, with no call into the solver, so that it moves at
// every kept step and after the run (docs/theory.md §3, "Off-body flow survey").
#pragma once
#include <QWidget>

#include "aero/flow_survey.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace telltale::app {

/// Where the designer put the plane: the survey's own slice until they move it.
struct SlicePlane {
  bool moved = false;
  int normal_axis = 2;      ///< 2: horizontal (Z), 0: vertical across the wind (X)
  double position_m = 0.0;  ///< along the normal axis, GFF
};

class FlowSliceControls : public QWidget {
  Q_OBJECT
 public:
  explicit FlowSliceControls(QWidget* parent = nullptr);
  /// The box of the shown survey's volume sets the range; none (no survey, or no volume:
  /// aero.flow_survey_volume_levels = 0) disables the controls with the reason.
  void set_survey(const aero::FlowSurvey* survey);
  const SlicePlane& plane() const { return plane_; }

 signals:
  void plane_changed();

 private:
  void set_position(double position_m, bool from_slider);
  void update_range();

  QComboBox* axis_ = nullptr;
  QDoubleSpinBox* position_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* note_ = nullptr;
  SlicePlane plane_;
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};
  bool have_volume_ = false;
  bool updating_ = false;
};

}  // namespace telltale::app
