// SPDX-License-Identifier: GPL-3.0-or-later
// The fibre-layout editor and the draggable wind gradient, driven with QTest mouse and
// keys on widgets shown under Xvfb: drags change the document in one undo step, undo
// restores it, out-of-range values are refused with the limit in the message.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QMainWindow>
#include <QTabWidget>
#include <QTest>
#include <QUndoStack>
#include <cmath>

#include "app/gui/document/document.h"
#include "app/gui/editors/fibre_canvas.h"
#include "app/gui/editors/fibre_editor.h"
#include "app/gui/editors/gradient_plot.h"
#include "app/gui/editors/panels.h"
#include "app/gui/editors/project_tree.h"
#include "app/gui/editors/property_editor.h"
#include "app/gui/editors/wind_editor.h"
#include "document_test_support.h"

namespace telltale::gui {
namespace {

using test::qt_app;
using test::type_into;
using H = FibreCanvas::HandleKind;

/// Press on `from`, move in 10 steps to `to`, release there (a user's drag).
void drag(QWidget* w, QPointF from, QPointF to) {
  const QPoint a = from.toPoint(), b = to.toPoint();
  QTest::mousePress(w, Qt::LeftButton, {}, a);
  for (int k = 1; k <= 10; ++k) QTest::mouseMove(w, a + (b - a) * k / 10);
  QTest::mouseRelease(w, Qt::LeftButton, {}, b);
}

std::optional<FibreCanvas::Handle> find_handle(const FibreCanvas& c, H kind) {
  for (const auto& h : c.handles())
    if (h.kind == kind) return h;
  return std::nullopt;
}

/// The default project with its preset turned into a string fan from the clew and one
/// free-form fibre added, the history cleared.
void string_and_free_fibre(Document& doc) {
  io::Project p = doc.project();
  auto& s = p.analysis.sails[0];
  s.fibre_layouts[0].kind = coupling::FibreLayoutKind::kString;
  s.fibre_layouts[0].corner = structure::SailCorner::kClew;
  s.fibre_layouts[0].bow = 0.08;
  s.membrane.fibres.push_back({{Vec2(0.2, 0.3), Vec2(0.5, 0.5), Vec2(0.8, 0.6)}, {}, 2e4});
  doc.reset(p);
}

struct ShownEditor {
  Document doc;
  FibreEditor editor{&doc};
  ShownEditor() {
    string_and_free_fibre(doc);
    editor.resize(900, 560);
    editor.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&editor));
  }
  FibreCanvas& canvas() { return *editor.canvas(); }
};

TEST(FibreEditorTest, DraggingAFreeFibrePointMovesItUnderTheMouseAndUndoRestoresIt) {
  qt_app();
  ShownEditor e;
  const auto before = e.doc.project().analysis.sails[0].membrane.fibres[0].points_uv;
  const Vec2 middle = before[1];
  const auto from = e.canvas().widget_position(middle);
  ASSERT_TRUE(from);
  const QPointF to = *from + QPointF(-35, 25);
  drag(&e.canvas(), *from, to);
  const Vec2 moved = e.doc.project().analysis.sails[0].membrane.fibres[0].points_uv[1];
  // A 43 px drag at the plan's tens of px per metre moves the point by metres, a good
  // fraction of the 5 m foot in u: 0.02 only says the point followed the mouse; the lines
  // below check where it landed.
  EXPECT_GT((moved - middle).norm(), 0.02);
  const auto now = e.canvas().widget_position(moved);
  ASSERT_TRUE(now);
  // The point follows the mouse: Newton inverts the plan map to ~1e-10 m; the press was
  // at the handle's rounded pixel, so the point ends within ~0.71 px of the release.
  EXPECT_LT(std::hypot(now->x() - to.toPoint().x(), now->y() - to.toPoint().y()), 1.0);
  EXPECT_EQ(e.doc.undo_stack()->count(), 1);  // ten moves merged into one step
  e.doc.undo_stack()->undo();
  EXPECT_EQ(e.doc.project().analysis.sails[0].membrane.fibres[0].points_uv, before);
}

