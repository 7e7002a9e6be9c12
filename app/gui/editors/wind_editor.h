// SPDX-License-Identifier: GPL-3.0-or-later
// Wind: the wind fields (true wind speed and angle, boat speed, reference height,
// gradient) and a plot of the apparent wind angle and speed against height from
// solver/wind (the twisted onset flow the sails will see), beside the gradient curve
// you can drag (gradient_plot.h).
#pragma once
#include <QWidget>
#include <vector>

#include "wind/wind.h"

class QChart;
class QLabel;
class QLineSeries;
class QValueAxis;

namespace telltale::gui {

class Document;
class GradientPlot;
class PropertyEditor;

/// Apparent wind at heights `z_m`: angle from the course [deg] and speed [m/s].
struct ApparentProfile {
  std::vector<double> z_m, awa_deg, aws_mps;
};
/// Sampled from the spec's onset flow at `samples` heights in [0.5 m, top_m]; empty if
/// the spec is invalid.
ApparentProfile apparent_profile(const wind::WindSpec& spec, double top_m, int samples = 40);

class WindEditor : public QWidget {
  Q_OBJECT
 public:
  explicit WindEditor(Document* doc, QWidget* parent = nullptr);
  PropertyEditor* fields() const { return fields_; }
  GradientPlot* gradient() const { return gradient_; }
  /// The curves as drawn (SI), for tests.
  const ApparentProfile& profile() const { return profile_; }

 private:
  void refresh();

  Document* doc_;
  PropertyEditor* fields_ = nullptr;
  GradientPlot* gradient_ = nullptr;
  QLabel* gradient_message_ = nullptr;
  ApparentProfile profile_;
  QChart* chart_ = nullptr;
  QLineSeries* awa_ = nullptr;
  QLineSeries* aws_ = nullptr;
  QValueAxis* angle_axis_ = nullptr;
  QValueAxis* speed_axis_ = nullptr;
  QValueAxis* height_axis_ = nullptr;
};

}  // namespace telltale::gui
