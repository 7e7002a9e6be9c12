// SPDX-License-Identifier: GPL-3.0-or-later
// Qt input -> VTK interactor events. VTK wants device pixels with y up.
#include <vtkCommand.h>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include "viz/detail/vtk_view_impl.h"

namespace telltale::viz {
namespace {

void set_position(vtkRenderWindowInteractor* iren, const QWidget* w, QPointF pos, Qt::KeyboardModifiers mods,
                  int repeat) {
  const double dpr = w->devicePixelRatioF();
  iren->SetEventInformationFlipY(static_cast<int>(pos.x() * dpr), static_cast<int>(pos.y() * dpr),
                                 (mods & Qt::ControlModifier) ? 1 : 0, (mods & Qt::ShiftModifier) ? 1 : 0, 0,
                                 repeat);
  iren->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
}

unsigned long press_event(Qt::MouseButton b) {
  switch (b) {
    case Qt::LeftButton:
      return vtkCommand::LeftButtonPressEvent;
    case Qt::MiddleButton:
      return vtkCommand::MiddleButtonPressEvent;
    case Qt::RightButton:
      return vtkCommand::RightButtonPressEvent;
    default:
      return vtkCommand::NoEvent;
  }
}

unsigned long release_event(Qt::MouseButton b) {
  switch (b) {
    case Qt::LeftButton:
      return vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton:
      return vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton:
      return vtkCommand::RightButtonReleaseEvent;
    default:
      return vtkCommand::NoEvent;
  }
}

// Key symbols VTK's interactor styles react to; printable keys pass their character.
const char* key_sym(int key) {
  switch (key) {
    case Qt::Key_Left:
      return "Left";
    case Qt::Key_Right:
      return "Right";
    case Qt::Key_Up:
      return "Up";
    case Qt::Key_Down:
      return "Down";
    case Qt::Key_Escape:
      return "Escape";
    case Qt::Key_Shift:
      return "Shift_L";
    case Qt::Key_Control:
      return "Control_L";
    default:
      return nullptr;
  }
}

void forward_key(vtkRenderWindowInteractor* iren, QKeyEvent* e, bool press) {
  const QByteArray text = e->text().toLatin1();
  const char ascii = text.isEmpty() ? '\0' : text.at(0);
  const char* sym = key_sym(e->key());
  const std::string sym_text = sym != nullptr ? std::string(sym) : std::string(1, ascii);
  const auto mods = e->modifiers();
  iren->SetKeyEventInformation((mods & Qt::ControlModifier) ? 1 : 0, (mods & Qt::ShiftModifier) ? 1 : 0,
                               ascii, e->isAutoRepeat() ? 1 : 0, sym_text.c_str());
  iren->InvokeEvent(press ? vtkCommand::KeyPressEvent : vtkCommand::KeyReleaseEvent, e);
  if (press && ascii != '\0') iren->InvokeEvent(vtkCommand::CharEvent, e);
}

}  // namespace

void VtkViewWidget::mousePressEvent(QMouseEvent* e) {
  const unsigned long ev = press_event(e->button());
  if (ev == vtkCommand::NoEvent) return;
  set_position(impl_->interactor, this, e->position(), e->modifiers(), 0);
  impl_->interactor->InvokeEvent(ev, e);
}

void VtkViewWidget::mouseDoubleClickEvent(QMouseEvent* e) {
  const unsigned long ev = press_event(e->button());
  if (ev == vtkCommand::NoEvent) return;
  set_position(impl_->interactor, this, e->position(), e->modifiers(), 1);
  impl_->interactor->InvokeEvent(ev, e);
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* e) {
  const unsigned long ev = release_event(e->button());
  if (ev == vtkCommand::NoEvent) return;
  set_position(impl_->interactor, this, e->position(), e->modifiers(), 0);
  impl_->interactor->InvokeEvent(ev, e);
}

void VtkViewWidget::mouseMoveEvent(QMouseEvent* e) {
  set_position(impl_->interactor, this, e->position(), e->modifiers(), 0);
  impl_->interactor->InvokeEvent(vtkCommand::MouseMoveEvent, e);
}

void VtkViewWidget::wheelEvent(QWheelEvent* e) {
  const int dy = e->angleDelta().y();
  if (dy == 0) return;
  set_position(impl_->interactor, this, e->position(), e->modifiers(), 0);
  impl_->interactor->InvokeEvent(
      dy > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent, e);
  e->accept();
}

void VtkViewWidget::keyPressEvent(QKeyEvent* e) {
  forward_key(impl_->interactor, e, true);
}
void VtkViewWidget::keyReleaseEvent(QKeyEvent* e) {
  forward_key(impl_->interactor, e, false);
}

void VtkViewWidget::enterEvent(QEnterEvent* e) {
  set_position(impl_->interactor, this, e->position(), Qt::NoModifier, 0);
  impl_->interactor->InvokeEvent(vtkCommand::EnterEvent, e);
}

void VtkViewWidget::leaveEvent(QEvent* e) {
  impl_->interactor->InvokeEvent(vtkCommand::LeaveEvent, e);
}

}  // namespace telltale::viz
