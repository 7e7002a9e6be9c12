// SPDX-License-Identifier: GPL-3.0-or-later
// The default sloop with its mast and hull (docs/bodies.md "Bodies beside the sails"):
// 200 steps without NaN and with no wake point inside a body; the mast's effect on the
// main's luff; the hull's deck under the genoa's foot against the mirror alone.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "aero/detail/body_coupling.h"
#include "aero/solver.h"
#include "bodies/body_solver.h"
#include "bodies/bubble.h"
#include "core/validation.h"
#include "sloop_bodies.h"

namespace telltale::aero {
namespace {

struct RunStats {
  StepResult last;
  int gmres_first = 0, gmres_max = 0;
  double gmres_mean = 0.0;
  double first_step_s = 0.0, step_s = 0.0;
};

RunStats run(const sloop::BodyChoice& c, int steps, const std::function<void(const StepResult&)>& each = {}) {
  const auto flow = sloop::wind();
  UnsteadySolver s(sloop::configuration(c, sloop::sail_grids()), *flow, Options{});
  RunStats r;
  double total = 0.0;
  for (int k = 0; k < steps; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    r.last = s.step();
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (k == 0)
      r.first_step_s = dt;
    else
      total += dt;
    if (k == 0) r.gmres_first = r.last.linear_iterations;
    r.gmres_max = std::max(r.gmres_max, r.last.linear_iterations);
    r.gmres_mean += r.last.linear_iterations / double(steps);
    if (each) each(r.last);
  }
  r.step_s = steps > 1 ? total / (steps - 1) : 0.0;
  return r;
}

/// Main's luff: the mean over the span of the first chordwise panel's leeward Cp (the
/// suction peak sits there) and of Delta Cp on the first three panels.
struct Luff {
  double suction_peak = 0.0;  ///< min over the strips of the luff panel's Cp_L
  double delta_cp = 0.0;      ///< area-weighted mean Delta Cp over the first 3 chordwise panels
};

Luff luff(const SurfaceSnapshot& s) {
  Luff l;
  double a = 0.0;
  for (int j = 0; j < s.panels_j; ++j) {
    l.suction_peak = std::min(l.suction_peak, s.cp_leeward[size_t(j * s.panels_i)]);
    for (int i = 0; i < 3; ++i) {
      const size_t p = size_t(j * s.panels_i + i);
      l.delta_cp += s.delta_cp[p] * s.panel_area_m2[p];
      a += s.panel_area_m2[p];
    }
  }
  l.delta_cp /= a;
  return l;
}

/// The lowest Cp a panel of these bodies may show. Potential flow round the meshes' edges
/// gives at most -26 (the example's meshes: the hull's narrow last column at the transom's
/// 90-degree edge, the stem's deck triangle; the deck under the genoa's foot vortex -17; the
/// mast -9.6 in the coupled run; the coarse meshes -13 and -7 over 200 steps; docs/bodies.md);
/// a sail's vortex through a body makes mu
/// jump by its circulation between panels a centimetre apart, Cp ~ -1e4 (the example's
/// genoa luff through the mast's top, before the solver refused it). -100 lies a factor 4
/// below the first and 100 above the second.
constexpr double kBodyCpFloor = -100.0;

TEST(SloopBodies, TwoHundredStepsNoNaNNoWakePointInsideABody) {
  sloop::BodyChoice c;
  c.mast = c.hull = true;
  c.mast_around = 16;
  c.mast_height = 24;
  c.hull_length = 24;
  c.hull_side = 4;
  c.hull_deck = 6;
  const auto flow = sloop::wind();
  const Configuration config = sloop::configuration(c, sloop::sail_grids());
  const BodyCoupling probe(config, Options{});  // the same bodies, for the inside test
  int inside = 0, checked = 0;
  double cp_min[2] = {0.0, 0.0};
  const RunStats r = run(c, 200, [&](const StepResult& s) {
    EXPECT_TRUE(s.total.force_gff_N.allFinite()) << "step " << s.step;
    for (size_t b = 0; b < 2; ++b)
      for (double cp : s.bodies[b].cp) {
        EXPECT_TRUE(std::isfinite(cp)) << "step " << s.step;
        cp_min[b] = std::min(cp_min[b], cp);
      }
    for (const WakeSnapshot& w : s.wakes)
      for (size_t k = 0; k < w.points_gff_m.size(); ++k) {
        const Vec3& x = w.points_gff_m[k];
        EXPECT_TRUE(x.allFinite()) << "step " << s.step;
        // Rows 0 and 1 are the shed line and the prescribed near-wake row (on and next to the
        // sail); every point is checked all the same.
        ++checked;
        if (probe.inside(x)) ++inside;
      }
  });
  std::printf(
      "sloop + mast %d + hull %d panels: 200 steps, %d wake points checked, %d inside a body; "
      "GMRES first %d, max %d, mean %.1f; first step %.2f s, then %.2f s/step\n",
      int(r.last.bodies[0].cp.size()), int(r.last.bodies[1].cp.size()), checked, inside, r.gmres_first,
      r.gmres_max, r.gmres_mean, r.first_step_s, r.step_s);
  std::printf("body Cp min over the 200 steps: mast %.2f, hull %.2f\n", cp_min[0], cp_min[1]);
  EXPECT_EQ(inside, 0);
  EXPECT_GT(cp_min[0], kBodyCpFloor);
  EXPECT_GT(cp_min[1], kBodyCpFloor);
}

// The example's mast and hull (resources/examples/sloop-mast-hull.json: the same meshes, mast
// 24 x 40, hull 40 x (6 + 8 + 6)): with the mast's top 0.3 m above the main's head the
// genoa's luff, on the forestay to its head at the mast's axis, pierces the mast's top and
// the run is refused; at 0.1 m (the example) the luff passes 4 cm ahead of it and every
// body panel's Cp stays above the floor over the aero window.
TEST(SloopBodies, TheExampleMastTopClearsTheGenoaLuff) {
  sloop::BodyChoice c;
  c.mast = c.hull = true;
  const auto flow = sloop::wind();
  {
    sloop::BodyChoice high = c;
    high.mast_top_above_main_head_m = 0.3;
    UnsteadySolver s(sloop::configuration(high, sloop::sail_grids()), *flow, Options{});
    try {
      s.step();
      ADD_FAILURE() << "the genoa's luff through the mast's top was accepted";
    } catch (const ValidationError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("aero.components[1]: vortex segment"), std::string::npos) << m;
      EXPECT_NE(m.find("crosses body 'mast'"), std::string::npos) << m;
    }
  }
  UnsteadySolver s(sloop::configuration(c, sloop::sail_grids()), *flow, Options{});
  double cp_min[2] = {0.0, 0.0};
  for (int k = 0; k < 40; ++k) {  // the example's aero window (relaxation from step 40)
    const StepResult r = s.step();
    for (size_t b = 0; b < 2; ++b)
      for (double cp : r.bodies[b].cp) cp_min[b] = std::min(cp_min[b], cp);
  }
  std::printf("example's bodies, 40 steps: Cp min mast %.2f, hull %.2f\n", cp_min[0], cp_min[1]);
  EXPECT_GT(cp_min[0], kBodyCpFloor);
  EXPECT_GT(cp_min[1], kBodyCpFloor);
}

}  // namespace
}  // namespace telltale::aero
namespace telltale::aero {
namespace {

struct SailNumbers {
  double main_lift_N = 0.0, main_CL = 0.0, sails_CL = 0.0, sails_CD = 0.0, sails_lift_N = 0.0;
  double genoa_CL = 0.0, main_CDi = 0.0, genoa_CDi = 0.0;
  Luff luff;
  Vec3 body_force_N = Vec3::Zero();
  int gmres_first = 0;
  double gmres_mean = 0.0, first_step_s = 0.0, step_s = 0.0;
};

/// kSteps steps (the default example's aero window: the genoa's wake is well past the main's
/// leech by step 40); bodies coarse as in the 200-step test. `lower`: each sail moved down
/// onto the mirror (its foot on Z = 0), the foot-on-the-mirror reference of validation B3.
SailNumbers numbers(const sloop::BodyChoice& c, bool lower = false) {
  constexpr int kSteps = 60;
  std::vector<StructuredGrid> grids = sloop::sail_grids();
  if (lower)
    for (StructuredGrid& g : grids) {
      double z0 = 1e9;
      for (int i = 0; i < g.ni; ++i) z0 = std::min(z0, g.at(i, 0).z());
      for (Vec3& p : g.points_gff_m) p.z() -= z0;
    }
  const auto flow = sloop::wind();
  UnsteadySolver s(sloop::configuration(c, grids), *flow, Options{});
  SailNumbers n;
  double total = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const StepResult r = s.step();
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (k == 0) {
      n.first_step_s = dt;
      n.gmres_first = r.linear_iterations;
    } else {
      total += dt;
    }
    n.gmres_mean += r.linear_iterations / double(kSteps);
    if (k + 1 < kSteps) continue;
    n.main_lift_N = r.surfaces[0].loads.lift_N;
    n.main_CL = r.surfaces[0].loads.CL;
    n.genoa_CL = r.surfaces[1].loads.CL;
    n.main_CDi = r.surfaces[0].loads.CDi_trefftz;
    n.genoa_CDi = r.surfaces[1].loads.CDi_trefftz;
    for (const SurfaceSnapshot& sn : r.surfaces) {
      n.sails_CL += sn.loads.CL;
      n.sails_CD += sn.loads.CD;
      n.sails_lift_N += sn.loads.lift_N;
    }
    n.luff = luff(r.surfaces[0]);
    for (const BodySnapshot& b : r.bodies) n.body_force_N += b.loads.force_gff_N;
  }
  n.step_s = total / (kSteps - 1);
  return n;
}

void print(const char* what, const SailNumbers& n) {
  std::printf(
      "%-26s main lift %7.1f N CL %.4f, luff Cp_L min %.3f, dCp(3 luff panels) %.3f; sails CL %.4f CD "
      "%.4f lift %.1f N; bodies F (%.1f, %.1f, %.1f) N; GMRES first %d mean %.1f; first step %.2f s, "
      "then %.2f s\n",
      what, n.main_lift_N, n.main_CL, n.luff.suction_peak, n.luff.delta_cp, n.sails_CL, n.sails_CD,
      n.sails_lift_N, n.body_force_N.x(), n.body_force_N.y(), n.body_force_N.z(), n.gmres_first, n.gmres_mean,
      n.first_step_s, n.step_s);
  std::printf("%-26s genoa CL %.4f; Trefftz CDi main %.4f genoa %.4f\n", "", n.genoa_CL, n.main_CDi,
              n.genoa_CDi);
}

sloop::BodyChoice coarse(bool mast, bool hull) {
  sloop::BodyChoice c;
  c.mast = mast;
  c.hull = hull;
  c.mast_around = 16;
  c.mast_height = 24;
  c.hull_length = 24;
  c.hull_side = 4;
  c.hull_deck = 6;
  return c;
}

// The mast just ahead of the luff: the main's luff sits in the mast's slowed flow, so its
// load near the luff falls (potential flow, no bubble yet; docs/bodies.md).
// The hull's deck 0.2 m under the genoa's foot: part of the foot-on-the-mirror benefit
// (validation B3) comes back; the sails' CL lies between the two.
TEST(SloopBodies, MastAtTheLuffAndHullUnderTheFoot) {
  const SailNumbers none = numbers(coarse(false, false));
  print("sails only", none);
  const SailNumbers mast = numbers(coarse(true, false));
  print("mast (on the mirror)", mast);
  const SailNumbers hull = numbers(coarse(false, true));
  print("hull", hull);
  const SailNumbers lowered = numbers(coarse(false, false), true);
  print("sails on the mirror", lowered);
  EXPECT_LT(mast.luff.delta_cp, none.luff.delta_cp);
  EXPECT_GT(hull.sails_CL, none.sails_CL);
  EXPECT_LT(hull.sails_CL, lowered.sails_CL);
  // The deck as an end plate: the rig's drag due to lift, CD / CL^2, lies between the gap's
  // and the foot on the mirror's too (near-field pressure drag: the Trefftz figures are the
  // sails' wakes alone and do not see the deck).
  auto k = [](const SailNumbers& n) { return n.sails_CD / (n.sails_CL * n.sails_CL); };
  std::printf("CD / CL^2: gap %.4f, deck %.4f, foot on the mirror %.4f\n", k(none), k(hull), k(lowered));
  EXPECT_LT(k(hull), k(none));
  EXPECT_GT(k(hull), k(lowered));
}

}  // namespace
}  // namespace telltale::aero

