// SPDX-License-Identifier: GPL-3.0-or-later
// How close the sails of a trim come to each other (docs/vpp.md §5.1c): a trim that lays
// one sail's leech onto another (a genoa sheeted in behind an eased main) is one the
// lattice cannot run, its near-wake ring on the other sail's surface; the best-trim
// table refuses it before running. Internal to the VPP.
#pragma once
#include <vector>

#include "core/types.h"

namespace telltale::vpp::detail {

/// The smallest gap between two sails' grids [m]: every node of one to the other's
/// panels (the distance to the panel's plane where the node's foot falls inside the
/// panel, else to its nearest corner), both ways.
double sail_gap_m(const StructuredGrid& a, const StructuredGrid& b);

/// The mean panel size of a grid (the mean of its panels' chordwise and spanwise sides).
double mean_panel_size_m(const StructuredGrid& g);

/// The smallest gap between any two of the grids over the smaller mean panel size of
/// the pair; +infinity with fewer than two grids.
double smallest_gap_in_panels(const std::vector<StructuredGrid>& grids);

}  // namespace telltale::vpp::detail
