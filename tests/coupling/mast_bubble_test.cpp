// SPDX-License-Identifier: GPL-3.0-or-later
// The mast's lee bubble in a run (coupling/detail/mast_bubble.h; docs/bodies.md "The
// mast's lee bubble in a run"): a mast on the mirror in a cross flow, in the lattice's
// system beside a flat sail at zero incidence 20 m to port (the lattice needs a lifting
// surface; at zero incidence and 100 mast radii away it carries no circulation to speak
// of, so the mast sees the uniform cross flow).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "aero/solver.h"
#include "bodies/shapes.h"
#include "coupling/detail/mast_bubble.h"
#include "coupling/runner.h"
#include "io/run_output.h"
#include "test_cases.h"
#include "wind/onset_flow.h"

namespace telltale::coupling {
namespace {

constexpr double kU = 8.0;  // m/s along +X

StructuredGrid far_plate() {
  StructuredGrid g(6, 4);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 4; ++j) g.at(i, j) = Vec3(-0.5 + 0.2 * i, -20.0, 0.2 + 0.3 * j);
  return g;
}

struct CrossFlow {
  bodies::SeparatedRegion region;
  double wall_rms = 0.0;  ///< the wall flow's Cp about its mean over the same panels (step from_step)
  double area = 0.0;      ///< the bubble's area
  bool finite = true;
};

CrossFlow cross_flow(bodies::SeparationCriterion criterion, int steps, bool line_fixed_point = false,
                     bool open_wake = false, std::optional<double> set_cp = std::nullopt) {
  bodies::MastSpec m;  // D = 0.2 m, 1 m on the water, as the mast alone of tests/bodies
  m.height_m = 1.0;
  m.n_around = 32;
  m.n_height = 16;
  aero::Configuration config;
  config.add_lifting_surface("plate", far_plate());
  const aero::ComponentId mast = config.add_body("mast", bodies::mast_mesh(m));
  const wind::UniformApparentWind flow(0.0, kU);
  aero::Options o;
  aero::UnsteadySolver s(config, flow, o);
  bodies::LeeBubbleOptions b;
  b.enabled = true;
  b.criterion = criterion;
  b.top_gap_m = 0.2;  // below 0.8 m
  b.from_step = 3;
  b.modes_across = 9;  // the mast alone's (32 round)
  b.line_fixed_point = line_fixed_point;
  b.open_wake = open_wake;
  if (set_cp) {
    b.pressure = bodies::BubblePressure::kSet;
    b.cp = *set_cp;
  }
  MastBubble bubble(b, mast, o.mirror, o.air_density_kgm3);
  CrossFlow out;
  for (int k = 0; k < steps; ++k) {
    aero::StepResult r = s.step();
    bubble.after_step(r, s, flow);
    const aero::BodySnapshot& mb = *r.body(mast);
    for (double cp : mb.cp) out.finite = out.finite && std::isfinite(cp);
    if (r.step == b.from_step) {  // the wall flow over the region's pressure part
      const auto& g = *bubble.region();
      double a = 0.0, mean = 0.0, sum = 0.0;
      for (size_t q = 0; q < g.panels.size(); ++q) {
        const size_t p = size_t(g.panels[q]);
        mean += mb.cp[p] * mb.panel_area_m2[p];
        a += mb.panel_area_m2[p];
      }
      mean /= a;
      for (int p : g.panels)
        sum += (mb.cp[size_t(p)] - mean) * (mb.cp[size_t(p)] - mean) * mb.panel_area_m2[size_t(p)];
      out.wall_rms = std::sqrt(sum / a);
      out.area = a;
    }
    if (k + 1 == steps) {
      EXPECT_TRUE(mb.separated.has_value());
      out.region = *mb.separated;
    }
  }
  return out;
}

// The bubble's definition in the run: the net source zero (the constraint, to GMRES's
// 1e-10 and the relaxation's remainder), and the run's Cp over the bubble flat about the
// bubble's set pressure: RMS(Cp - Cp_b) over the pressure part against the wall flow's
// spread over the whole region at the step the lines were taken. The mast alone
// (tests/bodies, free Cp_b) reaches 0.054 against 0.85; with Cp_b set from the wall flow
// at the separation lines the fixed point is another, so the bound is a factor 3 flatter,
// not that figure.
TEST(MastBubble, CrossFlowGivesConstantPressureAndNetZeroSource) {
  const CrossFlow c = cross_flow(bodies::SeparationCriterion::kAngle, 40);
  const bodies::SeparatedRegion& g = c.region;
  std::printf(
      "mast in cross flow, bubble from 80 deg: %zu panels, z %.3f..%.3f m, Cp_b %.3f, RMS(Cp - Cp_b) %.3f "
      "(wall flow's %.3f), net %.2e m3/s, stagnation %.2f deg\n",
      g.panels.size(), g.z_min_m, g.z_max_m, g.cp, g.cp_rms_deviation, c.wall_rms, g.net_outflow_m3ps,
      g.stagnation_deg);
  EXPECT_TRUE(c.finite);
  EXPECT_EQ(g.model, "lee bubble");
  EXPECT_NEAR(g.separation_deg[0], 80.0, 1e-12);
  EXPECT_NEAR(g.separation_deg[1], 80.0, 1e-12);
  EXPECT_NEAR(g.stagnation_deg, 0.0, 1e-6);  // the flow along +X meets the panel at theta = 0
  EXPECT_LT(std::abs(g.net_outflow_m3ps), 1e-8 * kU * c.area);
  EXPECT_LT(g.cp_rms_deviation, c.wall_rms / 3.0);
  ASSERT_EQ(g.separation_lines_gff_m.size(), 2u);
  EXPECT_GT(g.separation_lines_gff_m[0].size(), 5u);
}

// Stratford's criterion on the run's own surface speed at mid-height: the same on both
// sides of the symmetric flow, after the speed's peak (90 deg on the cylinder).
TEST(MastBubble, StratfordLinesAreSymmetricInACrossFlow) {
  const CrossFlow c = cross_flow(bodies::SeparationCriterion::kStratford, 6);
  const bodies::SeparatedRegion& g = c.region;
  std::printf("Stratford separation on the mast (32 round, AR 5 at mid-height): %.2f / %.2f deg\n",
              g.separation_deg[0], g.separation_deg[1]);
  EXPECT_EQ(g.criterion, "stratford");
  EXPECT_NEAR(g.separation_deg[0], g.separation_deg[1], 1e-6);
  EXPECT_GT(g.separation_deg[0], 90.0);
  EXPECT_TRUE(c.finite);
}

// The boundary layer marched round the mid-height ring from the stagnation line on the
// run's own surface speed (32 round, D 0.2 m at 8 m/s: Re 1.1e5, laminar): symmetric, past
// the speed's peak, and laminar. The mast alone's speed there is nearly the 2-D cylinder's
// 2 U sin(theta), whose laminar layer separates at 104.5 deg (Terrill 1960; tests/bodies
// BoundaryLayerOnTheCylinderAgreesWithTerrill gives the sampling's own error), so the line
// lies within 10 deg of it (the AR 5 mast's finite length and the 16 samples a side).
TEST(MastBubble, BoundaryLayerLinesAreSymmetricLaminarInACrossFlow) {
  const CrossFlow c = cross_flow(bodies::SeparationCriterion::kBoundaryLayer, 6);
  const bodies::SeparatedRegion& g = c.region;
  std::printf("boundary-layer separation on the mast (32 round, AR 5 at mid-height): %.2f / %.2f deg (%s)\n",
              g.separation_deg[0], g.separation_deg[1], g.criterion.c_str());
  EXPECT_EQ(g.criterion, "boundary layer (port: laminar) (starboard: laminar)");
  EXPECT_NEAR(g.separation_deg[0], g.separation_deg[1], 1e-6);
  EXPECT_NEAR(g.separation_deg[0], 104.5, 10.0);
  EXPECT_TRUE(c.finite);
}

// The lines iterated on the run's own bubble flow (mast.bubble_separation_fixed_point): the
// iteration of tests/bodies MastSeparation in the run, one iteration a step once the
// outflow has settled. Symmetric, and
// moved upstream of the wall flow's lines by the bubble's outflow, as on the mast alone
// (there 105.8 -> 98.3 deg on a long 32-round mast with the line's pressure; docs/bodies.md
// "The separation line on the bubble's own flow"), still short of a real cylinder's 80-82 deg.
TEST(MastBubble, BoundaryLayerLinesOnTheBubblesFlowMoveUpstream) {
  const CrossFlow once = cross_flow(bodies::SeparationCriterion::kBoundaryLayer, 6);
  const CrossFlow c = cross_flow(bodies::SeparationCriterion::kBoundaryLayer, 30, true);
  const bodies::SeparatedRegion& g = c.region;
  std::printf(
      "lines on the bubble's flow: %.2f / %.2f deg (once: %.2f), %zu panels, Cp_b %.3f, RMS %.3f (%s)\n",
      g.separation_deg[0], g.separation_deg[1], once.region.separation_deg[0], g.panels.size(), g.cp,
      g.cp_rms_deviation, g.criterion.c_str());
  EXPECT_NE(g.criterion.find("lines on the bubble's flow: "), std::string::npos) << g.criterion;
  // Upstream of the wall flow's lines by at least 3 deg, as on the mast alone (observed
  // 105.85 -> 92.58 deg at iteration 3, step 30; 89.63 deg and still moving at iteration 18,
  // step 80: each move waits for the rebuilt bubble's outflow to settle, so in a run the
  // iteration is slow and this short mast's lines had not converged by step 80).
  EXPECT_LT(g.separation_deg[0], once.region.separation_deg[0] - 3.0);
  EXPECT_NEAR(g.separation_deg[0], g.separation_deg[1], 1e-6);
  EXPECT_TRUE(c.finite);
}

// The open wake in a run (docs/bodies.md "An open wake behind the mast"): net outflow, one
// pressure to the rear line, q_b relaxed each step toward the lines' speed in the run's flow,
// and the boundary layer's lines following that flow.
TEST(MastBubble, OpenWakeLinesFollowTheWakesFlow) {
  const CrossFlow once = cross_flow(bodies::SeparationCriterion::kBoundaryLayer, 6);
  const CrossFlow c = cross_flow(bodies::SeparationCriterion::kBoundaryLayer, 30, true, true);
  const bodies::SeparatedRegion& g = c.region;
  std::printf(
      "open wake in a run: %.2f / %.2f deg (once: %.2f), %zu panels, Cp_b %.3f, RMS %.3f, net %.4f m3/s "
      "(%s)\n",
      g.separation_deg[0], g.separation_deg[1], once.region.separation_deg[0], g.panels.size(), g.cp,
      g.cp_rms_deviation, g.net_outflow_m3ps, g.criterion.c_str());
  EXPECT_TRUE(c.finite);
  EXPECT_GT(g.net_outflow_m3ps, 0.0);  // observed 1.77 m3/s, about 1.5 U D per unit height of the wake
  // Upstream of the closed bubble's run at the same step (92.58 deg, iteration 3): observed
  // 85.59 deg at iteration 3, still moving (the mast alone's fixed point is 79.2 deg).
  EXPECT_LT(g.separation_deg[1], once.region.separation_deg[1] - 15.0);
  // Symmetric: the plate 20 m to port tilts the flow by about 1e-6 deg here (observed
  // 1.3e-6 deg between the sides), far below a panel's 11 deg.
  EXPECT_NEAR(g.separation_deg[0], g.separation_deg[1], 1e-4);
  // One pressure over the wake, to a factor 3 of the wall flow's spread (observed 0.119)
  EXPECT_LT(g.cp_rms_deviation, c.wall_rms / 3.0);
}

// The open wake with its base pressure set (`bubble_pressure` "set": a measured base's,
// Parkinson & Jandali's input; docs/bodies.md "The open wake's base pressure"): q_b from
// the set Cp against the apparent wind at mid-height, not relaxed toward the lines' speed.
// Observed (the cross-flow mast, 30 steps, -1.1 set): the lines 105.85 -> 71.43 deg at
// iteration 4, still moving (the lines' own pressure: 85.56 deg), 180 panels, RMS 0.388
// against the wall flow's 1.266, net outflow 2.60 m^3/s.
TEST(MastBubble, OpenWakeHoldsASetBasePressure) {
  const CrossFlow c = cross_flow(bodies::SeparationCriterion::kBoundaryLayer, 30, true, true,
                                 bodies::kMeasuredCylinderBaseCp);
  const bodies::SeparatedRegion& g = c.region;
  std::printf(
      "open wake, Cp_b set: %.2f / %.2f deg, %zu panels, Cp_b %.4f, RMS %.3f (wall %.3f), net %.4f m3/s "
      "(%s)\n",
      g.separation_deg[0], g.separation_deg[1], g.panels.size(), g.cp, g.cp_rms_deviation, c.wall_rms,
      g.net_outflow_m3ps, g.criterion.c_str());
  EXPECT_TRUE(c.finite);
  // A uniform wind: the run's reference dynamic pressure is the mid-height's, so the region's
  // Cp is the set one to round-off.
  EXPECT_NEAR(g.cp, bodies::kMeasuredCylinderBaseCp, 1e-9);
  EXPECT_GT(g.net_outflow_m3ps, 0.0);  // an open wake
}

// The closed bubble with a set pressure (`bubble_pressure` "set"): its region's Cp is the
// set one to round-off (a uniform wind: the reference is the mid-height's), still net-zero
// (the constraint, as CrossFlowGivesConstantPressureAndNetZeroSource's bound).
// Observed (12 steps, 80 deg): 162 panels, net 1.2e-16 m^3/s, RMS(Cp - Cp_b) 0.81 against the
// wall flow's 1.44: the set -1.1 is far from the closed bubble's own (the mast alone's
// fixed point: 0.46 with it set), so no flatness is asserted.
TEST(MastBubble, ClosedBubbleHoldsASetPressure) {
  const CrossFlow c =
      cross_flow(bodies::SeparationCriterion::kAngle, 12, false, false, bodies::kMeasuredCylinderBaseCp);
  const bodies::SeparatedRegion& g = c.region;
  std::printf("closed bubble, Cp_b set: %zu panels, Cp_b %.4f, RMS %.3f (wall %.3f), net %.2e m3/s\n",
              g.panels.size(), g.cp, g.cp_rms_deviation, c.wall_rms, g.net_outflow_m3ps);
  EXPECT_TRUE(c.finite);
  EXPECT_NEAR(g.cp, bodies::kMeasuredCylinderBaseCp, 1e-9);
  EXPECT_LT(std::abs(g.net_outflow_m3ps), 1e-8 * kU * c.area);
}

}  // namespace
}  // namespace telltale::coupling