namespace telltale::aero {
namespace {

/// The main's numbers after kSteps steps with the mast on the mirror (the coarse mast of the
/// table), its lee bubble coupled (docs/bodies.md "Bubble"): from step kBubbleFrom the
/// bubble's outflow is updated each step from the run's own mast velocities
/// (bodies::CoupledBubble, the mast alone's sensitivities), separation at sep_deg from the
/// mast's stagnation line (where the run's flow meets the mast at mid-height, not the
/// apparent wind: the sails' upwash turns it), the bubble up to 0.5 m under the mast's top.
struct BubbleRun {
  double main_lift_N = 0.0, main_CL = 0.0, cp_b = 0.0, vn_min = 0.0, vn_max = 0.0, net = 0.0;
  double cp_rms = 0.0, wall_rms = 0.0, vn_change = 0.0, stagnation_deg = 0.0;
  int panels = 0;
  Luff luff;
};

BubbleRun bubble_run(double sep_deg, bool set_pressure) {
  constexpr int kSteps = 60, kBubbleFrom = 10;
  const sloop::BodyChoice c = coarse(true, false);
  const auto flow = sloop::wind();
  const Configuration config = sloop::configuration(c, sloop::sail_grids());
  UnsteadySolver s(config, *flow, Options{});
  const ComponentId mast_id = config.components().back().id;
  const bodies::BodyMesh& mesh = config.components().back().body;
  bodies::BodySolverOptions bo;
  bo.mirror_z0 = true;
  const bodies::BodySolver alone({mesh}, bo);
  double z_top = 0.0;
  for (const Vec3& v : mesh.vertices_gff_m) z_top = std::max(z_top, v.z());
  std::unique_ptr<bodies::CoupledBubble> bubble;
  BubbleRun out;
  std::vector<double> last;
  const double VR = flow->apparent_speed_mps(z_top / 2);
  for (int k = 0; k < kSteps; ++k) {
    const StepResult r = s.step();
    const BodySnapshot& m = r.bodies[0];
    if (k + 1 == kBubbleFrom) {  // the stagnation line at mid-height: the highest Cp on the front half
      const Vec3 va =
          flow->apparent_velocity_gff_mps(z_top / 2);  // (the back's high Cp is the main's luff's)
      size_t best = 0;
      double z_mid = 1e9;
      for (size_t p = 0; p < m.cp.size(); ++p)
        z_mid = std::min(z_mid, std::abs(m.panel_centre_gff_m[p].z() - z_top / 2));
      double cp_max = -1e9;
      for (size_t p = 0; p < m.cp.size(); ++p)
        if (std::abs(std::abs(m.panel_centre_gff_m[p].z() - z_top / 2) - z_mid) < 1e-9 &&
            std::abs(m.normal_gff[p].z()) < 1e-6 && m.normal_gff[p].dot(va) < 0.0 && m.cp[p] > cp_max) {
          cp_max = m.cp[p];
          best = p;
        }
      const Vec3 n = m.normal_gff[best];
      const Vec3 onset = -VR * Vec3(n.x(), n.y(), 0.0).normalized();
      out.stagnation_deg = std::atan2(onset.y(), onset.x()) * 180.0 / M_PI;
      bodies::BubbleSpec spec = bodies::mast_lee_bubble(alone, 0, onset, mesh.vertices_gff_m[0],
                                                        sep_deg * M_PI / 180.0, z_top - 0.5);
      // 16 panels round: 7-9 across the bubble resolve Legendre degrees up to about 4 (the
      // mast alone's 9 across modes need its 32 round).
      spec.modes_u = 5;
      {  // the wall flow's pressure spread over the same panels (no outflow yet)
        double a = 0.0, mean = 0.0, sum = 0.0;
        for (size_t q = 0; q < spec.panels.size(); ++q)
          if (std::abs(spec.coordinates[q].x()) >= spec.recovery_u) {
            const size_t p = size_t(spec.panels[q]);
            mean += m.cp[p] * m.panel_area_m2[p];
            a += m.panel_area_m2[p];
          }
        mean /= a;
        for (size_t q = 0; q < spec.panels.size(); ++q)
          if (std::abs(spec.coordinates[q].x()) >= spec.recovery_u) {
            const size_t p = size_t(spec.panels[q]);
            sum += (m.cp[p] - mean) * (m.cp[p] - mean) * m.panel_area_m2[p];
          }
        out.wall_rms = std::sqrt(sum / a);
      }
      bubble = std::make_unique<bodies::CoupledBubble>(alone, onset, spec);
      out.panels = int(spec.panels.size());
      if (set_pressure) {  // constant static pressure, that of the wall flow at the separation lines
        std::vector<double> w;
        double a = 0.0, q2 = 0.0;
        for (size_t q = 0; q < spec.panels.size(); ++q) {
          const size_t p = size_t(spec.panels[q]);
          w.push_back(flow->apparent_velocity_gff_mps(m.panel_centre_gff_m[p].z()).squaredNorm() - VR * VR);
          if (std::abs(spec.coordinates[q].x()) < 0.8) continue;  // the panels next to the lines
          q2 += (m.velocity_gff_mps[p].squaredNorm() - w.back()) * m.panel_area_m2[p];
          a += m.panel_area_m2[p];
        }
        bubble->set_condition(w, std::sqrt(q2 / a));
      }
    } else if (bubble) {
      std::vector<Vec3> t;
      for (int p : bubble->spec().panels) {
        const Vec3& v = m.velocity_gff_mps[size_t(p)];
        const Vec3& n = m.normal_gff[size_t(p)];
        t.push_back(v - v.dot(n) * n);
      }
      bubble->update(t, 0.5);
    }
    if (bubble) {
      std::vector<double> vn(m.cp.size(), 0.0);
      const auto& spec = bubble->spec();
      for (size_t q = 0; q < spec.panels.size(); ++q) vn[size_t(spec.panels[q])] = bubble->outflow_mps()[q];
      if (!last.empty()) {
        out.vn_change = 0.0;
        for (size_t q = 0; q < vn.size(); ++q)
          out.vn_change = std::max(out.vn_change, std::abs(vn[q] - last[q]));
      }
      last = vn;
      s.set_transpiration(mast_id, vn);
    }
    if (k + 1 < kSteps) continue;
    out.main_lift_N = r.surfaces[0].loads.lift_N;
    out.main_CL = r.surfaces[0].loads.CL;
    out.luff = luff(r.surfaces[0]);
    // The bubble's pressure (total-head Cp as the run's, at the mast's mid-height) and how
    // flat the run's Cp is over the pressure part of the bubble (|u| >= recovery_u).
    const double qb = bubble->bubble_speed_mps();
    out.cp_b = (VR * VR - qb * qb) / (2.0 * r.reference_dynamic_pressure_Pa / Options{}.air_density_kgm3);
    const auto& spec = bubble->spec();
    double a = 0.0, sum = 0.0, net = 0.0, amax = 0.0;
    out.vn_min = 1e9;
    out.vn_max = -1e9;
    for (size_t q = 0; q < spec.panels.size(); ++q) {
      const size_t p = size_t(spec.panels[q]);
      const double vn = bubble->outflow_mps()[q];
      out.vn_min = std::min(out.vn_min, vn / VR);
      out.vn_max = std::max(out.vn_max, vn / VR);
      net += vn * m.panel_area_m2[p];
      amax += m.panel_area_m2[p];
      if (std::abs(spec.coordinates[q].x()) < spec.recovery_u) continue;
      sum += (m.cp[p] - out.cp_b) * (m.cp[p] - out.cp_b) * m.panel_area_m2[p];
      a += m.panel_area_m2[p];
    }
    out.cp_rms = std::sqrt(sum / a);
    out.net = net / (amax * VR);
  }
  return out;
}

// The mast's lee bubble beside the sails: the main's luff in the mast's separated wake. The
// bubble's outflow displaces the flow round the mast's lee, where the main's luff sits; the
// numbers are printed for docs/bodies.md. What is asserted is the bubble's own definition:
// net outflow zero (the constraint, to GMRES's 1e-10 and the relaxation's remainder 0.5^50)
// and the pressure flatter over the bubble than the wall flow's (RMS about its mean over the
// same panels, at the step before the outflow starts; the mast alone, tests/bodies: 0.054
// against 0.85).
// (The table's "mast, no bubble" row is MastAtTheLuffAndHullUnderTheFoot's "mast (on the
// mirror)" run, the same case and steps: printed there, not run again here.)
TEST(SloopBodies, TheMastsLeeBubbleAtTheMainsLuff) {
  for (double sep : {80.0, 100.0}) {
    const BubbleRun b = bubble_run(sep, true);
    std::printf(
        "mast + lee bubble (sep %.0f deg, Cp_b set, stagnation from %.1f deg, %d panels): main lift %.1f N "
        "CL %.4f, "
        "luff "
        "Cp_L min %.3f, dCp(3 luff panels) %.3f; Cp_b %.3f, RMS(Cp - Cp_b) %.3f (wall flow's %.3f), V_N "
        "%.2f..%.2f V, net %.1e V "
        "dS, last step's V_N change %.2e m/s\n",
        sep, b.stagnation_deg, b.panels, b.main_lift_N, b.main_CL, b.luff.suction_peak, b.luff.delta_cp,
        b.cp_b, b.cp_rms, b.wall_rms, b.vn_min, b.vn_max, b.net, b.vn_change);
    EXPECT_LT(std::abs(b.net), 1e-6);
    EXPECT_LT(b.cp_rms, b.wall_rms);
  }
}

}  // namespace
}  // namespace telltale::aero
