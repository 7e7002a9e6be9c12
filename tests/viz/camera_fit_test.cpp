// SPDX-License-Identifier: GPL-3.0-or-later
// The default camera's placement of the sails' outline clear of the boxes drawn over the
// view (viz/detail/camera_fit.h), on outlines whose best placement is known by hand. No
// display needed.
#include "viz/detail/camera_fit.h"

#include <gtest/gtest.h>

namespace telltale::viz::detail {
namespace {

using Outline = std::vector<std::array<double, 2>>;

// A w x h rectangle's corners about the view's centre.
Outline rectangle(double w, double h) {
  return {{-0.5 * w, -0.5 * h}, {0.5 * w, -0.5 * h}, {0.5 * w, 0.5 * h}, {-0.5 * w, 0.5 * h}};
}

// Every placed point at least `margin` inside the view and outside every box.
void expect_clear(const Outline& pts, const ViewFit& f, double w, double h,
                  const std::vector<PixelBox>& boxes, double margin) {
  for (const auto& p : pts) {
    const double x = 0.5 * w + f.scale * p[0] + f.shift_x_px, y = 0.5 * h + f.scale * p[1] + f.shift_y_px;
    EXPECT_GE(x, margin - 1e-9);
    EXPECT_LE(x, w - margin + 1e-9);
    EXPECT_GE(y, margin - 1e-9);
    EXPECT_LE(y, h - margin + 1e-9);
    for (const PixelBox& b : boxes)
      EXPECT_FALSE(x > b.x0 && x < b.x1 && y > b.y0 && y < b.y1) << x << ", " << y;
  }
}

// A legend 200 px wide and 150 px deep in the upper left of a 600 x 400 view: a square fills
// the height (400 - 2 x 20 margin = 360 px, scale 3.6) beside the legend, where under it only
// 250 - 20 = 230 px are left. Vertically it stays centred (the legend does not reach it).
TEST(CameraFit, ASquareStandsBesideTheLegendAtTheViewsFullHeight) {
  const Outline sq = rectangle(100, 100);
  const std::vector<PixelBox> legend{{0, 250, 200, 400}};
  const ViewFit f = fit_clear_of(sq, 600, 400, legend, 20, 0);
  EXPECT_DOUBLE_EQ(f.scale, 3.6);
  EXPECT_DOUBLE_EQ(f.shift_y_px, 0.0);
  EXPECT_GT(f.shift_x_px, 0.0);  // moved right, off the legend
  expect_clear(sq, f, 600, 400, legend, 20);
}

// A bar on the right only (120 px of a 600 px view): a wide outline takes the room on the
// left instead of keeping the bar's width clear on both sides. Its width reaches from the
// left margin to the bar: 480 - 20 = 460 px, scale 4.6 (the symmetric fit had 600 - 2 x 120
// less the margins). The bisection halves [s/2, s] 14 times from the view's scale 5.6: the
// scale is found to 2.8 / 2^14 = 1.7e-4 below the limit.
TEST(CameraFit, ABarOnOneSideTakesRoomOnThatSideOnly) {
  const Outline wide = rectangle(100, 50);
  const std::vector<PixelBox> bar{{480, 0, 600, 400}};
  const ViewFit f = fit_clear_of(wide, 600, 400, bar, 20, 0);
  EXPECT_LT(f.scale, 4.6);
  EXPECT_GT(f.scale, 4.6 - 2.8 / 16384.0);
  EXPECT_LT(f.shift_x_px, 0.0);  // moved left, off the bar
  expect_clear(wide, f, 600, 400, bar, 20);
}

// The gap keeps the outline that far from a box, the box grown by it on every side.
TEST(CameraFit, TheGapIsKeptToEveryBox) {
  const Outline sq = rectangle(100, 100);
  const std::vector<PixelBox> legend{{0, 250, 200, 400}};
  const ViewFit f = fit_clear_of(sq, 600, 400, legend, 20, 8);
  expect_clear(sq, f, 600, 400, {{-8, 242, 208, 408}}, 20);
}

// A triangle (a sail seen from the side) whose empty upper left corner may lie over the
// legend's box, which no vertex and no edge enters: larger than its bounding box allows.
TEST(CameraFit, OnlyTheOutlineNotItsBoundingBoxKeepsClear) {
  const Outline sail{{-50, -50}, {50, -50}, {50, 50}};  // the hypotenuse from lower left to upper right
  const std::vector<PixelBox> legend{{0, 300, 150, 400}};
  const ViewFit f = fit_clear_of(sail, 600, 400, legend, 20, 0);
  EXPECT_DOUBLE_EQ(f.scale, 3.6);  // the full height: the corner over the legend is empty
  expect_clear(sail, f, 600, 400, legend, 20);
  // The box's own upper left corner is over the legend.
  const double x = 300 + f.scale * -50 + f.shift_x_px, y = 200 + f.scale * 50 + f.shift_y_px;
  EXPECT_TRUE(x < 150 && y > 300) << x << ", " << y;
}

// Boxes over the whole view: nothing clears them; the outline fills the view, centred.
TEST(CameraFit, BoxesOverTheWholeViewGiveTheViewsFit) {
  const Outline sq = rectangle(100, 100);
  const ViewFit f = fit_clear_of(sq, 600, 400, {{0, 0, 600, 400}}, 20, 0);
  EXPECT_DOUBLE_EQ(f.scale, 3.6);
  EXPECT_DOUBLE_EQ(f.shift_x_px, 0.0);
  EXPECT_DOUBLE_EQ(f.shift_y_px, 0.0);
}

}  // namespace
}  // namespace telltale::viz::detail
