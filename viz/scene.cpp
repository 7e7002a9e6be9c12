// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/scene.h"

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "viz/colour_range.h"
#include "viz/detail/bar_layout.h"
#include "viz/detail/body_mesh.h"
#include "viz/detail/camera_fit.h"
#include "viz/detail/sail_mesh.h"
#include "viz/detail/scene_fit.h"

namespace telltale::viz {

namespace {

constexpr double kSailGrey[3] = {0.92, 0.92, 0.88};  // undyed sailcloth when there is no scalar
constexpr double kWaterBlue[3] = {0.10, 0.38, 0.72};
constexpr std::array<double, 3> kSeparationLineColour{0.1, 0.75, 0.2};  // green: off the cool-warm scale
constexpr double kBodyClipPercent = 2.0;  // the bodies' colour range: 2-98 % of their panels' values
constexpr double kWaterOpacity = 0.45;    // translucent: the foot gap above Z = 0 stays readable
constexpr double kWakeOpacity = 0.3;      // faded: the sails behind and under a wake stay readable
constexpr double kTriadViewport = 0.16;   // the axis triad's corner: this fraction of the view's height
constexpr double kDefinitionTop = 0.985;  // the field's definition's top, normalised viewport

// A font with Greek capitals and the minus sign for the ΔCp definition (Debian's
// fonts-dejavu-core). VTK's embedded Arial has neither: without the file the text is ASCII.
constexpr const char* kUnicodeFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

bool unicode_font_available() {
  static const bool available = std::ifstream(kUnicodeFont).good();
  return available;
}

// `text` for a text property: as it is with the Unicode font, else Δ and − spelt in ASCII.
std::string drawable_text(std::string text, vtkTextProperty* p) {
  if (unicode_font_available()) {
    p->SetFontFamily(VTK_FONT_FILE);
    p->SetFontFile(kUnicodeFont);
    return text;
  }
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"\u0394", "Delta "}, {"\u2212", "-"}}) {
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  }
  return text;
}

// Colours an actor by its mapper's scalars through `lut`, or plain sailcloth grey without
// one. Returns whether it is coloured.
bool colour_by(vtkPolyDataMapper* mapper, vtkActor* actor, vtkLookupTable* lut, bool has_scalar) {
  if (!has_scalar || lut == nullptr) {
    mapper->ScalarVisibilityOff();
    actor->GetProperty()->SetColor(kSailGrey[0], kSailGrey[1], kSailGrey[2]);
    return false;
  }
  mapper->ScalarVisibilityOn();
  actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  mapper->SetLookupTable(lut);
  mapper->UseLookupTableScalarRangeOn();
  return true;
}

// One sail or wake sheet: its pipeline is kept while the layer's topology stays the same
// (a run's frames), so a new frame only overwrites points and scalars in place.
struct LayerView {
  detail::LayerTopology topology;
  vtkSmartPointer<vtkPolyData> poly;
  vtkNew<vtkPolyDataNormals> normals;  // smooth shading across panels, no splitting at creases
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;

  explicit LayerView(double opacity) {
    normals->SplittingOff();
    normals->ConsistencyOn();
    mapper->SetInputConnection(normals->GetOutputPort());
    actor->SetMapper(mapper);
    auto* prop = actor->GetProperty();
    prop->EdgeVisibilityOn();           // panel edges: the reader sees the grid the solver used
    prop->SetEdgeColor(0.3, 0.3, 0.3);  // not black: edge-on views stay readable
    prop->SetOpacity(opacity);
    prop->SetSpecular(0.15);
  }

