// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/image.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <filesystem>

namespace telltale::viz {

bool write_png(const Image& image, const std::string& path) {
  if (image.empty() || image.rgb.size() != static_cast<std::size_t>(3 * image.width * image.height))
    return false;
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<std::uint8_t*>(data->GetScalarPointer());
  const std::size_t row = static_cast<std::size_t>(3 * image.width);
  for (int y = 0; y < image.height; ++y) {  // VTK images are bottom-up
    std::copy_n(image.rgb.data() + row * static_cast<std::size_t>(image.height - 1 - y), row, dst + row * y);
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(data);
  writer->Write();
  return writer->GetErrorCode() == 0 && std::filesystem::exists(path);
}

std::optional<Image> read_png(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  vtkNew<vtkPNGReader> reader;
  if (reader->CanReadFile(path.c_str()) == 0) return std::nullopt;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  const int comps = data->GetNumberOfScalarComponents();
  if (dims[0] <= 0 || dims[1] <= 0 || data->GetScalarType() != VTK_UNSIGNED_CHAR) return std::nullopt;
  Image img{dims[0], dims[1], std::vector<std::uint8_t>(static_cast<std::size_t>(3 * dims[0] * dims[1]))};
  const auto* src = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* s =
          src + static_cast<std::size_t>(comps) * (static_cast<std::size_t>(y) * img.width + x);
      std::uint8_t* d = img.rgb.data() + 3 * (static_cast<std::size_t>(img.height - 1 - y) * img.width + x);
      for (int c = 0; c < 3; ++c) d[c] = s[comps >= 3 ? c : 0];
    }
  }
  return img;
}

namespace {

std::vector<double> luminance(const Image& img) {
  std::vector<double> y(static_cast<std::size_t>(img.width * img.height));
  for (std::size_t k = 0; k < y.size(); ++k) {  // ITU-R BT.601 luma weights
    y[k] = 0.299 * img.rgb[3 * k] + 0.587 * img.rgb[3 * k + 1] + 0.114 * img.rgb[3 * k + 2];
  }
  return y;
}

// SSIM of one window (Wang et al. 2004, eq. 13) with the usual K1 = 0.01, K2 = 0.03.
double window_ssim(const std::vector<double>& a, const std::vector<double>& b, int width, int x0, int y0,
                   int n) {
  constexpr double kC1 = (0.01 * 255) * (0.01 * 255);
  constexpr double kC2 = (0.03 * 255) * (0.03 * 255);
  double ma = 0, mb = 0, vaa = 0, vbb = 0, vab = 0;
  for (int y = y0; y < y0 + n; ++y) {
    for (int x = x0; x < x0 + n; ++x) {
      const double pa = a[static_cast<std::size_t>(y * width + x)],
                   pb = b[static_cast<std::size_t>(y * width + x)];
      ma += pa;
      mb += pb;
      vaa += pa * pa;
      vbb += pb * pb;
      vab += pa * pb;
    }
  }
  const double count = n * n;
  ma /= count;
  mb /= count;
  vaa = vaa / count - ma * ma;
  vbb = vbb / count - mb * mb;
  vab = vab / count - ma * mb;
  return ((2 * ma * mb + kC1) * (2 * vab + kC2)) / ((ma * ma + mb * mb + kC1) * (vaa + vbb + kC2));
}

}  // namespace

ImageComparison compare_images(const Image& a, const Image& b) {
  ImageComparison out;
  if (a.width != b.width || a.height != b.height || a.empty()) return out;
  out.same_size = true;
  double sq = 0.0;
  for (std::size_t k = 0; k < a.rgb.size(); ++k) {
    const double d = static_cast<double>(a.rgb[k]) - b.rgb[k];
    sq += d * d;
  }
  out.rms_difference = std::sqrt(sq / static_cast<double>(a.rgb.size()));
  const auto la = luminance(a), lb = luminance(b);
  constexpr int kWindow = 8, kStride = 4;
  double sum = 0.0;
  long windows = 0;
  for (int y = 0; y + kWindow <= a.height; y += kStride) {
    for (int x = 0; x + kWindow <= a.width; x += kStride) {
      sum += window_ssim(la, lb, a.width, x, y, kWindow);
      ++windows;
    }
  }
  out.mean_ssim = windows > 0 ? sum / static_cast<double>(windows) : (out.rms_difference == 0.0 ? 1.0 : 0.0);
  return out;
}

double luminance_stddev(const Image& image) {
  if (image.empty()) return 0.0;
  const auto y = luminance(image);
  double mean = 0.0, sq = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  for (double v : y) sq += (v - mean) * (v - mean);
  return std::sqrt(sq / static_cast<double>(y.size()));
}

}  // namespace telltale::viz
