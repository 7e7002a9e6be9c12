// SPDX-License-Identifier: GPL-3.0-or-later
// Pressure force and moment of a body's panels (docs/bodies.md "Forces"): each flat panel
// carries -q Cp n dS at its centroid. The one definition the lattice's bodies
// (aero/body_coupling.cpp) and the body tests use.
#pragma once
#include <vector>

#include "bodies/panel.h"

namespace telltale::bodies {

struct PressureLoads {
  Vec3 force_N = Vec3::Zero();
  Vec3 moment_Nm = Vec3::Zero();  ///< about the origin
  std::vector<Vec3> panel_force_N;
};

/// q_Pa: the dynamic pressure Cp refers to. Panels and cp in the same order.
PressureLoads pressure_loads(const std::vector<Panel>& panels, const std::vector<double>& cp, double q_Pa);

}  // namespace telltale::bodies
