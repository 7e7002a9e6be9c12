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

#include "core/types.h"

namespace telltale::bodies {

enum class SeparationCriterion {
  kAngle,      ///< a set angle from the stagnation line
  kStratford,  ///< Stratford's laminar criterion (stratford_laminar_separation)
};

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
