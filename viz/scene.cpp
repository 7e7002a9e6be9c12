// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/scene.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "viz/detail/sail_mesh.h"

namespace telltale::viz {

namespace {

constexpr double kSailGrey[3] = {0.92, 0.92, 0.88};  // undyed sailcloth when there is no scalar
constexpr double kWaterBlue[3] = {0.10, 0.38, 0.72};
constexpr double kWaterOpacity = 0.45;  // translucent: the foot gap above Z = 0 stays readable

vtkSmartPointer<vtkActor> surface_actor(const SurfaceLayer& layer, vtkLookupTable* lut, double opacity) {
  vtkNew<vtkPolyDataNormals> normals;  // smooth shading across panels, no splitting at creases
  normals->SetInputData(detail::make_surface_polydata(layer));
  normals->SplittingOff();
  normals->ConsistencyOn();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  if (layer.scalar.values.empty() || lut == nullptr) {
    mapper->ScalarVisibilityOff();
    actor->GetProperty()->SetColor(kSailGrey[0], kSailGrey[1], kSailGrey[2]);
  } else {
    mapper->SetLookupTable(lut);
    mapper->UseLookupTableScalarRangeOn();
    mapper->InterpolateScalarsBeforeMappingOn();  // sharp contour bands, not smeared vertex colours
    mapper->SetScalarMode(layer.scalar.location == ScalarLocation::kNode ? VTK_SCALAR_MODE_USE_POINT_DATA
                                                                         : VTK_SCALAR_MODE_USE_CELL_DATA);
  }
  auto* prop = actor->GetProperty();
  prop->EdgeVisibilityOn();  // panel edges: the reader sees the grid the solver used
  prop->SetEdgeColor(0.3, 0.3, 0.3);  // not black: edge-on views stay readable
  prop->SetOpacity(opacity);
  prop->SetSpecular(0.15);
  return actor;
}

}  // namespace

struct Scene::Impl {
  vtkRenderer* renderer;
  SceneContent content;
  std::vector<vtkSmartPointer<vtkActor>> actors;  // sails then wakes
  vtkNew<vtkActor> water;
  vtkNew<vtkPlaneSource> water_plane;
  vtkNew<vtkScalarBarActor> scalar_bar;
  vtkSmartPointer<vtkLookupTable> lut;
  std::optional<ScalarRange> range;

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
    style_scalar_bar();
    renderer->AddActor(water);
    renderer->AddActor2D(scalar_bar);
    renderer->GradientBackgroundOn();
    renderer->SetBackground(0.93, 0.95, 0.97);   // horizon
    renderer->SetBackground2(0.62, 0.74, 0.88);  // sky
  }

  void style_scalar_bar() {
    scalar_bar->SetNumberOfLabels(5);
    scalar_bar->SetOrientationToVertical();
    scalar_bar->SetPosition(0.76, 0.1);
    scalar_bar->SetWidth(0.22);  // the title is laid out inside this box: room for ~20 characters
    scalar_bar->SetHeight(0.8);
    scalar_bar->SetBarRatio(0.25);
    scalar_bar->SetLabelFormat("%-#6.3g");
    for (vtkTextProperty* t : {scalar_bar->GetTitleTextProperty(), scalar_bar->GetLabelTextProperty()}) {
      t->SetColor(0.1, 0.1, 0.1);
      t->ShadowOff();
      t->ItalicOff();
      t->SetFontFamilyToArial();
    }
    scalar_bar->GetTitleTextProperty()->BoldOn();
    scalar_bar->UnconstrainedFontSizeOn();
    scalar_bar->GetTitleTextProperty()->SetFontSize(14);
    scalar_bar->GetLabelTextProperty()->SetFontSize(12);
  }

