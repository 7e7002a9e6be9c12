// SPDX-License-Identifier: GPL-3.0-or-later
// What the fibre editor draws, without widgets: the presets expanded into fibres as the
// solver expands them, the sail plan's (u, v) map onto the flat plan and back, and the
// strength colour scale.
#pragma once
#include <QColor>
#include <QPointF>
#include <memory>
#include <optional>
#include <vector>

#include "coupling/case.h"

namespace telltale::geometry {
class MouldSurface;
}

namespace telltale::gui {

using Vec2 = structure::Vec2;

/// The fibres of a preset, expanded exactly as the solver does (coupling/sail_model.cpp).
std::vector<structure::Fibre> expand_layout(const coupling::FibreLayout& layout);

/// (u, v) <-> flat plan (x aft, z up) [m] of a sail.
class Planform {
 public:
  /// std::nullopt when the plan cannot be built (an invalid plan).
  static std::optional<Planform> of(const geometry::SailPlan& plan);
  QPointF xz(const Vec2& uv) const;
  /// The (u, v) whose flat-plan point is nearest `xz` (Newton on the map, clamped to [0,1]^2).
  Vec2 uv(const QPointF& xz) const;

 private:
  std::shared_ptr<const geometry::MouldSurface> mould_;
};

/// Viridis at t in [0, 1] (weak = dark blue, strong = yellow).
QColor strength_colour(double t);

}  // namespace telltale::gui
