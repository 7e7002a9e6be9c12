// SPDX-License-Identifier: GPL-3.0-or-later
// Shared by the GUI tests: where the 3-D view's overlays (texts, scalar bars) are drawn, as
// boxes in the renderer's pixels, to check that none covers another.
#pragma once
#include <vtkCoordinate.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>

#include <ostream>

namespace telltale::app::test {

// A box in the renderer's pixels, y up (VTK's display coordinates).
struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};
inline std::ostream& operator<<(std::ostream& os, const Box& b) {
  return os << "[" << b.x0 << ", " << b.x1 << "] x [" << b.y0 << ", " << b.y1 << "] px";
}
inline Box text_box(vtkTextActor* text, vtkRenderer* renderer) {
  double box[4];  // x0, x1, y0, y1 about the anchor, justification included
  text->GetBoundingBox(renderer, box);
  const double* anchor = text->GetPositionCoordinate()->GetComputedDoubleDisplayValue(renderer);
  return {anchor[0] + box[0], anchor[1] + box[2], anchor[0] + box[1], anchor[1] + box[3]};
}

/// A scalar bar's frame and the title drawn above it, within three 8 px margins
/// (viz/bar_layout.cpp).
inline Box bar_box(vtkScalarBarActor* bar, vtkRenderer* renderer) {
  const double* at = bar->GetPosition();  // the bar's frame, normalised viewport
  const double w = renderer->GetSize()[0], h = renderer->GetSize()[1];
  return {at[0] * w, at[1] * h, (at[0] + bar->GetWidth()) * w, (at[1] + bar->GetHeight()) * h + 24.0};
}

}  // namespace telltale::app::test
