// SPDX-License-Identifier: GPL-3.0-or-later
// Where a body's flow separates and what the separated region is in the run
// (docs/bodies.md "Separation on the bodies"; docs/theory.md §3: "source outflow for bluff
// bases (lee of hull) and laminar bubbles (lee of mast)"). Without a boundary layer on the
// body the separation line comes from a criterion: a set angle from the stagnation line, or
// Stratford's laminar criterion on the run's own surface speed.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "boundary_layer/options.h"
#include "core/types.h"

namespace telltale::bodies {

enum class SeparationCriterion {
  kAngle,          ///< a set angle from the stagnation line
  kStratford,      ///< Stratford's laminar criterion (stratford_laminar_separation)
  kBoundaryLayer,  ///< the integral boundary layer marched on the surface speed
                   ///< (boundary_layer_separation)
};

/// The separated lee region's pressure (the mast's bubble or open wake).
enum class BubblePressure {
  kSeparationLine,  ///< the speed at the lines in the last flow (free-streamline: the region
                    ///< holds the separation point's pressure), taken again each iteration
  kFree,            ///< the least-squares q_b of solve_with_bubble (the fixed point only)
  kSet,             ///< a set Cp, e.g. a measured base's (kMeasuredCylinderBaseCp)
};

/// A circular cylinder's measured base pressure at subcritical Reynolds numbers (Re_D 1e4 -
/// 2e5, the mast's regime): Cp_b -1.0 to -1.2 (Roshko 1961, J. Fluid Mech. 10, 345-356, its
/// compilation of the subcritical data; Achenbach 1968, J. Fluid Mech. 34, 625-639), the
/// middle of the band. The steady open wake cannot find it (its own base is -0.65:
/// docs/bodies.md "The open wake's base pressure"), so a model that needs it takes it as
/// Parkinson & Jandali (1970) do: as the one measured input.
inline constexpr double kMeasuredCylinderBaseCp = -1.1;

/// The mast's lee bubble in a project's run (the project file's `mast.bubble*` fields,
/// bodies/options_table.h; docs/bodies.md "The mast's lee bubble in a run").
struct LeeBubbleOptions {
  bool enabled = false;
  SeparationCriterion criterion = SeparationCriterion::kAngle;
  /// From the stagnation line round each side (kAngle). 80 deg: a circular cylinder's
  /// laminar separation at subcritical Reynolds numbers (Achenbach 1968, 78-80 deg), the
  /// mast's regime (0.2 m at 8 m/s: Re 1e5).
  double separation_deg = 80.0;
  double top_gap_m = 0.5;   ///< the bubble ends this far below the masthead
  int from_step = 10;       ///< the step whose flow gives the stagnation and separation
                            ///< lines (the wake has grown); outflow from the next step on
  int modes_across = 5;     ///< Legendre degrees 0..n-1 across the bubble
  int modes_along = 3;      ///< and up the mast
  double relaxation = 0.5;  ///< of each step's Gauss-Newton change of the modes
  /// V_N >= 0 on every transom panel: the base only blows out (bounded least squares;
  /// docs/bodies.md "The hull's base flow in a yawed flow").
  bool outflow_only = false;
  /// kBoundaryLayer: after the lines are taken, the layer is marched again each step on the
  /// run's speed (the bubble's flow) and the lines moved to their fixed point
  /// (bodies::SeparationIteration's relaxation, tolerance and cap; docs/bodies.md "The
  /// separation line on the bubble's own flow").
  bool line_fixed_point = false;
  /// An open wake instead of the closed bubble: net outflow over the lee side, the pressure
  /// held to the rear line, the lines' speed taken again each step (relaxed); docs/bodies.md
  /// "An open wake behind the mast".
  bool open_wake = false;
  /// The region's pressure: kSeparationLine (the flow's next to the lines; the open wake's
  /// the lines' speed, relaxed each step) or kSet (`cp`, against the apparent wind at the
  /// mast's mid-height: a measured base's, Parkinson & Jandali's one input).
  BubblePressure pressure = BubblePressure::kSeparationLine;
  double cp = kMeasuredCylinderBaseCp;  ///< with kSet
};

/// How the hull's base pressure is set (BaseFlowOptions::pressure).
enum class BasePressure {
  kEdge,  ///< the wall flow's just upstream of the separation edge (free-streamline: the base
          ///< pressure is the separation point's), taken again from each step's flow
  kSet,   ///< a set base Cp (BaseFlowOptions::cp)
};

/// The hull's base flow in a project's run (the project file's `hull.base_flow*` fields,
/// bodies/options_table.h; docs/bodies.md "The hull's base flow"): the transom separates at
/// its sharp edges (the separation line is the edge: no criterion needed), and a source
/// outflow over it (not net-zero: the base's fluid leaves with the wake) holds its pressure
/// constant (docs/theory.md §3: "source outflow for bluff bases (lee of hull)").
struct BaseFlowOptions {
  bool enabled = false;
  BasePressure pressure = BasePressure::kEdge;
  double cp = 0.0;  ///< the base Cp with kSet (the paper's "Base Cp ~ 0" of its Figure 3)
  /// kEdge: the wall flow's mean |V|^2 over the panels within this fraction of the transom's
  /// height of its edge (bodies::edge_band; docs/bodies.md "The hull's base flow": 0.4 gives
  /// a base drag converged to 3e-4 q A at 848-3392 panels, 0.2 to 8e-3)
  double edge_band = 0.4;
  int modes = 3;            ///< Legendre degrees 0..n-1 of the outflow across and up the transom
  int from_step = 1;        ///< the outflow from the step after this one
  double relaxation = 0.5;  ///< of each step's Gauss-Newton change of the modes
  /// V_N >= 0 on every transom panel: the base only blows out (bounded least squares;
  /// docs/bodies.md "The hull's base flow in a yawed flow").
  bool outflow_only = false;
  /// The lee topside's aft run separated too (bodies/lee_topside.h; docs/bodies.md "The lee
  /// topside's separation"): its line from the boundary layer marched along each row of the
  /// lee topside's panels at base_flow_from_step, the base flow over the transom and it.
  bool lee_topside = false;
};

/// Stratford's (1954) laminar separation criterion on a surface-speed distribution: past
/// the speed's peak U_m, with the canonical pressure Cp' = 1 - (u_e/U_m)^2 and x the
/// distance from the origin of the flat plate of the same momentum thickness at the peak
/// (Thwaites: x_0 = int_0^s_m (u_e/U_m)^5 ds), separation where Cp' (x dCp'/dx)^2 = 0.0104.
/// `s_m` from the stagnation point (s = 0, u_e = 0 there, implied), increasing; `speed_mps`
/// the edge speed at each s (samples, e.g. panel centroids round a section). Returns the
/// arc length of separation (linear between samples), or nullopt if the criterion is not
/// reached. On u_e = 2 U sin(s/R) it gives 104.9 deg (Terrill's exact 104.5 deg).
std::optional<double> stratford_laminar_separation(const std::vector<double>& s_m,
                                                   const std::vector<double>& speed_mps);

/// Where the integral boundary layer (boundary_layer/march.h, docs/boundary-layer.md) marched
/// on a body's surface speed separates. The separation under the prescribed speed is where
/// the direct march becomes singular (Goldstein: H reaches the march's direct limit,
/// laminar_direct_max_h 3.8 or turbulent_direct_max_h 2.5, linear in H between stations),
/// not the inverse march's Cf = 0, which its bounded growth of H puts later (9 deg on
/// Hiemenz's cylinder: docs/bodies.md "Separation from the boundary layer").
struct LayerSeparation {
  std::optional<double> first_s_m;  ///< the first separation (a bubble's start)
  std::string first_kind;           ///< "laminar" or "turbulent" ("" if none)
  /// The start of the separation that lasts to the last sample (none if every separated
  /// stretch reattaches); e.g. the turbulent separation behind a laminar bubble.
  std::optional<double> final_s_m;
  std::string final_kind;
};

/// The boundary layer marched from the stagnation point (s = 0, u_e = 0, implied when s_m[0]
/// > 0) along `s_m` with edge speed `speed_mps` (as stratford_laminar_separation's samples,
/// ending at the first speed of 0: a rear stagnation). On u_e = 2 U sin(s/R) the first
/// (laminar) separation is at 105.3 deg (Terrill 1960: 104.5 deg), on Hiemenz's measured
/// speed at 80.3 deg (about 80.5 deg); docs/bodies.md "Separation from the boundary layer".
LayerSeparation boundary_layer_separation(const std::vector<double>& s_m,
                                          const std::vector<double>& speed_mps,
                                          const boundary_layer::Options& options = {});

/// A separated region on a body as the run holds it (streamed with the body's snapshot:
/// summary.json, the 3-D view).
struct SeparatedRegion {
  std::string model;                               ///< "lee bubble" (mast) or "base flow" (hull)
  std::string criterion;                           ///< "angle", "stratford", ...
  std::vector<int> panels;                         ///< the region's panels on the body
  std::vector<double> outflow_mps;                 ///< V_N on them (same order)
  std::array<double, 2> separation_deg{0.0, 0.0};  ///< from the stagnation line, port / starboard
  double stagnation_deg = 0.0;                     ///< the flow's direction onto the body, from +X toward +Y
  double z_min_m = 0.0, z_max_m = 0.0;             ///< the region's height range
  double cp = 0.0;                                 ///< the region's pressure (the run's Cp)
  double cp_rms_deviation = 0.0;                   ///< area-weighted RMS of the run's Cp - cp over it
  double net_outflow_m3ps = 0.0;                   ///< sum V_N dS (0 for a closed bubble)
  /// The separation lines on the surface, bottom to top (for drawing).
  std::vector<std::vector<Vec3>> separation_lines_gff_m;
  /// The region's other edges (the bubble's top and foot round the lee), for drawing.
  std::vector<std::vector<Vec3>> edges_gff_m;
};

}  // namespace telltale::bodies
