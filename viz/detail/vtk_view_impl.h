// SPDX-License-Identifier: GPL-3.0-or-later
// Private: the VTK objects behind VtkViewWidget (shared by its two source files).
#pragma once
#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <QMetaObject>
#include <QString>

#include "viz/vtk_view_widget.h"

namespace telltale::viz {

struct VtkViewWidget::Impl {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkNew<vtkCallbackCommand> make_current_cb, is_current_cb, render_cb, exit_cb, support_cb;
  QMetaObject::Connection context_destroyed;
  long frames = 0;
  double last_render_ms = 0.0;
  double last_render_cpu_ms = 0.0;
  QString problem;
};

}  // namespace telltale::viz
