// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/detail/loads.h"

#include "geometry/centre_of_effort.h"

namespace telltale::aero {

std::vector<Vec3> segment_midpoints(const SurfaceLattice& L) {
  std::vector<Vec3> m(static_cast<size_t>(L.rings.segment_count()));
  Vec3 a, b;
  for (int s = 0; s < L.rings.segment_count(); ++s) {
    L.rings.segment_ends(s, a, b);
    m[size_t(s)] = 0.5 * (a + b);
  }
  return m;
}

namespace {

/// Kutta-Joukowski on every bound segment: dF = rho Gamma V_m x l (paper eq. 8,
/// discretised on the ring edges).
std::vector<Vec3> segment_forces(const SurfaceLattice& L, const std::vector<double>& seg_gamma,
                                 const std::vector<Vec3>& v_mid, double rho, Vec3& moment) {
  std::vector<Vec3> f(seg_gamma.size());
  Vec3 a, b;
  for (int s = 0; s < L.rings.segment_count(); ++s) {
    L.rings.segment_ends(s, a, b);
    f[size_t(s)] = rho * seg_gamma[size_t(s)] * v_mid[size_t(s)].cross(b - a);
    moment += (0.5 * (a + b)).cross(f[size_t(s)]);
  }
  return f;
}

}  // namespace

void fill_surface_snapshot(const SurfaceLattice& L, const double* gamma, const double* gamma_prev,
                           const std::vector<Vec3>& v_colloc, const std::vector<Vec3>& v_mid,
                           const LoadContext& ctx, SurfaceSnapshot& out) {
  const int np = L.panels_i * L.panels_j;
  const std::vector<double> g(gamma, gamma + np);
  std::vector<double> seg_gamma = L.rings.segment_strengths(g);
  // The shed line carries Gamma_TE(n) - Gamma_TE(n-1): vorticity shed this step, part of
  // the free (force-free) wake, so neither a Kutta-Joukowski force nor surface vorticity.
  for (int j = 0; j < L.panels_j; ++j) seg_gamma[size_t(L.rings.span_segment(L.panels_i, j))] = 0.0;
  out.panels_i = L.panels_i;
  out.panels_j = L.panels_j;
  out.ring_strength_m2ps = g;
  out.panel_centre_gff_m = L.panel_centre;
  out.collocation_gff_m = L.collocation;
  out.normal_gff = L.normal;
  out.panel_area_m2 = L.panel_area_m2;
  out.mean_velocity_gff_mps = v_colloc;
  for (auto* v : {&out.windward_velocity_gff_mps, &out.leeward_velocity_gff_mps, &out.panel_force_gff_N})
    v->assign(size_t(np), Vec3::Zero());
  for (auto* v : {&out.cp_windward, &out.cp_leeward, &out.delta_cp}) v->assign(size_t(np), 0.0);
  out.loads.moment_gff_Nm.setZero();
  const std::vector<Vec3> fseg = segment_forces(L, seg_gamma, v_mid, ctx.rho_kgm3, out.loads.moment_gff_Nm);

  std::vector<int> users(seg_gamma.size(), 0);  // rings sharing each segment
  int seg[4];
  double sign[4];
  for (int r = 0; r < np; ++r) {
    L.rings.ring_segments(r, seg, sign);
    for (int k = 0; k < 4; ++k) ++users[size_t(seg[k])];
  }
  const double VR2 = ctx.V_R_mps * ctx.V_R_mps;
  Vec3 a, b;
  for (int r = 0; r < np; ++r) {
    const auto p = size_t(r);
    L.rings.ring_segments(r, seg, sign);
    Vec3 omega_area = Vec3::Zero();  // sheet vorticity x area, half of each edge segment
    for (int k = 0; k < 4; ++k) {
      L.rings.segment_ends(seg[k], a, b);
      omega_area += 0.5 * seg_gamma[size_t(seg[k])] * (b - a);
      out.panel_force_gff_N[p] += fseg[size_t(seg[k])] / users[size_t(seg[k])];
    }
    // Velocity jump V_W - V_L = omega x n across the sheet (n to windward).
    const Vec3 jump = (omega_area / L.ring_area_m2[p]).cross(L.normal[p]);
    out.windward_velocity_gff_mps[p] = v_colloc[p] + 0.5 * jump;
    out.leeward_velocity_gff_mps[p] = v_colloc[p] - 0.5 * jump;
    // Cp = 1 - (V/V_R)^2 - H(z), H = 1 - |V_A(z)|^2 / V_R^2 (paper eq. 3 and docs/theory.md §1).
    const double VA2 = ctx.onset->apparent_velocity_gff_mps(L.collocation[p].z()).squaredNorm();
    out.cp_windward[p] = (VA2 - out.windward_velocity_gff_mps[p].squaredNorm()) / VR2;
    out.cp_leeward[p] = (VA2 - out.leeward_velocity_gff_mps[p].squaredNorm()) / VR2;
    out.delta_cp[p] = out.cp_leeward[p] - out.cp_windward[p];
    // Unsteady term: p_W - p_L gains -rho d(phi_W - phi_L)/dt = rho dGamma/dt, so the
    // force along n (to windward) is -rho dGamma/dt A (derivation in tests/aero).
    const double dgdt = (gamma[r] - gamma_prev[r]) / ctx.dt_s;
    const Vec3 fu = -ctx.rho_kgm3 * dgdt * L.ring_area_m2[p] * L.normal[p];
    out.panel_force_gff_N[p] += fu;
    out.loads.moment_gff_Nm += L.panel_centre[p].cross(fu);
  }
  out.strip_force_gff_N.assign(size_t(L.panels_j), Vec3::Zero());
  out.loads.force_gff_N.setZero();
  for (int r = 0; r < np; ++r) {
    out.strip_force_gff_N[size_t(r / L.panels_i)] += out.panel_force_gff_N[size_t(r)];
    out.loads.force_gff_N += out.panel_force_gff_N[size_t(r)];
  }
}

Loads make_loads(const Vec3& F, const Vec3& M, const LoadContext& ctx) {
  Loads l;
  l.force_gff_N = F;
  l.moment_gff_Nm = M;
  const Vec3 U = ctx.wind_dir_gff;
  // Lift normal to the reference apparent wind in the horizontal plane, positive to
  // leeward on either tack (towards +Y on port tack, beta > 0).
  Vec3 lift_dir = Vec3::UnitZ().cross(U);
  if (U.y() < 0.0) lift_dir = -lift_dir;
  const double qS = ctx.q_Pa() * ctx.S_R_m2;
  l.lift_N = F.dot(lift_dir);
  l.drag_N = F.dot(U);
  l.CL = l.lift_N / qS;
  l.CD = l.drag_N / qS;
  l.thrust_N = -F.x();
  l.side_force_N = F.y();
  l.heeling_moment_Nm = M.x();
  l.yawing_moment_Nm = M.z();
  l.centre_of_effort_gff_m = geometry::centre_of_effort_gff_m(F, M, ctx.y_ref_m);
  return l;
}

}  // namespace telltale::aero
