// SPDX-License-Identifier: GPL-3.0-or-later
// World (X aft, Z up, metres) to widget pixels for the flat 2-D side views: the sail-plan
// editor and the fibre plan. Equal scales on both axes; world X grows to the right and
// world Z upwards from the top-left margin.
#pragma once
#include <QPointF>
#include <algorithm>

namespace telltale::gui {

struct SideView {
  double scale = 1.0;      ///< pixels per metre
  double x0_m = 0.0;       ///< world X at widget x = margin
  double z1_m = 0.0;       ///< world Z at widget y = margin
  double margin_px = 0.0;  ///< left and top margin

  /// The largest scale that fits [x_lo, x_hi] x [z_lo, z_hi] into `w_px` x `h_px` (the
  /// drawing area after the margins; spans under 1e-6 m count as 1e-6).
  static SideView fit(double x_lo, double x_hi, double z_lo, double z_hi, double w_px, double h_px,
                      double margin_px) {
    SideView v;
    v.scale = std::min(std::max(1.0, w_px) / std::max(1e-6, x_hi - x_lo),
                       std::max(1.0, h_px) / std::max(1e-6, z_hi - z_lo));
    v.x0_m = x_lo;
    v.z1_m = z_hi;
    v.margin_px = margin_px;
    return v;
  }
  QPointF to_widget(double x_m, double z_m) const {
    return {margin_px + (x_m - x0_m) * scale, margin_px + (z1_m - z_m) * scale};
  }
  /// (X, Z) of a widget point.
  QPointF to_world(const QPointF& p) const {
    return {x0_m + (p.x() - margin_px) / scale, z1_m - (p.y() - margin_px) / scale};
  }
};

}  // namespace telltale::gui
