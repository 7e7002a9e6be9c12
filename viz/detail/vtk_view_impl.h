// SPDX-License-Identifier: GPL-3.0-or-later
// Private: the VTK objects and the native GL window behind VtkViewWidget (shared by its two
// source files).
#pragma once
#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <QMetaObject>
#include <QOpenGLWindow>
#include <QString>

#include "viz/vtk_view_widget.h"

namespace telltale::viz {
namespace detail {

// The native child window the picture is drawn in: its GL calls go to the view.
class VtkGlWindow : public QOpenGLWindow {
 public:
  explicit VtkGlWindow(VtkViewWidget* view) : view_(view) {}

 protected:
  void initializeGL() override { view_->initialize_gl(); }
  void resizeGL(int, int) override { view_->resize_gl(); }
  void paintGL() override { view_->paint_gl(); }

 private:
  VtkViewWidget* view_;
};

}  // namespace detail

struct VtkViewWidget::Impl {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkNew<vtkCallbackCommand> make_current_cb, is_current_cb, render_cb, exit_cb, support_cb;
  detail::VtkGlWindow* gl = nullptr;  // owned by `container`
  QWidget* container = nullptr;       // a child of the view
  QMetaObject::Connection context_destroyed;
  long frames = 0;
  double last_render_ms = 0.0;
  double last_render_cpu_ms = 0.0;
  bool painting_for_grab = false;  // paintEvent draws the picture (grab_window)
  QString problem;
};

}  // namespace telltale::viz
