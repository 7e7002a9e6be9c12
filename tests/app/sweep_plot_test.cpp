// SPDX-License-Identifier: GPL-3.0-or-later
// The sweep plot (app/gui/plots/sweep_plot.cpp): a finished sweep's table, any figure
// against any axis, one curve per value of the other axis.
#include <gtest/gtest.h>

#include <QApplication>
#include <QChart>
#include <QComboBox>
#include <QXYSeries>

#include "app/gui/plots/sweep_plot.h"
#include "document_test_support.h"

namespace telltale::gui {
namespace {

// 2 AWA x 3 sheeting; thrust = AWA * 10 + sheeting; the case at (25, 12) has no figure.
sweep::TableData table() {
  sweep::TableData t;
  t.axes = {"coupling.max_steps", "wind.apparent_angle_deg", "sails[0].plan.sheeting_angle_deg"};
  t.figures = {"final.thrust_N", "steps"};
  size_t k = 0;
  for (double awa : {20.0, 25.0})
    for (double sheet : {10.0, 12.0, 14.0}) {
      sweep::TableRow r;
      r.index = k++;
      r.inputs = {12, awa, sheet};
      const bool missing = awa == 25.0 && sheet == 12.0;
      r.status = missing ? "failed" : "converged";
      r.figures = {missing ? std::nullopt : std::optional<double>(awa * 10 + sheet), 12.0};
      t.rows.push_back(r);
    }
  return t;
}

TEST(SweepPlot, PlotsAFigureAgainstAnAxisOneCurvePerValueOfTheOthers) {
  test::qt_app();
  SweepPlot plot;
  plot.set_table(table());
  // The default horizontal axis is the one with the most values (sheeting, 3), not the
  // fixed step limit.
  EXPECT_EQ(plot.axis_box()->currentIndex(), 2);
  EXPECT_EQ(plot.figure_box()->currentText(), "final.thrust_N");
  auto series = plot.chart()->series();
  ASSERT_EQ(series.size(), 2);  // one curve per AWA
  auto* s25 = qobject_cast<QXYSeries*>(series[1]);
  ASSERT_NE(s25, nullptr);
  EXPECT_EQ(s25->name(), "coupling.max_steps = 12, wind.apparent_angle_deg = 25");
  ASSERT_EQ(s25->count(), 2);  // the case without a figure is left out
  EXPECT_EQ(s25->at(0), QPointF(10, 260));
  EXPECT_EQ(s25->at(1), QPointF(14, 264));
  // Against AWA: one curve per sheeting angle, the CSV export holds the points shown.
  plot.select(1, 0);
  EXPECT_EQ(plot.chart()->series().size(), 3);
  EXPECT_EQ(plot.csv_table().rows.size(), 5u);
  EXPECT_EQ(plot.csv_table().header[1], "wind.apparent_angle_deg");
}

}  // namespace
}  // namespace telltale::gui
