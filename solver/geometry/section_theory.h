// SPDX-License-Identifier: GPL-3.0-or-later
// Thin-aerofoil theory on a cut section (a stripe of a mould or a flying shape): the
// zero-lift angle and the 2-D lift slope's ideal lift, so a shape change can be read as
// an angle change. Used to check that the coupled loop's force changes follow from the
// flying shape it computed (docs/validation-a3.md), and by sailmakers as "how much
// angle of attack a stripe's shape is worth".
#pragma once
#include <vector>

#include "core/types.h"

namespace telltale::geometry {

/// Zero-lift angle [deg] of a section (points luff -> leech, any orientation in space;
/// at least 3 points, chordwise positions increasing along the chord) by thin-aerofoil
/// theory: alpha_L0 = -(1/pi) * integral_0^pi (dy/dx) (cos theta - 1) d theta with
/// x = (1 - cos theta) / 2, the section taken as piecewise linear between its points
/// (the integral of each segment exact). y is the offset from the chord line towards
/// the side of the section's largest offset, so a normally cambered section gives a
/// negative angle whichever tack it is on. Parabolic arc 4 f x (1 - x): -2 f [rad]
/// exactly in the limit of many points; NACA a=0.8 mean line: -7.5793 deg per unit
/// design Cl (docs/validation.md B1).
/// Throws ValidationError for fewer than 3 points, a non-finite point, a zero chord,
/// or points that go backwards along the chord.
double thin_aerofoil_zero_lift_angle_deg(const std::vector<Vec3>& section_gff_m);

}  // namespace telltale::geometry
