// SPDX-License-Identifier: GPL-3.0-or-later
// The wind gradient you can drag: the speed ratio f(z) = V_W(z) / V_T against height
// (wind/wind.h), with the power law and the log law both drawn (the active one solid, the
// other dashed at its own parameter) and, for a table gradient, its (z, factor) points.
// Dragging the active curve through a point (f, z) solves its parameter from that point:
//   power law  f = (z/H)^a                    ->  a = ln f / ln(z/H)
//   log law    f = ln(z/z0) / ln(H/z0)        ->  ln z0 = (ln z - f ln H) / (1 - f)
// (every curve passes through f = 1 at the reference height H, so points near H are not
// used); a table point is moved to (z, f). A drag is one undo step; a parameter the
// validator refuses (exponent outside [0, 1], say) is not applied and the limit is shown.
#pragma once
#include <QChartView>
#include <optional>

class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace telltale::gui {

class Document;

class GradientPlot : public QChartView {
  Q_OBJECT
 public:
  explicit GradientPlot(Document* doc, QWidget* parent = nullptr);

  /// Viewport position of the active curve (or of table point `z_m` is nearest) at height z.
  std::optional<QPointF> curve_point(double z_m) const;
  /// Pixels per unit of factor along the horizontal axis (for tests).
  double pixels_per_factor() const;
  QString message() const { return message_; }

 signals:
  void message_changed(const QString& message);

 protected:
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;

 private:
  void refresh();
  QPointF to_value(const QPointF& viewport) const;
  QPointF to_viewport(const QPointF& value) const;
  void drag_to(const QPointF& viewport);

  Document* doc_;
  QLineSeries* power_ = nullptr;
  QLineSeries* log_ = nullptr;
  QLineSeries* table_ = nullptr;
  QScatterSeries* points_ = nullptr;
  QValueAxis* factor_axis_ = nullptr;
  QValueAxis* height_axis_ = nullptr;
  bool dragging_ = false;
  int drag_point_ = -1;  ///< table row, -1 = the power / log curve
  QString message_;
};

}  // namespace telltale::gui
