// SPDX-License-Identifier: GPL-3.0-or-later
// Image-baseline check (F3D style): every render is written to the build tree; a
// missing baseline fails and says where the render is, so a person can look at it and
// commit it to tests/viz/baselines/.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "viz/image.h"

namespace telltale::viz::test {

// Thresholds, measured on this machine's Mesa llvmpipe (see render_test.cpp,
// RenderBaseline.ThresholdsSeparateSmallChanges): the same scene rendered twice is
// bit-identical (SSIM 1, RMS 0); a 2 deg camera turn gives SSIM 0.926 / RMS 9.9, the
// rainbow map instead of viridis SSIM 0.932 / RMS 27, no water plane SSIM 0.948 / RMS 48.
// The thresholds sit between, leaving room for another Mesa version's rasterisation
// and font hinting (sub-pixel edge shifts) without letting a visible change pass.
inline constexpr double kMinSsim = 0.97;
inline constexpr double kMaxRms = 6.0;  // on the 0..255 scale, all channels

inline std::filesystem::path render_dir() {
  return std::filesystem::path(TELLTALE_BINARY_DIR) / "tests" / "viz" / "renders";
}

inline void expect_matches_baseline(const Image& render, const std::string& name) {
  std::filesystem::create_directories(render_dir());
  const auto out = render_dir() / (name + ".png");
  ASSERT_TRUE(write_png(render, out.string())) << "could not write " << out;
  const auto baseline_path =
      std::filesystem::path(TELLTALE_SOURCE_DIR) / "tests" / "viz" / "baselines" / (name + ".png");
  const auto baseline = read_png(baseline_path.string());
  ASSERT_TRUE(baseline.has_value()) << "no baseline " << baseline_path << ". This render was written to "
                                    << out << ": look at it and, if it is right, copy it to "
                                    << baseline_path;
  const ImageComparison cmp = compare_images(render, *baseline);
  ASSERT_TRUE(cmp.same_size) << name << ": render " << render.width << "x" << render.height << ", baseline "
                             << baseline->width << "x" << baseline->height;
  EXPECT_GE(cmp.mean_ssim, kMinSsim) << name << ": render " << out << " differs from " << baseline_path;
  EXPECT_LE(cmp.rms_difference, kMaxRms) << name << ": render " << out << " differs from " << baseline_path;
  std::cout << name << ": SSIM " << cmp.mean_ssim << ", RMS " << cmp.rms_difference << "\n";
}

}  // namespace telltale::viz::test
