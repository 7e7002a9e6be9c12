// SPDX-License-Identifier: GPL-3.0-or-later
// D'Alembert: no net force on a closed body in uniform potential flow (docs/bodies.md
// "Forces"). A hemisphere on the mirror (a sphere with its image: smooth) against the
// parametric hull (sharp sheer, stem and transom edges), each refined: the hull's drag
// falls with the panel count, as the discretisation error of the suction peaks round the
// transom's edges (a canoe stern, without them, has almost none).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bodies/body_solver.h"
#include "bodies/hull.h"
#include "bodies/loads.h"
#include "bodies/shapes.h"

namespace telltale::bodies {
namespace {

struct Drag {
  int panels = 0;
  double drag = 0.0;  ///< F_x / (q A_frontal)
  double side = 0.0;  ///< F_y / (q A_frontal)
};

Drag drag_of(const BodyMesh& m, const Vec3& onset) {
  BodySolverOptions opt;
  opt.mirror_z0 = true;
  const BodySolver solver({m}, opt);
  const BodySolution s = solver.solve(onset);
  EXPECT_TRUE(s.gmres.converged()) << s.gmres.message;
  const PressureLoads L = pressure_loads(solver.panels(0), s.bodies[0].cp, 1.0);
  double frontal = 0.0;
  for (const Panel& p : solver.panels(0))
    frontal += std::max(0.0, -p.normal.dot(onset.normalized())) * p.area_m2;
  return {m.panel_count(), L.force_N.dot(onset.normalized()) / frontal, L.force_N.y() / frontal};
}

/// The upper half (z > 0) of a sphere about the X axis, open on Z = 0 (n_lon even: meridians on Z = 0).
BodyMesh hemisphere(int n_lat) {
  BodyMesh s = sphere_mesh(1.0, n_lat, 2 * n_lat);
  BodyMesh h;
  h.mirror_z0 = true;
  std::vector<int> index(s.vertices_gff_m.size(), -1);
  for (auto p : s.panels) {
    double z = 0.0;
    for (int k = 0; k < BodyMesh::corner_count(p); ++k) z += s.vertices_gff_m[size_t(p[size_t(k)])].z();
    if (z <= 0.0) continue;
    for (int k = 0; k < BodyMesh::corner_count(p); ++k) {
      int& i = index[size_t(p[size_t(k)])];
      if (i < 0) {
        i = int(h.vertices_gff_m.size());
        Vec3 x = s.vertices_gff_m[size_t(p[size_t(k)])];
        x.z() = std::max(x.z(), 0.0);  // the equator's round-off
        h.vertices_gff_m.push_back(x);
      }
      p[size_t(k)] = i;
    }
    h.panels.push_back(p);
  }
  return h;
}

TEST(DAlembert, HemisphereOnTheMirrorHasNoDrag) {
  for (int n : {8, 16}) {
    const Drag d = drag_of(hemisphere(n), Vec3(1, 0, 0));
    std::printf("hemisphere on the mirror, %d panels: drag %.3e q A_frontal\n", d.panels, d.drag);
    // Fore-aft symmetric mesh: the drag cancels panel by panel up to GMRES's 1e-10.
    EXPECT_LT(std::abs(d.drag), 1e-8);
  }
}

TEST(DAlembert, HullDragFallsWithThePanelCount) {
  double previous = 1e9;
  for (int r : {1, 2, 4}) {
    HullSpec h;
    h.n_length = 20 * r;
    h.n_side = 3 * r;
    h.n_deck = 4 * r;
    const Drag d = drag_of(parametric_hull_mesh(h), Vec3(1, 0, 0));
    std::printf("hull head wind, %d panels: drag %.4f q A_frontal, side %.1e\n", d.panels, d.drag, d.side);
    EXPECT_LT(std::abs(d.drag), previous);  // the discretisation error falls with refinement
    previous = std::abs(d.drag);
  }
  for (int r : {1, 2, 4}) {  // the same without a transom (a canoe stern) and without flare
    HullSpec h;
    h.transom_beam_fraction = 0.0;
    h.n_length = 20 * r;
    h.n_side = 3 * r;
    h.n_deck = 4 * r;
    const Drag d = drag_of(parametric_hull_mesh(h), Vec3(1, 0, 0));
    std::printf("canoe-stern hull head wind, %d panels: drag %.4f q A_frontal\n", d.panels, d.drag);
    // Without the transom's two 90-degree edges the drag is a hundred times smaller at every
    // refinement (measured 0.002): what is left is the sheer's edge. Bound: 1 % of q A.
    EXPECT_LT(std::abs(d.drag), 0.01);
  }
}

}  // namespace
}  // namespace telltale::bodies
