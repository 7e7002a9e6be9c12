// SPDX-License-Identifier: GPL-3.0-or-later
// RGB images for the offscreen renderer and the rendering tests, with PNG I/O and
// the comparison the image-baseline tests use (mean SSIM on luminance, as F3D does).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace telltale::viz {

/// 8-bit RGB, rows top to bottom, 3 bytes a pixel.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  bool empty() const { return width <= 0 || height <= 0; }
};

/// Writes a PNG; returns false (and leaves no partial promise) when it cannot.
bool write_png(const Image& image, const std::string& path);
/// Reads a PNG as RGB (alpha dropped, grey expanded); empty when unreadable.
std::optional<Image> read_png(const std::string& path);

struct ImageComparison {
  bool same_size = false;
  double mean_ssim = 0.0;       ///< 1 = identical; on 8x8 luminance windows, stride 4
  double rms_difference = 0.0;  ///< over all channels, on the 0..255 scale
};

/// Compares two images of the same size (same_size false otherwise, other fields 0).
ImageComparison compare_images(const Image& a, const Image& b);

/// Standard deviation of the luminance [0..255]: ~0 for a blank (single-colour) view.
double luminance_stddev(const Image& image);

}  // namespace telltale::viz
