// SPDX-License-Identifier: GPL-3.0-or-later
// The hull's lee topside separation in a yawed flow (docs/bodies.md "The lee topside's
// separation"): the cross flow leaves the lee topside's aft run before the transom, so the
// base flow's separated region (bodies/base_flow.h) goes on forward over it. The line comes
// from a criterion along surface lines: each row of the lee topside's panels, stem to
// transom, with the integral boundary layer marched on the run's surface speed along it
// (bodies::boundary_layer_separation: transition, then turbulent separation), or
// Stratford's laminar criterion. The panels aft of each row's separation point join the
// transom's region; the outflow's modes run over the surface unfolded round the transom's
// lee corner.
#pragma once
#include <vector>

#include "bodies/body_mesh.h"
#include "bodies/bubble.h"
#include "bodies/panel.h"
#include "bodies/separation.h"

namespace telltale::bodies {

/// The lee topside's rows: chains of panels stem to transom (each the aft neighbour across
/// the edge furthest aft of the one before), of the panels whose outward normal points to
/// the lee (n.y `lee_sign` > 0.5: lee_sign +1 starboard, -1 port) and that are not in
/// `transom`. Each row from its foremost panel.
std::vector<std::vector<int>> lee_topside_rows(const BodyMesh& mesh, const std::vector<Panel>& panels,
                                               const std::vector<int>& transom, int lee_sign);

struct LeeSeparation {
  std::vector<int> panels;           ///< the separated panels (aft of each row's line)
  std::vector<double> separation_x;  ///< per row: the line's x [m] (the row's end if attached)
  std::vector<std::string> kind;     ///< per row: "laminar", "turbulent", "stratford" or "attached"
};

/// Along each row the tangential speed at the centroids (`velocity_gff_mps`, one per panel
/// of the mesh, its normal part removed), arc length from the row's first centroid plus
/// that centroid's distance from the stem's attachment (s = 0, u_e = 0: the row's start
/// less one panel), and `criterion` (kBoundaryLayer or kStratford; kAngle has no meaning on
/// a hull and is refused by the options).
LeeSeparation lee_topside_separation(const std::vector<std::vector<int>>& rows,
                                     const std::vector<Panel>& panels,
                                     const std::vector<Vec3>& velocity_gff_mps,
                                     SeparationCriterion criterion);

/// The base flow's spec on the transom and the lee topside's separated panels: v up (z), u
/// the unfolded surface coordinate, across the transom from its windward edge and on
/// forward along the lee topside (the distance aft of the transom's x), both mapped to
/// [-1, 1]; otherwise as base_flow_spec.
BubbleSpec unfolded_base_flow_spec(const BodySolver& solver, int body, const std::vector<int>& transom,
                                   const std::vector<int>& topside, int lee_sign, int modes, double speed_mps,
                                   bool outflow_only);

}  // namespace telltale::bodies
