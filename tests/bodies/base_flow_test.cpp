// SPDX-License-Identifier: GPL-3.0-or-later
// The hull's base flow (bodies/base_flow.h; docs/bodies.md "The hull's base flow"): the
// parametric hull (transom 0.7 beam) alone in a head wind on the mirror, its transom's
// panels carrying the source outflow that holds their pressure at the wall flow's just
// upstream of the transom's edge. Without it the flow turns the transom's two 90-degree
// edges (singular suction peaks, a spurious drag falling only as N^-0.28:
// tests/bodies/dalembert_test.cpp); with it the flow leaves the edges and the drag is the
// base's, converging with refinement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bodies/base_flow.h"
#include "bodies/hull.h"
#include "bodies/loads.h"

namespace telltale::bodies {
namespace {

const Vec3 kOnset(1.0, 0.0, 0.0);  // head wind: from the bow (the hull along +X from its stem)

HullSpec refined(int r, double transom = 0.7) {
  HullSpec h;
  h.transom_beam_fraction = transom;
  h.n_length = 20 * r;
  h.n_side = 3 * r;
  h.n_deck = 4 * r;
  return h;
}

BodySolver solver_of(const HullSpec& h) {
  BodySolverOptions o;
  o.mirror_z0 = true;
  return BodySolver({parametric_hull_mesh(h)}, o);
}

// F_x / (q A_frontal), q = 1/2 rho U^2 with rho = 1 (bodies/loads.h: -q Cp n dS).
double drag_of(const BodySolver& s, const std::vector<double>& cp) {
  const PressureLoads L = pressure_loads(s.panels(0), cp, 1.0);
  double frontal = 0.0;
  for (const Panel& p : s.panels(0)) frontal += std::max(0.0, -p.normal.dot(kOnset)) * p.area_m2;
  return L.force_N.x() / frontal;
}

double min_over(const std::vector<double>& v, const std::vector<int>& panels) {
  double m = 1e300;
  for (int k : panels) m = std::min(m, v[size_t(k)]);
  return m;
}

TEST(BaseFlow, TransomPanelsAreTheAftFace) {
  const BodySolver s = solver_of(refined(2));
  const HullSpec h = refined(2);
  // The flat transom: n_deck x n_side panels (its image below the water is the mirror's).
  EXPECT_EQ(transom_panels(s.panels(0)).size(), size_t(h.n_deck * h.n_side));
  // A canoe stern has none, and the base flow is refused with its reason.
  const BodySolver canoe = solver_of(refined(2, 0.0));
  EXPECT_TRUE(transom_panels(canoe.panels(0)).empty());
  EXPECT_THROW((void)solve_with_base_flow(canoe, 0, kOnset, BaseFlowOptions{}), ValidationError);
}

TEST(BaseFlow, TheTransomEdgePeakGoesAndThePressureIsConstant) {
  const BodySolver s = solver_of(refined(2));
  const BodySolution wall = s.solve(kOnset);
  const BaseFlowSolution b = solve_with_base_flow(s, 0, kOnset, BaseFlowOptions{});
  ASSERT_TRUE(b.converged) << b.iterations;
  const auto& cp0 = wall.bodies[0].cp;
  const auto& cp1 = b.flow.bodies[0].cp;
  double a = 0.0, mean0 = 0.0;
  for (int k : b.panels) {
    mean0 += cp0[size_t(k)] * s.panels(0)[size_t(k)].area_m2;
    a += s.panels(0)[size_t(k)].area_m2;
  }
  std::printf(
      "848 panels: transom %zu, edge %zu panels; without: edge Cp min %.2f, transom Cp min %.2f, mean %.3f; "
      "with: edge Cp min %.3f, transom Cp min %.3f, base Cp %.4f (edge %.4f), RMS %.2e, V_N %.3f..%.3f U, "
      "net %.4f U m^2, %d iterations\n",
      b.panels.size(), b.edge.size(), min_over(cp0, b.edge), min_over(cp0, b.panels), mean0 / a,
      min_over(cp1, b.edge), min_over(cp1, b.panels), b.cp_base, b.cp_edge, b.cp_rms_deviation,
      *std::min_element(b.outflow_mps.begin(), b.outflow_mps.end()),
      *std::max_element(b.outflow_mps.begin(), b.outflow_mps.end()), b.net_outflow_m3ps, b.iterations);
  // Without: the edge columns' singular suction (measured -29.4 at the narrowest column).
  EXPECT_LT(min_over(cp0, b.edge), -10.0);
  // With: gone; what is left is the source sheet's edge (a logarithmic, integrable
  // singularity of the wall speed where V_N jumps): measured -0.35, bound -1.
  EXPECT_GT(min_over(cp1, b.edge), -1.0);
  // The fixed point: the base holds the edge band's pressure (secant to 1e-8 U in speed).
  EXPECT_NEAR(b.cp_base, b.cp_edge, 1e-6);
  // Constant over the transom: 3 x 3 modes on 8 x 6 panels leave 1.2e-3 (bound 1e-2).
  EXPECT_LT(b.cp_rms_deviation, 1e-2);
}

TEST(BaseFlow, TheBaseDragConvergesWithRefinement) {
  std::vector<double> drag, cp;
  for (int r : {1, 2, 4}) {
    const BodySolver s = solver_of(refined(r));
    const BaseFlowSolution b = solve_with_base_flow(s, 0, kOnset, BaseFlowOptions{});
    EXPECT_TRUE(b.converged);
    drag.push_back(drag_of(s, b.flow.bodies[0].cp));
    cp.push_back(b.cp_base);
    std::printf(
        "%d panels: drag with the base flow %.4f q A_frontal (base Cp %.4f, RMS %.2e, V_N %.3f..%.3f U, %d "
        "solves)\n",
        s.mesh(0).panel_count(), drag.back(), b.cp_base, b.cp_rms_deviation,
        *std::min_element(b.outflow_mps.begin(), b.outflow_mps.end()),
        *std::max_element(b.outflow_mps.begin(), b.outflow_mps.end()), b.iterations);
  }
  std::printf("drag differences %.4f, %.4f; base Cp differences %.4f, %.4f\n", drag[1] - drag[0],
              drag[2] - drag[1], cp[1] - cp[0], cp[2] - cp[1]);
  // Converging: each refinement (4 x the panels) changes the drag less than the last, and
  // the last change is below 1e-3 q A (measured 3e-4): against the wall flow's 0.07 (-0.20
  // to -0.13, tests/bodies/dalembert_test.cpp) from its transom edges' singular peaks.
  EXPECT_LT(std::abs(drag[2] - drag[1]), std::abs(drag[1] - drag[0]));
  EXPECT_LT(std::abs(drag[2] - drag[1]), 1e-3);
  // And small: the base's pressure is about the free stream's (measured |drag| <= 0.01 q A;
  // bound 0.02, a fifth of the wall flow's finest error).
  for (double d : drag) EXPECT_LT(std::abs(d), 0.02);
  // The base Cp converges too, more slowly (measured differences -0.016, -0.011): bound 0.02.
  EXPECT_LT(std::abs(cp[2] - cp[1]), 0.02);
}

// The set base pressure (the paper's "Base Cp ~ 0", its Figure 3): held over the transom.
TEST(BaseFlow, ASetBaseCpIsHeld) {
  const BodySolver s = solver_of(refined(2));
  BaseFlowOptions set;
  set.pressure = BasePressure::kSet;
  set.cp = 0.0;
  const BaseFlowSolution b = solve_with_base_flow(s, 0, kOnset, set);
  std::printf("848 panels, base Cp set 0: drag %.4f q A_frontal, RMS(Cp - 0) %.2e, edge band Cp %.4f\n",
              drag_of(s, b.flow.bodies[0].cp), b.cp_rms_deviation, b.cp_edge);
  EXPECT_NEAR(b.cp_base, 0.0, 1e-12);  // set, not solved for
  // 3 x 3 modes on 8 x 6 panels: the least squares leaves 1.4e-3 (bound 1e-2).
  EXPECT_LT(b.cp_rms_deviation, 1e-2);
  BaseFlowOptions bad = set;
  bad.cp = 1.5;  // above the stagnation pressure: refused with the field and the limit
  EXPECT_THROW((void)solve_with_base_flow(s, 0, kOnset, bad), ValidationError);
}

// A yawed flow (24.5 deg off the bow: the sloop's apparent wind at its transom; and 45 deg)
// onto the 848-panel hull, with outflow_only (V_N >= 0 on every panel, the active-set
// bounded least squares: the base may only blow out) and without. Measured for
// docs/bodies.md "The hull's base flow in a yawed flow": each side's edge band Cp, the drag
// and side force, the V_N range. The hull alone's base does not sink with its pressure
// from the edge (the sloop's does); held at Cp 0.5 in the 45-deg flow it does.
TEST(BaseFlow, InAYawedFlowTheOutflowOnlyBaseNeverSinks) {
  const BodySolver s = solver_of(refined(2));
  const struct {
    double yaw_deg;
    bool set;
    double cp;
  } cases[] = {{24.5, false, 0.0}, {45.0, false, 0.0}, {45.0, true, 0.5}};
  for (const auto& c : cases) {
    const double yaw_deg = c.yaw_deg;
    const double yaw = yaw_deg * M_PI / 180.0;
    const Vec3 onset(std::cos(yaw), std::sin(yaw), 0.0);
    const BodySolution wall = s.solve(onset);
    auto sides = [&](const std::vector<double>& cp, const std::vector<int>& band, double& windward,
                     double& lee) {
      windward = lee = 1e300;  // the flow goes from -y to +y: the lee side is +y
      for (int k : band) {
        double& side = s.panels(0)[size_t(k)].centroid_gff_m.y() > 0.0 ? lee : windward;
        side = std::min(side, cp[size_t(k)]);
      }
    };
    auto forces = [&](const std::vector<double>& cp) {
      const PressureLoads L = pressure_loads(s.panels(0), cp, 1.0);
      double frontal = 0.0;
      for (const Panel& p : s.panels(0)) frontal += std::max(0.0, -p.normal.dot(onset)) * p.area_m2;
      return Vec3(L.force_N.dot(onset) / frontal, L.force_N.dot(Vec3(-onset.y(), onset.x(), 0.0)) / frontal,
                  0.0);
    };
    BaseFlowOptions free, only;
    if (c.set) free.pressure = BasePressure::kSet, free.cp = c.cp;
    only = free;
    only.outflow_only = true;
    const BaseFlowSolution a = solve_with_base_flow(s, 0, onset, free),
                           b = solve_with_base_flow(s, 0, onset, only);
    double w0, l0, wa, la, wb, lb;
    sides(wall.bodies[0].cp, a.edge, w0, l0);
    sides(a.flow.bodies[0].cp, a.edge, wa, la);
    sides(b.flow.bodies[0].cp, b.edge, wb, lb);
    const Vec3 f0 = forces(wall.bodies[0].cp), fa = forces(a.flow.bodies[0].cp),
               fb = forces(b.flow.bodies[0].cp);
    auto range = [](const std::vector<double>& v) {
      return std::make_pair(*std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()));
    };
    const auto ra = range(a.outflow_mps), rb = range(b.outflow_mps);
    std::printf(
        "yaw %.1f deg, base Cp %s, 848 panels: edge band Cp min windward / lee; drag, side force (q "
        "A_frontal)\n"
        "  wall flow:    %.2f / %.2f; %.4f, %.4f\n",
        yaw_deg, c.set ? "set 0.5" : "from the edge", w0, l0, f0.x(), f0.y());
    std::printf(
        "  base flow:    %.2f / %.2f; %.4f, %.4f; base Cp %.4f, RMS %.3f, V_N %.3f..%.3f U, %d solves%s\n"
        "  outflow only: %.2f / %.2f; %.4f, %.4f; base Cp %.4f, RMS %.3f, V_N %.3f..%.3f U, %d solves%s\n",
        wa, la, fa.x(), fa.y(), a.cp_base, a.cp_rms_deviation, ra.first, ra.second, a.iterations,
        a.converged ? "" : " (not converged)", wb, lb, fb.x(), fb.y(), b.cp_base, b.cp_rms_deviation,
        rb.first, rb.second, b.iterations, b.converged ? "" : " (not converged)");
    EXPECT_TRUE(a.converged);
    EXPECT_TRUE(b.converged);
    EXPECT_GE(rb.first, 0.0);  // the bounded base never sinks (the active set holds V_N = 0 exactly)
    // Where the unbounded one does not sink either, the bound is inactive: the same solution
    // (to the secant's 1e-8 U).
    if (ra.first > 0.0) {
      EXPECT_NEAR(a.cp_base, b.cp_base, 1e-7);
    }
    // A base held at Cp 0.5 (above the edge's) in the 45-deg flow: the unbounded outflow
    // sinks at a corner (measured -0.031 U), so there the bound is active.
    if (c.set) {
      EXPECT_LT(ra.first, 0.0);
    }
  }
}

}  // namespace
}  // namespace telltale::bodies
