// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/detail/scene_fit.h"

#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>

#include <cmath>

#include "viz/detail/bar_layout.h"

namespace telltale::viz::detail {

Bounds content_bounds(const SceneContent& content) {
  Bounds b;
  bool any = false;
  const auto add = [&](const std::vector<Vec3>& points) {
    for (const Vec3& p : points) {
      b.min_gff_m = any ? b.min_gff_m.cwiseMin(p) : p;
      b.max_gff_m = any ? b.max_gff_m.cwiseMax(p) : p;
      any = true;
    }
  };
  for (const auto& s : content.sails) add(s.grid.points_gff_m);
  for (const auto& body : content.bodies) add(body.vertices_gff_m);
  if (!any) b.max_gff_m = Vec3::Ones();
  return b;
}

std::array<double, 6> vtk_box(const Bounds& b) {
  return {b.min_gff_m.x(), b.max_gff_m.x(), b.min_gff_m.y(),
          b.max_gff_m.y(), b.min_gff_m.z(), b.max_gff_m.z()};
}

std::vector<Vec3> fit_points(const SceneContent& content, const std::vector<Vec3>& more,
                             const std::array<double, 6>& box) {
  std::vector<Vec3> points;
  for (const auto& s : content.sails)
    points.insert(points.end(), s.grid.points_gff_m.begin(), s.grid.points_gff_m.end());
  for (const auto& body : content.bodies)
    points.insert(points.end(), body.vertices_gff_m.begin(), body.vertices_gff_m.end());
  if (!points.empty()) points.insert(points.end(), more.begin(), more.end());
  if (points.empty())
    for (int k = 0; k < 8; ++k)
      points.emplace_back(box[k & 1], box[2 + ((k >> 1) & 1)], box[4 + ((k >> 2) & 1)]);
  return points;
}

std::vector<PixelBox> drawn_over_boxes(vtkRenderer* renderer, const DrawnOver& over) {
  const int* size = renderer->GetSize();
  const double w = size[0], h = size[1];
  std::vector<PixelBox> out;
  for (vtkScalarBarActor* bar : over.bars)
    if (bar->GetVisibility() != 0) out.push_back(bar_box(bar, renderer));
  out.push_back({0.0, h - over.legend_px[1], over.legend_px[0], h});
  if (over.definition != nullptr && over.definition->GetVisibility() != 0)
    out.push_back(text_box(over.definition, renderer));
  if (over.triad_side_px > 0.0) out.push_back({w - over.triad_side_px, 0.0, w, over.triad_side_px});
  if (over.top_inset_px > 0.0) out.push_back({0.0, h - over.top_inset_px, w, h});  // the GUI's banner
  return out;
}

void FitRecord::remember(vtkRenderer* renderer, Kind k, ViewPreset p, const FitLayout& now) {
  kind = k;
  preset = p;
  camera = camera_state(renderer);
  const int* s = renderer->GetSize();
  size = {s[0], s[1]};
  layout = now;
}

bool FitRecord::wants_refit(vtkRenderer* renderer, const FitLayout& now) const {
  if (kind == Kind::kNone || camera_state(renderer) != camera) return false;
  const int* s = renderer->GetSize();
  const bool same = s[0] == size[0] && s[1] == size[1] &&
                    std::abs(now.reserve_px - layout.reserve_px) < 1.0 &&
                    std::abs(now.legend_px[0] - layout.legend_px[0]) < kBarMargin_px &&
                    std::abs(now.legend_px[1] - layout.legend_px[1]) < 1.0 &&
                    std::abs(now.top_inset_px - layout.top_inset_px) < 1.0;
  return !same;
}

}  // namespace telltale::viz::detail
