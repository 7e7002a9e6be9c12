// SPDX-License-Identifier: GPL-3.0-or-later
// The Qt 6 bridge: a widget holding a native child window (a QOpenGLWindow in a
// QWidget::createWindowContainer) that hosts a vtkGenericOpenGLRenderWindow, with a
// forwarded trackball-camera interactor. Debian's QVTKOpenGLNativeWidget links Qt 5, so this
// replaces it. A native window, not a QOpenGLWidget: a 3-D frame swaps only its own surface,
// and the rest of the main window stays a raster backing store instead of being composed
// with OpenGL on every flush (docs/qt6-vtk.md, "The bridge widget", for the traps).
#pragma once
#include <QImage>
#include <QSurfaceFormat>
#include <QWidget>
#include <memory>

class vtkRenderer;
class vtkRenderWindow;
class QPixmap;
class QWindow;

namespace telltale::viz {

/// The default surface format VTK 9.1 needs: OpenGL 3.2 core, depth 24, no MSAA
/// (8x MSAA costs ~180 ms a frame on llvmpipe). Call before constructing QApplication.
QSurfaceFormat vtk_surface_format();
void install_vtk_surface_format();

namespace detail {
class VtkGlWindow;
}

/// A 3-D view. Every VTK render happens inside the GL window's paint; call
/// request_render() after changing the scene. Mouse, wheel and key events reach this widget
/// (the GL window is transparent for input) and are forwarded to VTK's interactor.
class VtkViewWidget : public QWidget {
  Q_OBJECT
 public:
  explicit VtkViewWidget(QWidget* parent = nullptr);
  ~VtkViewWidget() override;

  /// The renderer holding the scene (owned by the widget).
  vtkRenderer* renderer() const;
  /// The render window (for tests and exporters; do not render it directly).
  vtkRenderWindow* render_window() const;
  /// The native window the picture is drawn in (its frameSwapped: one per 3-D frame).
  QWindow* gl_window() const;
  /// Number of frames painted so far (for tests and the smoke harness).
  long frames_painted() const;
  /// Wall time [ms] of the last paint's VTK render.
  double last_render_ms() const;
  /// CPU time [ms] of the GUI thread in the last paint's VTK render (llvmpipe's rasteriser
  /// threads spend about as much again): unlike the wall time, it does not grow when other
  /// programs load the machine, so callers pace their redraws by it.
  double last_render_cpu_ms() const;
  /// The GL program objects alive in the view's context (-1 before it has one): VTK compiles
  /// one per shader variant it meets and keeps it, so a frame that makes this grow paid for
  /// a compile (a run's first frames, unless warmed: warm_up()).
  int shader_programs();
  /// Renders the scene once into the back buffer, not shown (the next paint draws over it),
  /// not counted in frames_painted: compiles the shaders of the actors now in the scene.
  /// False before the window has a context.
  bool render_unshown();
  /// Empty when the context is usable; otherwise why not (e.g. GL version too old).
  QString gl_problem() const;
  /// The scene rendered now and read back (device pixels); null before the window has a
  /// context. Neither counted in frames_painted nor signalled.
  QImage grabFramebuffer();

 public slots:
  void request_render();

 signals:
  /// Emitted after every paint that rendered the VTK scene (before its swap).
  void frame_rendered();
  /// Emitted after each swap of the GL window: a 3-D frame on the screen (the rest of the
  /// main window is flushed apart, by its raster backing store).
  void frame_swapped();

 protected:
  void paintEvent(QPaintEvent* e) override;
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
  friend class detail::VtkGlWindow;
  friend QPixmap grab_window(QWidget* window);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  void initialize_gl();
  void resize_gl();
  void paint_gl();
  void render_scene();
  void release_context();
};

/// `window` as the user sees it, 3-D views included: QWidget::grab leaves a native child
/// window's area empty, so each VtkViewWidget inside paints its picture for the grab (and
/// the widgets over it, e.g. a banner, on top as on the screen).
QPixmap grab_window(QWidget* window);

}  // namespace telltale::viz
