// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/vtk_view_widget.h"

#include <time.h>
#include <vtkCommand.h>
#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QPainter>
#include <QPixmap>
#include <QVBoxLayout>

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

detail::VtkGlWindow* window_of(void* client) {
  return static_cast<detail::VtkGlWindow*>(client);
}

bool window_context_is_current(detail::VtkGlWindow* w) {
  return w->context() != nullptr && QOpenGLContext::currentContext() == w->context();
}

// The black-view trap: VTK asks for MakeCurrent many times a frame, and each
// QOpenGLWindow::makeCurrent rebinds the default framebuffer under VTK, so only make current
// when another context (or none) is current.
void on_make_current(vtkObject*, unsigned long, void* client, void*) {
  auto* w = window_of(client);
  if (w->context() != nullptr && !window_context_is_current(w)) w->makeCurrent();
}

void on_is_current(vtkObject*, unsigned long, void* client, void* call_data) {
  *static_cast<bool*>(call_data) = window_context_is_current(window_of(client));
}

void on_supports_query(vtkObject*, unsigned long, void*, void* call_data) {
  *static_cast<int*>(call_data) = 1;  // a Qt-created 3.2 core context is direct and GL capable
}

// The interactor never renders itself: its renders become update() so that every
// render happens inside paintGL with the window's framebuffer bound.
void on_interactor_render(vtkObject*, unsigned long, void* client, void*) {
  window_of(client)->update();
}

void on_exit(vtkObject*, unsigned long, void*, void*) {}  // swallow 'q' / 'e': never quit the app

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