  void show(const SurfaceLayer& layer, vtkLookupTable* lut) {
    const auto topo = detail::topology_of(layer);
    if (poly != nullptr && topo == topology) {
      detail::update_surface_polydata(poly, layer);
    } else {
      poly = detail::make_surface_polydata(layer);
      normals->SetInputData(poly);
      topology = topo;
    }
    if (!colour_by(mapper, actor, lut, topo.scalar)) return;
    mapper->InterpolateScalarsBeforeMappingOn();  // sharp contour bands, not smeared vertex colours
    mapper->SetScalarMode(topo.location == ScalarLocation::kNode ? VTK_SCALAR_MODE_USE_POINT_DATA
                                                                 : VTK_SCALAR_MODE_USE_CELL_DATA);
  }
};

// One body (mast, hull): its panels coloured per panel, creases kept sharp (the deck's
// edge, the transom), the pipeline kept while the mesh stays the same.
struct BodyView {
  vtkSmartPointer<vtkPolyData> poly;
  vtkNew<vtkPolyDataNormals> normals;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkPolyData> line_poly;
  vtkNew<vtkPolyDataMapper> line_mapper;
  vtkNew<vtkActor> line_actor;  ///< separation lines (docs/bodies.md), over the panels

  BodyView() {
    normals->SplittingOn();  // a body's edges (deck, transom, mast caps) are real creases
    normals->SetFeatureAngle(50.0);
    normals->ConsistencyOn();
    mapper->SetInputConnection(normals->GetOutputPort());
    actor->SetMapper(mapper);
    auto* prop = actor->GetProperty();
    prop->EdgeVisibilityOn();  // the panels the solver used, as on the sails
    prop->SetEdgeColor(0.35, 0.35, 0.35);
    prop->SetSpecular(0.15);
    // The headlight at a grazing angle leaves a face nearly black (the deck seen from astern,
    // 10 deg above it): some ambient light keeps every panel's Cp colour readable.
    prop->SetAmbient(0.35);
    prop->SetDiffuse(0.65);
    line_mapper->SetInputData(line_poly);
    line_actor->SetMapper(line_mapper);
    auto* lp = line_actor->GetProperty();
    lp->SetColor(kSeparationLineColour[0], kSeparationLineColour[1], kSeparationLineColour[2]);
    lp->SetLineWidth(4.0);
    lp->LightingOff();
  }

  // The separation lines and the separated region's edges as polylines.
  void show_lines(const BodyLayer& layer) {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    for (const auto& l : layer.lines_gff_m) {
      cells->InsertNextCell(vtkIdType(l.size()));
      for (const Vec3& p : l) cells->InsertCellPoint(points->InsertNextPoint(p.x(), p.y(), p.z()));
    }
    line_poly->SetPoints(points);
    line_poly->SetLines(cells);
    line_actor->SetVisibility(layer.lines_gff_m.empty() ? 0 : 1);
  }

  void show(const BodyLayer& layer, vtkLookupTable* lut) {
    show_lines(layer);
    if (detail::same_body_topology(poly, layer)) {
      detail::update_body_polydata(poly, layer);
    } else {
      poly = detail::make_body_polydata(layer);
      normals->SetInputData(poly);
    }
    if (colour_by(mapper, actor, lut, !layer.scalar.values.empty())) mapper->SetScalarModeToUseCellData();
  }
};

// Sets the table's range (and colours, which a range change would otherwise let VTK
// rebuild as its default hue ramp) only when they change: an unchanged table keeps the
// scalar bar's layout and the mappers' colour textures.
void set_lut(vtkLookupTable* lut, std::optional<ColourMap>& current_map, ColourMap map,
             const ScalarRange& r) {
  const double* now = lut->GetRange();
  if (current_map == map && now[0] == r.min && now[1] == r.max) return;
  lut->SetRange(r.min, r.max);
  detail::fill_lookup_table(lut, map);
  current_map = map;
}

}  // namespace

