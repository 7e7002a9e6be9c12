// SPDX-License-Identifier: GPL-3.0-or-later
// Bodies beside the sails (docs/bodies.md "Bodies beside the sails"): the ring potential
// against the rings' Biot-Savart velocity, a body far from a sail against each alone,
// d'Alembert on closed bodies, a mast ahead of a wing's luff, wakes kept out of bodies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "aero/detail/biot_savart.h"
#include "aero/detail/body_coupling.h"
#include "aero/detail/lattice.h"
#include "aero/detail/system.h"
#include "aero/detail/wake.h"
#include "aero/solver.h"
#include "bodies/body_solver.h"
#include "bodies/hull.h"
#include "bodies/shapes.h"
#include "core/run.h"
#include "core/validation.h"
#include "test_grids.h"

namespace telltale::aero {
namespace {

Vec3 ring_velocity(const Vec3 c[4], const Vec3& p) {
  Vec3 v = Vec3::Zero();
  for (int k = 0; k < 4; ++k) v += segment_velocity(c[k], c[(k + 1) % 4], p, 0.0, CoreModel::kSingular);
  return v;
}

// The sail->body blocks use the ring's potential, the body->sail blocks the body panels'
// velocity (bodies/influence.h, tested in tests/bodies): the two conventions meet only if
// grad phi_ring is the ring's Biot-Savart velocity, sign included.
TEST(RingPotential, GradientIsTheBiotSavartVelocity) {
  const Vec3 c[4] = {Vec3(0, 0, 0), Vec3(1, 0, 0.1), Vec3(1.1, 0.8, 0), Vec3(0, 1, -0.05)};  // non-planar
  const Vec3 points[] = {Vec3(0.4, 0.5, 0.3), Vec3(0.5, 0.4, -0.2), Vec3(2.0, -1.0, 0.7),
                         Vec3(-1.5, 2.0, -2.0)};
  for (const Vec3& p : points) {
    const double h = 1e-5;
    Vec3 g;
    for (int k = 0; k < 3; ++k) {
      Vec3 e = Vec3::Zero();
      e[k] = h;
      g[k] = (ring_potential(c, p + e) - ring_potential(c, p - e)) / (2 * h);
    }
    const Vec3 v = ring_velocity(c, p);
    // Central differences: error ~ h^2 phi''' ~ 1e-10 here; 1e-7 of |v| leaves room for round-off
    // (phi ~ 0.1, eps phi / h ~ 1e-12).
    EXPECT_LT((g - v).norm(), 1e-7 * v.norm() + 1e-9)
        << p.transpose() << ": grad " << g.transpose() << " v " << v.transpose();
  }
  // The jump across the ring is the circulation: phi(+n side) - phi(-n side) = -1 for a
  // unit ring (a doublet sheet of strength -Gamma, docs/bodies.md).
  const Vec3 mid = (c[0] + c[1] + c[2]) / 3.0;  // on the sheet's first triangle
  EXPECT_NEAR(ring_potential(c, mid + Vec3(0, 0, 1e-6)) - ring_potential(c, mid - Vec3(0, 0, 1e-6)), -1.0,
              1e-4);
}

TEST(RingPotential, FarFieldDipoleBeyondFiveDiameters) {
  const Vec3 c[4] = {Vec3(0, 0, 0), Vec3(1, 0, 0.1), Vec3(1.1, 0.8, 0), Vec3(0, 1, -0.05)};
  for (double r : {6.0, 10.0, 30.0}) {
    const Vec3 p = Vec3(0.5, 0.45, 0.0) + r * Vec3(0.3, -0.5, 0.8).normalized();
    const double exact = ring_potential(c, p, 1e12), far = ring_potential(c, p);
    // The omitted quadrupole term is O((d/r)^1) about the vertex mean of a non-planar quad,
    // the dipole's error here measured 2.6 % at r = 6: bound it by (d / r) with d = 1.6.
    EXPECT_LT(std::abs(far - exact), (1.6 / r) * std::abs(exact)) << "r " << r;
  }
}

TEST(BodyConfiguration, LiftingSurfacesComeFirst) {
  Configuration c;
  c.add_lifting_surface("wing", test::rectangular_wing(4, 4, 1.0, 2.0, 5.0));
  const ComponentId b = c.add_body("ball", bodies::sphere_mesh(0.3, 6, 12, Vec3(5, 0, 2)));
  EXPECT_EQ(b.value(), 1);
  EXPECT_EQ(c.body_count(), 1);
  EXPECT_EQ(c.lifting_surface_count(), 1);
  EXPECT_THROW(c.add_lifting_surface("late", test::rectangular_wing(4, 4, 1.0, 2.0, 5.0)), ValidationError);
}

double sphere_cp_rms(const std::vector<double>& cp, const std::vector<Vec3>& centre, const Vec3& c0,
                     const Vec3& dir) {
  double e2 = 0.0;
  for (size_t k = 0; k < cp.size(); ++k) {
    const double ct = (centre[k] - c0).normalized().dot(dir);
    const double d = cp[k] - (1.0 - 2.25 * (1.0 - ct * ct));
    e2 += d * d;
  }
  return std::sqrt(e2 / double(cp.size()));
}

// A sphere 200 spans from a small wing: each is as if alone (the wing's velocity there is
// ~Gamma b / (4 pi r^2) ~ 1e-6 U; the sphere's dipole at the wing ~ (a/r)^3 ~ 1e-7).
TEST(BodiesBesideSails, AFarBodyAndWingAreAsIfAlone) {
  const wind::UniformApparentWind wind(0.0, 10.0);
  Options o;
  o.mirror = false;
  const StructuredGrid wing = test::rectangular_wing(8, 6, 1.0, 4.0, 6.0, 1.0, 0.05);
  const Vec3 c0(-400.0, 0.0, 3.0);
  Configuration with = test::surfaces({{"wing", wing}});
  const ComponentId ball = with.add_body("ball", bodies::sphere_mesh(1.0, 12, 24, c0));
  UnsteadySolver a(with, wind, o), b(test::surfaces({{"wing", wing}}), wind, o);
  StepResult ra, rb;
  for (int k = 0; k < 6; ++k) {
    ra = a.step();
    rb = b.step();
  }
  EXPECT_NEAR(ra.surfaces[0].loads.CL, rb.surfaces[0].loads.CL, 1e-5 * std::abs(rb.surfaces[0].loads.CL));
  const BodySnapshot* s = ra.body(ball);
  ASSERT_NE(s, nullptr);
  bodies::BodySolver alone({bodies::sphere_mesh(1.0, 12, 24, c0)}, bodies::BodySolverOptions{});
  const bodies::BodySolution sa = alone.solve(Vec3(10, 0, 0));
  const double rms = sphere_cp_rms(s->cp, s->panel_centre_gff_m, c0, Vec3::UnitX());
  const double rms_alone = sphere_cp_rms(sa.bodies[0].cp, s->panel_centre_gff_m, c0, Vec3::UnitX());
  std::printf("far sphere: Cp RMS error %.4e (alone %.4e), GMRES %d, force %.3e q pi a^2\n", rms, rms_alone,
              ra.linear_iterations, s->loads.force_gff_N.norm() / (ra.reference_dynamic_pressure_Pa * M_PI));
  EXPECT_NEAR(rms, rms_alone, 1e-4);  // the same discrete solution up to the far wing's ~1e-6 U
  EXPECT_GT(ra.linear_iterations, 0);
  // d'Alembert: the fore-aft symmetric mesh gives no drag, the exact Cp no force; what is left
  // is GMRES's 1e-10 and the wing's 1e-6 U: below 1e-4 q pi a^2.
  EXPECT_LT(s->loads.force_gff_N.norm(), 1e-4 * ra.reference_dynamic_pressure_Pa * M_PI);
}

// The mirror for a body: a sphere above Z = 0 with the mirror equals the sphere and its image
// sphere without it (bodies and sails share the one reflection plane, docs/theory.md §1).
TEST(BodiesBesideSails, MirrorEqualsTheImageBody) {
  const wind::UniformApparentWind wind(20.0, 10.0);
  // A tiny flat wing 50 m up at zero incidence carries the lattice (one lifting surface is
  // required); its circulation is ~0 and its image's effect on the sphere below 1e-9.
  auto one = [&](bool mirror) {
    Options o;
    o.mirror = mirror;
    Configuration c = test::surfaces({{"wing", test::rectangular_wing(4, 4, 0.2, 0.4, 0.0, 50.0, 0.0)}});
    c.add_body("ball", bodies::sphere_mesh(0.5, 8, 16, Vec3(-1.5, 0.3, 1.0)));
    if (!mirror) {
      bodies::BodyMesh m = bodies::sphere_mesh(0.5, 8, 16, Vec3(-1.5, 0.3, 1.0));
      for (auto& v : m.vertices_gff_m) v.z() = -v.z();
      for (auto& p : m.panels) {  // z -> -z reverses the orientation
        if (p[3] < 0)
          std::swap(p[1], p[2]);
        else
          std::swap(p[1], p[3]);
      }
      c.add_body("image", m);
    }
    UnsteadySolver s(c, wind, o);
    s.step();
    return s.step();
  };
  const StepResult m = one(true), d = one(false);
  const Vec3 fm = m.bodies[0].loads.force_gff_N, fd = d.bodies[0].loads.force_gff_N;
  std::printf("sphere 0.5 m at 1 m over the mirror: force %s N (mirror) vs %s N (image body)\n",
              (std::to_string(fm.x()) + "," + std::to_string(fm.y()) + "," + std::to_string(fm.z())).c_str(),
              (std::to_string(fd.x()) + "," + std::to_string(fd.y()) + "," + std::to_string(fd.z())).c_str());
  // The same discrete problem (image panels as the mirror's): GMRES's 1e-10 apart, plus the
  // far wing (50 m up, 0 incidence, whose image differs: it is not doubled in the second).
  EXPECT_NEAR(fm.z(), fd.z(), 1e-6 * fm.norm() + 1e-9);
  EXPECT_LT(fm.z(), 0.0);  // a sphere near a wall in cross-flow is drawn to it (Bernoulli)
}

/// Validation B3's AR-2 sail (tests/aero/mirror_test.cpp): steady CL after 30 steps with
/// the foot on the mirror, with a foot gap of 0.25 chord, and with that gap but a box
/// "deck" under the foot (2 chords long, 1 wide, its deck 0.05 chord under the foot).
double b3_CL(double gap_m, bool deck, int* gmres = nullptr) {
  const wind::UniformApparentWind wind(0.0, 10.0);
  Configuration c = test::surfaces({{"sail", test::rectangular_wing(8, 6, 1.0, 2.0, 6.0, gap_m, 0.05)}});
  if (deck) {
    std::string csv = "x_m,z_m,y_m\n";
    for (double x : {-0.5, 0.0, 0.5, 1.0, 1.5})
      for (double z : {0.0, 0.1, 0.2}) csv += std::to_string(x) + "," + std::to_string(z) + ",0.5\n";
    c.add_body("deck", bodies::hull_from_offsets_csv_text(csv, 4, 6));
  }
  UnsteadySolver s(c, wind, Options{});
  double cl = 0.0;
  for (int k = 0; k < 30; ++k) {  // step() throws if the system fails to converge
    const StepResult r = s.step();
    cl = r.surfaces[0].loads.CL;
    if (gmres) *gmres = std::max(*gmres, r.linear_iterations);
  }
  return cl;
}

// Validation B3 with a deck: a body under the foot closes most of the gap's loss, so the
// sail's CL lies between the foot-gap and the foot-on-the-mirror values.
TEST(BodiesBesideSails, ADeckUnderTheFootRecoversPartOfTheMirrorBenefit) {
  int gmres = 0;
  const double on = b3_CL(0.0, false), gap = b3_CL(0.25, false), deck = b3_CL(0.25, true, &gmres);
  std::printf(
      "B3 AR 2 sail: CL foot on mirror %.4f, gap 0.25 c %.4f, gap 0.25 c over a deck 0.05 c below %.4f "
      "(GMRES <= %d)\n",
      on, gap, deck, gmres);
  EXPECT_GT(deck, gap);
  EXPECT_LT(deck, on);
}

// A sail's vortex segment through a body: the sail's potential jumps by the segment's
// circulation inside the body, where the Dirichlet condition needs it smooth, so mu jumps
// between neighbouring panels and grad mu is ~Gamma / (panel size): the example's genoa luff
// through the mast's top gave Cp of -1.2e4 there (docs/bodies.md). Refused, naming the sail,
// the segment and the body; a ball clear of the wing runs.
TEST(BodiesBesideSails, AVortexSegmentThroughABodyIsRefused) {
  const wind::UniformApparentWind wind(0.0, 10.0);
  Options o;
  o.mirror = false;
  const StructuredGrid wing = test::rectangular_wing(8, 6, 1.0, 4.0, 6.0, 1.0, 0.05);
  // The leading bound segments lie a quarter of the first panel behind the luff; a ball of
  // radius 0.02 m round a lattice vertex there, on a span station: the nearest collocation
  // points (three quarters of the first panel, mid-span) are 0.06 m away, outside it.
  const Vec3 luff = wing.at(0, 3), next = wing.at(1, 3);
  const Vec3 on_lattice = luff + 0.25 * (next - luff);
  auto run = [&](const Vec3& centre) {
    Configuration c = test::surfaces({{"wing", wing}});
    c.add_body("ball", bodies::sphere_mesh(0.02, 8, 16, centre));
    UnsteadySolver s(c, wind, o);
    return s.step();
  };
  try {
    run(on_lattice);
    ADD_FAILURE() << "a vortex segment through the ball was accepted";
  } catch (const ValidationError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("aero.components[0]: vortex segment"), std::string::npos) << m;
    EXPECT_NE(m.find("crosses body 'ball'"), std::string::npos) << m;
  }
  const StepResult r = run(luff - Vec3(0.1, 0.0, 0.0));  // 0.08 m clear of the luff
  EXPECT_TRUE(r.total.force_gff_N.allFinite());
}

// The transpiration door on a body (a separated region's source outflow): a uniform
// outflow w over a sphere is a point source at its centre, radial everywhere, so the
// tangential surface velocity does not change (to the flat panels' discretisation of the
// source sheet, second order in h: measured 1.2e-3 U at 12 x 24, bound 4e-3 U), the normal
// part is w (exactly: V_N n is added), and a wrong size is refused.
TEST(BodiesBesideSails, AUniformOutflowOnASphereIsRadial) {
  const wind::UniformApparentWind wind(0.0, 10.0);
  Options o;
  o.mirror = false;
  auto config = [] {
    Configuration c = test::surfaces({{"wing", test::rectangular_wing(4, 4, 0.2, 0.4, 0.0, 50.0, 0.0)}});
    c.add_body("ball", bodies::sphere_mesh(1.0, 12, 24, Vec3(0.0, 0.0, 3.0)));
    return c;
  };
  const Configuration c = config();
  const ComponentId ball = c.components().back().id;
  const size_t n = c.components().back().body.panels.size();
  UnsteadySolver wall(c, wind, o), blowing(c, wind, o);
  blowing.set_transpiration(ball, std::vector<double>(n, 2.0));
  const StepResult a = wall.step(), b = blowing.step();
  double worst_t = 0.0, worst_n = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const Vec3& nk = b.bodies[0].normal_gff[k];
    const Vec3 va = a.bodies[0].velocity_gff_mps[k], vb = b.bodies[0].velocity_gff_mps[k];
    worst_t = std::max(worst_t, ((vb - vb.dot(nk) * nk) - (va - va.dot(nk) * nk)).norm() / 10.0);
    worst_n = std::max(worst_n, std::abs(vb.dot(nk) - 2.0));
  }
  std::printf("sphere with a uniform outflow 0.2 U: tangential change up to %.2e U, normal error %.1e m/s\n",
              worst_t, worst_n);
  EXPECT_LT(worst_t, 4e-3);
  EXPECT_LT(worst_n, 1e-12);
  try {
    blowing.set_transpiration(ball, std::vector<double>(n - 1, 0.0));
    ADD_FAILURE() << "a short V_N was accepted";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("violated constraint: == panel count"), std::string::npos)
        << e.what();
  }
}