TEST(FibreEditorTest, DraggingTheStringBowOutwardsIncreasesItAndTooFarIsRefused) {
  qt_app();
  ShownEditor e;
  e.editor.select_row(0);
  const auto bow = find_handle(e.canvas(), H::kBow);
  ASSERT_TRUE(bow);
  // The middle fibre of the fan, straight (bow 0): the bow handle sits at its chord's
  // mid-point plus bow x the sideways vector (layouts.cpp), so doubling the handle's
  // offset from that mid-point on screen about doubles the bow (the plan map is close to
  // affine over this small region: between 1.5x and 2.5x).
  coupling::FibreLayout straight = e.doc.project().analysis.sails[0].fibre_layouts[0];
  straight.bow = 0.0;
  const auto fibres = expand_layout(straight);
  const auto& middle = fibres[fibres.size() / 2].points_uv;
  const auto from = e.canvas().widget_position(bow->uv);
  const auto mid = e.canvas().widget_position(0.5 * (middle.front() + middle.back()));
  ASSERT_TRUE(from && mid);
  drag(&e.canvas(), *from, *from + (*from - *mid));
  const double bent = e.doc.project().analysis.sails[0].fibre_layouts[0].bow;
  // Twice the handle's offset from the chord midpoint is twice the bow of 0.08 where the bow
  // maps linearly to the offset; the +-25 % band is for the string's curvature at the handle.
  EXPECT_GT(bent, 1.5 * 0.08);
  EXPECT_LT(bent, 2.5 * 0.08);
  EXPECT_EQ(e.doc.undo_stack()->count(), 1);
  // Far out of the sail towards the tack: the bow would exceed case.cpp's limit 0.5.
  const auto bow2 = find_handle(e.canvas(), H::kBow);
  const auto from2 = e.canvas().widget_position(bow2->uv);
  const auto tack = e.canvas().widget_position(Vec2(0.0, 0.0));
  drag(&e.canvas(), *from2, *tack);
  EXPECT_TRUE(e.canvas().message().contains(QStringLiteral("fibre_layouts[0].bow")))
      << e.canvas().message().toStdString();
  EXPECT_TRUE(e.canvas().message().contains(QStringLiteral("<= 0.5"))) << e.canvas().message().toStdString();
  EXPECT_LE(std::abs(e.doc.project().analysis.sails[0].fibre_layouts[0].bow), 0.5);
  while (e.doc.undo_stack()->canUndo()) e.doc.undo_stack()->undo();
  EXPECT_DOUBLE_EQ(e.doc.project().analysis.sails[0].fibre_layouts[0].bow, 0.08);
}

TEST(FibreEditorTest, DraggingTheFanCornerSnapsItToTheNearestCorner) {
  qt_app();
  ShownEditor e;
  e.editor.select_row(0);
  const auto corner = find_handle(e.canvas(), H::kCorner);
  ASSERT_TRUE(corner);
  EXPECT_EQ(corner->uv, Vec2(1.0, 0.0));  // the clew
  const auto from = e.canvas().widget_position(corner->uv);
  const auto head = e.canvas().widget_position(Vec2(0.0, 1.0));
  drag(&e.canvas(), *from, *head + QPointF(8, 8));
  EXPECT_EQ(e.doc.project().analysis.sails[0].fibre_layouts[0].corner, structure::SailCorner::kHead);
  e.doc.undo_stack()->undo();
  EXPECT_EQ(e.doc.project().analysis.sails[0].fibre_layouts[0].corner, structure::SailCorner::kClew);
}

