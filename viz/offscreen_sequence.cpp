// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/offscreen_sequence.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "viz/scene.h"

namespace telltale::viz {

Image render_offscreen_sequence(const std::vector<SceneContent>& contents, const OffscreenOptions& options) {
  Validator v;
  v.require(!contents.empty(), "contents is empty, violated constraint: at least one scene");
  v.in_range("width_px", options.width_px, 16, 8192, " px");
  v.in_range("height_px", options.height_px, 16, 8192, " px");
  for (const auto& c : contents) v.merge(validate(c));
  v.throw_if_any();
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    throw std::runtime_error("render_offscreen_sequence: no X display (DISPLAY unset); run under xvfb-run -a");
  }
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);  // as render_offscreen: deterministic edges
  window->SetSize(options.width_px, options.height_px);
  window->AddRenderer(renderer);
  Scene scene(renderer);
  for (const auto& c : contents) {
    scene.set_content(c);
    scene.apply_view(options.view);  // each step, so the last camera is a fresh Scene's
    window->Render();                // every step executes its pipelines, as a paint would
  }
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* data = grab->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  if (data->GetNumberOfScalarComponents() != 3) throw std::runtime_error("render_offscreen_sequence: not an RGB read-back");
  Image img{dims[0], dims[1], std::vector<std::uint8_t>(static_cast<std::size_t>(3 * dims[0] * dims[1]))};
  const auto* src = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  const std::size_t row = 3 * static_cast<std::size_t>(img.width);
  for (int y = 0; y < img.height; ++y) {  // VTK is bottom-up, Image top-down (RGB: rows copy whole)
    std::copy_n(src + static_cast<std::size_t>(y) * row, row,
                img.rgb.data() + static_cast<std::size_t>(img.height - 1 - y) * row);
  }
  return img;
}

}  // namespace telltale::viz