struct Scene::Impl {
  vtkRenderer* renderer;
  SceneContent content;
  std::vector<std::unique_ptr<LayerView>> sails, wakes;
  std::vector<std::unique_ptr<BodyView>> bodies;
  vtkNew<vtkScalarBarActor> body_bar;  // the bodies' own scale (Cp), on the left
  vtkNew<vtkLookupTable> body_lut;
  std::optional<ColourMap> body_map;
  vtkNew<vtkActor> water;
  vtkNew<vtkPlaneSource> water_plane;
  vtkNew<vtkScalarBarActor> scalar_bar;
  vtkNew<vtkTextActor> definition;  // the field's definition, under the scalar bar
  // The axis triad: a vtkAxesActor in a corner renderer on layer 1 whose camera copies the
  // main camera's direction before every render (a vtkOrientationMarkerWidget would need
  // an interactor, which the offscreen renderer does not have; this works in both).
  vtkNew<vtkRenderer> triad_renderer;
  vtkNew<vtkAxesActor> triad;
  vtkNew<vtkCallbackCommand> triad_sync;
  unsigned long triad_observer = 0;
  vtkNew<vtkLookupTable> sail_lut;
  std::optional<ColourMap> sail_map;
  std::optional<ScalarRange> range;
  detail::FitRecord fitted;  ///< the last fit, fitted again before a render while untouched
  std::function<OverlayExtent()> overlay_extent;  ///< the overlays' legend and points, or none
  std::array<double, 2> legend_px() const {
    if (!overlay_extent) return {0.0, 0.0};
    const OverlayExtent e = overlay_extent();
    return {std::max(0.0, e.legend_width_px), std::max(0.0, e.legend_depth_px)};
  }
  double top_inset_px = 0.0;  ///< a band at the view's top kept free (Scene::set_top_inset_px)
  // How far down from the view's top the right-hand bar keeps clear: the legend, or the
  // top band when it reaches lower.
  double top_px() const { return std::max(legend_px()[1], top_inset_px); }

