// SPDX-License-Identifier: GPL-3.0-or-later
// The treecode (aero/detail/treecode.h) against the direct sum on wake-like sheets of 5k, 20k
// and 50k vortex segments: a rolled-up ring grid with smooth strengths and the default cores,
// evaluated at its own points (the wake-on-wake convection) and off the sheet. The
// requirement: at the default settings every point within 1e-4 of the rms speed. At 20k and
// 50k the direct sum is evaluated at every 5th / 23rd point only (the error check; the
// treecode at all of them), to keep the test short. The speed-up is printed, not asserted
// (bench/aero_bench.cpp BM_Treecode measures it; docs/theory.md §3 has the figures). The same
// bound with strong and weak vortices mixed on one sheet, and the bound of the cores' effect
// that lets far pairs inside the distance margin use the expansions.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "aero/detail/lattice.h"
#include "aero/detail/treecode.h"
#include "wake_sheet.h"

namespace telltale::aero {
namespace {

using Sheet = testing::WakeSheet;
Sheet sheet(int nvi, int nvj) {
  return testing::wake_sheet(nvi, nvj);
}

void compare(const Sheet& s, int stride) {
  std::vector<Vec3> sample;
  for (size_t k = 0; k < s.points.size(); k += size_t(stride)) sample.push_back(s.points[k]);
  std::vector<Vec3> direct(sample.size(), Vec3::Zero()), tree(s.points.size(), Vec3::Zero()),
      tree2(s.points.size(), Vec3::Zero());
  const auto t0 = std::chrono::steady_clock::now();
  add_induced_velocity(s.segments, CoreModel::kVatistas2, sample, direct, 1);
  const auto t1 = std::chrono::steady_clock::now();
  const SegmentTree t(s.segments, CoreModel::kVatistas2, TreeSettings{});
  t.add_velocity(s.points, tree, 1);
  const auto t2 = std::chrono::steady_clock::now();
  t.add_velocity(s.points, tree2, 2);
  double rms = 0.0, worst = 0.0, worst_single = 0.0;
  for (const Vec3& v : direct) rms += v.squaredNorm();
  rms = std::sqrt(rms / static_cast<double>(direct.size()));
  for (size_t k = 0; k < direct.size(); ++k)
    worst = std::max(worst, (tree[k * size_t(stride)] - direct[k]).norm());
  for (size_t k = 0; k < direct.size(); k += 17)  // one point alone (cluster-point interactions)
    worst_single = std::max(worst_single, (t.velocity_at(sample[k]) - direct[k]).norm());
  const double td = std::chrono::duration<double>(t1 - t0).count() * stride,
               tt = std::chrono::duration<double>(t2 - t1).count();
  std::printf(
      "treecode, %d segments, %zu points: largest error %.2e (one point alone %.2e) of the rms velocity; "
      "direct %.3f s (from every %d-th point), tree %.3f s (build included; speed-up %.1fx, 1 thread, "
      "wall time on a possibly loaded machine)\n",
      s.segments.size(), s.points.size(), worst / rms, worst_single / rms, td, stride, tt, td / tt);
  EXPECT_LT(worst / rms, 1e-4);
  EXPECT_LT(worst_single / rms, 1e-4);
  // The bound holds with far pairs inside the 80-core-radii margin taken by their cores'
  // strength-weighted bound (docs/theory.md §3): the comparison covers them.
  const SegmentTree::Plan plan = t.plan(s.points);
  std::printf("  %d far pairs inside the distance margin, taken by the cores' bound\n",
              plan.core_weighted_pairs);
  EXPECT_GT(plan.core_weighted_pairs, 0);
  // Each target cluster is summed by one thread in a fixed order: the team size changes nothing.
  for (size_t k = 0; k < tree.size(); ++k) ASSERT_EQ(tree[k], tree2[k]) << "point " << k;
}

void compare(int nvi, int nvj, int stride) {
  compare(sheet(nvi, nvj), stride);
}

TEST(Treecode, MatchesTheDirectSumAt5kSegments) {
  compare(50, 50, 1);
}

TEST(Treecode, MatchesTheDirectSumAt20kSegments) {
  compare(100, 100, 5);
}

TEST(Treecode, MatchesTheDirectSumAt50kSegments) {
  compare(158, 158, 23);
}

// The bound the treecode's strength-weighted acceptance rests on (docs/theory.md §3): at a
// point h from a segment's line and D from the segment, the regularised and the singular
// kernels differ by at most core_deviation_bound(h / delta) Gamma l delta / (4 pi D^3), in
// line with the segment and beside it, near and far; and the bound is attained to within the
// spread of distances along the segment (its worst point in line, 10 m away: the velocity
// there comes from distances D to D + l, so at least (D / (D + l))^3 = 0.86 of the bound is
// reached; 0.94 measured).
TEST(Treecode, TheCoreBoundHoldsInLineAndBesideASegment) {
  const double l = 0.5, delta = 0.05;
  const Vec3 a(0.0, 0.0, 0.0), b(l, 0.0, 0.0);
  for (CoreModel m : {CoreModel::kVatistas2, CoreModel::kVatistas1}) {
    double tightest = 0.0;
    for (double s : {-10.0, -3.0, -1.0, 0.25, 1.5, 5.0, 10.5})
      for (double x : {0.0, 0.1, 0.3, 0.6272, 1.0, 1.5, 2.0, 5.0, 20.0, 100.0})
        for (double angle : {0.0, 1.0, 2.5}) {  // about the segment's line
          const Vec3 p(s, x * delta * std::cos(angle), x * delta * std::sin(angle));
          const Vec3 reg = segment_velocity(a, b, p, delta, m),
                     sing = segment_velocity(a, b, p, 0.0, CoreModel::kSingular);
          const double D = s < 0.0 ? (p - a).norm() : s > l ? (p - b).norm() : x * delta;
          const double bound = core_deviation_bound(m, x) * l * delta / (4.0 * M_PI * D * D * D);
          // (1e-9: the kernels' rounding, far below the bound's own scale)
          EXPECT_LE((reg - sing).norm(), bound * (1.0 + 1e-9)) << "s " << s << " h/delta " << x;
          if (std::abs(s) >= 5.0) tightest = std::max(tightest, (reg - sing).norm() / bound);
        }
    std::printf("core model %d: the kernels' largest difference is %.3f of the bound\n", int(m), tightest);
    EXPECT_GT(tightest, 0.86);  // 10 m in line at the peak: (10 / 10.5)^3 = 0.86 of the bound
    EXPECT_LE(tightest, 1.0);
  }
}

// Strong and weak vortices mixed: the 20k sheet with the strengths of every other block of
// 10 segments scaled by 1000 and the rest by 1e-3 (a rolled-up tip vortex beside a nearly
// shed-free sheet, six decades apart). The acceptance test is geometric (cluster sizes,
// distance, cores), not weighted by strength, and the expansions are linear in the strengths,
// so the bound must hold as it does on the smooth sheet: every point within 1e-4 of the rms
// speed, which the strong vortices now set.
TEST(Treecode, MatchesTheDirectSumWithStrongAndWeakVorticesMixed) {
  Sheet s = sheet(100, 100);
  for (int k = 0; k < s.segments.size(); ++k) s.segments.gamma[size_t(k)] *= (k / 10) % 2 == 0 ? 1e3 : 1e-3;
  compare(s, 5);
}

}  // namespace
}  // namespace telltale::aero