TEST(FibreEditorTest, OutOfRangeCountAndStrengthAreRefusedWithTheLimit) {
  qt_app();
  ShownEditor e;
  e.editor.select_row(0);
  auto* count = qobject_cast<QDoubleSpinBox*>(
      e.editor.fields()->editor_for(QStringLiteral("sails[0].fibre_layouts[0].count")));
  auto* strength = qobject_cast<QDoubleSpinBox*>(
      e.editor.fields()->editor_for(QStringLiteral("sails[0].fibre_layouts[0].strength_N_each")));
  ASSERT_NE(count, nullptr);
  ASSERT_NE(strength, nullptr);
  EXPECT_EQ(strength->suffix(), QStringLiteral(" N"));
  type_into(count, QStringLiteral("5000"));
  EXPECT_TRUE(e.editor.fields()->message().contains(QStringLiteral("count <= 2000")))
      << e.editor.fields()->message().toStdString();
  EXPECT_EQ(e.doc.project().analysis.sails[0].fibre_layouts[0].count, 10);
  type_into(strength, QStringLiteral("-5"));
  EXPECT_TRUE(e.editor.fields()->message().contains(QStringLiteral("0 N <= ")))
      << e.editor.fields()->message().toStdString();
  EXPECT_DOUBLE_EQ(e.doc.project().analysis.sails[0].fibre_layouts[0].strength_N_each, 1e4);
  e.editor.select_row(1);  // the free fibre: its strength is checked against the file's limit
  type_into(e.editor.free_strength(), QStringLiteral("-100"));
  EXPECT_TRUE(e.editor.message().contains(QStringLiteral("sails[0].structure.fibres[0].strength_N")))
      << e.editor.message().toStdString();
  EXPECT_TRUE(e.editor.message().contains(QStringLiteral("0 N <= "))) << e.editor.message().toStdString();
  EXPECT_DOUBLE_EQ(e.doc.project().analysis.sails[0].membrane.fibres[0].strength_N, 2e4);
  EXPECT_DOUBLE_EQ(e.editor.free_strength()->value(), 2e4);  // put back
  EXPECT_EQ(e.doc.undo_stack()->count(), 0);
  e.editor.select_row(0);  // the form is rebuilt for the preset
  count = qobject_cast<QDoubleSpinBox*>(
      e.editor.fields()->editor_for(QStringLiteral("sails[0].fibre_layouts[0].count")));
  ASSERT_NE(count, nullptr);
  type_into(count, QStringLiteral("24"));
  EXPECT_EQ(e.doc.project().analysis.sails[0].fibre_layouts[0].count, 24);
}

TEST(FibreEditorTest, TheProjectTreesFibreLayoutItemOpensTheFibreEditor) {
  qt_app();
  QMainWindow window;
  Document doc(&window);
  const Panels p = install_panels(&window, &doc);
  EXPECT_EQ(p.editors->count(), 5);
  p.tree->select({ItemRef::Kind::kFibreLayout, 0, 0});
  EXPECT_EQ(p.editors->tabText(p.editors->currentIndex()), QStringLiteral("Fibres"));
  EXPECT_EQ(p.fibres->selected_row(), 0);
  EXPECT_EQ(p.fibres->fields()->item(), (ItemRef{ItemRef::Kind::kFibreLayout, 0, 0}));
}

