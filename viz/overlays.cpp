// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/overlays.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Geometry>  // cross()

#include "viz/detail/flow_layer.h"
#include "viz/detail/overlays_vtk.h"
#include "viz/detail/sail_mesh.h"
#include "viz/legend_text.h"
#include "viz/overlays_from_snapshot.h"
#include "viz/section.h"

namespace telltale::viz {

namespace {

constexpr double kGhostOpacity = 0.25;  // the mould reads as a ghost; the flying sail stays in front
constexpr double kPlaneOpacity = 0.18;  // the section plane: faint, the cut curve carries the information
// The legend's top left corner, in pixels from the view's top left: under the one line of
// the field's definition (viz/scene.cpp, 13 pt at the top left).
constexpr int kLegendLeft_px = 8;
constexpr int kLegendTop_px = 30;

using detail::arrow_matrix;
using detail::LineLayer;
using detail::offset_in_plane;

}  // namespace

struct Overlays::Impl {
  vtkRenderer* renderer;
  OverlayContent content;
  OverlayVisibility vis;
  double fraction = 0.5;
  std::vector<vtkSmartPointer<vtkActor>> ghosts;
  LineLayer windward{1.0, 1.0, 1.0, 1.5f};
  LineLayer leeward{0.05, 0.05, 0.05, 1.5f};
  LineLayer cords{0.0, 0.0, 0.0, 1.5f};
  LineLayer cuts{0.75, 0.0, 0.55, 4.0f};  // magenta: apart from every colour map in use
  // Violet and pink: apart from the white and black streamlines, the magenta section and
  // every colour of the ΔCp map they are drawn over.
  LineLayer transition{0.5, 0.0, 1.0, 4.0f};
  LineLayer separation{1.0, 0.45, 0.75, 5.0f};
  // The mast: a dark tube in the picture's depth, forward of the luff by its radius (a line
  // on the luff was lost among the luff's panel edges and the camber map's dark purple, and
  // one drawn over it hid the luff), and its forward face as a thin near-black line drawn over
  // the picture by a renderer on layer 1 that shares the main camera (as the axis triad's
  // corner does, viz/scene.cpp): the genoa hides the mast in most views.
  LineLayer mast{0.0, 0.0, 0.0, 2.0f};
  vtkNew<vtkTubeFilter> mast_tube;
  vtkNew<vtkPolyDataMapper> mast_tube_mapper;
  vtkNew<vtkActor> mast_tube_actor;
  vtkNew<vtkRenderer> through_renderer;

  // Adds the layer-1 renderer to the main renderer's window once there is one (outside a
  // render: one added while the window renders is refused for that frame).
  void attach_through() {
    vtkRenderWindow* window = renderer->GetRenderWindow();
    if (window == nullptr || window->HasRenderer(through_renderer)) return;
    window->SetNumberOfLayers(std::max(2, window->GetNumberOfLayers()));
    window->AddRenderer(through_renderer);
  }
  vtkNew<vtkActor> wind_arrow;
  vtkNew<vtkActor> plane;
  vtkNew<vtkPolyDataMapper> plane_mapper;
  vtkNew<vtkScalarBarActor> cord_bar;
  vtkSmartPointer<vtkLookupTable> cord_lut;
  vtkNew<vtkArrowSource> arrow_source;
  vtkNew<vtkSphereSource> sphere_source;
  std::vector<vtkSmartPointer<vtkActor>> arrows, balls;
  vtkNew<vtkTextActor> legend;
  vtkNew<vtkCallbackCommand> legend_placer;
  unsigned long legend_observer = 0;
  int top_inset_px = 0;  ///< Overlays::set_top_inset_px
  std::vector<SectionDrawing> sections;
  detail::FlowLayer flow;

  // Before every render: the legend's top left corner at a fixed distance from the view's
  // top left, whatever the view's height.
  void place_legend() {
    const int* size = renderer->GetSize();
    legend->SetDisplayPosition(kLegendLeft_px, std::max(0, size[1] - kLegendTop_px - top_inset_px));
  }

