// SPDX-License-Identifier: GPL-3.0-or-later
// Fibre layout presets a sail designer recognises (all in mould parameters (u, v)):
// cross-cut, radial from the three corners, load-path "string" fans; free-form fibres are
// plain Fibre polylines.
#pragma once
#include <vector>

#include "structure/membrane.h"

namespace telltale::structure {

/// Sail corners in (u, v): tack (0,0), clew (1,0), head (0,1) (top of the luff).
enum class SailCorner { kTack, kClew, kHead };
Vec2 corner_uv(SailCorner c);

/// `count` straight fibres along u (across the chord) at equally spaced v (cross-cut).
std::vector<Fibre> cross_cut_layout(int count, double strength_N_each);

/// `count` straight fibres fanning out from `corner` to equally spaced points on the two
/// sail edges that do not meet at that corner (a radial panel layout).
std::vector<Fibre> radial_layout(SailCorner corner, int count, double strength_N_each);

/// Load-path "string" fan: like radial, but each fibre is a curve (quadratic Bezier through
/// `segments` points) bowed sideways by `bow` x its length, as laminated string sails lay them.
std::vector<Fibre> string_layout(SailCorner corner, int count, double strength_N_each, double bow = 0.08,
                                 int segments = 16);

/// All three corners' radial fans together.
std::vector<Fibre> tri_radial_layout(int count_per_corner, double strength_N_each);

}  // namespace telltale::structure
