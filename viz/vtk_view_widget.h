// SPDX-License-Identifier: GPL-3.0-or-later
// The Qt 6 bridge: a QOpenGLWidget hosting a vtkGenericOpenGLRenderWindow with a
// forwarded trackball-camera interactor. Debian's QVTKOpenGLNativeWidget links Qt 5,
// so this replaces it (see docs/qt6-vtk.md for the traps this class avoids).
#pragma once
#include <QOpenGLWidget>
#include <QSurfaceFormat>
#include <memory>

class vtkRenderer;
class vtkRenderWindow;

namespace telltale::viz {

/// The default surface format VTK 9.1 needs: OpenGL 3.2 core, depth 24, no MSAA
/// (8x MSAA costs ~180 ms a frame on llvmpipe). Call before constructing QApplication.
QSurfaceFormat vtk_surface_format();
void install_vtk_surface_format();

/// A 3-D view. Every VTK render happens inside paintGL; call request_render()
/// (or update()) after changing the scene.
class VtkViewWidget : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkViewWidget(QWidget* parent = nullptr);
  ~VtkViewWidget() override;

  /// The renderer holding the scene (owned by the widget).
  vtkRenderer* renderer() const;
  /// The render window (for tests and exporters; do not render it directly).
  vtkRenderWindow* render_window() const;
  /// Number of frames painted so far (for tests and the smoke harness).
  long frames_painted() const;
  /// Wall time [ms] of the last paint's VTK render.
  double last_render_ms() const;
  /// CPU time [ms] of the GUI thread in the last paint's VTK render (llvmpipe's rasteriser
  /// threads spend about as much again): unlike the wall time, it does not grow when other
  /// programs load the machine, so callers pace their redraws by it.
  double last_render_cpu_ms() const;
  /// Empty when the context is usable; otherwise why not (e.g. GL version too old).
  QString gl_problem() const;

 public slots:
  void request_render();

 signals:
  /// Emitted after every paintGL that rendered the VTK scene.
  void frame_rendered();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;
  void enterEvent(QEnterEvent* e) override;
  void leaveEvent(QEvent* e) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  void release_context();
};

}  // namespace telltale::viz