// A cancel inside the sail-body system (its coupling assembly, the wake's potential on the
// bodies, the GMRES) stops it with CancelledError naming the loop, and leaves the system it
// had: the solves after it are those of a coupling never cancelled, to the last bit. (The
// GMRES's own checkpoints, inside one operator application, are tested in
// tests/bodies/block_cancel_test.cpp.)
TEST(BodiesBesideSails, ACancelInsideTheCouplingLeavesThePreviousSystem) {
  const wind::UniformApparentWind wind(0.0, 10.0);
  Options o;
  o.mirror = false;
  Configuration c = test::surfaces({{"wing", test::rectangular_wing(8, 6, 1.0, 4.0, 6.0, 1.0, 0.05)}});
  c.add_body("ball", bodies::sphere_mesh(0.5, 8, 16, Vec3(-1.5, 0.0, 3.0)));
  const std::vector<SurfaceLattice> surfaces{build_lattice(c.components()[0].grid, o, "wing")};
  const SurfaceLattice& L = surfaces[0];
  const SystemLayout layout = make_layout(surfaces);
  std::vector<Vec3> near(L.shed_line.size());
  for (size_t j = 0; j < near.size(); ++j)
    near[j] = L.shed_line[j] + 0.05 * wind.apparent_velocity_gff_mps(0.0);
  const std::vector<Wake> wakes{start_wake(L, near)};
  const Eigen::MatrixXd A = assemble_matrix(layout, surfaces, wakes, o);
  Eigen::VectorXd b(layout.unknowns);
  for (int p = 0; p < layout.unknowns; ++p)
    b(p) = -L.normal[size_t(p)].dot(wind.apparent_velocity_gff_mps(0.0));
  const Eigen::VectorXd g0 = Eigen::VectorXd::Zero(layout.unknowns);

  BodyCoupling plain(c, o), cut(c, o);
  for (BodyCoupling* bc : {&plain, &cut}) {
    bc->set_onset(wind);
    bc->set_matrix(A, layout, surfaces, wakes);
  }
  SolveInfo info;
  const Eigen::VectorXd first = plain.solve(b, wakes, g0, 1, info);
  ASSERT_GT(info.iterations, 0);
  const Eigen::VectorXd second = plain.solve(b, wakes, first, 2, info);
  EXPECT_EQ((cut.solve(b, wakes, g0, 1, info) - first).cwiseAbs().maxCoeff(), 0.0);
  {
    CancellationToken token;
    token.request_cancel();
    const ActiveCancelScope active(&token);
    try {
      cut.set_matrix(2.0 * A, layout, surfaces, wakes);  // another system, never kept
      ADD_FAILURE() << "the coupling was assembled to its end";
    } catch (const CancelledError& e) {
      EXPECT_NE(std::string(e.what()).find("sail-body coupling assembly"), std::string::npos) << e.what();
    }
    try {
      (void)cut.solve(b, wakes, first, 2, info);
      ADD_FAILURE() << "the cancelled solve ran to its end";
    } catch (const CancelledError& e) {
      EXPECT_NE(std::string(e.what()).find("cancelled during the"), std::string::npos) << e.what();
    }
  }
  // Neither the half-built system nor the half-done solve's doublets were kept.
  EXPECT_EQ((cut.solve(b, wakes, first, 2, info) - second).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace telltale::aero
