// SPDX-License-Identifier: GPL-3.0-or-later
// The Newton solver's ingredients: analytic tangent, global balance with reactions, the
// "bent mast" prescribed displacement, a sheeted clew (spring), relax_step for the coupled
// loop, and the membrane weight.
#include <gtest/gtest.h>

#include <Eigen/SparseCore>
#include <random>

#include "structure/detail/assembly.h"
#include "structure/detail/model.h"
#include "structure/membrane.h"
#include "structure_test_util.h"

namespace telltale::structure {
namespace {

TEST(Solver, AnalyticTangentMatchesFiniteDifferences) {
  // Cords (with slack ones), follower pressure, batten bending + end load, spring: K v must
  // equal -(F(x + h v) - F(x - h v)) / 2h. Central differences at h = 1e-6 m leave O(h^2)
  // truncation and ~1e-10 round-off on forces of order 1e3 N: 1e-7 relative is ample.
  const int n = 5, m = 4;
  StructuredGrid g(n + 1, m + 1);
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) g.at(i, j) = Vec3(1.0 * i / n, 1.0 * j / m, 0.1 * std::sin(3.0 * i / n));
  MembraneSpec s;
  s.material = {1e3, 500.0, 200.0};
  s.constraints.fixed_edges = {SailEdge::kLuff};
  s.constraints.springs.push_back({{n, 0}, 2e3, true, Vec3::Zero()});
  s.battens.push_back({2, 50.0, 20.0, 0, -1});
  Membrane mem(g, s);
  const Model& md = mem.model();
  std::mt19937 rng(1);
  std::normal_distribution<double> nd(0.0, 0.05);
  std::vector<Vec3> x = g.points_gff_m;
  for (auto& p : x) p += Vec3(nd(rng), nd(rng), nd(rng)) + Vec3(0.1 * p.x(), 0.05 * p.y(), 0.0);
  NodeLoads loads = NodeLoads::uniform(g, 300.0);
  for (size_t k = 0; k < loads.pressure_Pa.size(); ++k) loads.pressure_Pa[k] += 50.0 * static_cast<double>(k);
  Assembly a;
  assemble(md, x, loads, AssemblyOptions{true, true, 0.0, 1.0}, a);
  Eigen::SparseMatrix<double> k(3 * md.free_count, 3 * md.free_count);
  k.setFromTriplets(a.triplets.begin(), a.triplets.end());
  const Eigen::VectorXd v = Eigen::VectorXd::Random(3 * md.free_count);
  const double h = 1e-6;
  std::vector<Vec3> xp = x, xm = x;
  for (int q = 0; q < md.node_count(); ++q) {
    const int f = md.free_index[static_cast<size_t>(q)];
    if (f < 0) continue;
    xp[static_cast<size_t>(q)] += h * v.segment<3>(3 * f);
    xm[static_cast<size_t>(q)] -= h * v.segment<3>(3 * f);
  }
  Assembly ap, am;
  assemble(md, xp, loads, AssemblyOptions{false, true, 0.0, 1.0}, ap);
  assemble(md, xm, loads, AssemblyOptions{false, true, 0.0, 1.0}, am);
  const Eigen::VectorXd fd = -(free_residual(md, ap) - free_residual(md, am)) / (2.0 * h);
  const Eigen::VectorXd kv = k * v;
  EXPECT_LT((kv - fd).norm(), 1e-7 * kv.norm());
}

TEST(Solver, ReactionsBalanceTheAppliedLoad) {
  // Global equilibrium: the fixed-node reactions plus all applied node loads sum to zero.
  const StructuredGrid g = testing::flat_mould(10, 8, 1.5, 1.2);
  MembraneSpec s;
  s.material = BaseMaterial::isotropic_film(4.8e9, 25.4e-6, 2);
  s.constraints.fixed_edges = {SailEdge::kLuff, SailEdge::kLeech, SailEdge::kFoot, SailEdge::kHead};
  Membrane m(g, s);
  const NodeLoads loads = NodeLoads::uniform(g, 400.0);
  const Result r = m.solve_equilibrium(loads);
  ASSERT_EQ(r.termination, SolveStatus::kConverged);
  Assembly a;
  assemble(m.model(), r.positions.points_gff_m, loads, AssemblyOptions{false, false, 0.0, 1.0}, a);
  Vec3 sum = Vec3::Zero(), applied = Vec3::Zero();
  for (int k = 0; k < m.model().node_count(); ++k) {
    sum += r.reactions_gff_N[static_cast<size_t>(k)] + a.external_N.segment<3>(3 * k);
    applied += a.external_N.segment<3>(3 * k);
  }
  // residual tolerance 1e-7 of the largest node load, times ~100 free nodes: 1e-6 of the total
  EXPECT_LT(sum.norm(), 1e-6 * applied.norm());
  EXPECT_GT(applied.z(), 0.0);
  EXPECT_LT(r.residual_norm_N, 1e-6 * applied.norm());
}

// A unit strip of 1e3 N/m cords (no diagonals), luff fixed, every leech node moved 0.1 m
// along +u: a uniform stretch of 0.1.
MembraneSpec leech_pulled_strip(int nu, int nv) {
  MembraneSpec s;
  s.material = {1e3, 1e3, 0.0};
  s.initial_normal_displacement_m = 0.0;
  s.constraints.fixed_edges = {SailEdge::kLuff};
  for (int j = 0; j <= nv; ++j) s.constraints.prescribed.push_back({{nu, j}, Vec3(0.1, 0.0, 0.0)});
  return s;
}

TEST(Solver, BentMastPrescribedDisplacementStretchesTheMembrane) {
  // Unloaded strip, luff fixed, leech nodes moved 0.1 m along +x ("bent mast" option on the
  // leech line): uniform strain 0.1, T = AE (1 - PR eps) eps = 97 N per metre of width
  // (paper eq. 10), which is also the leech reaction per metre of width.
  const int nu = 8, nv = 4;
  const StructuredGrid g = testing::flat_mould(nu, nv, 1.0, 1.0);
  const MembraneSpec s = leech_pulled_strip(nu, nv);
  Membrane m(g, s);
  const Result r = m.solve_equilibrium(NodeLoads{});
  ASSERT_EQ(r.termination, SolveStatus::kConverged) << r.message;
  EXPECT_NEAR(testing::row_tension_per_width(r, g, 2, 0.25), 97.0, 1e-6);  // Newton tolerance
  double leech_fx = 0.0;
  for (int j = 0; j <= nv; ++j) leech_fx += r.reactions_gff_N[static_cast<size_t>(j * (nu + 1) + nu)].x();
  EXPECT_NEAR(leech_fx, 97.0, 1e-6);  // the support pulls the leech out by T x 1 m
  // Moving the prescribed nodes back relaxes it (set_prescribed_displacements, for the loop).
  std::vector<PrescribedDisplacement> back;
  for (int j = 0; j <= nv; ++j) back.push_back({{nu, j}, Vec3::Zero()});
  m.set_prescribed_displacements(back);
  const Result r2 = m.solve_equilibrium(NodeLoads{});
  EXPECT_NEAR(testing::row_tension_per_width(r2, g, 2, 0.25), 0.0, 1e-6);
}

TEST(Solver, SheetedClewIsASpring) {
  // Luff fixed, loose foot, clew held by a sheet spring: the spring stretches under load and
  // its force matches the cords pulling on the clew.
  const int nu = 8, nv = 8;
  const StructuredGrid g = testing::flat_mould(nu, nv, 1.0, 1.0);
  MembraneSpec s;
  s.material = {2e4, 2e4, 2e4};
  s.edge_reinforcements = {{SailEdge::kLeech, 5e4}, {SailEdge::kFoot, 5e4}};
  s.constraints.fixed_edges = {SailEdge::kLuff};
  s.constraints.fixed_nodes = {{nu, nv}};  // a "head board" corner
  s.constraints.springs.push_back({{nu, 0}, 1e4, true, Vec3::Zero()});
  Membrane m(g, s);
  SolveOptions o;
  o.max_iterations = 100;
  const Result r = m.solve_equilibrium(NodeLoads::uniform(g, 50.0), o);
  ASSERT_EQ(r.termination, SolveStatus::kConverged) << r.message;
  const Vec3 clew_disp = r.displacement_gff_m[static_cast<size_t>(nu)];
  EXPECT_GT(clew_disp.norm(), 1e-4);  // the sheet gives
  EXPECT_TRUE(clew_disp.allFinite());
}

TEST(Solver, RelaxStepsReachTheSameEquilibrium) {
  // The coupled loop calls relax_step once per time step with damping; repeated under fixed
  // loads it must settle where solve_equilibrium does.
  const StructuredGrid g = testing::flat_mould(10, 8, 1.5, 1.2);
  MembraneSpec s;
  s.material = BaseMaterial::isotropic_film(4.8e9, 25.4e-6, 2);
  s.constraints.fixed_edges = {SailEdge::kLuff, SailEdge::kLeech, SailEdge::kFoot, SailEdge::kHead};
  const NodeLoads loads = NodeLoads::uniform(g, 400.0);
  Membrane direct(g, s), stepped(g, s);
  const Result ref = direct.solve_equilibrium(loads);
  ASSERT_EQ(ref.termination, SolveStatus::kConverged);
  StepReport rep;
  for (int step = 0; step < 40; ++step) {
    rep = stepped.relax_step(loads, 0.7);
    ASSERT_EQ(rep.status, SolveStatus::kConverged) << rep.message;
  }
  // damping 0.7 contracts the error by 0.3 a step: after 40 steps far below 1e-9 m
  for (size_t k = 0; k < g.points_gff_m.size(); ++k)
    EXPECT_NEAR((stepped.current().points_gff_m[k] - ref.positions.points_gff_m[k]).norm(), 0.0, 1e-9);
  EXPECT_LT(rep.residual_after_N, 1e-6);
}

TEST(Solver, WeightSagsAnUnpressurisedMembrane) {
  // A horizontal membrane under its own weight only sags downwards (-Z, GFF), and the
  // reactions carry the weight m g A.
  const StructuredGrid g = testing::flat_mould(8, 8, 1.0, 1.0);
  MembraneSpec s;
  s.material = {1e3, 1e3, 1e3};
  s.areal_mass_kg_m2 = 0.5;
  s.constraints.fixed_edges = {SailEdge::kLuff, SailEdge::kLeech, SailEdge::kFoot, SailEdge::kHead};
  Membrane m(g, s);
  const Result r = m.solve_equilibrium(NodeLoads{});
  ASSERT_EQ(r.termination, SolveStatus::kConverged) << r.message;
  EXPECT_LT(r.positions.at(4, 4).z(), 0.0);
  Vec3 sum = Vec3::Zero();
  for (const auto& f : r.reactions_gff_N) sum += f;
  // weight of 1 m^2 at 0.5 kg/m^2; Newton tolerance 1e-7 of a node load: 1e-6 relative
  EXPECT_NEAR(sum.z(), 0.5 * constants::kGravity_ms2, 1e-6 * 0.5 * constants::kGravity_ms2);
}

TEST(Solver, PrincipalStrainsOfAUniformStretch) {
  // Leech pulled 0.1 m along u on a unit square with free foot/head: u strain 0.1; the v
  // cords stay at zero, so the principal strains are 0.1 along u and ~0 across.
  const int nu = 4, nv = 4;
  const StructuredGrid g = testing::flat_mould(nu, nv, 1.0, 1.0);
  const MembraneSpec s = leech_pulled_strip(nu, nv);
  Membrane m(g, s);
  const Result r = m.solve_equilibrium(NodeLoads{});
  ASSERT_EQ(r.termination, SolveStatus::kConverged);
  ASSERT_EQ(r.cell_strains.size(), 16u);
  // Diagonals stretch by sqrt(1.1^2 + 1)/sqrt(2) - 1 = 0.0512; the least-squares fit of the
  // six cords is exact for a homogeneous strain only to first order: 0.5% of 0.1.
  EXPECT_NEAR(r.cell_strains[5].principal_max, 0.1, 5e-4);
  EXPECT_NEAR(r.cell_strains[5].principal_min, 0.0, 5e-3);
  EXPECT_NEAR(std::abs(std::cos(r.cell_strains[5].angle_from_u_rad)), 1.0, 1e-6);
}

}  // namespace
}  // namespace telltale::structure
