// SPDX-License-Identifier: GPL-3.0-or-later
// The mast's lee bubble in the 3-D view (viz/snapshot_scene.cpp, viz/scene.cpp; docs/bodies.md
// "The mast's lee bubble in a run"): a short run of resources/examples/sloop-mast-hull.json
// with the bubble on (coarse bodies, the lines taken at step 5) streams its separation lines
// and edges with the mast's layer, and the offscreen render draws them in their own colour.
// Needs an X display (xvfb-run -a). TELLTALE_BUBBLE_PNG=file also writes the picture.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "coupling/runner.h"
#include "io/project.h"
#include "tests/coupling/test_cases.h"
#include "viz/offscreen.h"
#include "viz/snapshot_scene.h"

namespace telltale::viz {
namespace {

const coupling::Snapshot& bubble_run() {
  static const coupling::Snapshot snap = [] {
    coupling::Case c = coupling::testing::sloop_mast_hull_coarse_bodies();
    c.kind = coupling::AnalysisKind::kAero;
    c.mast->bubble.enabled = true;
    c.mast->bubble.from_step = 5;
    c.coupling.max_steps = 6;
    coupling::Runner r(c);
    r.run();
    return r.snapshot();
  }();
  return snap;
}

// Pixels of the separation lines' green (0.1, 0.75, 0.2), which the cool-warm Cp scale, the
// sails' colours, the grey edges and the water do not reach (their green channel never
// exceeds both others by 80); the triad's Y arrow does.
int green_pixels(const Image& im) {
  int n = 0;
  for (size_t k = 0; k + 2 < im.rgb.size(); k += 3) {
    const int r = im.rgb[k], g = im.rgb[k + 1], b = im.rgb[k + 2];
    if (g - r > 80 && g - b > 80) ++n;
  }
  return n;
}

TEST(BubbleInTheView, SeparationLinesOfTheMastFromARun) {
  const coupling::Snapshot& snap = bubble_run();
  ASSERT_TRUE(snap.aero);
  const aero::BodySnapshot* mast = nullptr;
  for (const auto& b : snap.aero->bodies)
    if (b.name == "mast") mast = &b;
  ASSERT_NE(mast, nullptr);
  ASSERT_TRUE(mast->separated.has_value());
  const SceneContent scene = scene_from_snapshot(snap);
  const auto it = std::find_if(scene.bodies.begin(), scene.bodies.end(),
                               [](const BodyLayer& b) { return b.label == "mast"; });
  ASSERT_NE(it, scene.bodies.end());
  // two separation lines and the bubble's top and foot, the run's points unchanged
  ASSERT_EQ(it->lines_gff_m.size(), 4u);
  EXPECT_EQ(it->lines_gff_m[0], mast->separated->separation_lines_gff_m[0]);
  EXPECT_EQ(it->lines_gff_m[3], mast->separated->edges_gff_m[1]);
  for (const auto& hull : scene.bodies) {
    if (hull.label == "hull") {
      EXPECT_TRUE(hull.lines_gff_m.empty());  // no separated region there yet
    }
  }

  const char* d = std::getenv("DISPLAY");
  ASSERT_TRUE(d != nullptr && *d != '\0') << "no X display: run the rendering tests under xvfb-run -a";
  // The bodies alone (the main stands 3 cm behind the mast's lee and hides it): from
  // leeward and aft, the side the bubble is on.
  SceneContent bodies = scene;
  bodies.sails.clear();
  bodies.wakes.clear();
  OffscreenOptions o;
  o.view = ViewPreset::kFromLeeward;
  o.azimuth_deg = 60.0;
  const Image with = render_offscreen(bodies, o);
  SceneContent plain = bodies;
  for (auto& b : plain.bodies) b.lines_gff_m.clear();
  const Image without = render_offscreen(plain, o);
  if (const char* png = std::getenv("TELLTALE_BUBBLE_PNG")) write_png(with, png);
  std::printf("green pixels: %d with the lines, %d without\n", green_pixels(with), green_pixels(without));
  // The triad's Y arrow is green in both; the lines (4 px wide, some 14 m of mast at
  // 800 x 600, 3 px per metre) add at least a few hundred.
  EXPECT_GT(green_pixels(with) - green_pixels(without), 200);
}

// The hull's transom edges (docs/bodies.md "The hull's base flow in a run"): a short aero run
// with hull.base_flow on streams the edges between the transom's panels and the topsides'
// and deck's as separation-line segments of the hull's layer, drawn in the lines' green
// over the hull's Cp. TELLTALE_TRANSOM_PNG=file.png also writes the pictures (file.png from
// astern, file-above.png from above); with TELLTALE_TRANSOM_EXAMPLE=1 they are of the
// example's own meshes after 30 steps (to look at, not asserted further).
TEST(BubbleInTheView, TransomEdgesOfTheHullFromARun) {
  const bool example = std::getenv("TELLTALE_TRANSOM_EXAMPLE") != nullptr;
  coupling::Case c = example ? coupling::testing::example_project("sloop-mast-hull.json").analysis
                             : coupling::testing::sloop_mast_hull_coarse_bodies();
  c.kind = coupling::AnalysisKind::kAero;
  c.hull->base_flow.enabled = true;
  c.coupling.max_steps = example ? 30 : 4;
  coupling::Runner r(c);
  r.run();
  const coupling::Snapshot snap = r.snapshot();
  ASSERT_TRUE(snap.aero);
  const aero::BodySnapshot* hull = nullptr;
  for (const auto& b : snap.aero->bodies)
    if (b.name == "hull") hull = &b;
  ASSERT_NE(hull, nullptr);
  ASSERT_TRUE(hull->separated.has_value());
  // The transom's boundary above the water: two topside edges of n_side segments and the
  // deck's edge of n_deck (its foot lies on the mirror, with no panel beyond it).
  EXPECT_EQ(int(hull->separated->separation_lines_gff_m.size()), 2 * c.hull->n_side + c.hull->n_deck);
  const SceneContent scene = scene_from_snapshot(snap);
  SceneContent bodies = scene;
  bodies.sails.clear();
  bodies.wakes.clear();
  const auto it = std::find_if(bodies.bodies.begin(), bodies.bodies.end(),
                               [](const BodyLayer& b) { return b.label == "hull"; });
  ASSERT_NE(it, bodies.bodies.end());
  EXPECT_EQ(it->lines_gff_m.size(), hull->separated->separation_lines_gff_m.size());
  const char* d = std::getenv("DISPLAY");
  ASSERT_TRUE(d != nullptr && *d != '\0') << "no X display: run the rendering tests under xvfb-run -a";
  OffscreenOptions o;
  o.view = ViewPreset::kFromAstern;
  o.azimuth_deg = 25.0;
  const Image with = render_offscreen(bodies, o);
  SceneContent plain = bodies;
  for (auto& b : plain.bodies) b.lines_gff_m.clear();
  const Image without = render_offscreen(plain, o);
  if (const char* png = std::getenv("TELLTALE_TRANSOM_PNG")) {
    write_png(with, png);
    OffscreenOptions above = o;
    above.view = ViewPreset::kFromAbove;
    above.azimuth_deg = 0.0;
    std::string name = png;
    name = name.substr(0, name.rfind('.')) + "-above.png";
    write_png(render_offscreen(bodies, above), name);
  }
  std::printf("transom: %zu edge segments; green pixels %d with the lines, %d without\n",
              it->lines_gff_m.size(), green_pixels(with), green_pixels(without));
  // The transom's outline: about 3.8 m + 2 x 0.8 m of line, 4 px wide.
  EXPECT_GT(green_pixels(with) - green_pixels(without), 200);
}

}  // namespace
}  // namespace telltale::viz