  explicit Impl(vtkRenderer* r) : renderer(r) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(water_plane->GetOutputPort());
    water->SetMapper(mapper);
    water->GetProperty()->SetColor(kWaterBlue[0], kWaterBlue[1], kWaterBlue[2]);
    water->GetProperty()->SetOpacity(kWaterOpacity);
    // Mostly ambient: seen at a grazing angle a diffusely lit plane turns grey.
    water->GetProperty()->SetAmbient(0.7);
    water->GetProperty()->SetDiffuse(0.3);
    water->GetProperty()->SetSpecular(0.0);
    water->PickableOff();
    detail::style_scalar_bar(scalar_bar);
    scalar_bar->SetLookupTable(sail_lut);
    detail::style_scalar_bar(body_bar);
    body_bar->SetLookupTable(body_lut);
    body_bar->SetTextPositionToSucceedScalarBar();
    body_bar->VisibilityOff();
    renderer->AddActor(water);
    renderer->AddActor2D(scalar_bar);
    // Top left: clear of the scalar bar (right), the legend (lower left) and the triad
    // (lower right).
    definition->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    definition->SetPosition(0.01, kDefinitionTop);  // and under the top band: layout_bars
    vtkTextProperty* t = definition->GetTextProperty();
    t->SetVerticalJustificationToTop();
    t->SetColor(0.1, 0.1, 0.1);
    t->SetFontSize(13);
    t->ShadowOff();
    t->SetBackgroundColor(1.0, 1.0, 1.0);
    t->SetBackgroundOpacity(0.6);
    definition->SetVisibility(0);
    renderer->AddActor2D(definition);
    style_triad();
    triad_sync->SetClientData(this);
    triad_sync->SetCallback(
        [](vtkObject*, unsigned long, void* self, void*) { static_cast<Impl*>(self)->before_render(); });
    triad_observer = renderer->AddObserver(vtkCommand::StartEvent, triad_sync);
    renderer->AddActor2D(body_bar);
    renderer->GradientBackgroundOn();
    renderer->SetBackground(0.93, 0.95, 0.97);   // horizon
    renderer->SetBackground2(0.62, 0.74, 0.88);  // sky
  }

  void style_triad() {
    triad->SetTotalLength(1.0, 1.0, 1.0);
    triad->SetShaftTypeToCylinder();
    triad->SetCylinderRadius(0.04);
    triad->SetConeRadius(0.5);
    triad->SetXAxisLabelText("X");
    triad->SetYAxisLabelText("Y");
    triad->SetZAxisLabelText("Z");
    for (vtkCaptionActor2D* c : {triad->GetXAxisCaptionActor2D(), triad->GetYAxisCaptionActor2D(),
                                 triad->GetZAxisCaptionActor2D()}) {
      vtkTextProperty* t = c->GetCaptionTextProperty();
      t->SetColor(0.1, 0.1, 0.1);
      t->ShadowOff();
      t->ItalicOff();
      t->BoldOn();
      t->SetFontSize(14);
      c->GetTextActor()->SetTextScaleModeToNone();
    }
    triad->PickableOff();
    triad_renderer->AddActor(triad);
    triad_renderer->InteractiveOff();  // the mouse turns the rig, never the triad's camera
    triad_renderer->SetLayer(1);
    triad_renderer->SetViewport(1.0 - kTriadViewport, 0.0, 1.0, kTriadViewport);
  }

  // Adds the corner renderer to the main renderer's window, once there is one (outside a
  // render: a renderer added while the window renders is refused for that frame).
  void attach_triad() {
    vtkRenderWindow* window = renderer->GetRenderWindow();
    if (window == nullptr || window->HasRenderer(triad_renderer)) return;
    window->SetNumberOfLayers(std::max(2, window->GetNumberOfLayers()));
    window->AddRenderer(triad_renderer);
  }

  // Before every render: the triad follows the camera, the bars take their frames for the
  // view's size, and an untouched default camera is fitted again to a new size.
  void before_render() {
    sync_triad();
    if (!fitted.wants_refit(renderer, {layout_bars(), legend_px(), top_inset_px})) return;
    if (fitted.kind == detail::FitRecord::Kind::kPreset)
      apply_preset(fitted.preset);
    else
      fit_current();
  }

  // The bars' frames for the view's size; returns the widest side's strip [px] the sails keep
  // clear of (frame and margins), 0 without a bar.
  double layout_bars() {
    const int* size = renderer->GetSize();
    const double h = size[1];
    // The field's definition: its top 1.5 % of the height below the view's top, under the top band.
    if (h > 0.0) definition->SetPosition(0.01, (kDefinitionTop * h - top_inset_px) / h);
    double reserve = 0.0;
    if (scalar_bar->GetVisibility() != 0) {
      // Right: above the axis triad's corner, up to the top margin.
      const double w = detail::layout_scalar_bar(scalar_bar, renderer, detail::BarSide::kRight,
                                                 kTriadViewport * h + detail::kBarMargin_px, h - top_px());
      reserve = std::max(reserve, w > 0.0 ? w + 2.0 * detail::kBarMargin_px : 0.0);
    }
    if (body_bar->GetVisibility() != 0) {
      // Left: under the overlays' legend (upper left) and the top band, as the right-hand bar.
      const double w =
          detail::layout_scalar_bar(body_bar, renderer, detail::BarSide::kLeft, 0.1 * h, h - top_px());
      reserve = std::max(reserve, w > 0.0 ? w + 2.0 * detail::kBarMargin_px : 0.0);
    }
    return reserve;
  }

  // Before every render of the main renderer: the triad's camera takes the main camera's
  // direction and view-up.
  void sync_triad() {
    vtkRenderWindow* window = renderer->GetRenderWindow();
    if (window == nullptr || !window->HasRenderer(triad_renderer)) return;
    // A square lower right corner whatever the window's aspect ratio.
    const int* size = window->GetSize();
    if (size[0] > 0 && size[1] > 0) {
      const double w = kTriadViewport * static_cast<double>(size[1]) / static_cast<double>(size[0]);
      triad_renderer->SetViewport(1.0 - std::min(1.0, w), 0.0, 1.0, kTriadViewport);
    }
    vtkCamera* main = renderer->GetActiveCamera();
    vtkCamera* cam = triad_renderer->GetActiveCamera();
    double p[3], f[3];
    main->GetPosition(p);
    main->GetFocalPoint(f);
    const double d = std::sqrt((p[0] - f[0]) * (p[0] - f[0]) + (p[1] - f[1]) * (p[1] - f[1]) +
                               (p[2] - f[2]) * (p[2] - f[2]));
    if (!(d > 0.0)) return;
    constexpr double kDistance = 5.0;  // the unit triad seen at the main view's angle
    cam->SetFocalPoint(0.0, 0.0, 0.0);
    cam->SetPosition(kDistance * (p[0] - f[0]) / d, kDistance * (p[1] - f[1]) / d,
                     kDistance * (p[2] - f[2]) / d);
    cam->SetViewUp(main->GetViewUp());
    cam->SetViewAngle(30.0);
    triad_renderer->ResetCameraClippingRange();
  }

  // Keeps one LayerView per layer: views are added or removed only when the number of
  // layers changes, and each view rebuilds its polydata only when its topology does.
  void show_layers(std::vector<std::unique_ptr<LayerView>>& views, const std::vector<SurfaceLayer>& layers,
                   vtkLookupTable* lut, double opacity) {
    while (views.size() > layers.size()) {
      renderer->RemoveActor(views.back()->actor);
      views.pop_back();
    }
    while (views.size() < layers.size()) {
      views.push_back(std::make_unique<LayerView>(opacity));
      renderer->AddActor(views.back()->actor);
    }
    for (std::size_t k = 0; k < layers.size(); ++k) views[k]->show(layers[k], lut);
  }

  void update_actors() {
    range = content.sail_range ? content.sail_range : data_range(content.sails);
    if (range) set_lut(sail_lut, sail_map, content.colour_map, *range);
    show_layers(sails, content.sails, range ? sail_lut.Get() : nullptr, 1.0);
    // Wakes: faded and uncoloured, so the sails behind them stay readable and no wake colour
    // is read on the sails' ΔCp scale (their ring strengths stay in the layers' scalars).
    show_layers(wakes, content.wakes, nullptr, kWakeOpacity);
    update_scalar_bar();
    show_bodies();
  }

  // Bodies on their own scale: a body's Cp (about -3 to 1) and the sails' Delta Cp or
  // strain are different quantities, so they never share a colour bar.
  void show_bodies() {
    while (bodies.size() > content.bodies.size()) {
      renderer->RemoveActor(bodies.back()->actor);
      renderer->RemoveActor(bodies.back()->line_actor);
      bodies.pop_back();
    }
    while (bodies.size() < content.bodies.size()) {
      bodies.push_back(std::make_unique<BodyView>());
      renderer->AddActor(bodies.back()->actor);
      renderer->AddActor(bodies.back()->line_actor);
    }
    // Clipped to the 2-98 % percentiles, as the sails' default: a few panels next to a
    // passing wake vortex (the deck under a sail's foot) reach Cp of -1e3 and would grey
    // out the rest.
    std::vector<double> all;
    for (const auto& b : content.bodies)
      all.insert(all.end(), b.scalar.values.begin(), b.scalar.values.end());
    std::optional<ScalarRange> r;
    if (!all.empty())
      r = ScalarRange{*percentile(all, kBodyClipPercent), *percentile(all, 100.0 - kBodyClipPercent)};
    if (r && !(r->min < r->max)) *r = {r->min - 1e-9, r->max + 1e-9};
    // The cool-warm map's white at Cp = 0 (the undisturbed static pressure), not at the
    // clipped range's middle: on the example's hull (-5.8 .. +1.1) the middle is -2.4, and
    // a deck at Cp -1 showed red, as if above the free stream's pressure.
    if (r) {
      const double* now = body_lut->GetRange();
      if (!(body_map && now[0] == r->min && now[1] == r->max)) {
        body_lut->SetRange(r->min, r->max);
        detail::fill_lookup_table(body_lut, ColourMap::kCoolWarm, -r->min / (r->max - r->min));
        body_map = ColourMap::kCoolWarm;
      }
    }
    for (std::size_t k = 0; k < content.bodies.size(); ++k)
      bodies[k]->show(content.bodies[k], r ? body_lut.Get() : nullptr);
    const bool bar = content.show_scalar_bar && r.has_value();
    body_bar->SetVisibility(bar ? 1 : 0);
    if (bar) {
      const auto it = std::find_if(content.bodies.begin(), content.bodies.end(),
                                   [](const BodyLayer& b) { return !b.scalar.values.empty(); });
      body_bar->SetTitle((it->scalar.title + "\nclipped 2-98 %, white 0").c_str());
    }
  }

  void update_scalar_bar() {
    const bool show = content.show_scalar_bar && range.has_value();
    scalar_bar->SetVisibility(show ? 1 : 0);
    if (!show) {
      definition->SetVisibility(0);
      return;
    }
    const auto it = std::find_if(content.sails.begin(), content.sails.end(),
                                 [](const SurfaceLayer& s) { return !s.scalar.values.empty(); });
    std::string title = it != content.sails.end() ? it->scalar.title : "";
    if (!content.range_note.empty()) title += "\n" + content.range_note;
    scalar_bar->SetTitle(title.c_str());  // no relayout when the title is unchanged
    const std::string def = drawable_text(content.scalar_definition, definition->GetTextProperty());
    if (def != shown_definition) {
      definition->SetInput(def.c_str());
      shown_definition = def;
    }
    definition->SetVisibility(def.empty() ? 0 : 1);
  }
  std::string shown_definition;

  Bounds sail_bounds() const { return detail::content_bounds(content); }

  // The sails and bodies (or the box's corners) as large as they fit clear of what is drawn
  // over them, along the camera's current direction (viz/detail/camera_fit.h); remembered.
  void fit_clear(const std::array<double, 6>& box, detail::FitRecord::Kind kind, ViewPreset preset,
                 double reserve_px) {
    const std::vector<Vec3> more = overlay_extent ? overlay_extent().points_gff_m : std::vector<Vec3>{};
    const detail::DrawnOver over{{scalar_bar.GetPointer(), body_bar.GetPointer()},
                                 legend_px(),
                                 definition.GetPointer(),
                                 triad->GetVisibility() != 0 ? kTriadViewport * renderer->GetSize()[1] : 0.0,
                                 top_inset_px};
    detail::fit_camera_clear_of(renderer, detail::fit_points(content, more, box),
                                detail::drawn_over_boxes(renderer, over));
    renderer->ResetCameraClippingRange();
    fitted.remember(renderer, kind, preset, {reserve_px, legend_px(), top_inset_px});
  }

  void fit_current() {
    std::array<double, 6> box = detail::vtk_box(sail_bounds());
    const double reserve = layout_bars();
    // The presets' lens first: a fit narrows it, and a second fit would narrow it again.
    renderer->GetActiveCamera()->SetViewAngle(30.0);
    // Keeps the direction of view (and view-up); moves the focal point to the box's centre.
    renderer->ResetCamera(box.data());
    fit_clear(box, detail::FitRecord::Kind::kFitView, ViewPreset::kReset, reserve);
  }

  void apply_preset(ViewPreset preset) {
    const Bounds b = sail_bounds();
    double lee = 1.0;
    if (!content.sails.empty()) lee = leeward_sign_y(content.sails.front().grid);
    const CameraPose pose = camera_pose(preset, b, lee);
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetFocalPoint(pose.focal_point_gff_m.data());
    cam->SetPosition(pose.position_gff_m.data());
    cam->SetViewUp(pose.view_up.data());
    std::array<double, 6> box = detail::vtk_box(b);
    cam->SetViewAngle(30.0);
    const double reserve = layout_bars();
    renderer->ResetCamera(box.data());  // fits a sphere round the box: loose for a tall sail
    fit_clear(box, detail::FitRecord::Kind::kPreset, preset, reserve);
  }

  void update_water() {
    // A square on Z = 0 six sail-heights wide (the far edge stays near the horizon), centred under the sails.
    const Bounds b = sail_bounds();
    const double half = 3.0 * std::max({b.max_gff_m.z(), b.max_gff_m.x() - b.min_gff_m.x(), 1.0});
    const Vec3 c = b.centre();
    water_plane->SetOrigin(c.x() - half, c.y() - half, 0.0);
    water_plane->SetPoint1(c.x() + half, c.y() - half, 0.0);
    water_plane->SetPoint2(c.x() - half, c.y() + half, 0.0);
    water->SetVisibility(content.show_water ? 1 : 0);
  }
};

