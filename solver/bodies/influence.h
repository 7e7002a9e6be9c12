// SPDX-License-Identifier: GPL-3.0-or-later
// Influence of a flat panel carrying a unit constant source or a unit constant normal
// doublet (docs/theory.md §3; Hess & Smith 1967, Katz & Plotkin "Low-Speed Aerodynamics"
// §10.4, Newman 1986 "Distributions of sources and normal dipoles over a quadrilateral
// panel"). Conventions (n the panel's outward normal, Q on the panel, r = |P - Q|):
//   source  sigma: phi = -(sigma / 4 pi) int 1/r dS        (outflow sigma, jump of d phi/dn)
//   doublet mu:    phi = +(mu / 4 pi) int n.(P - Q)/r^3 dS (jump phi(+n side) - phi(-n) = mu)
// so a unit doublet is +1/2 just outside its panel and -1/2 just inside.
#pragma once
#include "bodies/panel.h"

namespace telltale::bodies {

/// Potentials [m^2/s per unit strength] at a point.
struct PotentialInfluence {
  double source = 0.0;
  double doublet = 0.0;
};

/// Velocities [m/s per unit strength] at a point.
struct VelocityInfluence {
  Vec3 source = Vec3::Zero();
  Vec3 doublet = Vec3::Zero();
};

/// Where the exact formulas give way to the point monopole and dipole: beyond
/// far_ratio panel diameters from the centroid (relative error about (d/r)^2 / 24 for the
/// source potential of a square; see docs/bodies.md).
struct InfluenceOptions {
  double far_ratio = 5.0;
};

/// At a point off the panel, or at the panel's own centroid approached from inside
/// (`self_inside`: the doublet's -1/2, the source's in-plane value).
PotentialInfluence potential_influence(const Panel& panel, const Vec3& point_gff_m,
                                       const InfluenceOptions& opt, bool self_inside = false);

/// At a point off the panel (not on its edges).
VelocityInfluence velocity_influence(const Panel& panel, const Vec3& point_gff_m,
                                     const InfluenceOptions& opt);

/// The exact formulas everywhere (for tests of the far-field switch).
PotentialInfluence potential_influence_exact(const Panel& panel, const Vec3& point_gff_m, bool self_inside);
VelocityInfluence velocity_influence_exact(const Panel& panel, const Vec3& point_gff_m);

}  // namespace telltale::bodies
