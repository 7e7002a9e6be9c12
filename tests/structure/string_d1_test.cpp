// SPDX-License-Identifier: GPL-3.0-or-later
// Validation D1: a tension-only string under uniform normal (follower) pressure takes a
// circular arc with T = p R; the sag follows the strength.
#include <gtest/gtest.h>

#include <cmath>

#include "structure/membrane.h"
#include "structure_test_util.h"

namespace telltale::structure {
namespace {

struct StringRun {
  double radius = 0.0, tension_per_width = 0.0, sag = 0.0;
  SolveStatus termination = SolveStatus::kMaxIterations;
};

// Unit chord, long edges fixed, 20 chordwise intervals, no diagonal strength (as in A2): every
// row is the same string. Moderate load: p = 100 Pa on S = 1e4 N/m (strain ~ 1.5%).
StringRun run_string(double strength_N_per_m, double pressure_Pa) {
  const int nu = 20, nv = 4;
  const double span = 1.0;
  const StructuredGrid mould = testing::flat_mould(nu, nv, 1.0, span);
  MembraneSpec spec;
  spec.material = {strength_N_per_m, strength_N_per_m, 0.0};
  spec.poisson_ratio = 0.3;
  spec.constraints.fixed_edges = {SailEdge::kLuff, SailEdge::kLeech};
  Membrane m(mould, spec);
  const Result r = m.solve_equilibrium(NodeLoads::uniform(mould, pressure_Pa));
  StringRun s;
  s.termination = r.termination;
  s.radius = testing::fit_circle_xz(testing::row_points(r.positions, nv / 2));
  s.tension_per_width = testing::row_tension_per_width(r, mould, nv / 2, span / nv);
  for (int i = 0; i <= nu; ++i) s.sag = std::max(s.sag, r.positions.at(i, nv / 2).z());
  return s;
}

TEST(ValidationD1, ArcTensionEqualsPressureTimesRadius) {
  const double p = 100.0;
  const StringRun s = run_string(1e4, p);
  ASSERT_EQ(s.termination, SolveStatus::kConverged);
  // validation D1: T = p R. For the node loading used (p x half-cords along the bisector) it
  // holds exactly on the discrete polygon (validation A2 note), so only the Newton tolerance
  // (1e-7 of the node load) and the circle fit's round-off remain: 1e-5 relative.
  EXPECT_NEAR(s.tension_per_width, p * s.radius, 1e-5 * p * s.radius);
  double t_exact = 0.0, sag_exact = 0.0;
  const double r_exact = testing::exact_polygon_radius(20, 1.0, 1e4, 0.3, p, &t_exact, &sag_exact);
  EXPECT_NEAR(s.radius, r_exact, 1e-5 * r_exact);  // same reason
  EXPECT_NEAR(s.sag, sag_exact, 1e-5 * sag_exact);
}

TEST(ValidationD1, HalvingTheStrengthIncreasesTheSag) {
  const StringRun strong = run_string(1e4, 100.0);
  const StringRun weak = run_string(5e3, 100.0);
  ASSERT_EQ(strong.termination, SolveStatus::kConverged);
  ASSERT_EQ(weak.termination, SolveStatus::kConverged);
  EXPECT_GT(weak.sag, strong.sag);
  // Shallow-string theory (T = S eps, eps = 8/3 (sag/L)^2, T = p L^2 / (8 sag)) gives
  // sag ~ S^(-1/3): ratio 2^(1/3) = 1.26. Eq. 10's Poisson term and the finite sag (~8% of
  // chord) shift it by about 1%, hence the 3% band.
  EXPECT_NEAR(weak.sag / strong.sag, std::cbrt(2.0), 0.03 * std::cbrt(2.0));
}

}  // namespace
}  // namespace telltale::structure
