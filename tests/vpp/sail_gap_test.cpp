// SPDX-License-Identifier: GPL-3.0-or-later
// How close two sails come (aero/sail_gap.h), and the trim the neighbour-start table
// reached at 30 deg AWA before touching sails were refused (docs/vpp.md §5.1c): its genoa's
// leech lies on the main, within aero.wake_standoff_fraction of a panel. The coupled Runner
// refuses such a trim before its first step, at the start and after apply_trim (a plain
// run, the GUI's, a sweep case, the best-trim table's evaluations all go through it).
#include "aero/sail_gap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>
#include <sstream>

#include "coarse_sloop.h"
#include "coupling/runner.h"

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
  EXPECT_NEAR(aero::surface_gap_m(flat(0.0), flat(0.05)), 0.05, kRound);
  EXPECT_NEAR(aero::mean_panel_size_m(flat(0.0)), 1.0, kRound);
  const auto g = aero::closest_surfaces({flat(0.0), flat(0.05)});
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(g->in_panels(), 0.05, kRound);
  EXPECT_FALSE(aero::closest_surfaces({flat(0.0)}).has_value());  // one surface: no pair
  // Side by side, 2 m apart in x, 0.05 m in z: no node's foot falls on the other's panels;
  // the nearest corners are sqrt(2^2 + 0.05^2) apart.
  EXPECT_NEAR(aero::surface_gap_m(flat(0.0), flat(0.05, 5.0)), std::hypot(2.0, 0.05), kRound);
  // The closest of three: the pair (1, 2), 0.02 m apart, not (0, 1) at 0.05 m.
  const auto three = aero::closest_surfaces({flat(0.0), flat(0.05), flat(0.07)});
  ASSERT_TRUE(three.has_value());
  EXPECT_EQ(three->a, 1u);
  EXPECT_EQ(three->b, 2u);
  EXPECT_NEAR(three->gap_m, 0.02, kRound);
}

coupling::Case at_30_deg(const std::vector<coupling::SailTrim>& trims) {
  coupling::Case c = test::coarse_sloop_vpp().project.analysis;
  c.wind.mode = wind::WindMode::kApparentDirect;
  c.wind.apparent_speed_mps = 8.0;
  c.wind.apparent_angle_deg = 30.0;
  c.trims = trims;
  return c;
}

// The trim the neighbour start's COBYLA tried at 30 deg (main eased 6.9 deg and twisted
// 6.5 deg, genoa sheeted in 3.3 deg with its twist at the -4 deg bound): a fresh run of it
// diverged at step 1 (the main's force 105 x q A) before the Runner refused it.
const std::vector<coupling::SailTrim> kTouching = {{6.948, 6.516, 0.981}, {-3.315, -4.0, 0.690}};

double gap_in_panels(const coupling::Runner& r) {
  std::vector<StructuredGrid> grids;
  for (const auto& s : r.snapshot().sails) grids.push_back(s.flying_aero);
  return aero::closest_surfaces(grids)->in_panels();
}

// The refusal's message: both sails by their JSON paths and names, the gap in m and in
// panels, the limit by its field and value.
void expect_touching_message(const std::string& m, double standoff) {
  EXPECT_TRUE(std::regex_search(m, std::regex("sails\\[0\\] \\('main'\\) and sails\\[1\\] \\('genoa'\\) come "
                                              "within [0-9.e-]+ m of each other \\([0-9.e-]+ panels of "
                                              "[0-9.]+ m\\), violated constraint: gap >= "
                                              "aero.wake_standoff_fraction = ")))
      << m;
  std::ostringstream limit;
  limit << "aero.wake_standoff_fraction = " << standoff << " panel";
  EXPECT_NE(m.find(limit.str()), std::string::npos) << m;
}

// The drawn trim keeps the genoa 0.21 panels off the main (measured); the trim above
// brings its leech to 0.0006 panels of the main on the mould (0.0055 on the continued
// run's carried shape). The threshold is the wake's standoff, 0.1 panel: the drawn trim
// lies over twice it, the bad one far under half. A plain run of the bad trim is refused
// as the Runner is built, before a step or a lattice: no divergence to wait for.
TEST(SailGap, TheTrimThatDivergedAt30DegIsRefusedBeforeItsFirstStep) {
  const coupling::Case drawn = at_30_deg({});
  const double standoff = drawn.aero.wake_standoff_fraction;
  const double drawn_gap = gap_in_panels(coupling::Runner(drawn));
  double bad_gap = HUGE_VAL;
  try {
    coupling::Runner r(at_30_deg(kTouching));
    ADD_FAILURE() << "a trim that lays the genoa on the main was accepted";
  } catch (const coupling::SailsTouchError& e) {
    bad_gap = e.gap_panels();
    ASSERT_EQ(e.problems().size(), 1u);
    expect_touching_message(e.problems()[0], standoff);
    std::printf("%s\n", e.problems()[0].c_str());
  }
  std::printf("gap in panels: drawn %.4f, the trim tried at 30 deg %.4f\n", drawn_gap, bad_gap);
  EXPECT_GT(drawn_gap, 2.0 * standoff);
  EXPECT_LT(bad_gap, 0.5 * standoff);
}

// After apply_trim: the same refusal, and the runner left as it was (its trim, its step
// count, its step budget), so that it runs on at its last trim.
TEST(SailGap, ApplyTrimRefusesATouchingTrimAndLeavesTheRunnerAsItWas) {
  coupling::Case c = at_30_deg({});
  c.coupling.max_steps = 2;  // two aero steps: the refusal needs no developed wake
  coupling::Runner r(c);
  r.run();
  const int steps = r.steps_taken(), budget = r.max_steps();
  try {
    r.apply_trim(kTouching, c.attitude, c.wind);
    ADD_FAILURE() << "apply_trim accepted a trim that lays the genoa on the main";
  } catch (const coupling::SailsTouchError& e) {
    expect_touching_message(e.problems()[0], c.aero.wake_standoff_fraction);
  }
  EXPECT_TRUE(r.current_case().trims.empty());
  EXPECT_EQ(r.steps_taken(), steps);
  EXPECT_EQ(r.max_steps(), budget);
  EXPECT_GT(gap_in_panels(r), 2.0 * c.aero.wake_standoff_fraction);
  r.apply_trim({}, c.attitude, c.wind);  // the drawn trim again: a fresh budget, and it runs
  const coupling::RunSummary s = r.run();
  EXPECT_EQ(s.steps, steps + 2);
  EXPECT_NE(s.termination, Termination::kDiverged) << s.message;
}

// The examples as drawn, on their own grids, are not refused: the sails keep their room.
TEST(SailGap, TheExamplesAreNotRefused) {
  for (const char* name : {"default-sloop.json", "sloop-mast-hull.json", "sloop-vpp.json"}) {
    const auto lp =
        io::load_project(std::filesystem::path(TELLTALE_SOURCE_DIR) / "resources/examples" / name);
    const coupling::Case& c = lp.project.analysis;
    double gap = 0.0;
    ASSERT_NO_THROW(gap = gap_in_panels(coupling::Runner(c))) << name;
    std::printf("%s: the sails %.3f panels apart\n", name, gap);
    EXPECT_GE(gap, c.aero.wake_standoff_fraction) << name;
  }
}

}  // namespace
}  // namespace telltale::vpp
