// SPDX-License-Identifier: GPL-3.0-or-later
// Offscreen renders of the overlays over a real short coupled run of Test 2
// (tests/viz/short_run.h) against committed baselines (Xvfb).
#include <gtest/gtest.h>

#include <cstdlib>

#include "tests/viz/baseline.h"
#include "tests/viz/short_run.h"
#include "viz/overlays_from_snapshot.h"
#include "viz/overlays_offscreen.h"
#include "viz/snapshot_scene.h"

namespace telltale::viz {
namespace {

void require_display() {
  const char* d = std::getenv("DISPLAY");
  ASSERT_TRUE(d != nullptr && *d != '\0') << "no X display: run the rendering tests under xvfb-run -a";
}

SceneContent scene() {
  SceneContent s = scene_from_snapshot(test::short_coupled_run());
  s.wakes.clear();  // the overlays are the subject; the 5-step wake adds nothing here
  return s;
}

// The Test 2 example as an aero-only (rigid) case.
coupling::Case test2_aero() {
  coupling::Case c =
      io::load_project(std::string(TELLTALE_SOURCE_DIR) + "/resources/examples/test2-trapezoid.json")
          .project.analysis;
  c.kind = coupling::AnalysisKind::kAero;
  return c;
}

TEST(OverlaysRender, DefaultLayersFromLeeward) {
  require_display();
  const OverlayContent o = overlays_from_snapshot(test::short_coupled_run());
  const Image img =
      render_offscreen(scene(), o, OverlayVisibility{}, {640, 480, ViewPreset::kFromLeeward, 0.0});
  test::expect_matches_baseline(img, "overlays_default_leeward");
  // The layers change the picture: without them it is a different image.
  OverlayVisibility none{false, false, false, false, false};
  const auto cmp =
      compare_images(img, render_offscreen(scene(), o, none, {640, 480, ViewPreset::kFromLeeward, 0.0}));
  std::cout << "default layers vs none: SSIM " << cmp.mean_ssim << ", RMS " << cmp.rms_difference << "\n";
  EXPECT_TRUE(cmp.mean_ssim < test::kMinSsim || cmp.rms_difference > test::kMaxRms);
}

TEST(OverlaysRender, CordsAndSectionHomeView) {
  require_display();
  const OverlayContent o = overlays_from_snapshot(test::short_coupled_run());
  OverlayVisibility v{false, false, false, true, true};
  test::expect_matches_baseline(render_offscreen(scene(), o, v, {640, 480, ViewPreset::kReset, 0.0}),
                                "overlays_cords_section");
}

// The boundary layer's lines (viz/boundary_layer_lines.h) on the rigid Test 2 sail after
// 20 aero steps with the layer on: from leeward, the leeward transition line (violet) across
// the sail and the separation near the leech at mid-height (pink, docs/validation-a3.md)
// are in the picture, and neither colour is without them. The render is written beside
// the build (boundary_layer_lines_leeward.png) for a look.
TEST(OverlaysRender, BoundaryLayerLinesFromLeeward) {
  require_display();
  coupling::Case c = test2_aero();
  c.coupling.max_steps = 20;
  c.boundary_layer.enabled = true;
  coupling::Runner runner(c);
  runner.run();
  const coupling::Snapshot snap = runner.snapshot();
  SceneContent sc = scene_from_snapshot(snap);
  sc.wakes.clear();
  OverlayContent o = overlays_from_snapshot(snap);
  ASSERT_FALSE(o.transition_lines.empty());
  const OffscreenOptions view{640, 480, ViewPreset::kFromLeeward, 0.0};
  const Image with = render_offscreen(sc, o, OverlayVisibility{}, view);
  write_png(with, std::string(TELLTALE_BINARY_DIR) + "/boundary_layer_lines_leeward.png");
  o.transition_lines = {};
  o.separation_lines = {};
  const Image without = render_offscreen(sc, o, OverlayVisibility{}, view);
  // Pixels of the two line colours (violet 0.5, 0, 1 and pink 1, 0.45, 0.75), shading allowed.
  const auto count = [](const Image& im, bool pink) {
    int n = 0;
    for (std::size_t k = 0; k + 2 < im.rgb.size(); k += 3) {
      const int r = im.rgb[k], g = im.rgb[k + 1], b = im.rgb[k + 2];
      n += pink ? (r > 200 && g > 80 && g < 150 && b > 150) : (r > 90 && r < 170 && g < 50 && b > 200);
    }
    return n;
  };
  std::cout << "violet px " << count(with, false) << " (without " << count(without, false) << "), pink px "
            << count(with, true) << " (without " << count(without, true) << ")\n";
  EXPECT_GT(count(with, false), count(without, false) + 50);  // a line 3.5 px wide, tens of px long
  EXPECT_GT(count(with, true), count(without, true) + 10);    // two short stretches near the leech
}

// The off-body flow survey (aero/flow_survey.h) of the rigid Test 2 sail after 10 aero steps,
// seen from above: its lines and slice put viridis' greens and yellows (V / V_R from about 1
// up, the fast flow to leeward) in the picture, and hiding the layer (View > Off-body flow)
// takes them out again. The render is written beside the build (offbody_flow_above.png).
TEST(OverlaysRender, OffBodyFlowFromAboveAndHidden) {
  require_display();
  coupling::Case c = test2_aero();
  c.coupling.max_steps = 10;
  c.aero.force_tolerance = 1e-12;
  c.aero.flow_survey_every_steps = 5;
  coupling::Runner runner(c);
  runner.run();
  const coupling::Snapshot snap = runner.snapshot();
  ASSERT_TRUE(snap.flow_survey);
  SceneContent sc = scene_from_snapshot(snap);
  sc.wakes.clear();
  const OverlayContent o = overlays_from_snapshot(snap);
  ASSERT_GE(o.flow_lines.line_count(), 20);
  ASSERT_TRUE(o.flow_slice);
  const OffscreenOptions view{640, 480, ViewPreset::kFromAbove, 0.0};
  const Image shown = render_offscreen(sc, o, OverlayVisibility{}, view);
  write_png(shown, std::string(TELLTALE_BINARY_DIR) + "/offbody_flow_above.png");
  OverlayVisibility off;
  off.flow = false;
  const Image hidden = render_offscreen(sc, o, off, view);
  // Viridis from its green (0.4, 0.8, 0.4) to its yellow (0.99, 0.91, 0.14): green above red
  // and blue, which no other layer, the ΔCp map, the sky or the water has.
  const auto greens = [](const Image& im) {
    int n = 0;
    for (std::size_t k = 0; k + 2 < im.rgb.size(); k += 3) {
      const int r = im.rgb[k], g = im.rgb[k + 1], b = im.rgb[k + 2];
      n += g > 150 && g > r + 20 && g > b + 60;
    }
    return n;
  };
  std::cout << "viridis green px shown " << greens(shown) << ", hidden " << greens(hidden) << "\n";
  EXPECT_GT(greens(shown), 1000) << "a slice over most of the view, lines across it";
  EXPECT_LT(greens(hidden), 50) << "nothing of the layer left";
}

TEST(OverlaysRender, RefusesBadOverlays) {
  OverlayContent o;
  o.marker_radius_m = -1.0;
  EXPECT_THROW(render_offscreen(scene(), o, OverlayVisibility{}, {}), ValidationError);
}

}  // namespace
}  // namespace telltale::viz
