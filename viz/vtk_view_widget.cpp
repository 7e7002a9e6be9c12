// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/vtk_view_widget.h"

#include <time.h>
#include <vtkCommand.h>
#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QOpenGLFunctions>

#include <cstdio>

#include "viz/detail/vtk_view_impl.h"

namespace telltale::viz {

QSurfaceFormat vtk_surface_format() {
  QSurfaceFormat fmt;
  fmt.setRenderableType(QSurfaceFormat::OpenGL);
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  fmt.setRedBufferSize(8);
  fmt.setGreenBufferSize(8);
  fmt.setBlueBufferSize(8);
  fmt.setAlphaBufferSize(8);
  fmt.setDepthBufferSize(24);
  fmt.setStencilBufferSize(8);
  fmt.setSamples(0);  // MSAA is far too slow on llvmpipe (docs/qt6-vtk.md)
  return fmt;
}

void install_vtk_surface_format() {
  QSurfaceFormat::setDefaultFormat(vtk_surface_format());
}

namespace {

VtkViewWidget* widget_of(void* client) {
  return static_cast<VtkViewWidget*>(client);
}

bool widget_context_is_current(VtkViewWidget* w) {
  return w->context() != nullptr && QOpenGLContext::currentContext() == w->context();
}

// The black-widget trap: VTK asks for MakeCurrent many times a frame. Calling
// QOpenGLWidget::makeCurrent each time rebinds Qt's framebuffer under VTK, so only
// make current when another context (or none) is current.
void on_make_current(vtkObject*, unsigned long, void* client, void*) {
  auto* w = widget_of(client);
  if (w->context() != nullptr && !widget_context_is_current(w)) w->makeCurrent();
}

void on_is_current(vtkObject*, unsigned long, void* client, void* call_data) {
  *static_cast<bool*>(call_data) = widget_context_is_current(widget_of(client));
}

void on_supports_query(vtkObject*, unsigned long, void*, void* call_data) {
  *static_cast<int*>(call_data) = 1;  // a Qt-created 3.2 core context is direct and GL capable
}

// The interactor never renders itself: its renders become update() so that every
// render happens inside paintGL with the widget's framebuffer bound.
void on_interactor_render(vtkObject*, unsigned long, void* client, void*) {
  widget_of(client)->update();
}

void on_exit(vtkObject*, unsigned long, void*, void*) {}

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}  // swallow 'q' / 'e': never quit the app

}  // namespace

VtkViewWidget::VtkViewWidget(QWidget* parent) : QOpenGLWidget(parent), impl_(std::make_unique<Impl>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(200, 150);
  auto& d = *impl_;
  d.window->SetReadyForRendering(false);  // not until initializeGL
  d.window->SetOwnContext(false);
  d.window->SetFrameBlitModeToBlitToCurrent();
  d.window->SetMultiSamples(0);
  d.window->AddRenderer(d.renderer);

  auto observe = [this](vtkObject* subject, unsigned long event, vtkCallbackCommand* cb,
                        void (*fn)(vtkObject*, unsigned long, void*, void*)) {
    cb->SetClientData(this);
    cb->SetCallback(fn);
    subject->AddObserver(event, cb);
  };
  observe(d.window, vtkCommand::WindowMakeCurrentEvent, d.make_current_cb, on_make_current);
  observe(d.window, vtkCommand::WindowIsCurrentEvent, d.is_current_cb, on_is_current);
  observe(d.window, vtkCommand::WindowSupportsOpenGLEvent, d.support_cb, on_supports_query);
  d.window->AddObserver(vtkCommand::WindowIsDirectEvent, d.support_cb);

  d.interactor->SetRenderWindow(d.window);
  d.interactor->SetInteractorStyle(d.style);
  d.interactor->SetEnableRender(false);
  observe(d.interactor, vtkCommand::RenderEvent, d.render_cb, on_interactor_render);
  observe(d.interactor, vtkCommand::ExitEvent, d.exit_cb, on_exit);
}

VtkViewWidget::~VtkViewWidget() {
  // ~QOpenGLWidget destroys the context after impl_ is gone: release VTK's GL
  // resources now and stop listening to aboutToBeDestroyed.
  disconnect(impl_->context_destroyed);
  if (context() != nullptr) release_context();
}

vtkRenderer* VtkViewWidget::renderer() const {
  return impl_->renderer;
}
vtkRenderWindow* VtkViewWidget::render_window() const {
  return impl_->window;
}
long VtkViewWidget::frames_painted() const {
  return impl_->frames;
}
double VtkViewWidget::last_render_ms() const {
  return impl_->last_render_ms;
}
double VtkViewWidget::last_render_cpu_ms() const {
  return impl_->last_render_cpu_ms;
}
QString VtkViewWidget::gl_problem() const {
  return impl_->problem;
}
void VtkViewWidget::request_render() {
  update();
}

void VtkViewWidget::initializeGL() {
  auto& d = *impl_;
  // VTK 9.1's InitializeFromCurrentContext reports success even when its GL version
  // check failed, so check the version Qt actually gave us.
  const auto version = context()->format().version();
  if (version < qMakePair(3, 2)) {
    d.problem =
        QStringLiteral("OpenGL %1.%2 context; VTK needs 3.2 core").arg(version.first).arg(version.second);
    qWarning("telltale: %s", qPrintable(d.problem));
    return;
  }
  d.problem.clear();
  disconnect(d.context_destroyed);
  // Context re-creation (re-parenting, docking): drop VTK's resources with the old
  // context; the next initializeGL adopts the new one.
  d.context_destroyed = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this,
                                &VtkViewWidget::release_context, Qt::DirectConnection);
  d.window->SetReadyForRendering(true);
  d.window->SetIsCurrent(true);
  d.window->InitializeFromCurrentContext();
  const double dpr = devicePixelRatioF();
  d.interactor->UpdateSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  if (d.interactor->GetInitialized() == 0) d.interactor->Initialize();
}

void VtkViewWidget::release_context() {
  auto& d = *impl_;
  if (!d.window->GetReadyForRendering()) return;
  makeCurrent();
  d.window->Finalize();
  d.window->SetReadyForRendering(false);
  doneCurrent();
}

void VtkViewWidget::resizeGL(int, int) {
  const double dpr = devicePixelRatioF();
  impl_->interactor->UpdateSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
}

void VtkViewWidget::paintGL() {
  auto& d = *impl_;
  if (!d.window->GetReadyForRendering()) return;
  static const bool profile = qEnvironmentVariableIsSet("TELLTALE_PROFILE_FRAMES");
  QElapsedTimer t;
  t.start();
  const double cpu0_ms = thread_cpu_ms();
  // VTK reads the bound framebuffer at Start and blits into it at Frame.
  d.window->Render();
  d.last_render_ms = t.nsecsElapsed() * 1e-6;
  d.last_render_cpu_ms = thread_cpu_ms() - cpu0_ms;
  if (profile)
    std::fprintf(stderr, "paintGL: VTK render %.1f ms (GUI thread CPU %.1f ms)\n", d.last_render_ms,
                 d.last_render_cpu_ms);
  // VTK leaves alpha < 1 where it blended; Qt would composite the widget translucent.
  QOpenGLFunctions* f = context()->functions();
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0.0F, 0.0F, 0.0F, 1.0F);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  ++d.frames;
  emit frame_rendered();
}

}  // namespace telltale::viz
