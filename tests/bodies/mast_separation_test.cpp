// SPDX-License-Identifier: GPL-3.0-or-later
// The mast's separation line at the fixed point with its lee bubble's own flow
// (bodies/mast_separation.h; docs/bodies.md "The separation line on the bubble's own flow"),
// on a long circular cylinder (the 2-D limit) against a real subcritical cylinder's
// measured laminar separation and base pressure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "long_mast.h"

namespace telltale::bodies {
namespace {

using namespace test;

void print(const char* name, const SeparationFixedPoint& f, double cp_min) {
  std::printf("%s: potential-flow line %.2f deg; lines", name, f.potential_rad[1] * kDeg);
  for (const auto& h : f.history_rad) std::printf(" %.2f", h[1] * kDeg);
  std::printf(
      "\n  fixed point %.2f / %.2f deg (%s), %d iterations, converged %d %s; residual %.3f deg, bracket %.3g "
      "deg;"
      " bubble Cp_b %.3f (RMS %.3f), Cp at 180 deg %.3f, ring Cp min %.3f\n",
      f.separation_rad[0] * kDeg, f.separation_rad[1] * kDeg, f.kind[1].c_str(), f.iterations,
      int(f.converged), f.message.c_str(), f.residual_rad[1] * kDeg, std::min(f.bracket_rad[1] * kDeg, 1e9),
      f.bubble.cp_bubble, f.bubble.cp_rms_deviation, f.cp_base, cp_min);
}

// The free-streamline bubble (its pressure the separation line's, taken again each
// iteration): the line moves upstream of the potential flow's, to a fixed point, but not to
// a real cylinder's. Observed at 32 round, 9 x 3 modes: 105.83 -> 98.26 deg in 6 iterations
// (residual 0.10 deg), Cp_b -2.15, Cp at the rear -0.58 (the closure zone's recovery), ring
// Cp min -2.77; at 24 / 40 / 48 round 96.3 / 94.6 / 98.5 deg, Cp_b -2.4 / -2.3 / -1.7.
TEST(MastSeparation, FixedPointOnALongCylinderStopsShortOfTheMeasuredLine) {
  const LongMast mast;
  const SeparationFixedPoint f = mast.run({});
  const double cp_min = mast.ring_cp_min(f);
  print("line's pressure", f, cp_min);
  EXPECT_TRUE(f.converged) << f.message;
  // The bracket halves each iteration once it closes; 12 leaves room over the observed 6.
  EXPECT_LE(f.iterations, 12);
  // A cross flow on a section symmetric about it: both sides the same to round-off.
  EXPECT_NEAR(f.separation_rad[0], f.separation_rad[1], 1e-6 / kDeg);
  EXPECT_EQ(f.kind[1], "laminar");
  // The bubble's outflow moves the line upstream: by at least 3 deg (observed 7.6; over
  // 24-48 round 5.0-12.0).
  EXPECT_LT(f.separation_rad[1] * kDeg, f.potential_rad[1] * kDeg - 3.0);
  // ... but it does not land on the measured 81 +- 2 deg, nor the bubble's pressure on the
  // measured base's -1.0 to -1.2: the bubble is closed on the mast's back (net-zero source,
  // its recovery on the rear line), so its displacement hardly changes the front's speed
  // (the ring's lowest Cp stays about the potential flow's -3, against the measured -1.2): a real
  // cylinder's lower, earlier speed peak is its open wake's (Roshko's free streamlines,
  // the base pressure set by the wake, not by the body's layer). Asserted as the gap it is
  // for the closed bubble; the open wake (OpenWakeSeparatesNearTheMeasuredLine... below)
  // closes the line's part of it.
  EXPECT_GT(f.separation_rad[1] * kDeg, kMeasuredSeparationDeg + kMeasuredSeparationSpreadDeg);
  EXPECT_LT(f.bubble.cp_bubble, kMeasuredBaseCpLow);
  EXPECT_LT(cp_min, -2.5);
}

// Even with the measured base pressure set (Cp_b -1.1), the layer on the bubble's flow
// separates at the potential flow's angle: the front's speed is unchanged (observed
// 100.72 deg in 7 iterations, ring Cp min -3.34, RMS(Cp - Cp_b) 0.46: the smooth outflow
// cannot hold -1.1 next to a line where the attached flow's Cp is -3).
TEST(MastSeparation, WithTheMeasuredBasePressureTheLineStaysThePotentialFlows) {
  const LongMast mast;
  SeparationIteration it;
  it.pressure = BubblePressure::kSet;
  it.cp_bubble = 0.5 * (kMeasuredBaseCpHigh + kMeasuredBaseCpLow);
  const SeparationFixedPoint f = mast.run(it);
  const double cp_min = mast.ring_cp_min(f);
  print("measured base Cp set", f, cp_min);
  EXPECT_TRUE(f.converged) << f.message;
  EXPECT_NEAR(f.bubble.cp_bubble, it.cp_bubble, 1e-12);  // set, not solved for
  EXPECT_GT(f.separation_rad[1] * kDeg, kMeasuredSeparationDeg + kMeasuredSeparationSpreadDeg);
  EXPECT_LT(cp_min, -2.5);
}

// The open wake (docs/bodies.md "An open wake behind the mast"): the lee side from the
// lines round the rear a wake source (net outflow, Parkinson & Jandali 1970) at one pressure,
// the lines' speed in its own flow (free-streamline), no closure on the mast. No measured
// figure goes in. Observed at 32 round, 9 x 3 modes: 105.83 -> 79.15 deg in 9 iterations,
// laminar, Cp_b -0.646 (RMS 0.046), net outflow 1.49 U D per unit height, ring Cp min
// -0.83; at 24 / 40 / 48 round 81.4 / 76.6 / 76.7 deg, Cp_b -0.644 / -0.643 / -0.651.
TEST(MastSeparation, OpenWakeSeparatesNearTheMeasuredLineButItsBaseIsHigher) {
  const LongMast mast;
  SeparationIteration it;
  it.region = LeeRegion::kOpenWake;
  const SeparationFixedPoint f = mast.run(it);
  const double cp_min = mast.ring_cp_min(f);
  print("open wake", f, cp_min);
  std::printf("  net outflow %.4f m3/s (%.4f U D per unit height), %d solves for q_b\n", f.net_outflow_m3ps,
              f.net_outflow_m3ps / (8.0 * 0.2 * (mast.spec.height_m - 0.4)), f.pressure_solves);
  EXPECT_TRUE(f.converged) << f.message;
  EXPECT_NEAR(f.separation_rad[0], f.separation_rad[1], 1e-6 / kDeg);  // a symmetric cross flow
  EXPECT_EQ(f.kind[1], "laminar");
  // The separation line: the measured subcritical band (78-82 deg: Achenbach 1968's 78-80
  // at Re 1e5, 80-82 over the subcritical range) widened by the model's own spread over
  // the mesh, 2.4 deg (76.6-81.4 at 24-48 round: the line lies between centroids 7.5-15 deg
  // apart and the layer's line jumps where it stops separating ahead of it).
  EXPECT_GE(f.separation_rad[1] * kDeg, 78.0 - 2.4);
  EXPECT_LE(f.separation_rad[1] * kDeg, 82.0 + 2.4);
  // The closed bubble's gap is closed: the line is more than 20 deg upstream of the
  // potential flow's (the closed bubble's fixed point moves it 7.6 deg).
  EXPECT_LT(f.separation_rad[1] * kDeg, f.potential_rad[1] * kDeg - 20.0);
  // The wake holds one pressure over the lee side (observed RMS 0.046: 9 modes across).
  EXPECT_LT(f.bubble.cp_rms_deviation, 0.1);
  EXPECT_GT(f.net_outflow_m3ps, 0.0);  // an open wake: its fluid leaves downstream
  // The base pressure is not the measured -1.0 to -1.2: this steady wake's base is higher
  // (observed -0.65, mesh-converged to 0.01) and so is the suction peak ahead of the line
  // (-0.83 against the measured -1.2): a real cylinder's base suction is deepened by its
  // shedding vortices (Roshko 1955: k = sqrt(1 - Cp_b) depends on the wake's dynamics),
  // which a steady source wake does not have. Asserted as the gap it is.
  EXPECT_GT(f.bubble.cp_bubble, kMeasuredBaseCpHigh + 0.25);
  EXPECT_LT(f.bubble.cp_bubble, 0.0);
  EXPECT_GT(cp_min, kMeasuredBaseCpLow);
}

// The open wake with the measured base set (Parkinson & Jandali's input).
SeparationIteration open_wake_with_the_measured_base() {
  SeparationIteration it;
  it.region = LeeRegion::kOpenWake;
  it.pressure = BubblePressure::kSet;
  it.cp_bubble = kMeasuredCylinderBaseCp;
  return it;
}

// The measured base set (Parkinson & Jandali's input, kMeasuredCylinderBaseCp -1.1) and the
// line left to the layer: the deeper base's larger outflow slows the front further and the
// layer separates ever further upstream; the bracket closes on a jump of the layer's line
// at 61.9 deg (residual 20.6 deg: no fixed point), where the attached flow's speed is
// 1.08 U against the wake's k U = 1.45 U. Observed at 32 round: -1.0 and -1.2 set give
// 61.9 and 28.1 deg. So the layer and the measured base together do not give the measured
// line: with this model the line is an input too, as in Parkinson & Jandali's cylinder.
TEST(MastSeparation, OpenWakeWithTheMeasuredBaseSetSeparatesUpstreamOfTheMeasuredLine) {
  const LongMast mast;
  SeparationIteration it = open_wake_with_the_measured_base();
  const SeparationFixedPoint f = mast.run(it);
  print("open wake, measured Cp_b set", f, mast.ring_cp_min(f));
  std::printf("  line speed / U %.4f against k %.4f\n", f.line_speed_mps / 8.0,
              std::sqrt(1.0 - it.cp_bubble));
  EXPECT_NEAR(f.bubble.cp_bubble, kMeasuredCylinderBaseCp, 1e-12);  // set, not solved for
  // Upstream of the measured band widened by the mesh's spread (78 - 2.4 deg): observed 61.9.
  EXPECT_LT(f.separation_rad[1] * kDeg, 78.0 - 2.4);
  EXPECT_NE(f.message.find("jump"), std::string::npos) << f.message;  // not a fixed point
  // The speed jumps at the line (observed 1.08 U against 1.45 U): more than 0.2 U.
  EXPECT_LT(f.line_speed_mps, std::sqrt(1.0 - it.cp_bubble) * 8.0 - 0.2 * 8.0);
}

// Parkinson & Jandali's cylinder: both the measured line (81 deg) and the measured base set.
// The wake holds -1.1 (RMS 0.065), but the attached front ahead of the line does not reach
// the measured suction (about -1.2 near 70 deg): the lee sources' outflow decelerates it
// into the line, Cp +0.23 at 73 deg, and the speed jumps there from 0.98 U to k U = 1.45 U
// (observed at 32 round; with V_N zero at the lines, edge exponent 0.5, the same to 0.01).
// So the measured base is an input this model holds but cannot join to its attached flow;
// docs/bodies.md "The open wake's base pressure".
TEST(MastSeparation, OpenWakeWithTheMeasuredLineAndBaseDoesNotJoinItsFront) {
  const LongMast mast;
  SeparationIteration it = open_wake_with_the_measured_base();
  it.set_lines_rad = std::array<double, 2>{kMeasuredSeparationDeg / kDeg, kMeasuredSeparationDeg / kDeg};
  const SeparationFixedPoint f = mast.run(it);
  print("open wake, measured line and Cp_b set", f, mast.ring_cp_min(f));
  const double k = std::sqrt(1.0 - it.cp_bubble);
  std::printf("  line speed / U %.4f against k %.4f\n", f.line_speed_mps / 8.0, k);
  std::vector<Vec3> c, n;
  for (const Panel& p : mast.solver.panels(0)) c.push_back(p.centroid_gff_m), n.push_back(p.normal);
  double cp_ahead = 0.0, angle_ahead = 0.0;  // the last centroid ahead of the line
  for (const auto& [t, p] : mast_ring(c, n, 0.5 * mast.spec.height_m, Vec3::UnitX()))
    if (t > 0.0 && t * kDeg < kMeasuredSeparationDeg)
      cp_ahead = f.bubble.flow.bodies[0].cp[p], angle_ahead = t;
  std::printf("  Cp at %.2f deg, ahead of the line: %.3f\n", angle_ahead * kDeg, cp_ahead);
  EXPECT_NEAR(f.bubble.cp_bubble, kMeasuredCylinderBaseCp, 1e-12);  // set, not solved for
  EXPECT_LT(f.bubble.cp_rms_deviation, 0.1);                        // one pressure over the wake
  // The gap, asserted as it is: ahead of the line the front is decelerated (observed +0.23)
  // where the measured is about -1.2, and the speed jumps at the line by more than 0.3 U
  // (observed 0.47 U).
  EXPECT_GT(cp_ahead, 0.0);
  EXPECT_LT(f.line_speed_mps, (k - 0.3) * 8.0);
}

TEST(MastSeparation, AnOpenWakeWithAFreePressureIsRefused) {
  const LongMast mast(16);
  SeparationIteration it;
  it.region = LeeRegion::kOpenWake;
  it.pressure = BubblePressure::kFree;
  try {
    mast.run(it);
    FAIL() << "no ValidationError";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("separation_iteration.pressure = free"), std::string::npos)
        << e.what();
  }
}

TEST(MastSeparation, BadOptionsNameTheField) {
  const LongMast mast;
  SeparationIteration it;
  it.relaxation = 0.0;
  try {
    mast.run(it);
    FAIL() << "no ValidationError";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("separation_iteration.relaxation = 0"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace telltale::bodies
