// SPDX-License-Identifier: GPL-3.0-or-later
// The mast's lee-side bubble by source outflow (docs/theory.md §3; docs/bodies.md
// "Bubble"): constant pressure over the bubble (outside its closure zone), zero net
// outflow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bodies/bubble.h"
#include "bodies/shapes.h"

namespace telltale::bodies {
namespace {

TEST(Bubble, LeeSideOfAMastHasConstantPressureAndNoNetOutflow) {
  MastSpec m;  // D = 0.2 m, 1 m on the water
  m.height_m = 1.0;
  m.n_around = 32;
  m.n_height = 16;
  BodySolverOptions opt;
  opt.mirror_z0 = true;
  const BodySolver solver({mast_mesh(m)}, opt);
  const Vec3 onset(1.0, 0.0, 0.0);
  // a laminar separation near 80 deg from the upstream stagnation line, below 0.8 m
  const BubbleSpec b = mast_lee_bubble(solver, 0, onset, m.foot_gff_m, 80.0 * M_PI / 180.0, 0.8);
  ASSERT_GT(b.panels.size(), 100u);
  const BodySolution wall = solver.solve(onset);
  const BubbleSolution s = solve_with_bubble(solver, onset, b);
  EXPECT_EQ(s.termination, BubbleSolution::Termination::kConverged) << s.message;
  double net = 0.0, area = 0.0, out = 0.0, in = 0.0;
  double wall_mean = 0.0, wall_area = 0.0, wall_rms = 0.0;  // over the constant-pressure part
  for (size_t i = 0; i < b.panels.size(); ++i) {
    const size_t k = size_t(b.panels[i]);
    const double a = solver.panels(0)[k].area_m2;
    net += s.outflow_mps[i] * a;
    area += a;
    out = std::max(out, s.outflow_mps[i]);
    in = std::min(in, s.outflow_mps[i]);
    if (std::abs(b.coordinates[i].x()) < b.recovery_u) continue;
    wall_mean += wall.bodies[0].cp[k] * a;
    wall_area += a;
  }
  wall_mean /= wall_area;
  for (size_t i = 0; i < b.panels.size(); ++i)
    if (std::abs(b.coordinates[i].x()) >= b.recovery_u)
      wall_rms += std::pow(wall.bodies[0].cp[size_t(b.panels[i])] - wall_mean, 2) *
                  solver.panels(0)[size_t(b.panels[i])].area_m2;
  wall_rms = std::sqrt(wall_rms / wall_area);
  std::printf(
      "bubble: %zu panels, Cp_b = %.4f, rms(Cp - Cp_b) = %.4f (wall: rms about its mean %.4f), "
      "V_N %.3f..%.3f U, %d Gauss-Newton steps, net outflow %.1e U\n",
      b.panels.size(), s.cp_bubble, s.cp_rms_deviation, wall_rms, in, out, s.iterations, net / area);
  // the constraint is linear and kept exactly by the KKT system: round-off only
  EXPECT_LT(std::abs(net / area), 1e-12);
  // the outflow flattens the pressure over the bubble outside its closure zone: the RMS
  // departure from one value falls to a tenth of the wall flow's (observed 0.054 against
  // 0.85 with 9 x 3 modes; 0.35 with 5 x 3, 0.15 with 7 x 3: smooth modes converge on it)
  EXPECT_LT(s.cp_rms_deviation, 0.1 * wall_rms);
  EXPECT_LE(s.iterations, 10);  // observed 5: a small residual, so Gauss-Newton is quick
  // a real bubble: fluid leaves and re-enters
  EXPECT_GT(out, 0.01);
  EXPECT_LT(in, -0.01);
}

TEST(Bubble, BadSpecNamesThePanel) {
  MastSpec m;
  m.n_around = 8;
  m.n_height = 4;
  BodySolverOptions opt;
  opt.mirror_z0 = true;
  const BodySolver solver({mast_mesh(m)}, opt);
  BubbleSpec b;
  b.modes_u = b.modes_v = 1;
  b.panels = {1, 1, 9999};
  b.coordinates.assign(3, Eigen::Vector2d::Zero());
  try {
    solve_with_bubble(solver, Vec3(1, 0, 0), b);
    FAIL() << "no ValidationError";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("panel 1 is listed twice"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("panel 9999, violated constraint"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace telltale::bodies
