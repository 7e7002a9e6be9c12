// SPDX-License-Identifier: GPL-3.0-or-later
// The sail flattened in 2-D with its fibres drawn coloured by strength (AE [N], legend on
// the right). The flat plan is the sail plan's (u, v) map: the side view (x, z) of the
// flat, unsheeted, untwisted mould (as the sail-plan editor draws it), so the luff curve,
// roach and chords are where the solver puts them; the camber depth is not developed
// (at the paper's 12.5 % camber the chord arc is ~4 % longer than drawn). Fibres live in
// (u, v) (structure/layouts.h) and are mapped through it.
//
// Handles of the selected preset: a string fan's bow (middle fibre's mid-point) and the
// radial / string fan's corner (snaps to the nearest corner); every point of the free-form
// fibres (structure::MembraneSpec::fibres). A drag is one undo step; a value the
// validators refuse (|bow| > 0.5, say) is not applied and the message says why.
#pragma once
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>
#include "app/gui/editors/side_view.h"

#include "app/gui/editors/fibre_plan.h"

namespace telltale::gui {

class Document;

class FibreCanvas : public QWidget {
  Q_OBJECT
 public:
  enum class HandleKind { kBow, kCorner, kFreePoint };
  struct Handle {
    HandleKind kind = HandleKind::kBow;
    int index = -1;  ///< layout (kBow, kCorner) or free fibre (kFreePoint)
    int point = -1;  ///< point of the free fibre
    Vec2 uv = Vec2::Zero();
  };

  explicit FibreCanvas(Document* doc, QWidget* parent = nullptr);
  QSize sizeHint() const override { return {520, 480}; }

  void set_sail(int sail);
  int sail() const { return sail_; }
  /// The preset whose handles are shown (-1: none).
  void set_selected_layout(int layout);
  /// Handles of the current sail as drawn now.
  std::vector<Handle> handles() const;
  /// Widget position of a (u, v) point (std::nullopt if the sail cannot be built).
  std::optional<QPointF> widget_position(const Vec2& uv) const;
  /// The strength range the colours span [N].
  std::pair<double, double> strength_range() const;
  QString message() const { return message_; }

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;

 private:
  using View = SideView;
  View fit_view(const Planform& plan) const;
  QPointF to_widget(const QPointF& xz) const;
  QPointF to_world(const QPointF& p) const;
  void drag_to(const QPointF& p);
  void draw_legend(class QPainter& g, double lo, double hi) const;

  Document* doc_;
  int sail_ = 0;
  int selected_ = 0;
  View view_;
  std::optional<View> frozen_;  // kept during a drag so the plan does not rescale under the mouse
  std::optional<Handle> drag_;
  QString message_;
};

}  // namespace telltale::gui
