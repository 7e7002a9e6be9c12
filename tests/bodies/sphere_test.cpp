// SPDX-License-Identifier: GPL-3.0-or-later
// A sphere in uniform flow (docs/bodies.md "Sphere"): surface Cp against the exact
// 1 - (9/4) sin^2(theta) (Lamb, Hydrodynamics §92), its convergence with the panel count,
// and the velocity off the surface against the exact dipole field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bodies/body_solver.h"
#include "bodies/shapes.h"

namespace telltale::bodies {
namespace {

const Vec3 kOnset(1.0, 0.0, 0.0);

struct SphereError {
  int panels = 0;
  double h = 0.0;    ///< mean panel size sqrt(4 pi / N)
  double rms = 0.0;  ///< area-weighted RMS of Cp - exact
  double max = 0.0;
  int iterations = 0;
};

SphereError sphere_error(int n_lat) {
  BodySolver solver({sphere_mesh(1.0, n_lat, 2 * n_lat)}, BodySolverOptions{});
  const BodySolution s = solver.solve(kOnset);
  EXPECT_TRUE(s.gmres.converged()) << s.gmres.message;
  SphereError e;
  e.panels = solver.mesh(0).panel_count();
  e.h = std::sqrt(4.0 * M_PI / e.panels);
  e.iterations = s.gmres.iterations;
  double area = 0.0;
  for (int k = 0; k < e.panels; ++k) {
    const Panel& p = solver.panels(0)[size_t(k)];
    const double cos_t = p.centroid_gff_m.normalized().dot(kOnset);
    const double err = s.bodies[0].cp[size_t(k)] - (1.0 - 2.25 * (1.0 - cos_t * cos_t));
    e.rms += err * err * p.area_m2;
    area += p.area_m2;
    e.max = std::max(e.max, std::abs(err));
  }
  e.rms = std::sqrt(e.rms / area);
  return e;
}

TEST(Sphere, CpConvergesToTheExactValue) {
  std::vector<SphereError> runs;
  for (int n : {8, 12, 16, 24}) runs.push_back(sphere_error(n));
  for (size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    const double order = i == 0 ? 0.0 : std::log(runs[i - 1].rms / r.rms) / std::log(runs[i - 1].h / r.h);
    std::printf("sphere N=%5d h=%.4f rms=%.3e max=%.3e order=%.2f gmres=%d\n", r.panels, r.h, r.rms, r.max,
                order, r.iterations);
  }
  // the finest mesh (1152 panels, 24 x 48)
  EXPECT_LT(runs.back().rms, 0.01);
  EXPECT_LT(runs.back().max, 0.03);
  const double order =
      std::log(runs.front().rms / runs.back().rms) / std::log(runs.front().h / runs.back().h);
  EXPECT_GT(order, 1.7);  // second order expected (flat panels, central differences of mu)
  for (const auto& r : runs) EXPECT_LE(r.iterations, 20);  // the Dirichlet operator is of the second kind
}

TEST(Sphere, VelocityOffTheSurface) {
  BodySolver solver({sphere_mesh(1.0, 24, 48)}, BodySolverOptions{});
  const BodySolution s = solver.solve(kOnset);
  double worst = 0.0;
  for (double r : {1.2, 1.5, 2.0, 4.0})
    for (double t : {0.0, 0.6, 1.3, 2.2, 3.0}) {
      const Vec3 x = r * Vec3(std::cos(t), std::sin(t) * std::cos(0.7), std::sin(t) * std::sin(0.7));
      // exact perturbation: the dipole phi = a^3 x / (2 r^3) for U = 1, a = 1
      const Vec3 exact = 0.5 * (kOnset / (r * r * r) - 3.0 * x.x() * x / std::pow(r, 5));
      const Vec3 v = solver.perturbation_velocity(s, x);
      worst = std::max(worst, (v - exact).norm());
      EXPECT_NEAR(solver.perturbation_potential(s, x), 0.5 * x.x() / (r * r * r), 5e-3);
    }
  std::printf("sphere 1152 panels: worst |dV| off the surface = %.3e U\n", worst);
  EXPECT_LT(worst, 5e-3);
}

}  // namespace
}  // namespace telltale::bodies
