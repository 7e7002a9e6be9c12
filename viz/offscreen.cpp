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
      const std::uint8_t* s = src + static_cast<std::size_t>(comps) * (static_cast<std::size_t>(y) * img.width + x);
      std::uint8_t* d = img.rgb.data() + 3 * (static_cast<std::size_t>(img.height - 1 - y) * img.width + x);
      d[0] = s[0]; d[1] = s[1]; d[2] = s[2];
    }
  }
  return img;
}

}  // namespace

Image render_offscreen(const SceneContent& content, const OffscreenOptions& options) {
  Validator v;
  v.in_range("width_px", options.width_px, 16, 8192, " px");
  v.in_range("height_px", options.height_px, 16, 8192, " px");
  v.in_range("azimuth_deg", options.azimuth_deg, -360, 360, " deg");
  v.merge(validate(content));
  v.throw_if_any();
  // Without a display Debian's VTK aborts the process ("bad X server connection").
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    throw std::runtime_error("render_offscreen: no X display (DISPLAY unset); run under xvfb-run -a");
  }
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);  // deterministic edges for the baselines
  window->SetSize(options.width_px, options.height_px);
  window->AddRenderer(renderer);
  Scene scene(renderer);
  scene.set_content(content);
  scene.apply_view(options.view);
  if (options.azimuth_deg != 0.0) {
    renderer->GetActiveCamera()->Azimuth(options.azimuth_deg);
    renderer->ResetCameraClippingRange();
  }
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  return to_image(grab->GetOutput());
}

}  // namespace telltale::viz