TEST(GradientPlotTest, DraggingThePowerLawCurveSetsTheExponentThroughThePointAndUndoRestoresIt) {
  qt_app();
  Document doc;
  WindEditor wind(&doc);
  wind.resize(900, 700);
  wind.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&wind));
  GradientPlot* plot = wind.gradient();
  constexpr double z = 3.0, H = 10.0;  // default reference height 10 m
  const auto from = plot->curve_point(z);
  ASSERT_TRUE(from);
  const double ppf = plot->pixels_per_factor();
  const double f0 = std::pow(z / H, 1.0 / 7.0);  // docs/theory.md §1 default exponent 1/7
  drag(plot->viewport(), *from, *from + QPointF(30, 0));
  // Through (f0 + 30 px, z): a = ln f / ln(z/H). The press was at a rounded pixel: up to
  // 0.5 px in f and in z; bound the exponent's error by both.
  const double f1 = f0 + (from->toPoint().x() + 30 - from->x()) / ppf;
  const double a = std::log(f1) / std::log(z / H);
  const double px_per_m = std::abs(plot->curve_point(z - 0.5)->y() - plot->curve_point(z + 0.5)->y());
  const double dz = 0.5 / px_per_m;
  const double tol = 0.5 / ppf / (f1 * std::abs(std::log(z / H))) +
                     std::abs(std::log(f1)) * dz / (z * std::pow(std::log(z / H), 2));
  EXPECT_NEAR(doc.project().analysis.wind.gradient.power_exponent, a, tol);
  EXPECT_LT(doc.project().analysis.wind.gradient.power_exponent,
            1.0 / 7.0);  // more wind low down: flatter profile
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  doc.undo_stack()->undo();
  EXPECT_DOUBLE_EQ(doc.project().analysis.wind.gradient.power_exponent, 1.0 / 7.0);
}

TEST(GradientPlotTest, DraggingALogLawCurveSetsTheRoughnessAndATablePointMoves) {
  qt_app();
  Document doc;
  doc.edit(QStringLiteral("log"),
           [](io::Project& p) { p.analysis.wind.gradient.kind = wind::GradientKind::kLogLaw; });
  WindEditor wind(&doc);
  wind.resize(900, 700);
  wind.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&wind));
  GradientPlot* plot = wind.gradient();
  const auto from = plot->curve_point(2.0);
  ASSERT_TRUE(from);
  drag(plot->viewport(), *from, *from + QPointF(-25, 0));
  // Less wind low down = rougher water: z0 grows from the open-sea 2e-4 m.
  EXPECT_GT(doc.project().analysis.wind.gradient.roughness_z0_m, 2e-4);
  doc.undo_stack()->undo();
  EXPECT_DOUBLE_EQ(doc.project().analysis.wind.gradient.roughness_z0_m, 2e-4);
  doc.edit(QStringLiteral("table"), [](io::Project& p) {
    p.analysis.wind.gradient.kind = wind::GradientKind::kTable;
    p.analysis.wind.gradient.table = {{1.0, 0.7}, {5.0, 0.9}, {10.0, 1.0}};
  });
  const auto point = plot->curve_point(5.0);
  ASSERT_TRUE(point);
  drag(plot->viewport(), *point, *point + QPointF(20, 0));
  EXPECT_GT(doc.project().analysis.wind.gradient.table[1].second,
            0.9);  // its value before: dragged right, it grows
  EXPECT_NEAR(doc.project().analysis.wind.gradient.table[1].first, 5.0,
              0.2);  // horizontal drag: height kept to a pixel
}

TEST(GradientPlotTest, ChoosingATableGradientSeedsItFromTheCurveShown) {
  qt_app();
  Document doc;
  WindEditor wind(&doc);
  auto* kind = qobject_cast<QComboBox*>(wind.fields()->editor_for(QStringLiteral("wind.gradient.kind")));
  ASSERT_NE(kind, nullptr);
  kind->setCurrentIndex(kind->findText(QStringLiteral("table")));
  const auto& g = doc.project().analysis.wind.gradient;
  ASSERT_EQ(g.kind, wind::GradientKind::kTable)
      << wind.fields()->message().toStdString();  // an empty table would be refused
  ASSERT_EQ(g.table.size(), 5u);
  EXPECT_DOUBLE_EQ(g.table[3].first, 10.0);                         // the reference height...
  EXPECT_DOUBLE_EQ(g.table[3].second, 1.0);                         // ...where every gradient is 1
  EXPECT_NEAR(g.table[0].second, std::pow(0.1, 1.0 / 7.0), 1e-12);  // the 1/7 power law it replaces, at 1 m
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.project().analysis.wind.gradient.kind, wind::GradientKind::kPowerLaw);
  EXPECT_TRUE(doc.project().analysis.wind.gradient.table.empty());
}

}  // namespace
}  // namespace telltale::gui
