// SPDX-License-Identifier: GPL-3.0-or-later
// Surface velocities, pressures and forces of a sail (docs/theory.md §3; paper eqs. 3-8).
#pragma once
#include <vector>

#include "aero/detail/lattice.h"
#include "aero/solver.h"
#include "wind/onset_flow.h"

namespace telltale::aero {

struct LoadContext {
  double rho_kgm3 = 1.225;
  double dt_s = 1.0;
  double V_R_mps = 1.0;
  double S_R_m2 = 1.0;
  Vec3 wind_dir_gff = Vec3::UnitX();  ///< horizontal unit vector of V_A(z_ref)
  double y_ref_m = 0.0;               ///< plane of the centre of effort (geometry/centre_of_effort.h)
  const wind::OnsetFlow* onset = nullptr;
  double q_Pa() const { return 0.5 * rho_kgm3 * V_R_mps * V_R_mps; }
};

/// Fills the per-panel fields and the surface's force and moment (out.loads.force_gff_N,
/// moment_gff_Nm; the rest of out.loads is make_loads' job).
/// gamma / gamma_prev: this sail's ring strengths now and one step ago;
/// v_colloc: total velocity at the collocation points; v_mid: at the segment midpoints
/// (RingGrid segment order).
void fill_surface_snapshot(const SurfaceLattice& L, const double* gamma, const double* gamma_prev,
                           const std::vector<Vec3>& v_colloc, const std::vector<Vec3>& v_mid,
                           const LoadContext& ctx, SurfaceSnapshot& out);

/// Segment midpoints of a sail lattice (RingGrid segment order).
std::vector<Vec3> segment_midpoints(const SurfaceLattice& L);

/// Coefficients and axes of a force / moment pair (docs/theory.md §1 reference quantities).
Loads make_loads(const Vec3& force_gff_N, const Vec3& moment_gff_Nm, const LoadContext& ctx);

}  // namespace telltale::aero
