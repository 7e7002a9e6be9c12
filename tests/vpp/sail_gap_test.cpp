// SPDX-License-Identifier: GPL-3.0-or-later
// How close two sails come (vpp/detail/sail_gap.h), and the trim the neighbour-start table
// reached at 30 deg AWA before the best-trim table refused touching sails (docs/vpp.md
// §5.1c): its genoa's leech lies on the main, within aero.wake_standoff_fraction of a panel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coarse_sloop.h"
#include "coupling/runner.h"
#include "vpp/detail/sail_gap.h"

namespace telltale::vpp {
namespace {

constexpr double kRound = 1e-12;  // [m]: sums of unit-size coordinates

// A flat 4 x 3 node grid, 1 m panels, in the plane z = z0, shifted by dx along x.
StructuredGrid flat(double z0, double dx = 0.0) {
  StructuredGrid g(4, 3);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) g.at(i, j) = Vec3(i + dx, j, z0);
  return g;
}

TEST(SailGap, ParallelGridsAreTheirDistanceApart) {
  EXPECT_NEAR(detail::sail_gap_m(flat(0.0), flat(0.05)), 0.05, kRound);
  EXPECT_NEAR(detail::mean_panel_size_m(flat(0.0)), 1.0, kRound);
  EXPECT_NEAR(detail::smallest_gap_in_panels({flat(0.0), flat(0.05)}), 0.05, kRound);
  // Side by side, 2 m apart in x, 0.05 m in z: no node's foot falls on the other's panels;
  // the nearest corners are sqrt(2^2 + 0.05^2) apart.
  EXPECT_NEAR(detail::sail_gap_m(flat(0.0), flat(0.05, 5.0)), std::hypot(2.0, 0.05), kRound);
}

coupling::Case at_30_deg(const std::vector<coupling::SailTrim>& trims) {
  coupling::Case c = test::coarse_sloop_vpp().project.analysis;
  c.wind.mode = wind::WindMode::kApparentDirect;
  c.wind.apparent_speed_mps = 8.0;
  c.wind.apparent_angle_deg = 30.0;
  c.trims = trims;
  return c;
}

double gap_in_panels(const coupling::Runner& r) {
  std::vector<StructuredGrid> grids;
  for (const auto& s : r.snapshot().sails) grids.push_back(s.flying_aero);
  return detail::smallest_gap_in_panels(grids);
}

// The drawn trim keeps the genoa 0.21 panels off the main (measured); the trim the
// neighbour start's COBYLA tried at 30 deg (main eased 6.9 deg and twisted 6.5 deg, genoa
// sheeted in 3.3 deg with its twist at the -4 deg bound) brings its leech to 0.0006 panels
// of the main on the mould (0.0055 on the continued run's carried shape): a fresh run at
// that trim diverged at step 1 (the main's force 105 x q A). The threshold is the wake's
// standoff, 0.1 panel: the drawn trim lies over twice it, the bad one far under half.
TEST(SailGap, TheTrimThatDivergedAt30DegLaysTheGenoaOnTheMain) {
  const coupling::Case drawn = at_30_deg({});
  const double standoff = drawn.aero.wake_standoff_fraction;
  const double drawn_gap = gap_in_panels(coupling::Runner(drawn));
  const double bad_gap =
      gap_in_panels(coupling::Runner(at_30_deg({{6.948, 6.516, 0.981}, {-3.315, -4.0, 0.690}})));
  std::printf("gap in panels: drawn %.4f, the trim tried at 30 deg %.4f\n", drawn_gap, bad_gap);
  EXPECT_GT(drawn_gap, 2.0 * standoff);
  EXPECT_LT(bad_gap, 0.5 * standoff);
}

}  // namespace
}  // namespace telltale::vpp
