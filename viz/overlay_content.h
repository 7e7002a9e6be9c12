// SPDX-License-Identifier: GPL-3.0-or-later
// What the 3-D view draws over the sails, as plain data (no VTK), built on the run's
// worker thread (viz/overlays_from_snapshot.h) and drawn by viz::Overlays: surface
// streamlines on both faces, the mould as a ghost under the flying shape, the cords
// coloured by tension, a force arrow from each sail's centre of effort, and the grids
// a section plane cuts.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"
#include "core/validation.h"
#include "viz/scene_content.h"

namespace telltale::viz {

/// Polylines with one scalar per point, flat so that drawing only copies arrays.
struct PolylineSet {
  std::vector<Vec3> points_gff_m;
  std::vector<double> values;    ///< per point; empty for a uniformly coloured set
  std::vector<int> line_starts;  ///< first point of each line; a line runs to the next start

  /// Appends one line (`values` empty, or one per point).
  void add(const std::vector<Vec3>& points, const std::vector<double>& point_values = {});
  int line_count() const { return static_cast<int>(line_starts.size()); }
  bool empty() const { return line_starts.empty(); }
};

struct ForceArrow {
  std::string sail;
  /// The solver's centre of effort of the sail (geometry/centre_of_effort.h; summary.json's).
  Vec3 centre_of_effort_gff_m = Vec3::Zero();
  Vec3 force_gff_N = Vec3::Zero();
};

/// The apparent wind at the masthead, drawn as an arrow whose tip is at the masthead: the
/// run's onset flow (aero::UnsteadySolver::onset_flow) at that height, never recomputed.
struct WindArrow {
  Vec3 masthead_gff_m = Vec3::Zero();
  Vec3 velocity_gff_mps = Vec3::Zero();
  double angle_deg = 0.0;  ///< wind::OnsetFlow::apparent_angle_deg at the masthead
  double speed_mps = 0.0;  ///< wind::OnsetFlow::apparent_speed_mps at the masthead
  double length_m = 1.0;   ///< drawn length (constant: the legend gives the speed)
};

struct SectionGrid {
  std::string sail;
  StructuredGrid grid;  ///< the grid drawn (flying shape, or the mould before relaxation)
};

struct OverlayContent {
  std::vector<SurfaceLayer> ghosts;  ///< mould surfaces of the sails whose flying shape differs
  PolylineSet streamlines_windward;  ///< values: tangential speed [m/s]
  PolylineSet streamlines_leeward;
  /// The boundary layer's lines on both faces (viz/boundary_layer_lines.h; empty when off).
  PolylineSet transition_lines;
  PolylineSet separation_lines;
  PolylineSet cords;                      ///< one two-point line per cord; values: tension [N]
  std::optional<ScalarRange> cord_range;  ///< colour range (0 to the 98th percentile: leech tapes saturate)
  std::vector<ForceArrow> forces;
  double force_scale_m_per_N = 1e-3;  ///< arrow length per newton (1 m per kN)
  bool force_scale_fixed = false;     ///< the scale is the run's (fitted to q_ref A_ref), not this step's
  double marker_radius_m = 0.1;       ///< centre-of-effort sphere
  std::vector<SectionGrid> section_grids;
  std::optional<WindArrow> wind;  ///< empty without aero results
  /// The mast as a line, water to masthead: the axis of the project's mast body when it has
  /// one (its panels are not drawn yet), else the luff of the aftmost sail (the mainsail on
  /// its mast) continued straight down to the water. Empty without sails.
  PolylineSet mast;
  /// The mast drawn as a tube of this radius [m] round the line moved forward by it (its aft
  /// face on the luff, which stays visible); 0 when the mast body's own panels are drawn.
  double mast_tube_radius_m = 0.0;
  std::string mast_note;  ///< what the line is, for the legend
  /// The off-body flow survey (aero/flow_survey.h; empty when the run takes none):
  /// streamlines through the rig, values V / V_R at each point, and the horizontal slice,
  /// node values V / V_R. flow_step: the solver step the survey is of.
  PolylineSet flow_lines;
  std::optional<SurfaceLayer> flow_slice;
  std::string flow_slice_place;  ///< where the slice is, for the legend ("Z = 5.2 m (40 % of the rig's top)")
  int flow_step = 0;
};

/// The colours of the off-body flow: V / V_R from 0.5 (dark) to 1.5 (yellow), fixed over a run
/// and symmetric about the reference speed, so that a frame's colours mean what the last one's did.
inline constexpr ScalarRange kFlowSpeedRatioRange{0.5, 1.5};

/// Sizes, finiteness, cord tensions >= 0, positive scales.
Validator validate(const OverlayContent& content);

/// A round arrow scale [m per N]: 1, 2 or 5 x 10^k m per kN, the one whose largest arrow
/// comes nearest (in ratio) to 0.35 x `sail_height_m` (readable next to the sail).
/// 1 m per kN when there is no force.
double fitted_force_scale_m_per_N(double largest_force_N, double sail_height_m);

}  // namespace telltale::viz
