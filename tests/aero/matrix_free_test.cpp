// SPDX-License-Identifier: GPL-3.0-or-later
// The matrix-free lattice solve (aero/detail/matrix_free.h, docs/theory.md §3 "Matrix-free
// solve") against the dense one on two cambered sails standing on the mirror, one beside and
// behind the other (the sloop's interaction: every block of the preconditioner sees the
// other sail only through GMRES).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "aero/detail/matrix_free.h"
#include "aero/solver.h"
#include "test_grids.h"
#include "wind/onset_flow.h"

namespace telltale::aero {
namespace {

struct TwoSails {
  Options opt;
  std::vector<SurfaceLattice> surfaces;
  SystemLayout layout;
  std::vector<Wake> wakes;
  Eigen::VectorXd b;  ///< the onset flow's Neumann right-hand side, -V . n
};

// The two sails: a main and a jib ahead and to windward of it, n_chord x n_span panels each.
Configuration two_sail_configuration(int n_chord, int n_span) {
  const StructuredGrid main = test::rectangular_wing(n_chord, n_span, 4.0, 12.0, 0.0, 0.3, 0.06);
  StructuredGrid jib = test::rectangular_wing(n_chord, n_span, 3.0, 10.0, 0.0, 0.3, 0.06);
  for (Vec3& p : jib.points_gff_m) p += Vec3(-3.5, 1.2, 0.0);  // ahead and to windward
  return test::surfaces({{"main", main}, {"jib", jib}});
}

TwoSails two_sails(int n_chord, int n_span, VelocityEvaluator evaluator) {
  TwoSails t;
  t.opt.velocity_evaluator = evaluator;
  t.opt.threads = 1;
  const Vec3 V(10.0, 2.0, 0.0);  // m/s, 11 deg on the chord
  const Configuration c = two_sail_configuration(n_chord, n_span);
  for (size_t s = 0; s < c.components().size(); ++s) {
    t.surfaces.push_back(build_lattice(c.components()[s].grid, t.opt, c.components()[s].name));
    const SurfaceLattice& L = t.surfaces.back();
    std::vector<Vec3> near(L.shed_line.size());
    for (size_t j = 0; j < near.size(); ++j) near[j] = L.shed_line[j] + 0.05 * V;
    t.wakes.push_back(start_wake(L, near));
  }
  t.layout = make_layout(t.surfaces);
  t.b.resize(t.layout.unknowns);
  for (const auto& blk : t.layout.blocks)
    for (int p = 0; p < blk.size; ++p)
      t.b(blk.offset + p) = -V.dot(t.surfaces[size_t(blk.component)].normal[size_t(p)]);
  return t;
}

// Steps the dense solver `a` and the matrix-free `b` side by side: the largest |F_b - F_a| / |F_a|
// over `steps` steps, each dense step without iterations and each matrix-free one with some.
double largest_force_difference(UnsteadySolver& a, UnsteadySolver& b, int steps) {
  double worst = 0.0;
  for (int k = 0; k < steps; ++k) {
    const StepResult ra = a.step(), rb = b.step();
    worst =
        std::max(worst, (rb.total.force_gff_N - ra.total.force_gff_N).norm() / ra.total.force_gff_N.norm());
    EXPECT_EQ(ra.linear_iterations, 0);
    EXPECT_GT(rb.linear_iterations, 0);
  }
  return worst;
}

double relative(const Eigen::VectorXd& a, const Eigen::VectorXd& ref) {
  return (a - ref).norm() / ref.norm();
}

// The product itself: with the direct sum it is the dense matrix's, to round-off (the same
// kernel summed in another order: 1e-12 of the product's size, at 1,600 unknowns each entry
// a sum of about 2e4 terms of 1e-16 relative error each).
TEST(MatrixFree, TheDirectProductIsTheDenseMatrixs) {
  const TwoSails t = two_sails(20, 40, VelocityEvaluator::kDirect);
  const Eigen::MatrixXd A = assemble_matrix(t.layout, t.surfaces, t.wakes, t.opt);
  const MatrixFreeSystem mf(t.layout, t.surfaces, t.wakes, t.opt);
  Eigen::VectorXd g(t.layout.unknowns);
  for (Eigen::Index k = 0; k < g.size(); ++k) g(k) = 1.0 + 0.5 * std::sin(0.37 * double(k));
  EXPECT_LT(relative(mf.apply(g), A * g), 1e-12);
  EXPECT_EQ(mf.block_count(), 2 * 2);  // 40 strips of 20 in blocks of 30 strips (600 unknowns) and 10
}

// The solve: matrix-free GMRES against the dense LU at 1,600 unknowns, the product forced to
// the treecode. Its product is exact to the treecode's tolerance (1e-4 of the rms speed at
// the targets, aero/solver.h kTreeErrorTolerance; measured by the tree's own samples), so
// the dense residual of the matrix-free strengths, |A x - b| / |b|, is that product error
// (the GMRES residual of 1e-7 is far below it): asserted below the tolerance; the strengths
// themselves differ by at most the residual times the block-preconditioned condition, asserted
// at 10 x the tolerance; and the total circulation (the lift) to the tolerance.
TEST(MatrixFree, TheTreecodeSolveEqualsTheDenseOneToTheTreecodesTolerance) {
  for (const VelocityEvaluator e : {VelocityEvaluator::kDirect, VelocityEvaluator::kTreecode}) {
    const TwoSails t = two_sails(20, 40, e);
    const Eigen::MatrixXd A = assemble_matrix(t.layout, t.surfaces, t.wakes, t.opt);
    const Eigen::VectorXd dense = A.partialPivLu().solve(t.b);
    const MatrixFreeSystem mf(t.layout, t.surfaces, t.wakes, t.opt);
    SolveInfo info;
    const Eigen::VectorXd x = mf.solve(t.b, Eigen::VectorXd(), info);
    const double residual = (A * x - t.b).norm() / t.b.norm(), dx = relative(x, dense),
                 lift = std::abs(x.sum() - dense.sum()) / std::abs(dense.sum());
    std::printf("%s: %d GMRES products, own residual %.2e, dense residual %.2e, strengths %.2e, sum %.2e\n",
                e == VelocityEvaluator::kDirect ? "direct" : "treecode", info.iterations,
                info.relative_residual, residual, dx, lift);
    EXPECT_LE(info.relative_residual, kMatrixFreeResidualFloor);
    if (e == VelocityEvaluator::kDirect) {  // an exact product: GMRES's residual alone
      EXPECT_LT(residual, 10.0 * kMatrixFreeResidualFloor);
      EXPECT_LT(dx, 100.0 * kMatrixFreeResidualFloor);
    } else {
      EXPECT_LT(residual, kTreeErrorTolerance);
      EXPECT_LT(dx, 10.0 * kTreeErrorTolerance);
      EXPECT_LT(lift, kTreeErrorTolerance);
    }
  }
}

// The solver switches over above Options::matrix_free_above_unknowns: 12 time steps of the two
// sails at 10 x 20 panels (400 unknowns) with the switch at 1 (matrix-free, the default evaluator: auto)
// against the dense run. Each step's strengths are GMRES's to its residual floor (1e-7) from the last step's
// (the auto evaluator sums these products directly), so the total force agrees to about that: asserted to
// 1e-6 of its size at every step, and the matrix-free run reports its products as the linear iterations.
TEST(MatrixFree, TheSolverSwitchesOverAboveItsThresholdWithTheDenseForces) {
  const TwoSails t = two_sails(10, 20, VelocityEvaluator::kAuto);
  const Configuration c = two_sail_configuration(10, 20);
  const wind::UniformApparentWind wind(10.0, 10.0);  // 10 deg incidence, 10 m/s
  Options dense = t.opt, mf = t.opt;
  dense.matrix_free_above_unknowns = 100000;
  mf.matrix_free_above_unknowns = 1;
  UnsteadySolver a(c, wind, dense), b(c, wind, mf);
  const double worst = largest_force_difference(a, b, 12);
  std::printf("12 steps, 400 unknowns: largest |F_mf - F_dense| / |F| %.2e\n", worst);
  EXPECT_LT(worst, 1e-6);
}

// The steady mode switches over by the same rule (aero::uses_matrix_free): the two sails at
// 10 x 20 panels, a straight fixed wake and two relaxations, matrix-free (switch at 1) against
// dense. Its fixed wake's rings, 24 a strip at the trailing-edge strength, are in the product
// and in each block of the preconditioner as the time step's near-wake ring is; GMRES stops at
// its residual floor (1e-7), so the forces agree to about that at every solve: asserted to 1e-6.
TEST(MatrixFree, TheSteadyModeSwitchesOverByTheSameRule) {
  const Configuration c = two_sail_configuration(10, 20);
  const wind::UniformApparentWind wind(10.0, 10.0);
  Options dense;
  dense.mode = AeroMode::kSteady;
  dense.steady_wake_relaxations = 2;
  dense.threads = 1;
  dense.matrix_free_above_unknowns = 100000;
  Options mf = dense;
  mf.matrix_free_above_unknowns = 1;
  ASSERT_FALSE(uses_matrix_free(dense, 400, false));
  ASSERT_TRUE(uses_matrix_free(mf, 400, false));
  EXPECT_FALSE(uses_matrix_free(mf, 400, true)) << "with bodies: the mixed system's matrix";
  UnsteadySolver a(c, wind, dense), b(c, wind, mf);
  const double worst = largest_force_difference(a, b, 3);
  std::printf("steady, 3 solves, 400 unknowns: largest |F_mf - F_dense| / |F| %.2e\n", worst);
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace telltale::aero
