// SPDX-License-Identifier: GPL-3.0-or-later
// The data side of the viz library: leeward side, validation, camera presets, and
// the image comparison the baseline tests rely on. No display needed.
#include <gtest/gtest.h>

#include "tests/common/scratch.h"
#include "tests/viz/fixture_sail.h"
#include "viz/image.h"
#include "viz/scene_content.h"
#include "viz/view_presets.h"

namespace telltale::viz {
namespace {

TEST(LeewardSide, FromTheCamberBulge) {
  StructuredGrid g = test::fixture_sail();
  EXPECT_EQ(leeward_sign_y(g), 1.0);              // the fixture bulges to +Y (port tack)
  for (Vec3& p : g.points_gff_m) p.y() = -p.y();  // starboard tack mirror image
  EXPECT_EQ(leeward_sign_y(g), -1.0);
}

TEST(SceneValidation, NamesTheFieldAndTheSizes) {
  SceneContent scene;
  SurfaceLayer sail{
      "main", test::fixture_sail(), {"dCp [-]", ScalarLocation::kPanel, std::vector<double>(7, 0.0)}};
  scene.sails.push_back(sail);
  const Validator v = validate(scene);
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.message().find("sails[0].scalar.values has 7 values, expected 300"), std::string::npos)
      << v.message();

  scene.sails[0].scalar.values.assign(300, 0.1);
  scene.sails[0].scalar.values[42] = std::nan("");
  EXPECT_NE(validate(scene).message().find("non-finite"), std::string::npos);

  scene.sails[0].scalar.values[42] = 0.0;
  EXPECT_TRUE(validate(scene).ok()) << validate(scene).message();
  scene.sail_range = ScalarRange{1.0, 1.0};
  EXPECT_NE(validate(scene).message().find("min < max"), std::string::npos);
}

// A tetrahedron as a body: a bad vertex index and a wrong Cp count are named, and the
// bodies' data range is their own (not the sails').
TEST(SceneValidation, BodiesNameTheIndexAndTheCount) {
  BodyLayer tet{"mast",
                {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)},
                {{{0, 2, 1, -1}}, {{0, 1, 3, -1}}, {{1, 2, 3, -1}}, {{0, 3, 2, -1}}},
                {"Body Cp [-]", ScalarLocation::kPanel, {-2.0, -0.5, 0.3, 1.0}},
                {}};
  SceneContent scene;
  scene.bodies.push_back(tet);
  EXPECT_TRUE(validate(scene).ok()) << validate(scene).message();
  const auto r = data_range(scene.bodies);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->min, -2.0);
  EXPECT_EQ(r->max, 1.0);
  scene.bodies[0].panels[2][1] = 4;
  scene.bodies[0].scalar.values.pop_back();
  const Validator v = validate(scene);
  EXPECT_NE(v.message().find("bodies[0].panels: a vertex index out of range [0, 4)"), std::string::npos)
      << v.message();
  EXPECT_NE(v.message().find("bodies[0].scalar.values has 3 values, expected one per panel (4)"),
            std::string::npos)
      << v.message();
}

TEST(ViewPresets, LookFromTheNamedSide) {
  Bounds b{Vec3(0, 0, 1), Vec3(5, 1, 11)};
  const Vec3 c = b.centre();
  const auto lee = camera_pose(ViewPreset::kFromLeeward, b, +1.0);
  EXPECT_GT(lee.position_gff_m.y() - c.y(), 0.0);
  EXPECT_NEAR(lee.position_gff_m.x(), c.x(), 1e-12);
  EXPECT_EQ(camera_pose(ViewPreset::kFromLeeward, b, -1.0).position_gff_m.y() < c.y(), true);
  const auto astern = camera_pose(ViewPreset::kFromAstern, b, 1.0);
  EXPECT_GT(astern.position_gff_m.x(), c.x());  // course along -X: astern is +X
  EXPECT_EQ(astern.view_up, Vec3(0, 0, 1));
  const auto above = camera_pose(ViewPreset::kFromAbove, b, 1.0);
  EXPECT_GT(above.position_gff_m.z(), c.z());
  EXPECT_EQ(above.view_up, Vec3(-1, 0, 0));  // bow at the top of the screen
  // Windward is opposite leeward, whichever tack.
  for (double sign : {1.0, -1.0}) {
    const auto wind = camera_pose(ViewPreset::kFromWindward, b, sign);
    const auto leeward = camera_pose(ViewPreset::kFromLeeward, b, sign);
    EXPECT_NEAR((wind.position_gff_m - c).dot(leeward.position_gff_m - c),
                -(wind.position_gff_m - c).squaredNorm(), 1e-9);
  }
  for (ViewPreset p : kAllPresets) {
    const auto pose = camera_pose(p, b, 1.0);
    EXPECT_EQ(pose.focal_point_gff_m, c);
    EXPECT_FALSE(preset_name(p).empty());
  }
}

Image gradient(int w, int h, int shift) {
  Image img{w, h, std::vector<std::uint8_t>(static_cast<size_t>(3 * w * h))};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        img.rgb[static_cast<size_t>(3 * (y * w + x) + c)] =
            static_cast<std::uint8_t>((x + shift) * 4 + y + c);
  return img;
}

TEST(ImageCompare, IdenticalIsOneAndDifferentIsLower) {
  const Image a = gradient(40, 30, 0);
  const auto same = compare_images(a, a);
  EXPECT_TRUE(same.same_size);
  EXPECT_DOUBLE_EQ(same.mean_ssim, 1.0);
  EXPECT_DOUBLE_EQ(same.rms_difference, 0.0);
  Image inverted = a;
  for (auto& v : inverted.rgb) v = static_cast<std::uint8_t>(255 - v);
  EXPECT_LT(compare_images(a, inverted).mean_ssim, 0.5);
  EXPECT_FALSE(compare_images(a, gradient(41, 30, 0)).same_size);
  EXPECT_GT(luminance_stddev(a), 10.0);
  Image blank{40, 30, std::vector<std::uint8_t>(3 * 40 * 30, 128)};
  EXPECT_NEAR(luminance_stddev(blank), 0.0, 1e-9);  // rounding of the luma weights only
}

TEST(ImagePng, RoundTrip) {
  const Image a = gradient(33, 17, 3);
  const std::string path = (tests::scratch_dir("files") / "roundtrip.png").string();
  ASSERT_TRUE(write_png(a, path));
  const auto b = read_png(path);
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->rgb, a.rgb);  // PNG is lossless
  EXPECT_FALSE(read_png(path + ".missing").has_value());
}

}  // namespace
}  // namespace telltale::viz
