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

/// A plane of points, i-fastest: point (i, j) = points_gff_m[j * nx + i]. The survey's own
/// slice is horizontal (normal_axis 2, at Z = height_m); one cut from the volume may also be
/// vertical (normal_axis 0, at X = position_m: across the rig and its slots).
struct FlowSlice {
  int nx = 0, ny = 0;
  double height_m = 0.0;    ///< Z of a horizontal slice
  int normal_axis = 2;      ///< 2: horizontal (Z constant); 0: vertical across the wind (X constant)
  double position_m = 0.0;  ///< the plane's coordinate along its normal axis (= height_m when horizontal)
  std::vector<Vec3> points_gff_m;
  std::vector<Vec3> velocity_gff_mps;
};

/// The velocity on a regular grid over the survey box, i fastest, then j, then k: node
/// (i, j, k) = lo + (i, j, k) * spacing, its velocity velocity_gff_mps[(k * ny + j) * nx + i].
/// A designer's slice plane is cut from it anywhere in the box (cut_slice) without the
/// solver: after a run, and at every kept step, with no call into the running solver
/// (docs/theory.md §3, "Off-body flow survey").
struct FlowVolume {
  int nx = 0, ny = 0, nz = 0;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  std::vector<Vec3> velocity_gff_mps;
  bool empty() const { return nx < 2 || ny < 2 || nz < 2; }
  Vec3 node(int i, int j, int k) const;
};

/// The plane of `volume` at `position_m` along `normal_axis` (2: horizontal at that Z, 0:
/// vertical at that X), its points the volume's nodes in the plane's two axes and its
/// velocities linear between the two node layers about it (position clamped into the box).
/// Empty (nx = ny = 0) when the volume is.
FlowSlice cut_slice(const FlowVolume& volume, int normal_axis, double position_m);

struct FlowSurvey {
  int step = 0;                      ///< the solver step the survey is of
  double reference_speed_mps = 0.0;  ///< V_R of the solver (the views colour speed / V_R)
  double rig_top_m = 0.0;            ///< the rig's top height (slice heights are fractions of it)
  std::vector<FlowLine> lines;
  FlowSlice slice;
  FlowVolume volume;               ///< empty when flow_survey_volume_levels = 0
  long long points_evaluated = 0;  ///< velocity evaluations made
  double wall_time_s = 0.0;  ///< what the survey took (a record of its cost, for the views and summary.json)
};

/// The survey's settings, from Options (flow_survey_*).
struct FlowSurveySettings {
  int seeds_per_height = 8;            ///< upstream rake seeds at each of the three heights
  double slice_height_fraction = 0.4;  ///< slice height / the rig's top height
  int slice_points_long = 48;          ///< slice points along its longer side
  int volume_levels = 12;              ///< node layers of the volume over the box's height; 0 = none
  /// Volume nodes along the box's longer side: half the slice's, so that a volume of 12
  /// layers costs about 3,700 points on the default sloop (3/4 of the lines and slice).
  int volume_points_long = 24;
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
