// SPDX-License-Identifier: GPL-3.0-or-later
// The mast's separation lines from its boundary layer, and their fixed point with the lee
// bubble's own flow (docs/bodies.md "The separation line on the bubble's own flow"). On the
// potential flow the layer separates at the potential-flow cylinder's 105 deg; the bubble's
// outflow changes the speed upstream of its lines, so the layer is marched again on the
// new speed, the lines moved (under-relaxed) and the bubble solved again, to a fixed point.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bodies/bubble.h"
#include "bodies/separation.h"

namespace telltale::bodies {

/// The outward normal `n`'s angle from the stagnation line about the onset `along` (0
/// upstream, > 0 toward starboard of it): the convention of mast_lee_bubble, of the rings
/// here and of the run's bubble stage.
double angle_from_stagnation(const Vec3& n, const Vec3& along);

/// The side panels (vertical outward normals) of the ring of a vertical mast nearest height
/// z (the lower of two at the same distance), each with its angle from the stagnation line
/// about the horizontal onset direction `along` (0 upstream, > 0 toward +Z x along), sorted
/// by angle. One entry per panel index into the per-panel vectors.
std::vector<std::pair<double, size_t>> mast_ring(const std::vector<Vec3>& centroid_gff_m,
                                                 const std::vector<Vec3>& normal_gff, double z_m,
                                                 const Vec3& along);

/// The separation angle [rad, > 0] on one side of a ring (`sign` +1: the angles > 0) by
/// Stratford's criterion or the boundary layer (kind: "laminar"/"turbulent", the first
/// separation), from the tangential speed at the panels' centroids, arc length from the
/// stagnation line (the first centroid's angle on the ring's radius, then chords);
/// nullopt if not reached.
std::optional<double> ring_separation(const std::vector<std::pair<double, size_t>>& ring,
                                      const std::vector<Vec3>& centroid_gff_m,
                                      const std::vector<Vec3>& normal_gff,
                                      const std::vector<Vec3>& velocity_gff_mps, int sign,
                                      SeparationCriterion criterion, std::string& kind,
                                      const boundary_layer::Options& layer = {});

/// What the separated lee side is (docs/bodies.md "An open wake behind the mast").
enum class LeeRegion {
  kClosedBubble,  ///< net-zero source, its recovery in a closure zone on the rear line
  kOpenWake,      ///< a wake source: net outflow over the whole lee side at one pressure, no
                  ///< closure on the body (the recovery is downstream, in the wake)
};

struct SeparationIteration {
  double relaxation = 0.5;     ///< of each iteration's change of the lines
  double tolerance_deg = 0.1;  ///< converged when both lines' changes are below this
  int max_iterations = 30;
  BubblePressure pressure = BubblePressure::kSeparationLine;
  double cp_bubble = kMeasuredCylinderBaseCp;  ///< with kSet
  int modes_u = 9, modes_v = 3;                ///< the bubble's modes (BubbleSpec)
  LeeRegion region = LeeRegion::kClosedBubble;
  double edge_exponent = 0.0;  ///< the bubble's modes' (BubbleSpec::edge_exponent)
  /// kOpenWake with kSeparationLine: at each set of lines the wake's speed q_b is found so
  /// that the speed at the lines in its own flow is q_b (the secant method, at most this
  /// many solves); a closed bubble takes the last flow's.
  int max_pressure_solves = 20;
  /// Set lines (port, starboard: the angles from the stagnation line, both > 0) instead of
  /// the layer's: one region on them and no iteration, e.g. the open wake's base pressure as
  /// a function of its line (docs/bodies.md "The open wake's base pressure").
  std::optional<std::array<double, 2>> set_lines_rad;
  boundary_layer::Options layer;
  void validate(Validator& v) const;
};

struct SeparationFixedPoint {
  std::array<double, 2> potential_rad{0.0, 0.0};   ///< the layer's lines on the wall flow (the start)
  std::array<double, 2> separation_rad{0.0, 0.0};  ///< the last lines, [0] port (theta < 0), [1] starboard
  std::array<std::string, 2> kind;                 ///< the layer's kind at the last lines
  std::vector<std::array<double, 2>> history_rad;  ///< the lines each iteration solved the bubble with
  /// At the last lines: the layer's line on their bubble's flow less the lines (0 at a
  /// fixed point), and the bracket's width (hi - lo, 1e300 while one side of it is open).
  std::array<double, 2> residual_rad{0.0, 0.0}, bracket_rad{1e300, 1e300};
  int iterations = 0;
  bool converged = false;         ///< every side's residual or bracket within tolerance_deg
  std::string message;            ///< why not converged, or that the bracket closed on a jump
  BubbleSolution bubble;          ///< the last bubble's flow
  double cp_base = 0.0;           ///< Cp at the rear of the ring (theta = 180 deg, between the centroids)
  double net_outflow_m3ps = 0.0;  ///< sum V_N dS over the region (0 for a closed bubble)
  int pressure_solves = 0;        ///< bubble solves spent on q_b (kOpenWake)
  /// The mean tangential speed at the last lines in the last flow: q_b's own with
  /// kSeparationLine (the speed continuous at the lines), else the attached flow's there
  /// beside a set q_b (the jump the free-streamline condition would not allow).
  double line_speed_mps = 0.0;
};

/// On a vertical mast of `solver` (body `body`, uniform `onset`): the layer's lines at the
/// ring nearest z_ring_m on the wall flow, then each iteration the bubble behind the lines
/// (mast_lee_bubble below z_top_m), the layer marched again on its flow's ring speed (the
/// first separation), the lines moved by `relaxation` of the change. A side whose layer does
/// not separate keeps its line and the result says so (not converged).
SeparationFixedPoint mast_separation_fixed_point(const BodySolver& solver, int body,
                                                 const Vec3& onset_gff_mps, const Vec3& axis_point_gff_m,
                                                 double z_ring_m, double z_top_m,
                                                 const SeparationIteration& options = {});

}  // namespace telltale::bodies
