// SPDX-License-Identifier: GPL-3.0-or-later
// Options of the 2-D integral boundary-layer march (docs/theory.md §4); they validate
// themselves (Ceres style: every message names the field, the value and the limit).
#pragma once
#include <optional>
#include <string>

#include "core/constants.h"
#include "core/validation.h"

namespace telltale::boundary_layer {

/// Free transition criterion (docs/validation.md C3).
enum class TransitionModel {
  /// e^N envelope of Drela & Giles 1987: transition where N reaches n_crit (default).
  kEnvelopeEN,
  /// Michel: Re_theta >= 2.9 Re_x^0.4, Re_x = ue s / nu with s from the start.
  kMichel,
};

struct Options {
  double nu_m2s = constants::kNuAir_m2s;  ///< kinematic viscosity (air, docs/theory.md §1)

  TransitionModel transition = TransitionModel::kEnvelopeEN;
  /// Critical amplification exponent. 9 stands for a freestream turbulence of about
  /// 0.07 %: Mack's relation N_crit = -8.43 - 2.4 ln(Tu) (Tu as a fraction).
  double n_crit = 9.0;
  /// Forced transition (a trip) at this arc length [m]; free transition still applies
  /// upstream of it.
  std::optional<double> forced_transition_s_m;

  /// The direct march (U_e prescribed) is kept while H stays below these values
  /// (Drela & Giles 1987: 3.8 laminar, 2.5 turbulent, below the H* minima where the
  /// direct problem is singular); above them each step is solved in inverse mode.
  double laminar_direct_max_h = 3.8;
  double turbulent_direct_max_h = 2.5;
  /// In inverse mode, the growth of H per momentum thickness of arc length allowed in
  /// a separated laminar layer, and the fall allowed in a turbulent one (its
  /// reattachment). The values of Drela's inverse start-up march.
  double laminar_inverse_dh_per_theta = 0.03;
  double turbulent_inverse_dh_per_theta = 0.15;
  /// Upper bound of H in a separated region (a reverse-flow layer; the closures are
  /// fitted up to about this value).
  double max_h = 10.0;
  /// Each interval is split into sub-steps no longer than this many momentum
  /// thicknesses, so that the march does not depend on how coarse the input is.
  double max_substep_theta = 20.0;

  Validator validate(const std::string& prefix = "boundary_layer.") const;
};

}  // namespace telltale::boundary_layer
