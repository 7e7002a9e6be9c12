// SPDX-License-Identifier: GPL-3.0-or-later
// The off-body flow survey (aero/flow_survey.h, docs/theory.md §3 "Off-body flow survey"):
// the streamline tracer against exact streamlines, and UnsteadySolver::velocity_at against
// Stokes' theorem round a wing section.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "aero/flow_survey.h"
#include "aero/solver.h"
#include "test_grids.h"

namespace telltale::aero {
namespace {

const wind::UniformApparentWind kWind(0.0, 1.0);

TraceBox box_of(double half) {
  TraceBox b;
  b.lo = Vec3::Constant(-half);
  b.hi = Vec3::Constant(half);
  return b;
}

// Solid-body rotation about Z: the streamlines are circles. The tracer steps in arc length,
// so on a circle of radius r it is RK4 on a rotation by h / r a step, whose amplification
// |R(i theta)| = 1 - theta^6 / 144 + ... drifts the radius by 2 pi theta^5 / 144 per turn:
// 4.4e-7 r at theta = 0.1. The bound 1e-6 r is that with the margin of the next term.
TEST(FlowSurvey, TracerFollowsTheCirclesOfARotationToItsOrder) {
  const BatchVelocity rotation = [](const std::vector<Vec3>& p) {
    std::vector<Vec3> v;
    for (const Vec3& x : p) v.emplace_back(-x.y(), x.x(), 0.0);
    return v;
  };
  const double r = 2.0, h = 0.1 * r;
  const int points = static_cast<int>(std::ceil(2.0 * M_PI * r / h)) + 1;  // one turn
  long long evaluated = 0;
  const std::vector<FlowLine> lines = trace_streamlines(rotation, {Vec3(r, 0.0, 0.5), Vec3(r, 0.0, -0.5)},
                                                        {+1, -1}, h, points, box_of(10.0), 1e-12, &evaluated);
  ASSERT_EQ(lines.size(), 2u);
  double worst = 0.0;
  for (const FlowLine& l : lines) {
    ASSERT_EQ(static_cast<int>(l.points_gff_m.size()), points);
    for (size_t k = 0; k < l.points_gff_m.size(); ++k) {
      const Vec3& x = l.points_gff_m[k];
      worst = std::max(worst, std::abs(std::hypot(x.x(), x.y()) - r) / r);
      EXPECT_NEAR(l.speed_mps[k], std::hypot(x.x(), x.y()), 1e-12);
      if (k > 0) {  // the points run along the flow, whichever way the line was traced
        const Vec3 step = x - l.points_gff_m[k - 1];
        EXPECT_GT(step.dot(Vec3(-x.y(), x.x(), 0.0)), 0.0) << "point " << k;
        EXPECT_NEAR(step.norm(), h, 1e-3 * h) << "arc-length steps (a chord of the arc h)";
      }
    }
  }
  std::printf("RK4 on a circle, h = r / 10, one turn: largest radius error %.3g r, %lld evaluations\n", worst,
              evaluated);
  EXPECT_LT(worst, 1e-6);
  EXPECT_EQ(evaluated, 2LL * (4 * (points - 1) + 1)) << "four stages a step and the first point";
}

// Uniform flow: straight lines that end at the box's wall, and a seed outside gives nothing.
TEST(FlowSurvey, TracerEndsALineWhereItLeavesTheBox) {
  const BatchVelocity uniform = [](const std::vector<Vec3>& p) {
    return std::vector<Vec3>(p.size(), Vec3(3, 0, 0));
  };
  const std::vector<FlowLine> lines = trace_streamlines(uniform, {Vec3(-1.0, 0.2, 0.3), Vec3(5.0, 0.0, 0.0)},
                                                        {+1, +1}, 0.3, 1000, box_of(1.0), 1e-9);
  ASSERT_EQ(lines.size(), 2u);
  // From x = -1 in steps of 0.3 while x <= 1: -1, -0.7, ..., 0.8 (7 points).
  ASSERT_EQ(lines[0].points_gff_m.size(), 7u);
  for (size_t k = 0; k < 7; ++k) {
    EXPECT_NEAR(lines[0].points_gff_m[k].x(), -1.0 + 0.3 * static_cast<double>(k), 1e-12);
    EXPECT_EQ(lines[0].points_gff_m[k].y(), 0.2);
    EXPECT_EQ(lines[0].speed_mps[k], 3.0);
  }
  EXPECT_TRUE(lines[1].points_gff_m.empty()) << "a seed outside the box";
}

// Stokes' theorem round a section of a steady flat AR-8 wing: the circulation of
// velocity_at round a circle in the plane between two spanwise grid lines at mid-span
// equals the vorticity through it, the strip's bound circulation, which the lattice's
// rings telescope to the trailing-edge ring's strength (the straight steady wake's
// spanwise segments cancel; its trailing lines run beside the plane and link nothing;
// the onset flow is uniform). Exact for singular vortices; the regularised cores (here the
// convection core, 1/16 chord) spread a segment's vorticity, of which about (core / h)^4
// lies beyond a distance h: circles of radius 0.75, 1 and 1.5 c about mid-chord, 0.25, 0.5
// and 1 c clear of the leading- and trailing-edge segments, measured 6.2e-4, 2.5e-5 and
// 1.9e-6. So the 1.5 c circle, within 1e-5 (the 1 c distance's (1/16)^4 / 2 = 7.6e-6 and
// the trapezoid rule's error on 4000 points, far below it).
TEST(FlowSurvey, VelocityAtCirculationRoundASectionIsTheStripsBoundCirculation) {
  const int n_chord = 8, n_span = 20;
  const StructuredGrid wing = test::rectangular_wing(n_chord, n_span, 1.0, 8.0, 5.0, 10.0);
  Options o;
  o.mirror = false;
  o.mode = AeroMode::kSteady;
  UnsteadySolver s(test::surfaces({{"wing", wing}}), kWind, o);
  const StepResult r = s.step();
  const SurfaceSnapshot& snap = r.surfaces.at(0);
  const int j = n_span / 2;
  const double gamma = snap.ring_strength_m2ps[static_cast<size_t>(j * n_chord + n_chord - 1)];
  // The plane between the grid lines j and j + 1, at mid-chord of the strip.
  const Vec3 le = 0.5 * (wing.at(0, j) + wing.at(0, j + 1)),
             te = 0.5 * (wing.at(n_chord, j) + wing.at(n_chord, j + 1));
  const Vec3 centre = 0.5 * (le + te);
  const double radius = 1.5 * (te - le).norm();
  const int n = 4000;
  std::vector<Vec3> points, tangents;
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * M_PI * k / n;
    points.push_back(centre + radius * Vec3(std::cos(t), std::sin(t), 0.0));
    tangents.emplace_back(-std::sin(t), std::cos(t), 0.0);
  }
  const std::vector<Vec3> v = s.velocity_at(points);
  double circulation = 0.0;
  for (int k = 0; k < n; ++k) circulation += v[static_cast<size_t>(k)].dot(tangents[static_cast<size_t>(k)]);
  circulation *= 2.0 * M_PI * radius / n;
  std::printf("circulation round the mid-span section %.8f m^2/s, trailing-edge ring %.8f m^2/s (rel %.2e)\n",
              circulation, gamma, std::abs(std::abs(circulation) - std::abs(gamma)) / std::abs(gamma));
  EXPECT_NEAR(std::abs(circulation), std::abs(gamma), 1e-5 * std::abs(gamma));
  EXPECT_GT(std::abs(gamma), 0.05) << "a lifting section (CL ~ 0.4, Gamma = CL c V / 2)";
}

// The survey of a steady wing: lines from the upstream rake, every point inside the box and
// above the water, finite speeds; at the slice's corners (a quarter of the rig's height
// beyond the wing's edges) the speed differs from the onset's by less than the largest
// strip circulation as an infinite line vortex at the corner's distance from the wing would
// induce (an upper bound for the finite bound vortex), twice over for its mirror image and
// the trailing lines, which are farther.
TEST(FlowSurvey, SurveyOfAWingSeedsUpstreamAndStaysInItsBox) {
  const int n_chord = 8, n_span = 20;
  const StructuredGrid wing = test::rectangular_wing(n_chord, n_span, 1.0, 8.0, 5.0, 0.5);
  Options o;
  o.mode = AeroMode::kSteady;
  UnsteadySolver s(test::surfaces({{"wing", wing}}), kWind, o);
  const StepResult r = s.step();
  double gamma_max = 0.0;
  for (int j = 0; j < n_span; ++j)
    gamma_max = std::max(
        gamma_max,
        std::abs(r.surfaces.at(0).ring_strength_m2ps[static_cast<size_t>(j * n_chord + n_chord - 1)]));
  FlowSurveySettings set;
  set.seeds_per_height = 5;
  const FlowSurvey f = survey_flow(s, set, 1);
  EXPECT_EQ(f.step, 1);
  ASSERT_EQ(f.lines.size(), 15u) << "3 heights x 5 seeds, no slot (one sail)";
  for (const FlowLine& l : f.lines) {
    EXPECT_EQ(l.seed, "upstream");
    ASSERT_GE(l.points_gff_m.size(), 10u);
    EXPECT_LT(l.points_gff_m.front().x(), -0.9) << "starts upstream of the wing (its leading edge at x ~ 0)";
    EXPECT_GT(l.points_gff_m.back().x(), 1.5) << "ends downstream of its trailing edge";
    for (size_t k = 0; k < l.points_gff_m.size(); ++k) {
      EXPECT_GE(l.points_gff_m[k].z(), 0.0);
      EXPECT_TRUE(std::isfinite(l.speed_mps[k]));
    }
  }
  ASSERT_GE(f.slice.nx, 2);
  ASSERT_EQ(f.slice.velocity_gff_mps.size(), static_cast<size_t>(f.slice.nx * f.slice.ny));
  for (const size_t corner : {size_t{0}, static_cast<size_t>(f.slice.nx - 1),
                              f.slice.velocity_gff_mps.size() - static_cast<size_t>(f.slice.nx),
                              f.slice.velocity_gff_mps.size() - 1}) {
    const Vec3& p = f.slice.points_gff_m[corner];
    double d = 1e300;
    for (const Vec3& q : wing.points_gff_m) d = std::min(d, (q - p).norm());
    const double bound = 2.0 * gamma_max / (2.0 * M_PI * d);
    const double dv = (f.slice.velocity_gff_mps[corner] - Vec3(1.0, 0.0, 0.0)).norm();
    std::printf("slice corner %zu: %.2f m from the wing, |V - V_inf| %.4f m/s, bound %.4f m/s\n", corner, d,
                dv, bound);
    EXPECT_LT(dv, bound);
  }
  EXPECT_GT(f.points_evaluated, static_cast<long long>(f.slice.velocity_gff_mps.size()));
  // The volume (flow_survey_volume_levels, 12 by default) over the same box, each node's
  // velocity the solver's at that node (the layout: i fastest, then j, then k).
  ASSERT_EQ(f.volume.nz, set.volume_levels);
  ASSERT_EQ(f.volume.velocity_gff_mps.size(), static_cast<size_t>(f.volume.nx * f.volume.ny * f.volume.nz));
  for (const auto& [i, j, k] : {std::array<int, 3>{0, 0, 0}, std::array<int, 3>{3, 2, 5},
                                std::array<int, 3>{f.volume.nx - 1, f.volume.ny - 1, f.volume.nz - 1}}) {
    const Vec3 at = s.velocity_at({f.volume.node(i, j, k)}).front();
    const Vec3& stored =
        f.volume.velocity_gff_mps[static_cast<size_t>((k * f.volume.ny + j) * f.volume.nx + i)];
    EXPECT_LT((stored - at).norm(), 1e-12 * at.norm()) << "node " << i << ", " << j << ", " << k;
  }
}

// aero::cut_slice: a plane cut from the volume is linear between the two node layers about
// it, so a field linear in every coordinate is reproduced exactly (to round-off, 1e-12) at
// every point of a horizontal and of a vertical plane between layers; a position beyond the
// box is clamped to its face.
TEST(FlowSurvey, CutSliceOfALinearFieldIsExactOnBothPlanes) {
  FlowVolume v;
  v.nx = 5;
  v.ny = 4;
  v.nz = 6;
  v.lo = Vec3(-1.0, -2.0, 0.0);
  v.hi = Vec3(3.0, 2.0, 5.0);
  auto field = [](const Vec3& p) {
    return Vec3(1.0 + 0.5 * p.x() - 0.2 * p.z(), 0.3 * p.y(), 0.1 * p.x() + 0.4 * p.z());
  };
  for (int k = 0; k < v.nz; ++k)
    for (int j = 0; j < v.ny; ++j)
      for (int i = 0; i < v.nx; ++i) v.velocity_gff_mps.push_back(field(v.node(i, j, k)));
  const FlowSlice h = cut_slice(v, 2, 1.7);
  ASSERT_EQ(h.nx, 5);
  ASSERT_EQ(h.ny, 4);
  EXPECT_DOUBLE_EQ(h.height_m, 1.7);
  const FlowSlice x = cut_slice(v, 0, 0.35);
  ASSERT_EQ(x.nx, 4);  // Y across
  ASSERT_EQ(x.ny, 6);  // Z up
  EXPECT_EQ(x.normal_axis, 0);
  for (const FlowSlice* sl : {&h, &x}) {
    ASSERT_EQ(sl->velocity_gff_mps.size(), sl->points_gff_m.size());
    for (size_t q = 0; q < sl->points_gff_m.size(); ++q) {
      EXPECT_NEAR(sl->points_gff_m[q][sl->normal_axis], sl->position_m, 1e-12);
      EXPECT_LT((sl->velocity_gff_mps[q] - field(sl->points_gff_m[q])).norm(), 1e-12);
    }
  }
  EXPECT_DOUBLE_EQ(cut_slice(v, 2, 99.0).position_m, 5.0);  // clamped to the roof
  EXPECT_TRUE(cut_slice(FlowVolume{}, 2, 1.0).points_gff_m.empty());
}

// One layer is no volume: refused with the field, the value and the limit; 65 is past the table's.
TEST(FlowSurvey, VolumeLevelsOutsideTheirLimitsAreRefusedByName) {
  Options o;
  o.flow_survey_volume_levels = 1;
  const Validator one = o.validate("aero.");
  ASSERT_EQ(one.problems().size(), 1u);
  EXPECT_EQ(
      one.problems().front(),
      "aero.flow_survey_volume_levels = 1, violated constraint: aero.flow_survey_volume_levels = 0 or 2 <= "
      "aero.flow_survey_volume_levels <= 64");
  o.flow_survey_volume_levels = 65;
  const Validator many = o.validate("aero.");
  ASSERT_EQ(many.problems().size(), 1u);
  EXPECT_NE(many.problems().front().find("aero.flow_survey_volume_levels = 65"), std::string::npos);
  EXPECT_NE(many.problems().front().find("<= 64"), std::string::npos);
  o.flow_survey_volume_levels = 0;
  EXPECT_TRUE(o.validate("aero.").ok());
}

}  // namespace
}  // namespace telltale::aero
