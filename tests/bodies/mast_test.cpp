// SPDX-License-Identifier: GPL-3.0-or-later
// A circular mast standing on the mirror Z = 0 (docs/bodies.md "Mast"): the images against
// the explicitly doubled mast, no flow through the water plane, and the 2-D limit
// Cp = 1 - 4 sin^2(theta) at mid-height of a mast of aspect ratio 20.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "bodies/body_solver.h"
#include "bodies/shapes.h"

namespace telltale::bodies {
namespace {

const Vec3 kOnset(1.0, 0.0, 0.0);

// The mast and its image as one closed mesh (no mirror): panels of the image reversed.
BodyMesh doubled(const BodyMesh& m) {
  BodyMesh out = m;
  out.mirror_z0 = false;
  std::map<int, int> image;
  for (size_t i = 0; i < m.vertices_gff_m.size(); ++i) {
    const Vec3& p = m.vertices_gff_m[i];
    if (p.z() == 0.0) {
      image[int(i)] = int(i);
    } else {
      image[int(i)] = int(out.vertices_gff_m.size());
      out.vertices_gff_m.push_back(mirrored(p));
    }
  }
  for (const auto& p : m.panels) {
    std::array<int, 4> q = {image[p[0]], -1, -1, -1};
    const int n = BodyMesh::corner_count(p);
    for (int k = 1; k < n; ++k) q[size_t(k)] = image[p[size_t(n - k)]];
    out.panels.push_back(q);
  }
  return out;
}

MastSpec short_mast() {
  MastSpec s;
  s.height_m = 1.0;
  s.n_around = 16;
  s.n_height = 12;
  return s;
}

TEST(Mast, ImagesEqualTheDoubledBody) {
  const BodyMesh half = mast_mesh(short_mast());
  BodySolverOptions mirror;
  mirror.mirror_z0 = true;
  mirror.gmres.tolerance = 1e-12;
  BodySolverOptions plain = mirror;
  plain.mirror_z0 = false;
  const BodySolver a({half}, mirror);
  const BodySolver b({doubled(half)}, plain);
  const BodySolution sa = a.solve(kOnset), sb = b.solve(kOnset);
  double worst = 0.0;
  for (int k = 0; k < half.panel_count(); ++k) {
    worst = std::max(worst, std::abs(sa.bodies[0].mu_m2ps[size_t(k)] - sb.bodies[0].mu_m2ps[size_t(k)]));
    // the image half carries the same doublets
    worst = std::max(worst, std::abs(sb.bodies[0].mu_m2ps[size_t(k + half.panel_count())] -
                                     sb.bodies[0].mu_m2ps[size_t(k)]));
  }
  // the same discrete system: equal to the GMRES tolerance (1e-12 relative, |mu| ~ 0.1)
  EXPECT_LT(worst, 1e-10);
  // no flow through the water plane next to the mast (the image's normal velocity cancels)
  for (const Vec3& x : {Vec3(0.3, 0.0, 0.0), Vec3(-0.2, 0.15, 0.0), Vec3(0.0, -0.5, 0.0)})
    EXPECT_NEAR(a.perturbation_velocity(sa, x).z(), 0.0, 1e-14);
  EXPECT_LT(
      (a.perturbation_velocity(sa, Vec3(0.3, 0.1, 0.2)) - b.perturbation_velocity(sb, Vec3(0.3, 0.1, 0.2)))
          .norm(),
      1e-10);
}

// Max |Cp - (1 - 4 sin^2 theta)| over the ring of panels nearest mid-height, and the
// GMRES iterations.
std::pair<double, int> mid_height_error(int n_around, int* ring = nullptr) {
  MastSpec s;  // D = 0.2 m, 4 m: aspect ratio 20 (40 with its image)
  s.chord_m = s.thickness_m = 0.2;
  s.height_m = 4.0;
  s.n_around = n_around;
  s.n_height = 40;
  BodySolverOptions opt;
  opt.mirror_z0 = true;
  const BodySolver solver({mast_mesh(s)}, opt);
  const BodySolution sol = solver.solve(kOnset);
  EXPECT_TRUE(sol.gmres.converged()) << sol.gmres.message;
  double z_mid = 1e9;
  for (const auto& p : solver.panels(0))
    if (std::abs(p.normal.z()) < 1e-9 && std::abs(p.centroid_gff_m.z() - 2.0) < std::abs(z_mid - 2.0))
      z_mid = p.centroid_gff_m.z();
  double worst = 0.0;
  int count = 0;
  for (int k = 0; k < solver.mesh(0).panel_count(); ++k) {
    const Panel& p = solver.panels(0)[size_t(k)];
    if (std::abs(p.centroid_gff_m.z() - z_mid) > 1e-9 || std::abs(p.normal.z()) > 1e-9) continue;
    const double sin_t = p.normal.y();  // theta from the upstream stagnation line
    worst = std::max(worst, std::abs(sol.bodies[0].cp[size_t(k)] - (1.0 - 4.0 * sin_t * sin_t)));
    ++count;
  }
  if (ring) *ring = count;
  std::printf(
      "mast AR 20, %d round, %d panels: mid-height (z = %.3f) max |Cp - (1 - 4 sin^2)| = %.3e gmres=%d\n",
      n_around, solver.mesh(0).panel_count(), z_mid, worst, sol.gmres.iterations);
  return {worst, sol.gmres.iterations};
}

TEST(Mast, TwoDimensionalLimitAtMidHeight) {
  int ring = 0;
  const auto [coarse, it_coarse] = mid_height_error(24);
  const auto [fine, it_fine] = mid_height_error(48, &ring);
  EXPECT_EQ(ring, 48);
  // Two errors add here (docs/bodies.md "Mast"): the inscribed polygon's, -2.4 (pi/n)^2
  // at the suction peak (measured on AR 40 meshes, 32 and 64 round), and the finite
  // length's, +5e-3 at mid-height of AR 20. So about -4e-2 and -5e-3 (observed -3.9e-2
  // and -4.8e-3); the bounds allow 25% on the polygon's term.
  EXPECT_LT(coarse, 5e-2);
  EXPECT_LT(fine, 1e-2);
  EXPECT_GT(coarse / fine, 4.0);                // at least second order in the section (observed 8)
  EXPECT_LE(std::max(it_coarse, it_fine), 30);  // observed 21 and 24
}

TEST(Mast, BadSetupsAreRejected) {
  auto message = [](std::vector<BodyMesh> meshes, const BodySolverOptions& o, Vec3 onset) {
    try {
      BodySolver(std::move(meshes), o).solve(onset);
    } catch (const ValidationError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  BodySolverOptions mirror;
  mirror.mirror_z0 = true;
  const BodyMesh mast = mast_mesh(short_mast());
  EXPECT_NE(message({mast}, BodySolverOptions{}, kOnset).find("bodies.mirror_z0 = true for a body open"),
            std::string::npos);
  EXPECT_NE(message({sphere_mesh(1.0, 6, 6)}, mirror, kOnset).find("may not cross its image"),
            std::string::npos);
  EXPECT_NE(message({mast}, mirror, Vec3(1.0, 0.0, 0.1)).find("bodies.onset.z = 0.1"), std::string::npos);
  BodySolverOptions bad = mirror;
  bad.gmres.tolerance = 0.0;
  EXPECT_NE(message({mast}, bad, kOnset).find("gmres.tolerance = 0"), std::string::npos);
}

}  // namespace
}  // namespace telltale::bodies
