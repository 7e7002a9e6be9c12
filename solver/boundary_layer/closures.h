// SPDX-License-Identifier: GPL-3.0-or-later
// Closure relations of the two-equation integral boundary layer (docs/theory.md §4).
// Incompressible forms (Mach 0, so the kinematic shape parameter H_k equals H).
// Sources: Drela & Giles 1987, AIAA J. 25(10) 1347-1355 (laminar closures, turbulent
// H*, e^N envelope), Swafford 1983 via Drela & Giles (turbulent Cf), Drela 1989,
// "XFOIL", Low Reynolds Number Aerodynamics, Springer LNE 54 (lag equation, turbulent
// dissipation). Written from the published equations.
#pragma once

namespace telltale::boundary_layer {

/// Closure values at one station. cf, cd are the skin friction and dissipation
/// coefficients on the edge velocity: tau_w / (rho ue^2 / 2), D / (rho ue^3).
struct Closure {
  double h_star;  ///< kinetic-energy shape parameter theta* / theta
  double cf;
  double cd;
  double sqrt_ctau_eq;  ///< equilibrium shear-stress coefficient^(1/2) (turbulent only)
  double delta_m;       ///< shear-layer thickness for the lag equation (turbulent only) [m]
};

/// Laminar closures (Drela & Giles 1987, fits of the Falkner-Skan profiles).
Closure laminar_closure(double h, double re_theta);

/// Turbulent closures; sqrt_ctau is the lagged shear-stress coefficient^(1/2) that sets
/// the outer-layer dissipation (Drela 1989).
Closure turbulent_closure(double h, double re_theta, double theta_m, double sqrt_ctau);

/// H0 of the turbulent H* fit, where H* has its minimum (the turbulent singular point of
/// the direct march): 3 + 400 / Re_theta, at most 4 (Drela & Giles 1987).
double turbulent_h0(double re_theta);

/// e^N envelope (Drela & Giles 1987): dN/ds [1/m] for the local laminar profile.
/// Zero below the critical Re_theta of the profile family.
double amplification_rate_per_m(double h, double re_theta, double theta_m);

/// Critical log10(Re_theta) of the envelope method (Drela & Giles 1987).
double log10_re_theta_critical(double h);

/// Michel's transition criterion: Re_theta,tr = 2.9 Re_x^0.4 (docs/validation.md C3).
double michel_re_theta(double re_x);

/// Initial turbulent shear stress^(1/2) at transition: 1.8 exp(-3.3 / (H - 1)) x the
/// equilibrium value (Drela, MISES/XFOIL transition treatment).
double transition_sqrt_ctau(double h, double re_theta, double theta_m);

}  // namespace telltale::boundary_layer