  void rebuild_actors() {
    for (auto& a : actors) renderer->RemoveActor(a);
    actors.clear();
    range = content.sail_range ? content.sail_range : data_range(content.sails);
    lut = range ? detail::make_lookup_table(content.colour_map, *range) : nullptr;
    for (const auto& s : content.sails) actors.push_back(surface_actor(s, lut, 1.0));
    // Wakes: translucent so the sails behind them stay readable; coloured by their own range.
    const auto wake_range = data_range(content.wakes);
    auto wake_lut = wake_range ? detail::make_lookup_table(ColourMap::kCoolWarm, *wake_range) : nullptr;
    for (const auto& w : content.wakes) actors.push_back(surface_actor(w, wake_lut, 0.55));
    for (auto& a : actors) renderer->AddActor(a);
    update_scalar_bar();
  }

  void update_scalar_bar() {
    const bool show = content.show_scalar_bar && lut != nullptr;
    scalar_bar->SetVisibility(show ? 1 : 0);
    if (!show) return;
    scalar_bar->SetLookupTable(lut);
    const auto it = std::find_if(content.sails.begin(), content.sails.end(),
                                 [](const SurfaceLayer& s) { return !s.scalar.values.empty(); });
    scalar_bar->SetTitle(it != content.sails.end() ? it->scalar.title.c_str() : "");
  }

  Bounds sail_bounds() const {
    Bounds b;
    bool any = false;
    for (const auto& s : content.sails) {
      for (const Vec3& p : s.grid.points_gff_m) {
        b.min_gff_m = any ? b.min_gff_m.cwiseMin(p) : p;
        b.max_gff_m = any ? b.max_gff_m.cwiseMax(p) : p;
        any = true;
      }
    }
    if (!any) b.max_gff_m = Vec3::Ones();
    return b;
  }

  // Zooms so the box's projected corners fill 90% of the view: ResetCamera's bounding
  // sphere leaves a 10 m luff seen from above at a third of the view.
  void fit_box_corners(const std::array<double, 6>& box) {
    double extent = 0.0;
    for (int k = 0; k < 8; ++k) {
      renderer->SetWorldPoint(box[k & 1], box[2 + ((k >> 1) & 1)], box[4 + ((k >> 2) & 1)], 1.0);
      renderer->WorldToView();
      const double* v = renderer->GetViewPoint();  // [-1, 1] across the viewport
      extent = std::max({extent, std::abs(v[0]), std::abs(v[1])});
    }
    if (extent > 1e-6) renderer->GetActiveCamera()->Zoom(0.9 / extent);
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

Scene::Scene(vtkRenderer* renderer) : impl_(std::make_unique<Impl>(renderer)) { impl_->update_water(); }
Scene::~Scene() {
  for (auto& a : impl_->actors) impl_->renderer->RemoveActor(a);
  impl_->renderer->RemoveActor(impl_->water);
  impl_->renderer->RemoveActor2D(impl_->scalar_bar);
}

void Scene::set_content(const SceneContent& content) {
  validate(content).throw_if_any();
  impl_->content = content;
  impl_->rebuild_actors();
  impl_->update_water();
}

const SceneContent& Scene::content() const { return impl_->content; }
Bounds Scene::sail_bounds() const { return impl_->sail_bounds(); }
std::optional<ScalarRange> Scene::colour_range() const { return impl_->range; }

void Scene::apply_view(ViewPreset preset) {
  const Bounds b = sail_bounds();
  double lee = 1.0;
  if (!impl_->content.sails.empty()) lee = leeward_sign_y(impl_->content.sails.front().grid);
  const CameraPose pose = camera_pose(preset, b, lee);
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  cam->SetFocalPoint(pose.focal_point_gff_m.data());
  cam->SetPosition(pose.position_gff_m.data());
  cam->SetViewUp(pose.view_up.data());
  std::array<double, 6> box = {b.min_gff_m.x(), b.max_gff_m.x(), b.min_gff_m.y(),
                               b.max_gff_m.y(), b.min_gff_m.z(), b.max_gff_m.z()};
  cam->SetViewAngle(30.0);
  impl_->renderer->ResetCamera(box.data());  // fits a sphere round the box: loose for a tall sail
  impl_->fit_box_corners(box);
  impl_->renderer->ResetCameraClippingRange();
}

}  // namespace telltale::viz
