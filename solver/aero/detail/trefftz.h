// SPDX-License-Identifier: GPL-3.0-or-later
// Induced drag in the Trefftz plane (far downstream, wake straight along the reference
// apparent wind): a check on the near-field Kutta-Joukowski drag, whose span
// efficiency converges slowly with the chordwise grid (the leading-edge suction).
#pragma once
#include <vector>

#include "aero/detail/lattice.h"
#include "aero/options.h"

namespace telltale::aero {

/// D_i of each sail [N]: (rho/2) sum_j Gamma_j (v_j . n_j) ds_j over the strips j of its
/// trailing edge, v_j the velocity of all trailing vortices (and mirror images) in the
/// Trefftz plane. te_strength[s][j]: trailing-edge ring strength of strip j of sail s.
/// Also the Trefftz-plane lift rho V sum_j Gamma_j (ds_j x U) . (-n_j), consistent with it.
struct TrefftzLoads {
  std::vector<double> induced_drag_N, lift_N;
};
TrefftzLoads trefftz_loads(const std::vector<SurfaceLattice>& surfaces,
                           const std::vector<std::vector<double>>& te_strength, const Vec3& wind_dir_gff,
                           double speed_mps, double rho_kgm3, bool mirror);

}  // namespace telltale::aero