VtkViewWidget::VtkViewWidget(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(200, 150);
  auto& d = *impl_;
  // The GL window takes neither the mouse nor the focus: its input falls through to this
  // widget, which keeps the focus, the shortcuts and the forwarding to VTK of a plain widget.
  d.gl = new detail::VtkGlWindow(this);
  d.gl->setFlags(d.gl->flags() | Qt::WindowTransparentForInput | Qt::WindowDoesNotAcceptFocus);
  d.container = QWidget::createWindowContainer(d.gl, this);
  d.container->setFocusPolicy(Qt::NoFocus);
  d.container->setMouseTracking(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(d.container);
  connect(d.gl, &QOpenGLWindow::frameSwapped, this, &VtkViewWidget::frame_swapped);

  d.window->SetReadyForRendering(false);  // not until initializeGL
  d.window->SetOwnContext(false);
  d.window->SetFrameBlitModeToBlitToCurrent();
  d.window->SetMultiSamples(0);
  d.window->AddRenderer(d.renderer);

  auto observe = [&d](vtkObject* subject, unsigned long event, vtkCallbackCommand* cb,
                      void (*fn)(vtkObject*, unsigned long, void*, void*)) {
    cb->SetClientData(d.gl);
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
  // The GL window (and its context) goes with its container: release VTK's GL resources
  // first, stop listening to aboutToBeDestroyed, and delete the container while impl_ lives.
  disconnect(impl_->context_destroyed);
  if (impl_->gl->context() != nullptr) release_context();
  delete impl_->container;
}

vtkRenderer* VtkViewWidget::renderer() const {
  return impl_->renderer;
}
vtkRenderWindow* VtkViewWidget::render_window() const {
  return impl_->window;
}
QWindow* VtkViewWidget::gl_window() const {
  return impl_->gl;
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
  impl_->gl->update();
}

void VtkViewWidget::initialize_gl() {
  auto& d = *impl_;
  // VTK 9.1's InitializeFromCurrentContext reports success even when its GL version
  // check failed, so check the version Qt actually gave us.
  QOpenGLContext* context = d.gl->context();
  const auto version = context->format().version();
  if (version < qMakePair(3, 2)) {
    d.problem =
        QStringLiteral("OpenGL %1.%2 context; VTK needs 3.2 core").arg(version.first).arg(version.second);
    qWarning("telltale: %s", qPrintable(d.problem));
    return;
  }
  d.problem.clear();
  disconnect(d.context_destroyed);
  // Should the context be destroyed with the window still alive, VTK's resources go with it.
  d.context_destroyed = connect(context, &QOpenGLContext::aboutToBeDestroyed, this,
                                &VtkViewWidget::release_context, Qt::DirectConnection);
  d.window->SetReadyForRendering(true);
  d.window->SetIsCurrent(true);
  d.window->InitializeFromCurrentContext();
  resize_gl();
  if (d.interactor->GetInitialized() == 0) d.interactor->Initialize();
}

void VtkViewWidget::release_context() {
  auto& d = *impl_;
  if (!d.window->GetReadyForRendering()) return;
  d.gl->makeCurrent();
  d.window->Finalize();
  d.window->SetReadyForRendering(false);
  d.gl->doneCurrent();
}

void VtkViewWidget::resize_gl() {
  const double dpr = impl_->gl->devicePixelRatio();
  impl_->interactor->UpdateSize(static_cast<int>(impl_->gl->width() * dpr),
                                static_cast<int>(impl_->gl->height() * dpr));
}

// One VTK render into the window's back buffer (the default framebuffer, bound).
void VtkViewWidget::render_scene() {
  auto& d = *impl_;
  // VTK reads the bound framebuffer at Start and blits into it at Frame.
  d.window->Render();
  // VTK leaves alpha < 1 where it blended; a window with an alpha channel would show through.
  QOpenGLFunctions* f = d.gl->context()->functions();
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0.0F, 0.0F, 0.0F, 1.0F);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void VtkViewWidget::paint_gl() {
  auto& d = *impl_;
  if (!d.window->GetReadyForRendering()) return;
  static const bool profile = qEnvironmentVariableIsSet("TELLTALE_PROFILE_FRAMES");
  QElapsedTimer t;
  t.start();
  const double cpu0_ms = thread_cpu_ms();
  render_scene();
  d.last_render_ms = t.nsecsElapsed() * 1e-6;
  d.last_render_cpu_ms = thread_cpu_ms() - cpu0_ms;
  if (profile)
    std::fprintf(stderr, "paintGL: VTK render %.1f ms (GUI thread CPU %.1f ms)\n", d.last_render_ms,
                 d.last_render_cpu_ms);
  ++d.frames;
  emit frame_rendered();
}

QImage VtkViewWidget::grabFramebuffer() {
  auto& d = *impl_;
  if (d.gl->context() == nullptr || !d.window->GetReadyForRendering()) return {};
  d.gl->makeCurrent();  // binds the default framebuffer
  render_scene();
  const double dpr = d.gl->devicePixelRatio();
  const QSize size(static_cast<int>(d.gl->width() * dpr), static_cast<int>(d.gl->height() * dpr));
  QImage image(size, QImage::Format_RGBA8888);
  QOpenGLExtraFunctions* f = d.gl->context()->extraFunctions();
  f->glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);  // VTK may leave its own bound for reading
  f->glReadBuffer(GL_BACK);                      // the frame just rendered, not yet swapped
  f->glPixelStorei(GL_PACK_ALIGNMENT, 4);
  f->glReadPixels(0, 0, size.width(), size.height(), GL_RGBA, GL_UNSIGNED_BYTE, image.bits());
  image = std::move(image).mirrored(false, true).convertToFormat(QImage::Format_RGB32);  // GL rows go up
  image.setDevicePixelRatio(dpr);
  return image;
}

int VtkViewWidget::shader_programs() {
  auto& d = *impl_;
  if (d.gl->context() == nullptr || !d.window->GetReadyForRendering()) return -1;
  d.gl->makeCurrent();
  QOpenGLExtraFunctions* f = d.gl->context()->extraFunctions();
  // Mesa names shaders and programs from one counter, from 1 up, and VTK keeps its programs
  // for the context's life: a scan of the first names finds them all (the default scene
  // holds about 20; a name beyond the scan would be a leak of thousands of objects).
  constexpr GLuint kScan = 8192;
  int programs = 0;
  for (GLuint id = 1; id <= kScan; ++id)
    if (f->glIsProgram(id) == GL_TRUE) ++programs;
  return programs;
}

bool VtkViewWidget::render_unshown() {
  auto& d = *impl_;
  if (d.gl->context() == nullptr || !d.window->GetReadyForRendering()) return false;
  d.gl->makeCurrent();
  render_scene();
  return true;
}

// On the screen the GL window covers this widget; painted only for grab_window.
void VtkViewWidget::paintEvent(QPaintEvent*) {
  if (!impl_->painting_for_grab) return;
  const QImage frame = grabFramebuffer();
  if (frame.isNull()) return;
  QPainter painter(this);
  painter.drawImage(QRectF(rect()), frame);
}

QPixmap grab_window(QWidget* window) {
  const QList<VtkViewWidget*> views = window->findChildren<VtkViewWidget*>();
  for (VtkViewWidget* v : views) v->impl_->painting_for_grab = true;
  QPixmap shot = window->grab();
  for (VtkViewWidget* v : views) v->impl_->painting_for_grab = false;
  return shot;
}

}  // namespace telltale::viz
