// SPDX-License-Identifier: GPL-3.0-or-later
// Offscreen rendering of the scene against committed baselines. Needs an X display:
// scripts/test.sh runs ctest under xvfb-run -a.
#include <gtest/gtest.h>

#include <cstdlib>

#include "geometry/section.h"
#include "tests/viz/baseline.h"
#include "tests/viz/fixture_sail.h"
#include "viz/offscreen.h"

namespace telltale::viz {
namespace {

SceneContent camber_scene() {
  SurfaceLayer sail;
  sail.label = "fixture";
  sail.grid = test::fixture_sail();
  sail.scalar = {"Camber depth [m]", ScalarLocation::kNode, geometry::camber_depth_m(sail.grid)};
  SceneContent scene;
  scene.sails.push_back(sail);
  scene.colour_map = ColourMap::kViridis;
  return scene;
}

// A per-panel field shaped like a sail's loading: high at the luff, falling to the
// leech, elliptic up the span (display only; not a solution).
SceneContent panel_scene() {
  SceneContent scene = camber_scene();
  auto& s = scene.sails.front();
  const int pi = s.grid.panels_i(), pj = s.grid.panels_j();
  s.scalar = {"dCp [-]", ScalarLocation::kPanel, {}};
  for (int j = 0; j < pj; ++j) {
    const double v = (j + 0.5) / pj;
    for (int i = 0; i < pi; ++i) {
      const double u = (i + 0.5) / pi;
      s.scalar.values.push_back(3.0 * std::sqrt((1.0 - u) / u) * 0.3 * std::sqrt(1.0 - v * v));
    }
  }
  scene.colour_map = ColourMap::kRainbow;
  scene.sail_range = ScalarRange{0.0, 4.0};
  return scene;
}

void require_display() {
  const char* d = std::getenv("DISPLAY");
  ASSERT_TRUE(d != nullptr && *d != '\0') << "no X display: run the rendering tests under xvfb-run -a";
}

TEST(RenderBaseline, CamberDepthHomeView) {
  require_display();
  const Image img = render_offscreen(camber_scene(), {640, 480, ViewPreset::kReset, 0.0});
  EXPECT_GT(luminance_stddev(img), 10.0);  // a blank view has ~0
  test::expect_matches_baseline(img, "camber_home");
}

TEST(RenderBaseline, PanelScalarFromLeeward) {
  require_display();
  test::expect_matches_baseline(render_offscreen(panel_scene(), {640, 480, ViewPreset::kFromLeeward, 0.0}),
                                "dcp_leeward");
}

TEST(RenderBaseline, FromAstern) {
  require_display();
  test::expect_matches_baseline(render_offscreen(camber_scene(), {480, 480, ViewPreset::kFromAstern, 0.0}),
                                "camber_astern");
}

TEST(RenderBaseline, FromAbove) {
  require_display();
  test::expect_matches_baseline(render_offscreen(camber_scene(), {480, 480, ViewPreset::kFromAbove, 0.0}),
                                "camber_above");
}

// The thresholds of baseline.h must pass a repeat render and fail a small change.
TEST(RenderBaseline, ThresholdsSeparateSmallChanges) {
  require_display();
  const OffscreenOptions home{640, 480, ViewPreset::kReset, 0.0};
  const Image a = render_offscreen(camber_scene(), home);
  const Image again = render_offscreen(camber_scene(), home);
  const auto repeat = compare_images(a, again);
  EXPECT_GE(repeat.mean_ssim, test::kMinSsim);
  EXPECT_LE(repeat.rms_difference, test::kMaxRms);
  std::cout << "repeat: SSIM " << repeat.mean_ssim << ", RMS " << repeat.rms_difference << "\n";

  OffscreenOptions turned = home;
  turned.azimuth_deg = 2.0;
  const auto turn = compare_images(a, render_offscreen(camber_scene(), turned));
  std::cout << "2 deg turn: SSIM " << turn.mean_ssim << ", RMS " << turn.rms_difference << "\n";
  EXPECT_TRUE(turn.mean_ssim < test::kMinSsim || turn.rms_difference > test::kMaxRms);

  SceneContent recoloured = camber_scene();
  recoloured.colour_map = ColourMap::kRainbow;
  const auto recolour = compare_images(a, render_offscreen(recoloured, home));
  std::cout << "rainbow instead of viridis: SSIM " << recolour.mean_ssim << ", RMS "
            << recolour.rms_difference << "\n";
  EXPECT_TRUE(recolour.mean_ssim < test::kMinSsim || recolour.rms_difference > test::kMaxRms);

  SceneContent dry = camber_scene();
  dry.show_water = false;
  const auto no_water = compare_images(a, render_offscreen(dry, home));
  std::cout << "without water: SSIM " << no_water.mean_ssim << ", RMS " << no_water.rms_difference << "\n";
  EXPECT_TRUE(no_water.mean_ssim < test::kMinSsim || no_water.rms_difference > test::kMaxRms);
}

TEST(RenderOffscreen, RefusesBadSizeAndContent) {
  EXPECT_THROW(render_offscreen(camber_scene(), {4, 480, ViewPreset::kReset, 0.0}), ValidationError);
  SceneContent bad = camber_scene();
  bad.sails[0].scalar.values.pop_back();
  try {
    render_offscreen(bad, {});
    FAIL() << "expected ValidationError";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("sails[0].scalar.values has 340 values, expected 341"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace telltale::viz