Scene::Scene(vtkRenderer* renderer) : impl_(std::make_unique<Impl>(renderer)) {
  impl_->update_water();
}
Scene::~Scene() {
  for (const auto* views : {&impl_->sails, &impl_->wakes})
    for (const auto& v : *views) impl_->renderer->RemoveActor(v->actor);
  for (const auto& v : impl_->bodies) {
    impl_->renderer->RemoveActor(v->actor);
    impl_->renderer->RemoveActor(v->line_actor);
  }
  impl_->renderer->RemoveActor2D(impl_->body_bar);
  impl_->renderer->RemoveActor(impl_->water);
  impl_->renderer->RemoveActor2D(impl_->scalar_bar);
  impl_->renderer->RemoveActor2D(impl_->definition);
  impl_->renderer->RemoveObserver(impl_->triad_observer);
  if (vtkRenderWindow* w = impl_->renderer->GetRenderWindow()) w->RemoveRenderer(impl_->triad_renderer);
}

void Scene::set_content(const SceneContent& content) {
  validate(content).throw_if_any();
  impl_->content = content;
  impl_->update_actors();
  impl_->update_water();
  impl_->attach_triad();
}

const SceneContent& Scene::content() const {
  return impl_->content;
}
Bounds Scene::sail_bounds() const {
  return impl_->sail_bounds();
}
std::optional<ScalarRange> Scene::colour_range() const {
  return impl_->range;
}
vtkScalarBarActor* Scene::scalar_bar_actor() const {
  return impl_->scalar_bar;
}
vtkScalarBarActor* Scene::body_bar_actor() const {
  return impl_->body_bar;
}
vtkTextActor* Scene::definition_actor() const {
  return impl_->definition;
}
std::vector<vtkActor*> Scene::body_actors() const {
  std::vector<vtkActor*> out;
  for (const auto& v : impl_->bodies) out.push_back(v->actor);
  return out;
}

void Scene::set_overlay_extent(std::function<OverlayExtent()> extent) {
  impl_->overlay_extent = std::move(extent);
}

void Scene::set_top_inset_px(double px) {
  impl_->top_inset_px = std::max(0.0, px);
}
double Scene::top_inset_px() const {
  return impl_->top_inset_px;
}

void Scene::set_triad_visible(bool visible) {
  impl_->triad->SetVisibility(visible ? 1 : 0);
}
bool Scene::triad_visible() const {
  return impl_->triad->GetVisibility() != 0;
}

void Scene::fit_view() {
  impl_->fit_current();
}

void Scene::apply_view(ViewPreset preset) {
  impl_->attach_triad();
  impl_->apply_preset(preset);
}

}  // namespace telltale::viz