  explicit Impl(vtkRenderer* r) : renderer(r) {
    plane->SetMapper(plane_mapper);
    plane->GetProperty()->SetColor(0.75, 0.0, 0.55);
    plane->GetProperty()->SetOpacity(kPlaneOpacity);
    plane->GetProperty()->SetAmbient(0.6);
    plane->PickableOff();
    arrow_source->SetTipResolution(24);
    arrow_source->SetShaftResolution(24);
    sphere_source->SetThetaResolution(24);
    sphere_source->SetPhiResolution(16);
    detail::style_lower_left_bar(cord_bar, "Cord tension [N]\n0-98 %", "%-#6.3g", 0.52);
    detail::style_overlay_text(legend->GetTextProperty());
    legend->GetTextProperty()->SetVerticalJustificationToTop();
    legend_placer->SetClientData(this);
    legend_placer->SetCallback(
        [](vtkObject*, unsigned long, void* self, void*) { static_cast<Impl*>(self)->place_legend(); });
    legend_observer = renderer->AddObserver(vtkCommand::StartEvent, legend_placer);
    through_renderer->SetLayer(1);
    through_renderer->InteractiveOff();
    through_renderer->SetActiveCamera(renderer->GetActiveCamera());
    through_renderer->AddActor(mast.actor);
    mast_tube->SetNumberOfSides(16);
    mast_tube->CappingOn();
    mast_tube_mapper->SetInputConnection(mast_tube->GetOutputPort());
    mast_tube_mapper->ScalarVisibilityOff();
    mast_tube_actor->SetMapper(mast_tube_mapper);
    mast_tube_actor->GetProperty()->SetColor(0.22, 0.24, 0.28);  // dark grey: no hue of the colour maps
    mast_tube_actor->GetProperty()->SetSpecular(0.4);
    mast_tube_actor->PickableOff();
    legend->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 1.0);  // readable over a sail
    legend->GetTextProperty()->SetBackgroundOpacity(0.6);
    vtkNew<vtkPolyDataMapper> wind_mapper;
    wind_mapper->SetInputConnection(arrow_source->GetOutputPort());
    wind_arrow->SetMapper(wind_mapper);
    wind_arrow->GetProperty()->SetColor(0.1, 0.35, 0.9);  // blue: the wind; red arrows are forces
    wind_arrow->PickableOff();
    for (vtkActor* a :
         {windward.actor.Get(), leeward.actor.Get(), cords.actor.Get(), cuts.actor.Get(), plane.Get(),
          transition.actor.Get(), separation.actor.Get(), wind_arrow.Get(), mast_tube_actor.Get()})
      renderer->AddActor(a);
    renderer->AddActor2D(cord_bar);
    renderer->AddActor2D(legend);
    flow.add_to(renderer);
  }

  ~Impl() {
    renderer->RemoveObserver(legend_observer);
    if (vtkRenderWindow* w = renderer->GetRenderWindow()) w->RemoveRenderer(through_renderer);
    for (auto& a : ghosts) renderer->RemoveActor(a);
    for (auto& a : arrows) renderer->RemoveActor(a);
    for (auto& a : balls) renderer->RemoveActor(a);
    for (vtkActor* a :
         {windward.actor.Get(), leeward.actor.Get(), cords.actor.Get(), cuts.actor.Get(), plane.Get(),
          transition.actor.Get(), separation.actor.Get(), wind_arrow.Get(), mast_tube_actor.Get()})
      renderer->RemoveActor(a);
    renderer->RemoveActor2D(cord_bar);
    renderer->RemoveActor2D(legend);
    flow.remove_from(renderer);
  }

  // Keeps `actors` at `count` entries (reusing the existing ones), each added to the renderer.
  void resize_actors(std::vector<vtkSmartPointer<vtkActor>>& actors, std::size_t count) {
    while (actors.size() > count) {
      renderer->RemoveActor(actors.back());
      actors.pop_back();
    }
    while (actors.size() < count) {
      actors.push_back(vtkSmartPointer<vtkActor>::New());
      actors.back()->SetMapper(vtkSmartPointer<vtkPolyDataMapper>::New());
      actors.back()->PickableOff();
      renderer->AddActor(actors.back());
    }
  }

  // The moulds do not move during a run: a ghost's polydata (and its upload to the GL)
  // is made again only when its grid changed.
  std::vector<StructuredGrid> ghost_grids;

  void update_ghosts() {
    resize_actors(ghosts, content.ghosts.size());
    ghost_grids.resize(ghosts.size());
    for (std::size_t k = 0; k < ghosts.size(); ++k) {
      const StructuredGrid& g = content.ghosts[k].grid;
      auto* mapper = static_cast<vtkPolyDataMapper*>(ghosts[k]->GetMapper());
      if (mapper->GetInput() != nullptr && ghost_grids[k].ni == g.ni && ghost_grids[k].nj == g.nj &&
          ghost_grids[k].points_gff_m == g.points_gff_m)
        continue;
      ghost_grids[k] = g;
      mapper->SetInputData(detail::make_surface_polydata(content.ghosts[k]));
      mapper->ScalarVisibilityOff();
      auto* p = ghosts[k]->GetProperty();
      p->SetColor(0.9, 0.9, 0.95);  // pale: reads as a ghost against the sky, the water and the sails
      p->SetOpacity(kGhostOpacity);
      p->EdgeVisibilityOn();  // the mould's panel lines show the shape the sail moved from
      p->SetEdgeColor(0.2, 0.2, 0.3);
    }
  }

