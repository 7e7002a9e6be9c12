// SPDX-License-Identifier: GPL-3.0-or-later
// "More cases": apply_trim carries the flying shape into the new mould.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "../structure/structure_test_util.h"
#include "coupling/detail/shape_carry.h"
#include "coupling/runner.h"
#include "test_cases.h"

namespace telltale::coupling {
namespace {

using testing::small_test2;

// The Test 2 sail on the coarse grids of small_test2 with the leech held too: the variant
// with a bounded equilibrium (validation_runs_test.cpp, Test2LeechHeld), so it converges.
Case converging_test2() {
  Case c = small_test2(8, 60);
  c.sails[0].membrane.constraints.fixed_edges.push_back(structure::SailEdge::kLeech);
  return c;
}

Runner converged_runner() {
  Runner r(converging_test2());
  const RunSummary s = r.run();
  EXPECT_EQ(s.termination, Termination::kConverged) << s.message;
  return r;
}

double max_of(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, x);
  return m;
}

// Steps from the trim to convergence (the runner's criteria) after apply_trim.
int steps_to_converge(Runner& r) {
  const int at = r.steps_taken();
  const RunSummary s = r.run();
  EXPECT_EQ(s.termination, Termination::kConverged) << s.message;
  return s.converged_step - at;
}

TEST(ApplyTrim, ZeroChangeContinuesWithoutAJump) {
  Runner r = converged_runner();
  const Case c = r.current_case();
  const StepRecord before = r.summary().history.back();
  const Snapshot s0 = r.snapshot();
  r.apply_trim({SailTrim{}}, c.attitude, c.wind, 0);
  const Snapshot s1 = r.snapshot();
  // Same mould, same frames: the carried shape is the old one to rounding.
  for (size_t k = 0; k < s0.sails[0].structure.positions.points_gff_m.size(); ++k)
    ASSERT_LT(
        (s1.sails[0].structure.positions.points_gff_m[k] - s0.sails[0].structure.positions.points_gff_m[k])
            .norm(),
        1e-12)
        << "node " << k;
  const StepRecord after = r.advance();
  ASSERT_EQ(after.phase, Phase::kCoupled);
  const double df =
      (after.total.force_gff_N - before.total.force_gff_N).norm() / before.total.force_gff_N.norm();
  std::printf(
      "zero trim change: force change %.2e (tolerance %.0e), first shape change %.2e m (tolerance %.2e m)\n",
      df, c.coupling.force_tolerance_rel, after.shape_change_m, c.coupling.shape_tolerance_rel * 10.0);
  // The converged state is an equilibrium: continuing it must stay within the run's own criteria.
  EXPECT_LT(df, c.coupling.force_tolerance_rel);
  EXPECT_LT(after.shape_change_m, c.coupling.shape_tolerance_rel * 10.0);  // x luff length (10 m)
  EXPECT_NEAR(after.max_deflection_m, before.max_deflection_m, c.coupling.shape_tolerance_rel * 10.0);
}

TEST(ApplyTrim, SheetingChangeCarriesTheFlyingShapeAndConvergesSooner) {
  constexpr double kDelta = 2.0;  // deg of sheeting
  Runner carried = converged_runner();
  Runner restarted = converged_runner();
  const Case c = carried.current_case();
  const Snapshot before = carried.snapshot();
  carried.apply_trim({SailTrim{kDelta, 0.0, 1.0}}, c.attitude, c.wind);
  restarted.apply_trim({SailTrim{kDelta, 0.0, 1.0}}, c.attitude, c.wind, 1, Runner::TrimStart::kFromMould);
  const Snapshot after = carried.snapshot();
  const double d0 = max_of(before.sails[0].node_deflection_m), d1 = max_of(after.sails[0].node_deflection_m);
  EXPECT_GT(d0, 0.01) << "the converged sail has not deflected";
  // The sheeting turns the mould about the (vertical) luff, and the local frames with it: the
  // carried deflection is the old one turned by the same angle, so its size is kept exactly.
  EXPECT_NEAR(d1, d0, 1e-9 * d0);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(kDelta * M_PI / 180.0, Vec3::UnitZ()).toRotationMatrix();
  const auto& u0 = before.sails[0].structure.displacement_gff_m;
  const auto& u1 = after.sails[0].structure.displacement_gff_m;
  for (size_t k = 0; k < u0.size(); ++k) ASSERT_LT((u1[k] - turn * u0[k]).norm(), 1e-9) << "node " << k;
  EXPECT_EQ(max_of(restarted.snapshot().sails[0].node_deflection_m), 0.0);  // from the mould
  const int n_carried = steps_to_converge(carried);
  const int n_restarted = steps_to_converge(restarted);
  std::printf(
      "sheeting +%.0f deg: converged %d steps after the trim with the carried shape, %d from the mould; "
      "max deflection %.4f m before, %.4f m right after the trim\n",
      kDelta, n_carried, n_restarted, d0, d1);
  EXPECT_LT(n_carried, n_restarted);
  // A larger sheeting angle eases the sail (the leech moves to leeward, 2 deg less incidence):
  // the converged force drops, whichever way the membrane started.
  const double f_before = before.record.total.force_gff_N.norm();
  const double f_carried = carried.summary().history.back().total.force_gff_N.norm();
  const double f_restarted = restarted.summary().history.back().total.force_gff_N.norm();
  std::printf("force %.1f N before, %.1f N after (carried), %.1f N (from the mould)\n", f_before, f_carried,
              f_restarted);
  EXPECT_LT(f_carried, f_before);
  // The same equilibrium both ways: the criteria bound the per-step change (1e-3), and the
  // remaining drift of a converging tail is a few of those steps, hence 5e-3.
  EXPECT_NEAR(f_carried, f_restarted, 5.0 * c.coupling.force_tolerance_rel * f_restarted);
}

// Twist (a turn growing up the luff) and camber (new strain-free lengths: the carried shape is
// only the initial guess) carried the same way.
struct TrimCase {
  const char* what;
  SailTrim trim;
};
class OtherTrims : public ::testing::TestWithParam<TrimCase> {};

TEST_P(OtherTrims, KeepTheLocalDeflectionAndConvergeSooner) {
  Runner carried = converged_runner();
  Runner restarted = converged_runner();
  const Case c = carried.current_case();
  const Snapshot before = carried.snapshot();
  carried.apply_trim({GetParam().trim}, c.attitude, c.wind);
  restarted.apply_trim({GetParam().trim}, c.attitude, c.wind, 1, Runner::TrimStart::kFromMould);
  const Snapshot after = carried.snapshot();
  // Local frames are orthonormal: the size of every node's deflection is kept.
  for (size_t k = 0; k < before.sails[0].node_deflection_m.size(); ++k)
    ASSERT_NEAR(after.sails[0].node_deflection_m[k], before.sails[0].node_deflection_m[k], 1e-9)
        << "node " << k;
  const int n_carried = steps_to_converge(carried);
  const int n_restarted = steps_to_converge(restarted);
  std::printf("%s: converged %d steps after the trim with the carried shape, %d from the mould\n",
              GetParam().what, n_carried, n_restarted);
  EXPECT_LT(n_carried, n_restarted);
}

INSTANTIATE_TEST_SUITE_P(ApplyTrim, OtherTrims,
                         ::testing::Values(TrimCase{"twist +3 deg at the head", SailTrim{0.0, 3.0, 1.0}},
                                           TrimCase{"camber x 0.8", SailTrim{0.0, 0.0, 0.8}}));

TEST(CarryDeflection, MismatchedGridsAreAnError) {
  const StructuredGrid a(3, 3), b(4, 3);
  EXPECT_THROW(carry_deflection(a, a, b), std::invalid_argument);
}

// A square membrane held on all four edges under a uniform pressure (validation A4's setting).
struct HeldSquare {
  StructuredGrid mould = structure::testing::flat_mould(6, 6, 1.0, 1.0);
  structure::MembraneSpec spec;
  structure::NodeLoads loads = structure::NodeLoads::uniform(mould, 200.0);
  HeldSquare() {
    spec.material = {1e4, 1e4, 1e4};
    using structure::SailEdge;
    spec.constraints.fixed_edges = {SailEdge::kLuff, SailEdge::kLeech, SailEdge::kFoot, SailEdge::kHead};
  }
};

std::string error_of(structure::Membrane& m, const std::vector<Vec3>& x) {
  try {
    m.set_positions(x);
  } catch (const ValidationError& e) {
    return e.what();
  }
  return {};
}

TEST(SetPositions, WrongSizeOrNonFiniteIsRefusedAndLeavesTheShape) {
  HeldSquare h;
  structure::Membrane m(h.mould, h.spec);
  std::string e = error_of(m, std::vector<Vec3>(3, Vec3::Zero()));
  EXPECT_NE(e.find("positions_gff_m has 3 entries, violated constraint: one per node = 49 (7 x 7)"),
            std::string::npos)
      << e;
  std::vector<Vec3> x = h.mould.points_gff_m;
  x[10].y() = std::nan("");
  e = error_of(m, x);
  EXPECT_NE(e.find("positions_gff_m[10] = (0.5, nan, 0)"), std::string::npos) << e;
  EXPECT_NE(e.find("violated constraint: finite coordinates"), std::string::npos) << e;
  for (size_t k = 0; k < x.size(); ++k) ASSERT_EQ(m.current().points_gff_m[k], h.mould.points_gff_m[k]) << k;
}

TEST(SetPositions, AnEquilibriumSetBackNeedsNoIterationAndSupportsStayPut) {
  HeldSquare h;
  structure::Membrane solved(h.mould, h.spec);
  const structure::Result r = solved.solve_equilibrium(h.loads);
  ASSERT_EQ(r.termination, structure::SolveStatus::kConverged) << r.message;
  std::vector<Vec3> x = r.positions.points_gff_m;
  x[0] += Vec3(0.1, 0.1, 0.1);  // a corner (fixed): must go back on its support
  structure::Membrane m(h.mould, h.spec);
  m.set_positions(x);
  EXPECT_EQ(m.current().points_gff_m[0], h.mould.points_gff_m[0]);
  EXPECT_EQ(m.current().points_gff_m[24], r.positions.points_gff_m[24]);  // centre node, free
  EXPECT_EQ(m.mould().points_gff_m[24], h.mould.points_gff_m[24]);        // the mould is unchanged
  // Started from an equilibrium (and no initial normal displacement added): Newton is done at once.
  const structure::Result again = m.solve_equilibrium(h.loads);
  EXPECT_EQ(again.termination, structure::SolveStatus::kConverged) << again.message;
  EXPECT_LE(again.iterations, 1);
  EXPECT_LT((again.positions.points_gff_m[24] - r.positions.points_gff_m[24]).norm(), 1e-9);
}

}  // namespace
}  // namespace telltale::coupling
