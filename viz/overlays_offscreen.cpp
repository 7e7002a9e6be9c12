// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/overlays_offscreen.h"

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

Image render_offscreen(const SceneContent& content, const OverlayContent& overlays, const OverlayVisibility& visibility,
                       const OffscreenOptions& options) {
  Validator v;
  v.in_range("width_px", options.width_px, 16, 8192, " px");
  v.in_range("height_px", options.height_px, 16, 8192, " px");
  v.in_range("azimuth_deg", options.azimuth_deg, -360, 360, " deg");
  v.merge(validate(content));
  v.merge(validate(overlays));
  v.throw_if_any();
  const char* display = std::getenv("DISPLAY");  // without one Debian's VTK aborts the process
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
  Overlays layers(renderer);
  layers.set_visibility(visibility);
  layers.set_content(overlays);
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
  vtkImageData* data = grab->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  Image img{dims[0], dims[1], std::vector<std::uint8_t>(static_cast<std::size_t>(3 * dims[0] * dims[1]))};
  const auto* src = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < img.height; ++y) {  // VTK is bottom-up, Image top-down
    const std::uint8_t* s = src + 3 * static_cast<std::size_t>(y) * img.width;
    std::copy(s, s + 3 * img.width, img.rgb.data() + 3 * static_cast<std::size_t>(img.height - 1 - y) * img.width);
  }
  return img;
}

}  // namespace telltale::viz
