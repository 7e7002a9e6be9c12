// SPDX-License-Identifier: GPL-3.0-or-later
// The overlays of one solver step (viz/overlay_content.h), built on the run's worker
// thread: the streamline tracing happens here, so the GUI thread only copies arrays.
#pragma once
#include "coupling/runner.h"
#include "viz/overlay_content.h"
#include "viz/streamlines.h"

namespace telltale::viz {

struct OverlayOptions {
  /// The run's onset flow (aero::UnsteadySolver::onset_flow; not owned, used only during
  /// the call): the wind arrow at the masthead. None: no wind arrow.
  const wind::OnsetFlow* onset = nullptr;
  /// q_ref x A_ref [N] (the lattice's reference dynamic pressure and area): the force arrows'
  /// scale is fitted to it (C_F = 1), so it stays the same over a run. <= 0: fitted to the
  /// largest force of the step, as for a single picture.
  double reference_force_N = 0.0;
  /// The project's mast body, when it has one: drawn as its axis.
  std::optional<bodies::MastSpec> mast;
  int seed_rows = 9;  ///< streamlines per face per sail, seeded along the luff
  double ghost_min_deflection_m =
      1e-3;  ///< the mould is drawn as a ghost once the flying shape moved this far
};

/// `slice` (the survey's own, or one cut from its volume: aero::cut_slice) as `out`'s flow
/// slice, coloured by V / V_R of `survey`, with where it is for the legend. A slice with no
/// points clears it.
void set_flow_slice(OverlayContent& out, const aero::FlowSurvey& survey, const aero::FlowSlice& slice);

/// Streamlines need aero results on the grid drawn (flying, or the mould before the
/// flying shape exists); the ghost needs a flying shape; cords need the structure's
/// cords; forces need aero results. What a step lacks is left empty.
OverlayContent overlays_from_snapshot(const coupling::Snapshot& snapshot, const OverlayOptions& options = {});

/// Before any run: the mast line and the apparent-wind arrow over the trimmed moulds
/// (the grids drawn, as the run's first step has them), from the same definitions as
/// overlays_from_snapshot; everything else is left empty.
OverlayContent overlays_for_moulds(const std::vector<StructuredGrid>& moulds, const OverlayOptions& options);

/// Length of the luff (i = 0 column) of a grid [m].
double luff_length_m(const StructuredGrid& grid);

}  // namespace telltale::viz
