// SPDX-License-Identifier: GPL-3.0-or-later
// The sail plan seen from the side (X aft to the right, Z up, the water at Z = 0), drawn
// from the flat, unsheeted mould of each sail (geometry::MouldSurface), so the luff
// curve and the roach look as the solver will build them. Handles to drag: tack, head,
// clew, head of the leech, roach (mid-leech). A drag is one undo step.
#pragma once
#include <QWidget>

#include <optional>
#include "app/gui/editors/side_view.h"

#include "core/types.h"

namespace telltale::gui {

class Document;

class SailPlanEditor : public QWidget {
  Q_OBJECT
 public:
  enum class Handle { kTack, kHead, kClew, kHeadLeech, kRoach };

  explicit SailPlanEditor(Document* doc, QWidget* parent = nullptr);
  QSize sizeHint() const override { return {520, 520}; }

  /// Widget position of a handle of sail `sail` (std::nullopt if the sail cannot be built).
  std::optional<QPointF> handle_position(int sail, Handle h) const;
  /// The last refusal of a drag (empty if none).
  QString message() const { return message_; }

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;

 private:
  using View = SideView;
  View fit_view() const;
  QPointF to_widget(double x_m, double z_m) const;
  Vec3 to_world(const QPointF& p) const;  // Y = 0
  void drag_to(const QPointF& p);

  Document* doc_;
  View view_;
  std::optional<View> frozen_;  // kept during a drag so the picture does not rescale under the mouse
  int drag_sail_ = -1;
  Handle drag_handle_ = Handle::kTack;
  QString message_;
};

}  // namespace telltale::gui