  void update_cords() {
    cords.set(content.cords);
    const ScalarRange range = content.cord_range.value_or(ScalarRange{0.0, 1.0});
    cord_lut =
        detail::make_lookup_table(ColourMap::kViridis, {range.min, std::max(range.max, range.min + 1e-9)});
    cords.mapper->SetLookupTable(cord_lut);
    cords.mapper->UseLookupTableScalarRangeOn();
    cords.mapper->SetScalarVisibility(content.cords.values.empty() ? 0 : 1);
    cord_bar->SetLookupTable(cord_lut);
  }

  void update_forces() {
    resize_actors(arrows, content.forces.size());
    resize_actors(balls, content.forces.size());
    sphere_source->SetRadius(content.marker_radius_m);
    for (std::size_t k = 0; k < content.forces.size(); ++k) {
      const ForceArrow& f = content.forces[k];
      static_cast<vtkPolyDataMapper*>(arrows[k]->GetMapper())
          ->SetInputConnection(arrow_source->GetOutputPort());
      vtkNew<vtkMatrix4x4> m;
      arrow_matrix(m, f.centre_of_effort_gff_m, f.force_gff_N,
                   std::max(1e-6, f.force_gff_N.norm() * content.force_scale_m_per_N));
      arrows[k]->SetUserMatrix(m);
      arrows[k]->GetProperty()->SetColor(0.8, 0.1, 0.1);
      static_cast<vtkPolyDataMapper*>(balls[k]->GetMapper())
          ->SetInputConnection(sphere_source->GetOutputPort());
      balls[k]->SetPosition(f.centre_of_effort_gff_m.x(), f.centre_of_effort_gff_m.y(),
                            f.centre_of_effort_gff_m.z());
      balls[k]->GetProperty()->SetColor(1.0, 0.85, 0.0);
    }
  }

  void update_wind() {
    if (!content.wind) return;
    const WindArrow& w = *content.wind;
    const Vec3 dir = w.velocity_gff_mps.normalized();
    vtkNew<vtkMatrix4x4> m;
    arrow_matrix(m, w.masthead_gff_m - w.length_m * dir, dir, w.length_m);  // the tip at the masthead
    wind_arrow->SetUserMatrix(m);
  }

  void update_sections() {
    sections.clear();
    PolylineSet curves;
    vtkNew<vtkPoints> corners;
    vtkNew<vtkCellArray> quads;
    for (const SectionGrid& g : content.section_grids) {
      SectionDrawing s = section_drawing(g.grid, fraction);
      if (s.curve_gff_m.size() < 2) continue;
      // On both faces, off the surface (the cut lies on the panels: drawn on them it
      // would flicker in and out of the depth buffer).
      const double d = std::max(0.01, 0.003 * luff_length_m(g.grid));
      for (double side : {d, -d}) curves.add(offset_in_plane(s.curve_gff_m, s.plane_normal, side));
      const vtkIdType first = corners->GetNumberOfPoints();
      for (const Vec3& p : s.plane_corners) corners->InsertNextPoint(p.data());
      const vtkIdType ids[4] = {first, first + 1, first + 2, first + 3};
      quads->InsertNextCell(4, ids);
      sections.push_back(std::move(s));
    }
    cuts.set(curves);
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(corners);
    poly->SetPolys(quads);
    plane_mapper->SetInputData(poly);
  }

  void update_legend() {
    const std::string text = legend_text();
    legend->SetInput(text.c_str());
    legend->SetVisibility(text.empty() ? 0 : 1);
  }

  std::string legend_text() const {
    return viz::legend_text(content, vis, vis.section && !sections.empty() ? fraction : -1.0);
  }

  // The tube round the line moved forward (-X, the bow) by its radius, and the line over the
  // picture along the tube's forward face: two radii clear of the luff, which stays visible.
  void update_mast() {
    PolylineSet axis = content.mast, face = content.mast;
    const double r = content.mast_tube_radius_m;
    for (Vec3& p : axis.points_gff_m) p.x() -= r;
    for (Vec3& p : face.points_gff_m) p.x() -= 2.0 * r;
    mast.set(face);
    mast_tube->SetInputData(detail::lines_polydata(axis));
    mast_tube->SetRadius(std::max(r, 1e-6));
  }

