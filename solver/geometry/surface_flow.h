// SPDX-License-Identifier: GPL-3.0-or-later
// Surface flow of one face of a sail: the bilinear surface of its grid, and streamlines
// of that face traced in the sail's (u, v) parameter space. The panel velocities (one
// per panel, at its collocation point) are projected onto each panel's tangent plane,
// mapped to parameter space, interpolated bilinearly between panel centres and
// integrated with RK4 from the seeds until the line leaves the sail (leech, head, foot
// or luff), stalls (stagnation) or reaches the step limit. One tracer for the GUI's
// streamlines and the boundary layer's (docs/architecture.md "Definitions").
#pragma once
#include <string>
#include <vector>

#include "core/types.h"
#include "geometry/mesh.h"  // GridParameters

namespace telltale::geometry {

/// The two faces of a sail. The windward normal is dP/du x dP/dv (geometry/mesh.h).
enum class Face { kWindward, kLeeward };

/// Why a line ended.
enum class FlowStop {
  kLeech,       ///< left through u = 1
  kHead,        ///< left through v = 1
  kFoot,        ///< left through v = 0
  kLuff,        ///< left through u = 0 (flow reversed towards the luff)
  kStagnation,  ///< the tangential speed fell below min_speed_mps, or the direction reversed
  kStepLimit,   ///< max_steps taken (a closed recirculation)
};
std::string to_string(FlowStop stop);

/// A seed in the sail's parameter space: u luff (0) -> leech (1), v foot (0) -> head (1).
struct FlowSeed {
  double u = 0.0;
  double v = 0.0;
};

struct TraceOptions {
  double step_cells = 0.2;      ///< RK4 step length in grid cells (parameter space)
  int max_steps = 2000;         ///< per line: a closed recirculation cannot loop forever
  double min_speed_mps = 1e-6;  ///< a line stops where the tangential speed falls below this
};

/// One streamline, seed first. Every vector has one entry per point.
struct FlowLine {
  std::vector<double> u, v;        ///< parameter-space positions
  std::vector<double> s_m;         ///< arc length on the surface from the seed (0 at the seed)
  std::vector<Vec3> points_gff_m;  ///< on the bilinear surface
  std::vector<Vec3> normal_gff;    ///< unit normal of the traced face (out of the sail)
  std::vector<double> speed_mps;   ///< tangential speed (bilinear between panel centres)
  FlowStop stop = FlowStop::kStepLimit;
};

/// The (u, v) of the grid's node lines. `params` empty (both vectors empty): the grid's
/// own index fractions u = i / (ni - 1), v = j / (nj - 1). Otherwise u has ni and v has
/// nj increasing values from 0 to 1 (mesh_parameters(...) of the mesh the grid came
/// from; a flying shape keeps its mould's). Throws ValidationError otherwise.
void validate(const StructuredGrid& grid, const GridParameters& params);

/// The bilinear surface point at (u, v), clamped to the sail.
Vec3 surface_point(const StructuredGrid& grid, const GridParameters& params, double u, double v);
/// Unit windward normal dP/du x dP/dv of the bilinear surface at (u, v); across a
/// collapsed edge (a sail's head point) the normal of the cell's diagonals.
Vec3 surface_normal(const StructuredGrid& grid, const GridParameters& params, double u, double v);

/// One line per seed, in the seeds' order (a line may have a single point: a seed in
/// stalled flow, or in flow leaving the sail at once). `panel_velocity_gff_mps`: the
/// face's velocity per panel, (ni-1)*(nj-1), i-fastest like the grid's panels. Throws
/// ValidationError for a velocity count that does not match the grid, bad parameters,
/// a seed outside [0, 1]^2 or non-positive step options.
std::vector<FlowLine> trace_surface_flow(const StructuredGrid& grid, const GridParameters& params, Face face,
                                         const std::vector<Vec3>& panel_velocity_gff_mps,
                                         const std::vector<FlowSeed>& seeds,
                                         const TraceOptions& options = {});

}  // namespace telltale::geometry
