// SPDX-License-Identifier: GPL-3.0-or-later
// The off-body flow survey (docs/theory.md §3, "Off-body flow survey"): 3-D streamlines
// through the rig and a horizontal slice of the flow speed, from the solver's current
// solution (UnsteadySolver::velocity_at: onset flow, bound rings with the convection core,
// wakes, sources, bodies; the wake velocity evaluator sums them, the treecode where it pays).
//
// Streamlines are seeded
//  - upstream: a rake across the apparent wind at 1/4, 1/2 and 3/4 of the rig's height, just
//    inside the survey box's upstream face, traced downstream;
//  - in each slot: midway between a forward sail's leech and the nearest point of a sail
//    aft of it (within a mean chord), at the same heights, traced both ways.
// A line is traced by classical 4th-order Runge-Kutta in arc length (dx/ds = V / |V|, so a
// slow region does not stall it), all lines together so that each stage is one evaluation
// of many points, and ends where it leaves the survey box (the rig's bounding box grown by
// a margin, above the water when the mirror is on) or the speed vanishes.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "aero/solver.h"
#include "core/types.h"

namespace telltale::aero {

/// One streamline: points in order along the flow, the speed at each.
struct FlowLine {
  std::vector<Vec3> points_gff_m;
  std::vector<double> speed_mps;
  std::string seed;  ///< "upstream" or "slot"
};

/// A horizontal plane of points, i-fastest: point (i, j) = points_gff_m[j * nx + i].
struct FlowSlice {
  int nx = 0, ny = 0;
  double height_m = 0.0;
  std::vector<Vec3> points_gff_m;
  std::vector<Vec3> velocity_gff_mps;
};

struct FlowSurvey {
  int step = 0;                      ///< the solver step the survey is of
  double reference_speed_mps = 0.0;  ///< V_R of the solver (the views colour speed / V_R)
  std::vector<FlowLine> lines;
  FlowSlice slice;
  long long points_evaluated = 0;  ///< velocity evaluations made
  double wall_time_s = 0.0;  ///< what the survey took (a record of its cost, for the views and summary.json)
};

/// The survey's settings, from Options (flow_survey_*).
struct FlowSurveySettings {
  int seeds_per_height = 8;            ///< upstream rake seeds at each of the three heights
  double slice_height_fraction = 0.4;  ///< slice height / the rig's top height
  int slice_points_long = 48;          ///< slice points along its longer side
  /// Streamline step as a fraction of the mean chord: 0.15 keeps the 4th-order tracer's error
  /// (h^4) far under a pixel of a whole-rig view, and a line through a sloop's box takes about
  /// 150 steps.
  double step_chords = 0.15;
  static FlowSurveySettings from(const Options& o);
};

/// Axis-aligned box a streamline stays in.
struct TraceBox {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  bool contains(const Vec3& p) const;
};

/// The velocities of a field at many points at once.
using BatchVelocity = std::function<std::vector<Vec3>(const std::vector<Vec3>&)>;

/// Streamlines of `field` from `seeds`, each traced in `direction[k]` (+1 along the flow, -1
/// against it; the points of a line always run along the flow) with arc-length step `step_m`,
/// at most `max_points` points, ending where it leaves `box`, where the speed is not finite
/// or where it falls below `min_speed_mps`. A seed outside the box gives an empty line.
/// `evaluated`, if given, counts the points evaluated.
std::vector<FlowLine> trace_streamlines(const BatchVelocity& field, const std::vector<Vec3>& seeds,
                                        const std::vector<int>& direction, double step_m, int max_points,
                                        const TraceBox& box, double min_speed_mps,
                                        long long* evaluated = nullptr);

/// The survey of the solver's current solution (its lifting surfaces' grids, onset flow and
/// mean chord set the box and the seeds), labelled with `step`.
FlowSurvey survey_flow(const UnsteadySolver& solver, const FlowSurveySettings& settings, int step);

}  // namespace telltale::aero
