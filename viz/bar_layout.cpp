// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/detail/bar_layout.h"

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>

namespace telltale::viz::detail {

namespace {

constexpr double kTextPad_px = 6.0;  // VTK's own padding round a bar's title and labels

// Width [px] of `text` drawn with `p` (0 when it cannot be measured).
double text_width_px(vtkTextProperty* p, const char* text, int dpi) {
  if (text == nullptr || *text == '\0') return 0.0;
  int box[4] = {0, 0, 0, 0};
  if (!vtkTextRenderer::GetInstance()->GetBoundingBox(p, vtkStdString(text), box, dpi)) return 0.0;
  return static_cast<double>(box[1] - box[0] + 1);
}

}  // namespace

void style_scalar_bar(vtkScalarBarActor* bar) {
  bar->SetNumberOfLabels(5);
  bar->SetOrientationToVertical();
  bar->SetLabelFormat("%-#6.3g");
  for (vtkTextProperty* t : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    t->SetColor(0.1, 0.1, 0.1);
    t->ShadowOff();
    t->ItalicOff();
    t->SetFontFamilyToArial();
  }
  bar->GetTitleTextProperty()->BoldOn();
  bar->UnconstrainedFontSizeOn();
  bar->GetTitleTextProperty()->SetFontSize(14);
  bar->GetLabelTextProperty()->SetFontSize(12);
  // Until the first layout (before a render): the right-hand frame of old.
  bar->SetPosition(0.76, 0.2);
  bar->SetWidth(0.22);
  bar->SetHeight(0.74);
  bar->SetBarRatio(0.25);
}

double layout_scalar_bar(vtkScalarBarActor* bar, vtkRenderer* renderer, BarSide side, double bottom_px,
                         double top_px) {
  const int* size = renderer->GetSize();
  const double w = size[0], h = size[1];
  if (!(w > 1.0 && h > 1.0)) return 0.0;
  const bool small = size[1] < kSmallView_px;
  bar->GetTitleTextProperty()->SetFontSize(small ? 12 : 14);
  bar->GetLabelTextProperty()->SetFontSize(small ? 10 : 12);
  bar->SetNumberOfLabels(small ? 3 : 5);
  const int dpi = renderer->GetRenderWindow() != nullptr ? renderer->GetRenderWindow()->GetDPI() : 72;
  const double title = text_width_px(bar->GetTitleTextProperty(), bar->GetTitle(), dpi);
  const double label = text_width_px(bar->GetLabelTextProperty(), "-0.000", dpi);
  const double thickness = small ? 12.0 : 16.0;  // the colour strip
  const double width =
      std::min(std::max(title, thickness + label + kTextPad_px) + 2.0 * kTextPad_px, 0.45 * w);
  const double x = side == BarSide::kRight ? w - width - kBarMargin_px : kBarMargin_px;
  // VTK draws the title from about a margin above the frame's top: three margins keep it whole.
  const double top = std::min(top_px, h) - 3.0 * kBarMargin_px;
  const double height = std::max(top - bottom_px, 0.25 * h);
  bar->SetPosition(x / w, std::max(0.0, std::min(bottom_px, top - height)) / h);
  bar->SetWidth(width / w);
  bar->SetHeight(height / h);
  bar->SetBarRatio(thickness / width);
  return width;
}

std::array<double, 13> camera_state(vtkRenderer* renderer) {
  vtkCamera* c = renderer->GetActiveCamera();
  std::array<double, 13> s{};
  c->GetPosition(s.data());
  c->GetFocalPoint(s.data() + 3);
  c->GetViewUp(s.data() + 6);
  s[9] = c->GetViewAngle();
  s[10] = c->GetWindowCenter()[0];
  s[11] = c->GetWindowCenter()[1];
  s[12] = c->GetParallelScale();
  return s;
}

}  // namespace telltale::viz::detail