  void apply_visibility() {
    for (auto& a : ghosts) a->SetVisibility(vis.ghost ? 1 : 0);
    windward.actor->SetVisibility(vis.streamlines ? 1 : 0);
    leeward.actor->SetVisibility(vis.streamlines ? 1 : 0);
    transition.actor->SetVisibility(vis.streamlines ? 1 : 0);  // with the streamlines they follow
    separation.actor->SetVisibility(vis.streamlines ? 1 : 0);
    cords.actor->SetVisibility(vis.cords ? 1 : 0);
    cord_bar->SetVisibility(vis.cords && !content.cords.empty() ? 1 : 0);
    for (auto& a : arrows) a->SetVisibility(vis.forces ? 1 : 0);
    for (auto& a : balls) a->SetVisibility(vis.forces ? 1 : 0);
    cuts.actor->SetVisibility(vis.section ? 1 : 0);
    mast.actor->SetVisibility(vis.mast ? 1 : 0);
    mast_tube_actor->SetVisibility(vis.mast && content.mast_tube_radius_m > 0.0 ? 1 : 0);

    wind_arrow->SetVisibility(vis.wind && content.wind ? 1 : 0);
    plane->SetVisibility(vis.section ? 1 : 0);
    flow.set_visible(vis.flow, content);
    // The flow's scale takes the lower left when both are on (the cord bar goes there too).
    if (vis.flow && (!content.flow_lines.empty() || content.flow_slice)) cord_bar->SetVisibility(0);
    update_legend();
  }
};

Overlays::Overlays(vtkRenderer* renderer) : impl_(std::make_unique<Impl>(renderer)) {
  impl_->apply_visibility();
}
Overlays::~Overlays() = default;

void Overlays::set_content(const OverlayContent& content) {
  validate(content).throw_if_any();
  impl_->content = content;
  impl_->update_ghosts();
  impl_->windward.set(content.streamlines_windward);
  impl_->leeward.set(content.streamlines_leeward);
  impl_->transition.set(content.transition_lines);
  impl_->separation.set(content.separation_lines);
  impl_->update_mast();
  impl_->through_renderer->SetActiveCamera(impl_->renderer->GetActiveCamera());
  impl_->attach_through();
  impl_->update_wind();
  impl_->update_cords();
  impl_->update_forces();
  impl_->update_sections();
  impl_->flow.set(content);
  impl_->apply_visibility();
}

const OverlayContent& Overlays::content() const {
  return impl_->content;
}
void Overlays::clear() {
  set_content(OverlayContent{});
}

void Overlays::set_visibility(const OverlayVisibility& v) {
  impl_->vis = v;
  impl_->apply_visibility();
}
OverlayVisibility Overlays::visibility() const {
  return impl_->vis;
}

void Overlays::set_section_fraction(double fraction) {
  impl_->fraction = std::clamp(fraction, 0.0, 1.0);
  impl_->update_sections();
  impl_->apply_visibility();
}
double Overlays::section_fraction() const {
  return impl_->fraction;
}
std::string Overlays::legend_text() const {
  return impl_->legend_text();
}
vtkTextActor* Overlays::legend_actor() const {
  return impl_->legend;
}
double Overlays::legend_bottom_px() const {
  vtkTextActor* legend = impl_->legend;
  if (legend->GetVisibility() == 0 || impl_->renderer->GetSize()[1] <= 0) return 0.0;
  double box[4];  // x0, x1, y0, y1 about the anchor
  legend->GetBoundingBox(impl_->renderer, box);
  // its top sits kLegendTop_px below the view's top band
  return impl_->top_inset_px + kLegendTop_px + (box[3] - box[2]) + 4.0;
}
std::vector<Vec3> Overlays::fit_points_gff_m() const {
  const OverlayContent& c = impl_->content;
  const OverlayVisibility& v = impl_->vis;
  std::vector<Vec3> out;
  if (v.forces)
    for (const ForceArrow& f : c.forces)
      out.push_back(f.centre_of_effort_gff_m + c.force_scale_m_per_N * f.force_gff_N);
  if (v.wind && c.wind && c.wind->velocity_gff_mps.norm() > 0.0)  // the tip at the masthead (update_wind)
    out.push_back(c.wind->masthead_gff_m - c.wind->length_m * c.wind->velocity_gff_mps.normalized());
  if (v.ghost)
    for (const SurfaceLayer& g : c.ghosts)
      out.insert(out.end(), g.grid.points_gff_m.begin(), g.grid.points_gff_m.end());
  return out;
}
void Overlays::set_top_inset_px(double px) {
  impl_->top_inset_px = static_cast<int>(std::ceil(std::max(0.0, px)));
}
OverlayExtent Overlays::extent() const {
  return {legend_right_px(), legend_bottom_px(), fit_points_gff_m()};
}
double Overlays::legend_right_px() const {
  vtkTextActor* legend = impl_->legend;
  if (legend->GetVisibility() == 0 || impl_->renderer->GetSize()[1] <= 0) return 0.0;
  double box[4];  // x0, x1, y0, y1 about the anchor
  legend->GetBoundingBox(impl_->renderer, box);
  return kLegendLeft_px + (box[1] - box[0]) + 4.0;
}

}  // namespace telltale::viz
