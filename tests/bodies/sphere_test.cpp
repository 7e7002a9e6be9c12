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
  // Second order: rms = C h^2 with C = 0.37-0.40 and max = 0.45-0.52 h^2 on these four
  // meshes (docs/bodies.md); the bounds 0.5 and 0.7 h^2 leave room for the next term only.
  for (const auto& r : runs) {
    EXPECT_LT(r.rms, 0.5 * r.h * r.h) << r.panels << " panels";
    EXPECT_LT(r.max, 0.7 * r.h * r.h) << r.panels << " panels";
  }
  const double order =
      std::log(runs.front().rms / runs.back().rms) / std::log(runs.front().h / runs.back().h);
  EXPECT_GT(order, 1.8);  // flat panels and central differences of mu: 2 (observed 2.0)
  // The Dirichlet operator is of the second kind (-1/2 I + a compact part): a dozen
  // iterations to 1e-10 whatever the panel count (observed 9-13).
  for (const auto& r : runs) EXPECT_LE(r.iterations, 16);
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
  // the surface Cp error there is 4e-3 rms (0.39 h^2), i.e. 2e-3 in |V|; off the surface
  // the panel-scale errors decay, the global ones do not: 5e-3 U bounds both
  EXPECT_LT(worst, 5e-3);
}

}  // namespace
}  // namespace telltale::bodies
