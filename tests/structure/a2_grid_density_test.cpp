// SPDX-License-Identifier: GPL-3.0-or-later
// Validation A2 (paper Test 1, Figure 8): a flat, high-aspect-ratio membrane of unit chord,
// long edges fixed, under uniform pressure P = 946.12 Pa with AE = 1e3 N per unit width and
// PR = 0.3 must take the semicircle of radius 0.5 with tension 473.06 N.
#include <gtest/gtest.h>

#include <cmath>

#include "structure/membrane.h"
#include "structure_test_util.h"

namespace telltale::structure {
namespace {

using testing::exact_polygon_radius;
using testing::fit_circle_xz;
using testing::flat_mould;

constexpr double kStrength = 1e3;     // validation A2: AE per unit width [N/m]
constexpr double kPoisson = 0.3;      // validation A2
constexpr double kPressure = 946.12;  // validation A2: P = T / R
constexpr double kExactR = 0.5;       // validation A2: semicircle on unit chord
constexpr double kExactT = 473.06;    // validation A2: eq. 10 at strain pi/2 - 1

struct A2Run {
  double radius = 0.0;
  double tension_per_width = 0.0;
  int iterations = 0;
  SolveStatus termination = SolveStatus::kMaxIterations;
};

// Span 4 chords, 8 spanwise intervals, short edges free. Diagonal cords carry no strength:
// the paper's exact solution is the chordwise string (u-cords), and with v-cords unstrained
// every row is that string, so the mid-span section is exactly two-dimensional.
A2Run run_a2(int intervals) {
  const int nv = 8;
  const double span = 4.0;
  const StructuredGrid mould = flat_mould(intervals, nv, 1.0, span);
  MembraneSpec spec;
  spec.material = {kStrength, kStrength, 0.0};
  spec.poisson_ratio = kPoisson;
  spec.constraints.fixed_edges = {SailEdge::kLuff, SailEdge::kLeech};
  Membrane m(mould, spec);
  const Result r = m.solve_equilibrium(NodeLoads::uniform(mould, kPressure));
  A2Run out;
  out.termination = r.termination;
  out.iterations = r.iterations;
  out.radius = fit_circle_xz(testing::row_points(r.positions, nv / 2));
  out.tension_per_width = testing::row_tension_per_width(r, mould, nv / 2, span / nv);
  return out;
}

TEST(ValidationA2, ThirtyIntervalsWithinTenthOfAPercentOfTheSemicircle) {
  const A2Run r = run_a2(30);
  ASSERT_EQ(r.termination, SolveStatus::kConverged);
  // validation A2: "at 30 chordwise intervals within 0.1% of exact"
  EXPECT_NEAR(r.radius, kExactR, 1e-3 * kExactR);
  EXPECT_NEAR(r.tension_per_width, kExactT, 1e-3 * kExactT);
  EXPECT_LE(r.iterations, 20);  // validation A2: converged in no more than 20 iterations
}

TEST(ValidationA2, CoarseGridsNoWorseThanThePaper) {
  // validation A2: the paper's 5 / 15 interval results, radius 0.4920 / 0.4990 and tension
  // 450.9 / 471.9 N; our errors from the exact semicircle must not exceed the paper's.
  const struct {
    int n;
    double paper_r, paper_t;
  } cases[] = {{5, 0.4920, 450.9}, {15, 0.4990, 471.9}};
  for (const auto& c : cases) {
    const A2Run r = run_a2(c.n);
    ASSERT_EQ(r.termination, SolveStatus::kConverged) << c.n;
    EXPECT_LE(std::abs(r.radius - kExactR), std::abs(c.paper_r - kExactR)) << c.n << " R " << r.radius;
    EXPECT_LE(std::abs(r.tension_per_width - kExactT), std::abs(c.paper_t - kExactT))
        << c.n << " T " << r.tension_per_width;
    EXPECT_LE(r.iterations, 20) << c.n;  // validation A2
  }
}

TEST(ValidationA2, MatchesTheExactEqualCordPolygon) {
  // validation A2 note: the equal-cord polygon loaded by P x its half-cords along the bisector
  // satisfies T = P R exactly at any n (R = 0.5002, T = 473.2 N at n = 5). The solver must hit
  // that discrete solution to the Newton tolerance (1e-7 of the load), so 1e-5 relative is
  // loose enough for round-off and tight enough to catch any modelling slip.
  for (int n : {5, 15, 30}) {
    double t_exact = 0.0;
    const double r_exact = exact_polygon_radius(n, 1.0, kStrength, kPoisson, kPressure, &t_exact);
    const A2Run r = run_a2(n);
    EXPECT_NEAR(r.radius, r_exact, 1e-5 * r_exact) << n;
    EXPECT_NEAR(r.tension_per_width, t_exact, 1e-5 * t_exact) << n;
  }
  double t5 = 0.0;
  // validation A2: R = 0.5002, T = 473.2 N at n = 5 (quoted to 4 figures)
  EXPECT_NEAR(exact_polygon_radius(5, 1.0, kStrength, kPoisson, kPressure, &t5), 0.5002, 5e-5);
  EXPECT_NEAR(t5, 473.2, 0.05);
}

}  // namespace
}  // namespace telltale::structure
