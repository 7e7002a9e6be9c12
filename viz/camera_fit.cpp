// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/detail/camera_fit.h"

#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/constants.h"
#include "viz/detail/bar_layout.h"

namespace telltale::viz::detail {

namespace {

using Point = std::array<double, 2>;

double cross(const Point& o, const Point& a, const Point& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Andrew's monotone chain: the hull counter-clockwise, without repeated points.
std::vector<Point> convex_hull(std::vector<Point> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Point> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Liang-Barsky: does the segment a-b enter the box?
bool segment_meets_box(const Point& a, const Point& b, const PixelBox& r) {
  double t0 = 0.0, t1 = 1.0;
  const double d[2] = {b[0] - a[0], b[1] - a[1]};
  const double lo[2] = {r.x0, r.y0}, hi[2] = {r.x1, r.y1};
  for (int axis = 0; axis < 2; ++axis) {
    for (const double side : {-1.0, 1.0}) {
      const double p = side * d[axis];
      const double q = side < 0 ? a[axis] - lo[axis] : hi[axis] - a[axis];
      if (p == 0.0) {
        if (q < 0.0) return false;
        continue;
      }
      const double t = q / p;
      if (p < 0.0)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
  }
  return true;
}

// Does the convex polygon (counter-clockwise) meet the box: an edge enters it, or the box
// lies inside the polygon.
bool polygon_meets_box(const std::vector<Point>& poly, const PixelBox& r) {
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i)
    if (segment_meets_box(poly[i], poly[(i + 1) % n], r)) return true;
  if (n < 3) return false;
  const Point c{0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1)};
  for (size_t i = 0; i < n; ++i)
    if (cross(poly[i], poly[(i + 1) % n], c) < 0.0) return false;
  return true;
}

struct Placement {
  bool found = false;
  double shift_x = 0.0, shift_y = 0.0;
};

// At `scale`: the shift (on a grid of the shifts that keep the outline inside the view)
// nearest the view's centre at which the outline misses every box.
Placement place(const std::vector<Point>& hull, double scale, double w, double h,
                const std::vector<PixelBox>& boxes, double margin) {
  double bx0 = std::numeric_limits<double>::max(), bx1 = -bx0, by0 = bx0, by1 = -bx0;
  for (const Point& p : hull) {
    bx0 = std::min(bx0, scale * p[0]);
    bx1 = std::max(bx1, scale * p[0]);
    by0 = std::min(by0, scale * p[1]);
    by1 = std::max(by1, scale * p[1]);
  }
  // Shifts keeping the outline inside [margin, size - margin], from the view's centre.
  const double sx0 = margin - 0.5 * w - bx0, sx1 = 0.5 * w - margin - bx1;
  const double sy0 = margin - 0.5 * h - by0, sy1 = 0.5 * h - margin - by1;
  if (sx0 > sx1 || sy0 > sy1) return {};
  constexpr int kSteps = 40;  // a 40 x 40 grid of shifts: about 1/40 of the free room apart
  Placement best;
  double best_d = std::numeric_limits<double>::max();
  std::vector<Point> moved(hull.size());
  for (int i = 0; i <= kSteps; ++i) {
    const double sx = sx0 + (sx1 - sx0) * i / kSteps;
    for (int j = 0; j <= kSteps; ++j) {
      const double sy = sy0 + (sy1 - sy0) * j / kSteps;
      // The outline's box centre from the view's centre: the distance to prefer.
      const double cx = sx + 0.5 * (bx0 + bx1), cy = sy + 0.5 * (by0 + by1);
      const double d = cx * cx + cy * cy;
      if (d >= best_d) continue;
      for (size_t k = 0; k < hull.size(); ++k)
        moved[k] = {0.5 * w + scale * hull[k][0] + sx, 0.5 * h + scale * hull[k][1] + sy};
      if (std::any_of(boxes.begin(), boxes.end(),
                      [&](const PixelBox& b) { return polygon_meets_box(moved, b); }))
        continue;
      best = {true, sx, sy};
      best_d = d;
    }
  }
  return best;
}

}  // namespace

ViewFit fit_clear_of(const std::vector<std::array<double, 2>>& points_px, double width_px, double height_px,
                     const std::vector<PixelBox>& keep_clear, double margin_px, double gap_px) {
  const std::vector<Point> hull = convex_hull(points_px);
  if (hull.empty() || !(width_px > 2.0 * margin_px) || !(height_px > 2.0 * margin_px)) return {};
  double bx0 = hull[0][0], bx1 = bx0, by0 = hull[0][1], by1 = by0;
  for (const Point& p : hull) {
    bx0 = std::min(bx0, p[0]);
    bx1 = std::max(bx1, p[0]);
    by0 = std::min(by0, p[1]);
    by1 = std::max(by1, p[1]);
  }
  const double span_x = std::max(bx1 - bx0, 1e-9), span_y = std::max(by1 - by0, 1e-9);
  // The largest scale: the outline's box fills the view less its margins.
  const double s_view =
      std::min((width_px - 2.0 * margin_px) / span_x, (height_px - 2.0 * margin_px) / span_y);
  std::vector<PixelBox> boxes;
  for (const PixelBox& b : keep_clear)
    if (b.x1 > b.x0 && b.y1 > b.y0)
      boxes.push_back({b.x0 - gap_px, b.y0 - gap_px, b.x1 + gap_px, b.y1 + gap_px});
  if (const Placement p = place(hull, s_view, width_px, height_px, boxes, margin_px); p.found)
    return {s_view, p.shift_x, p.shift_y};
  // Bisection between a scale that fits (found by halving) and one that does not; 14 halvings
  // give the scale to 1e-4 of the view's fit (under a pixel).
  double lo = s_view, hi = s_view;
  Placement at_lo;
  for (int k = 0; k < 12 && !at_lo.found; ++k) {
    hi = lo;
    lo *= 0.5;
    at_lo = place(hull, lo, width_px, height_px, boxes, margin_px);
  }
  if (!at_lo.found) {  // nothing clears the boxes: fit the view, centred
    return {s_view, -0.5 * s_view * (bx0 + bx1), -0.5 * s_view * (by0 + by1)};
  }
  for (int k = 0; k < 14; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (const Placement p = place(hull, mid, width_px, height_px, boxes, margin_px); p.found) {
      lo = mid;
      at_lo = p;
    } else {
      hi = mid;
    }
  }
  return {lo, at_lo.shift_x, at_lo.shift_y};
}

PixelBox bar_box(vtkScalarBarActor* bar, vtkRenderer* renderer) {
  const int* size = renderer->GetSize();
  const double* at = bar->GetPosition();  // normalised viewport, as layout_scalar_bar sets it
  return {at[0] * size[0], at[1] * size[1], (at[0] + bar->GetWidth()) * size[0],
          (at[1] + bar->GetHeight()) * size[1] + 3.0 * kBarMargin_px};
}

PixelBox text_box(vtkTextActor* text, vtkRenderer* renderer) {
  double box[4];  // x0, x1, y0, y1 about the anchor, justification included
  text->GetBoundingBox(renderer, box);
  const double* anchor = text->GetPositionCoordinate()->GetComputedDoubleDisplayValue(renderer);
  return {anchor[0] + box[0], anchor[1] + box[2], anchor[0] + box[1], anchor[1] + box[3]};
}

void fit_camera_clear_of(vtkRenderer* renderer, const std::vector<Vec3>& points_gff_m,
                         const std::vector<PixelBox>& keep_clear) {
  vtkCamera* cam = renderer->GetActiveCamera();
  cam->SetWindowCenter(0.0, 0.0);
  const int* size = renderer->GetSize();
  const double w = size[0], h = size[1];
  if (!(w > 1.0 && h > 1.0) || points_gff_m.empty()) return;
  std::vector<std::array<double, 2>> px;
  px.reserve(points_gff_m.size());
  for (const Vec3& p : points_gff_m) {
    renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    renderer->WorldToView();
    const double* v = renderer->GetViewPoint();  // [-1, 1] across the viewport
    px.push_back({0.5 * w * v[0], 0.5 * h * v[1]});
  }
  // A 5 % margin of the smaller side round the view's edge (the box fit before filled 90 %).
  const ViewFit fit = fit_clear_of(px, w, h, keep_clear, 0.05 * std::min(w, h), kBarMargin_px);
  if (cam->GetParallelProjection() != 0) {
    cam->SetParallelScale(cam->GetParallelScale() / fit.scale);
  } else {  // view coordinates scale with 1 / tan(half the view angle)
    const double half = 0.5 * cam->GetViewAngle() * constants::kDegToRad;
    cam->SetViewAngle(2.0 * std::atan(std::tan(half) / fit.scale) / constants::kDegToRad);
  }
  // vtkCamera moves the picture by -centre, in the view's [-1, 1] units.
  cam->SetWindowCenter(-2.0 * fit.shift_x_px / w, -2.0 * fit.shift_y_px / h);
}

}  // namespace telltale::viz::detail
