// SPDX-License-Identifier: GPL-3.0-or-later
// A prolate spheroid of fineness 6 in axial flow (docs/bodies.md "Spheroid"): the exact
// surface velocity is V = U (1 + k1) (x_hat - n_x n), i.e. Cp = 1 - (1 + k1)^2 (1 - n_x^2),
// with k1 = alpha0 / (2 - alpha0), alpha0 = 2 (1 - e^2) / e^3 (atanh e - e)
// (Lamb, Hydrodynamics §§105, 373).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bodies/body_solver.h"
#include "bodies/shapes.h"

namespace telltale::bodies {
namespace {

TEST(Spheroid, FinenessSixAxialFlow) {
  const double a = 3.0, b = 0.5;
  const double e = std::sqrt(1.0 - b * b / (a * a));
  const double alpha0 = 2.0 * (1.0 - e * e) / (e * e * e) * (std::atanh(e) - e);
  const double k1 = alpha0 / (2.0 - alpha0);
  EXPECT_NEAR(k1, 0.045, 5e-4);  // Lamb §373 tabulates k1 = 0.045 at a/b = 6 (3 decimals)
  BodySolver solver({spheroid_mesh(a, b, 60, 32)}, BodySolverOptions{});
  const BodySolution s = solver.solve(Vec3(1.0, 0.0, 0.0));
  ASSERT_TRUE(s.gmres.converged()) << s.gmres.message;
  double worst = 0.0, rms = 0.0, area = 0.0, worst_mid = 0.0;
  for (int k = 0; k < solver.mesh(0).panel_count(); ++k) {
    const Panel& p = solver.panels(0)[size_t(k)];
    const double x = p.centroid_gff_m.x();
    const double r2 = b * b * (1.0 - x * x / (a * a));  // the exact surface at that x
    const double gx = x / (a * a), gr2 = r2 / (b * b * b * b);
    const double nx2 = gx * gx / (gx * gx + gr2);
    const double err = s.bodies[0].cp[size_t(k)] - (1.0 - (1.0 + k1) * (1.0 + k1) * (1.0 - nx2));
    worst = std::max(worst, std::abs(err));
    if (std::abs(x) < 0.8 * a) worst_mid = std::max(worst_mid, std::abs(err));
    rms += err * err * p.area_m2;
    area += p.area_m2;
  }
  rms = std::sqrt(rms / area);
  std::printf("spheroid 6:1 N=%d: k1=%.5f rms=%.3e max=%.3e max(|x|<0.8a)=%.3e gmres=%d\n",
              solver.mesh(0).panel_count(), k1, rms, worst, worst_mid, s.gmres.iterations);
  // Observed: rms 1.3e-3, 3.7e-4 over |x| < 0.8 a, 3.9e-2 at worst, on the pole triangles
  // where the stagnation point sits (nose radius b^2 / a = 0.083 m, as large as the first
  // ring of panels). The bounds are about twice the observed values, for the next term.
  EXPECT_LT(rms, 3e-3);
  EXPECT_LT(worst_mid, 1e-3);
  EXPECT_LT(worst, 0.08);
  EXPECT_LE(s.gmres.iterations, 20);  // observed 15
}

}  // namespace
}  // namespace telltale::bodies
