// SPDX-License-Identifier: GPL-3.0-or-later
// The sails' colour range over a run: clipped to percentiles of the data (the default:
// a few luff suction peaks near -17 would otherwise wash the ΔCp picture out), growing
// over the run so steps compare, or fixed by the user. Plain data (no VTK, no Qt).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "viz/scene_content.h"

namespace telltale::viz {

/// The `p`-th percentile (0..100) of `values`, linear between order statistics (the
/// "linear" method of Hyndman & Fan 1996, numpy's default). Empty for no values.
std::optional<double> percentile(std::vector<double> values, double p);

/// [low_pct, high_pct] percentiles over the layers' scalars (min == max widened by 1e-9
/// like data_range). Empty without scalars; low_pct = 0 and high_pct = 100 give data_range.
std::optional<ScalarRange> percentile_range(const std::vector<SurfaceLayer>& layers, double low_pct,
                                            double high_pct);

enum class RangeMode { kClipped, kGrowing, kFixed };

struct RangeSettings {
  RangeMode mode = RangeMode::kClipped;
  double low_pct = 2.0;          ///< kClipped: values below this percentile take the first colour
  double high_pct = 98.0;        ///< kClipped: values above take the last colour
  ScalarRange fixed{-3.0, 3.0};  ///< kFixed (validated by validate(SceneContent) when applied)
};

/// Scalar bar note of a mode: "clipped 2-98 %", "whole-run range" (growing), "fixed".
std::string range_note(const RangeSettings& settings);

/// The colour range of a run's frames on the GUI side.
class RunColourRange {
 public:
  const RangeSettings& settings() const { return settings_; }
  void set_settings(const RangeSettings& s) { settings_ = s; }
  /// A new run: the growing range starts again.
  void reset() { grown_.reset(); }
  /// Every frame that arrives (drawn or not) widens the growing range.
  void observe(const SceneContent& scene);
  /// Sets scene.sail_range and scene.range_note as the mode says.
  void apply(SceneContent& scene) const;

 private:
  RangeSettings settings_;
  std::optional<ScalarRange> grown_;
};

}  // namespace telltale::viz
