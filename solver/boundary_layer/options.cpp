// SPDX-License-Identifier: GPL-3.0-or-later
#include "boundary_layer/options.h"

#include <string>

namespace telltale::boundary_layer {

Validator Options::validate(const std::string& prefix) const {
  Validator v;
  const auto f = [&](const char* name) { return prefix + name; };
  v.in_range(f("nu_m2s"), nu_m2s, 1e-8, 1e-2, " m^2/s");
  // Mack's relation covers Tu 0.01 % - 3 %: N_crit about 13.7 down to 0; beyond 20 no
  // practical flow stays laminar.
  v.in_range(f("n_crit"), n_crit, 0.0, 20.0);
  if (forced_transition_s_m) v.in_range(f("forced_transition_s_m"), *forced_transition_s_m, 0.0, 1e6, " m");
  v.in_range(f("laminar_direct_max_h"), laminar_direct_max_h, 2.3, 3.99);
  v.in_range(f("turbulent_direct_max_h"), turbulent_direct_max_h, 1.5, 3.2);
  v.in_range(f("laminar_inverse_dh_per_theta"), laminar_inverse_dh_per_theta, 1e-4, 1.0);
  v.in_range(f("turbulent_inverse_dh_per_theta"), turbulent_inverse_dh_per_theta, 1e-4, 1.0);
  v.in_range(f("max_h"), max_h, 4.5, 20.0);
  v.in_range(f("max_substep_theta"), max_substep_theta, 0.5, 1000.0);
  v.require(transition == TransitionModel::kEnvelopeEN || transition == TransitionModel::kMichel,
            f("transition") + " = " + std::to_string(static_cast<int>(transition)) +
                ", violated constraint: a TransitionModel value");
  return v;
}

}  // namespace telltale::boundary_layer
