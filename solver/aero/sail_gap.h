// SPDX-License-Identifier: GPL-3.0-or-later
// How close two lifting surfaces come (docs/bad-input.md: a trim that lays one sail on
// another; docs/vpp.md §5.1c). The lattice puts a wake point that crossed a sail back at
// Options::wake_standoff_fraction of a panel from it (aero/options.h); two sails closer
// than that have no room for the wake between them: a near-wake ring of one lies on the
// other's surface, the influence matrix is nearly singular and the run diverges (a genoa's
// leech laid onto an eased main). The one measure of it: the coupled Runner refuses such a
// trim before its first step (at the start and after apply_trim), the best-trim table
// through it, and a divergence message names the closest pair by it.
#pragma once
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"

namespace telltale::aero {

/// The smallest gap between two grids [m]: every node of one to the other's panels (the
/// distance to the panel's plane, the normal of its diagonals, where the node's foot falls
/// inside the panel, else to its nearest corner), both ways.
double surface_gap_m(const StructuredGrid& a, const StructuredGrid& b);

/// The mean panel size of a grid [m]: the mean over its panels of half the sum of the
/// panel's first chordwise and spanwise sides.
double mean_panel_size_m(const StructuredGrid& g);

/// Two surfaces' gap: grids a and b (indices into the list measured), the gap and the
/// smaller mean panel size of the pair.
struct SurfaceGap {
  size_t a = 0, b = 0;
  double gap_m = std::numeric_limits<double>::infinity();
  double panel_m = 0.0;
  double in_panels() const { return gap_m / panel_m; }
};

/// The pair of grids with the smallest gap in panels; nullopt with fewer than two grids
/// (or none with a panel).
std::optional<SurfaceGap> closest_surfaces(const std::vector<StructuredGrid>& grids);

/// The gap below which the lattice cannot run two surfaces: `wake_standoff_fraction` of a
/// panel (the Options' own field, aero/options.h).
inline bool surfaces_touch(const SurfaceGap& g, double wake_standoff_fraction) {
  return g.in_panels() < wake_standoff_fraction;
}

/// The refusal's words: "`name_a` and `name_b` come within G m of each other (G/P panels of
/// P m), violated constraint: gap >= aero.wake_standoff_fraction = F panel (...)".
std::string touching_message(const SurfaceGap& g, const std::string& name_a, const std::string& name_b,
                             double wake_standoff_fraction);

}  // namespace telltale::aero
