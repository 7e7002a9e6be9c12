// SPDX-License-Identifier: GPL-3.0-or-later
// Start of a laminar march: the self-similar (Falkner-Skan, ue ~ x^m) solution of the
// two-equation method itself, so that the march starts on its own solution and carries
// no start-up transient (a sharp edge: m ~ 0, Blasius; a stagnation point: m = 1).
#pragma once

namespace telltale::boundary_layer {

struct SimilarStart {
  double h;       ///< shape parameter of the similar profile
  double q;       ///< Re_theta^2 / Re_x of the similar profile
  double m_used;  ///< the pressure-gradient exponent after clamping
};

/// Similar solution for the exponent m, clamped to [-0.085, 2] (the method's own
/// Falkner-Skan separation is at m = -0.09).
SimilarStart similar_start(double m);

}  // namespace telltale::boundary_layer
