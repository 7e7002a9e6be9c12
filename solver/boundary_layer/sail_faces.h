// SPDX-License-Identifier: GPL-3.0-or-later
// The boundary layer on both faces of a sail panel grid (docs/theory.md §4): one march per
// spanwise strip and face, chordwise from the luff (a sharp edge) to the leech, with the
// face speed at the panels as the edge velocity. The chordwise line stands for the surface
// streamline (tracing it across strips is not done yet).
#pragma once
#include <span>
#include <vector>

#include "boundary_layer/march.h"
#include "core/types.h"

namespace telltale::boundary_layer {

/// Per-panel layer of one face, indexed like the aero panels: p = j * panels_i + i.
struct FaceLayer {
  std::vector<double> cf;  ///< on the local face speed
  std::vector<double> delta_star_m;
  std::vector<double> theta_m;
  std::vector<double> h;
  std::vector<FlowState> state;
  std::vector<double> transition_s_m;  ///< per strip j; -1 where the strip stays laminar
};

struct SailLayers {
  int panels_i = 0;
  int panels_j = 0;
  FaceLayer windward;
  FaceLayer leeward;
  int degraded_strips = 0;  ///< marches whose Termination was kDegraded
};

/// Marches every strip of both faces. panel_centre_gff_m, windward/leeward velocities:
/// panels_i x panels_j values each (aero::SurfaceSnapshot's fields). Throws ValidationError
/// for mismatched sizes or invalid options.
SailLayers march_sail_faces(int panels_i, int panels_j, std::span<const Vec3> panel_centre_gff_m,
                            std::span<const Vec3> windward_velocity_gff_mps,
                            std::span<const Vec3> leeward_velocity_gff_mps, const Options& options = {});

}  // namespace telltale::boundary_layer
