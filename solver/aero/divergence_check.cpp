// SPDX-License-Identifier: GPL-3.0-or-later
// Divergence caught at the step where it appears, before the step's result is handed out
// (docs/bad-input.md): a non-finite or runaway ring strength right after the solve, and the
// likely cause named in every divergence message (two sails on top of each other, which
// the lattice cannot separate, or a wake vortex passing through a sail).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "aero/detail/solver_impl.h"
#include "aero/sail_gap.h"
#include "core/run.h"

namespace telltale::aero {

std::string SolverImpl::likely_cause() const {
  // Two lifting surfaces closer than the wake's standoff somewhere (aero/sail_gap.h, the
  // measure the coupled Runner refuses a trim by): their rings are (nearly) the same rings,
  // the system is (nearly) singular and their wakes sit on each other.
  std::vector<StructuredGrid> grids;
  std::vector<ComponentId> ids;
  for (const Component& c : config.components())
    if (c.kind == ComponentKind::kLiftingSurface) grids.push_back(c.grid), ids.push_back(c.id);
  if (const auto g = closest_surfaces(grids); g && surfaces_touch(*g, opt.wake_standoff_fraction))
    return "likely cause: " +
           touching_message(*g, config.field(ids[g->a]), config.field(ids[g->b]), opt.wake_standoff_fraction);
  return "likely cause: a wake vortex passing through a sail or very close to it (a shorter time step, "
         "aero.wake_row_chords, or a larger aero.convection_core_fraction damps it), or an "
         "ill-conditioned influence matrix (a sail folded onto itself)";
}

void SolverImpl::check_ring_strengths(const Eigen::VectorXd& g) const {
  const int step = steps + 1;  // the step being solved
  if (!g.allFinite())
    throw DivergenceError(step, DivergedQuantity::kRingStrength,
                          "aero: non-finite ring strength at step " + std::to_string(step) +
                              " (singular influence matrix or non-finite onset flow); " + likely_cause());
  // Runaway: a ring's strength is the circulation it carries, |Gamma| ~ C_L V c / 2 with
  // C_L <= ~2 for any sail; the bound is the wake-speed limit's multiple of the flow speed V
  // (the larger of V_R and the onset speed at the sails) times the mean chord: C_L ~ 100
  // with the default 50, far beyond any flow the lattice represents.
  double V = V_R_mps;
  for (const SurfaceLattice& L : surfaces)
    for (const Vec3& p : L.collocation) V = std::max(V, onset->apparent_velocity_gff_mps(p.z()).norm());
  const double limit = opt.divergence_speed_ratio * V * mean_chord_m;
  for (size_t s = 0; s < surfaces.size() && s < layout.blocks.size(); ++s) {
    const auto& blk = layout.blocks[s];
    const double m = g.segment(blk.offset, blk.size).cwiseAbs().maxCoeff();
    if (m > limit) {
      std::ostringstream os;
      os << "aero: ring strength " << m << " m^2/s of " << config.field(config.components()[s].id)
         << " exceeds " << opt.divergence_speed_ratio << " x flow speed x mean chord = " << limit
         << " m^2/s at step " << step << "; " << likely_cause();
      throw DivergenceError(step, DivergedQuantity::kRingStrength, os.str());
    }
  }
}

void SolverImpl::check_forces(const StepResult& r) const {
  // A slow drift to absurd but finite loads (a flying shape or a transpiration that does not
  // settle, a wake vortex parked on a sail) stays below the ring-strength and wake-speed
  // bounds for many steps. The force bound is physical: no sail carries more than ~3 times
  // its area times the dynamic pressure of the fastest onset flow on it (C_L <= ~2 with its
  // drag; the impulsive start's first step, its added-mass peak, measured 2.7 on the default
  // sloop's jib), so Options::divergence_force_coefficient (10) x that is a runaway.
  const LoadContext ctx = load_context();
  for (size_t s = 0; s < surfaces.size() && s < r.surfaces.size(); ++s) {
    const SurfaceLattice& L = surfaces[s];
    double V = 0.0, area = 0.0;
    for (const Vec3& p : L.collocation) V = std::max(V, onset->apparent_velocity_gff_mps(p.z()).norm());
    for (double a : L.panel_area_m2) area += a;
    const double qA = 0.5 * ctx.rho_kgm3 * V * V * area;
    const double F = r.surfaces[s].loads.force_gff_N.norm();
    if (!(qA > 0.0) || F <= opt.divergence_force_coefficient * qA) continue;
    std::ostringstream os;
    os << "aero: force of " << config.field(config.components()[s].id) << " |F| = " << F << " N is " << F / qA
       << " x its area x the largest onset dynamic pressure on it (" << area << " m^2 x " << qA / area
       << " Pa), violated constraint: <= aero.divergence_force_coefficient = "
       << opt.divergence_force_coefficient << " (no sail carries more than ~3) at step " << r.step
       << "; likely cause: loads drifting step by step, from a flying shape that does not settle (in a "
          "coupled run, a smaller coupling.damping) or a transpiration that grows, or "
       << likely_cause().substr(std::string("likely cause: ").size());
    throw DivergenceError(r.step, DivergedQuantity::kForce, os.str());
  }
}

}  // namespace telltale::aero
