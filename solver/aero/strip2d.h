// SPDX-License-Identifier: GPL-3.0-or-later
// 2-D strip mode: the steady limit of the ring lattice on an infinitely long, spanwise
// uniform strip. Every ring's spanwise segment becomes a point vortex at the ring edge
// (ring_edges() with the lattice's own LayoutRule), the collocation points and normals
// are those of the 3-D lattice, and the last ring's trailing segment is cancelled by the
// steady wake (Kutta). Used for validation A1 / B1 (2-D sections) and by the 3-D tests
// as the strip reference.
#pragma once
#include <vector>

#include "aero/options.h"
#include "core/types.h"

namespace telltale::aero {

struct Strip2dResult {
  double Cl = 0.0;                      ///< lift / (q c), normal to the onset flow
  double Cd = 0.0;                      ///< drag / (q c), along the onset flow (0 in potential flow)
  double Cm_le = 0.0;                   ///< moment about the leading edge / (q c^2), positive nose-up
  std::vector<double> vortex_x_over_c;  ///< chordwise position of each vortex
  std::vector<double> vortex_strength;  ///< Gamma_k / (U c), counter-clockwise positive
  std::vector<double> collocation_x_over_c;
  /// Loading Cp_lower - Cp_upper at each collocation point (positive where it lifts).
  std::vector<double> loading_cp;
};

/// Steady 2-D solution for a camber line (x, y) in the section plane given leading edge
/// (index 0) to trailing edge, onset flow at alpha_deg to the chord line (LE -> TE).
/// Throws ValidationError for fewer than 2 points or a zero chord.
Strip2dResult solve_strip_2d(const std::vector<Eigen::Vector2d>& camber_line, double alpha_deg,
                             LatticeLayout layout);

}  // namespace telltale::aero
