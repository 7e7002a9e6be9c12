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

TEST(OverlaysRender, RefusesBadOverlays) {
  OverlayContent o;
  o.marker_radius_m = -1.0;
  EXPECT_THROW(render_offscreen(scene(), o, OverlayVisibility{}, {}), ValidationError);
}

}  // namespace
}  // namespace telltale::viz
