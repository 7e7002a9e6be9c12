// SPDX-License-Identifier: GPL-3.0-or-later
// The boundary layer on both faces of the paper's Test 2 sail (docs/validation.md A3), from
// the lattice's face velocities after 10 aero steps (the forces are within 1 % of
// converged by then: tests/aero heavy_test).
#include "boundary_layer/sail_faces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "aero/solver.h"
#include "geometry/mesh.h"
#include "geometry/sail.h"
#include "wind/wind.h"

namespace telltale::boundary_layer {
namespace {

aero::SurfaceSnapshot test2_snapshot() {
  const StructuredGrid grid = geometry::mesh(geometry::MouldSurface(geometry::paper_test2_sail()), 30, 10);
  const wind::UniformApparentWind flow(25.0, 10.0);  // validation A3: beta 25 deg, 10 m/s
  aero::Configuration config;
  const aero::ComponentId main = config.add_lifting_surface("main", grid);
  aero::UnsteadySolver solver(std::move(config), flow, aero::Options{});
  aero::StepResult r = solver.step();
  for (int k = 1; k < 10; ++k) r = solver.step();
  return *r.surface(main);
}

TEST(SailFaces, Test2SailBothFacesWithoutNaN) {
  const aero::SurfaceSnapshot s = test2_snapshot();
  const SailLayers l = march_sail_faces(s.panels_i, s.panels_j, s.panel_centre_gff_m,
                                        s.windward_velocity_gff_mps, s.leeward_velocity_gff_mps);
  EXPECT_EQ(l.degraded_strips, 0);
  int separated_lee = 0, turbulent_lee = 0;
  for (const FaceLayer* f : {&l.windward, &l.leeward}) {
    ASSERT_EQ(f->cf.size(), s.panel_area_m2.size());
    for (std::size_t p = 0; p < f->cf.size(); ++p) {
      for (double v : {f->cf[p], f->delta_star_m[p], f->theta_m[p], f->h[p]})
        ASSERT_TRUE(std::isfinite(v)) << p;
      EXPECT_GT(f->theta_m[p], 0.0);
      EXPECT_GT(f->h[p], 1.0);
    }
  }
  for (FlowState st : l.leeward.state) {
    separated_lee += st == FlowState::kSeparated;
    turbulent_lee += st == FlowState::kTurbulent;
  }
  // docs/validation.md A3: the paper reports "a small lee-side separation near the leech
  // at 50 % height before relaxation". Chord 2-5 m at 10 m/s (Re_c 1.3e6-3.3e6): the lee
  // face transitions on the middle strips, and separates only in the last 20 % of chord.
  int sep_near_leech_mid_height = 0;
  for (int j = 0; j < s.panels_j; ++j) {
    for (int i = 0; i < s.panels_i; ++i) {
      const FlowState st = l.leeward.state[static_cast<std::size_t>(j * s.panels_i + i)];
      if (st != FlowState::kSeparated) continue;
      EXPECT_GE(i, (8 * s.panels_i) / 10) << "strip " << j << " panel " << i;
      sep_near_leech_mid_height += j >= 3 && j <= 6;
    }
  }
  EXPECT_GT(sep_near_leech_mid_height, 0);
  for (int j = 3; j <= 6; ++j) EXPECT_GT(l.leeward.transition_s_m[static_cast<std::size_t>(j)], 0.0) << j;
  const int mid = s.panels_i / 2, j_mid = s.panels_j / 2;
  const std::size_t p = static_cast<std::size_t>(j_mid * s.panels_i + mid);
  std::printf(
      "Test 2, strip %d mid-chord: Cf windward %.5f leeward %.5f, H %.3f / %.3f; lee panels separated %d, "
      "turbulent %d of %zu\n",
      j_mid, l.windward.cf[p], l.leeward.cf[p], l.windward.h[p], l.leeward.h[p], separated_lee, turbulent_lee,
      l.leeward.state.size());
  EXPECT_GT(turbulent_lee, 0);
  for (int j = 0; j < s.panels_j; ++j) {
    std::string w, lw;
    for (int i = 0; i < s.panels_i; ++i) {
      w += "LBTS"[static_cast<int>(l.windward.state[static_cast<std::size_t>(j * s.panels_i + i)])];
      lw += "LBTS"[static_cast<int>(l.leeward.state[static_cast<std::size_t>(j * s.panels_i + i)])];
    }
    std::printf("strip %d W %s  L %s\n", j, w.c_str(), lw.c_str());
  }
}

TEST(SailFaces, MismatchedSizesNameTheField) {
  std::vector<Vec3> c(6, Vec3::Zero()), v(5, Vec3::UnitX());
  try {
    march_sail_faces(3, 2, c, v, c);
    FAIL() << "no exception";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("windward_velocity_gff_mps has 5 values"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace telltale::boundary_layer
