// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/offscreen.h"

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>
#include <stdexcept>

#include <string>

#include "viz/detail/offscreen_window.h"
#include "viz/scene.h"

namespace telltale::viz {

namespace {

Image to_image(vtkImageData* data) {
  int dims[3];
  data->GetDimensions(dims);
  const int comps = data->GetNumberOfScalarComponents();
  Image img{dims[0], dims[1], std::vector<std::uint8_t>(static_cast<std::size_t>(3 * dims[0] * dims[1]))};
  const auto* src = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < img.height; ++y) {  // VTK is bottom-up, Image top-down
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* s =
          src + static_cast<std::size_t>(comps) * (static_cast<std::size_t>(y) * img.width + x);
      std::uint8_t* d = img.rgb.data() + 3 * (static_cast<std::size_t>(img.height - 1 - y) * img.width + x);
      d[0] = s[0];
      d[1] = s[1];
      d[2] = s[2];
    }
  }
  return img;
}

}  // namespace

namespace detail {

void check_options(Validator& v, const OffscreenOptions& options) {
  v.in_range("width_px", options.width_px, 16, 8192, " px");
  v.in_range("height_px", options.height_px, 16, 8192, " px");
  v.in_range("azimuth_deg", options.azimuth_deg, -360, 360, " deg");
}

OffscreenWindow::OffscreenWindow(const char* who, int width_px, int height_px) {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0')
    throw std::runtime_error(std::string(who) + ": no X display (DISPLAY unset); run under xvfb-run -a");
  window_->SetOffScreenRendering(1);
  window_->SetMultiSamples(0);  // deterministic edges for the baselines
  window_->SetSize(width_px, height_px);
  window_->AddRenderer(renderer_);
}

void OffscreenWindow::turn(double azimuth_deg, Scene& scene) {
  if (azimuth_deg == 0.0) return;
  renderer_->GetActiveCamera()->Azimuth(azimuth_deg);
  scene.fit_view();
}

Image OffscreenWindow::grab() {
  window_->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window_);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  return to_image(grab->GetOutput());
}

}  // namespace detail

Image render_offscreen(const SceneContent& content, const OffscreenOptions& options) {
  Validator v;
  detail::check_options(v, options);
  v.merge(validate(content));
  v.throw_if_any();
  detail::OffscreenWindow window("render_offscreen", options.width_px, options.height_px);
  Scene scene(window.renderer());
  scene.set_content(content);
  scene.apply_view(options.view);
  window.turn(options.azimuth_deg, scene);
  return window.grab();
}

}  // namespace telltale::viz
