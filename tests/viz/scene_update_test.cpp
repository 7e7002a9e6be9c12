// SPDX-License-Identifier: GPL-3.0-or-later
// A run's frames update the Scene's VTK pipelines in place when the grids keep their size
// (viz/scene.cpp). The picture after a sequence of frames must be the one a fresh Scene
// draws of the last frame: the same scene rendered twice is bit-identical on this
// machine's llvmpipe (baseline.h), so any difference is a stale point, scalar or colour.
#include <gtest/gtest.h>

#include <cstdlib>

#include "tests/viz/fixture_sail.h"
#include "viz/offscreen_sequence.h"

namespace telltale::viz {
namespace {

// A sail with a per-panel field `scale` * (luff-high loading) and a wake of `rows` rows
// behind the leech, coloured by a made-up ring strength (display only, not a solution).
SceneContent frame(double scale, double shift_y_m, int rows) {
  SurfaceLayer sail;
  sail.label = "fixture";
  sail.grid = test::fixture_sail();
  for (Vec3& p : sail.grid.points_gff_m) p.y() += shift_y_m;
  const int pi = sail.grid.panels_i(), pj = sail.grid.panels_j();
  sail.scalar = {"Delta Cp [-]", ScalarLocation::kPanel, {}};
  for (int j = 0; j < pj; ++j)
    for (int i = 0; i < pi; ++i)
      sail.scalar.values.push_back(scale * (1.0 - (i + 0.5) / pi) * (1.0 - 0.5 * j / pj));
  SurfaceLayer wake;
  wake.label = "fixture wake";
  wake.grid = StructuredGrid(sail.grid.nj, rows);
  for (int r = 0; r < rows; ++r)
    for (int j = 0; j < sail.grid.nj; ++j)
      wake.grid.at(j, r) = sail.grid.at(sail.grid.ni - 1, j) + Vec3(1.5 * r, 0.0, 0.0);
  for (int k = 0; k < wake.grid.panel_count(); ++k) wake.scalar.values.push_back(scale * (k % 7));
  wake.scalar.title = "Wake ring strength [m^2/s]";
  wake.scalar.location = ScalarLocation::kPanel;
  SceneContent scene;
  scene.sails = {sail};
  scene.wakes = {wake};
  scene.range_note = "clipped 2-98 %";
  return scene;
}

void expect_same(const Image& a, const Image& b, const char* what) {
  const ImageComparison cmp = compare_images(a, b);
  ASSERT_TRUE(cmp.same_size) << what;
  EXPECT_EQ(cmp.rms_difference, 0.0) << what << ": SSIM " << cmp.mean_ssim;
  std::cout << what << ": SSIM " << cmp.mean_ssim << ", RMS " << cmp.rms_difference << "\n";
}

TEST(SceneUpdate, InPlaceFramesDrawWhatAFreshSceneDraws) {
  const char* d = std::getenv("DISPLAY");
  ASSERT_TRUE(d != nullptr && *d != '\0') << "no X display: run the rendering tests under xvfb-run -a";
  const OffscreenOptions options{480, 480, ViewPreset::kFromLeeward, 0.0};
  const SceneContent last = frame(1.0, 0.0, 4);
  const Image fresh = render_offscreen_sequence({last}, options);
  // Same grid sizes: points, scalars and colour ranges overwritten in place.
  expect_same(render_offscreen_sequence({frame(0.4, 0.3, 4), frame(2.0, -0.2, 4), last}, options), fresh,
              "in place");
  // A growing wake (new rows) and a sail that was uncoloured: those layers are rebuilt.
  SceneContent grey = frame(0.4, 0.3, 2);
  grey.sails[0].scalar.values.clear();
  expect_same(render_offscreen_sequence({grey, frame(0.7, 0.1, 3), last}, options), fresh, "rebuilt");
  // A fixed colour range then the data's range again.
  SceneContent fixed = last;
  fixed.sail_range = ScalarRange{-1.0, 0.5};
  expect_same(render_offscreen_sequence({fixed, last}, options), fresh, "range back to the data's");
  EXPECT_GT(compare_images(render_offscreen_sequence({fixed}, options), fresh).rms_difference, 1.0)
      << "a different colour range must change the picture (or this test compares nothing)";
}

}  // namespace
}  // namespace telltale::viz
