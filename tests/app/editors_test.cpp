// SPDX-License-Identifier: GPL-3.0-or-later
// Project tree, property editor and editors, driven as a user would (QTest keys and
// mouse) on widgets shown under Xvfb.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QTableWidget>
#include <QTest>
#include <QTreeWidgetItemIterator>
#include <QUndoStack>
#include <algorithm>
#include <cmath>

#include "app/gui/document/document.h"
#include "app/gui/editors/mould_editor.h"
#include "app/gui/editors/panels.h"
#include "app/gui/editors/project_tree.h"
#include "app/gui/editors/property_editor.h"
#include "app/gui/editors/property_fields.h"
#include "app/gui/editors/sail_plan_editor.h"
#include "app/gui/editors/section_view.h"
#include "app/gui/editors/trim_editor.h"
#include "app/gui/editors/wind_editor.h"
#include "app/gui/plots/plots_panel.h"
#include "bodies/shapes.h"
#include "coupling/mast_placement.h"
#include "coupling/runner.h"
#include "document_test_support.h"

namespace telltale::gui {
namespace {

using test::qt_app;
using test::type_into;

TEST(EditorsTest, TheTreeListsTheProjectAndSelectingAnItemFillsThePropertyEditor) {
  qt_app();
  Document doc;
  ProjectTree tree(&doc);
  PropertyEditor props(&doc);
  QObject::connect(&tree, &ProjectTree::item_selected, &props, &PropertyEditor::set_item);
  QStringList top;
  for (int i = 0; i < tree.topLevelItemCount(); ++i) top << tree.topLevelItem(i)->text(0);
  EXPECT_EQ(top, (QStringList{"Rig", "Fibre layouts", "Battens", "Wind", "Trim", "Solver", "Results"}));
  tree.select({ItemRef::Kind::kSail, 0});
  EXPECT_EQ(props.item().kind, ItemRef::Kind::kSail);
  auto* foot = qobject_cast<QDoubleSpinBox*>(props.editor_for(QStringLiteral("sails[0].plan.foot_chord_m")));
  ASSERT_NE(foot, nullptr);
  EXPECT_EQ(foot->suffix(), QStringLiteral(" m"));
  EXPECT_DOUBLE_EQ(foot->value(), 5.0);  // paper Test 2 foot chord (validation A3)
}

TEST(EditorsTest, APropertyEditThroughTheKeyboardIsUndoable) {
  qt_app();
  Document doc;
  PropertyEditor props(&doc);
  props.set_item({ItemRef::Kind::kSail, 0});
  props.show();
  auto* sheet =
      qobject_cast<QDoubleSpinBox*>(props.editor_for(QStringLiteral("sails[0].plan.sheeting_angle_deg")));
  ASSERT_NE(sheet, nullptr);
  EXPECT_EQ(sheet->suffix(), QStringLiteral(" deg"));
  type_into(sheet, QStringLiteral("15.5"));
  EXPECT_DOUBLE_EQ(doc.project().analysis.sails[0].plan.sheeting_angle_deg, 15.5);
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  doc.undo_stack()->undo();
  EXPECT_DOUBLE_EQ(sheet->value(), 13.5);  // the editor follows the document
  doc.undo_stack()->redo();
  EXPECT_DOUBLE_EQ(sheet->value(), 15.5);
}

QPushButton* button(QWidget& w, const QString& text) {
  for (auto* b : w.findChildren<QPushButton*>())
    if (b->text() == text) return b;
  return nullptr;
}

bool tree_has(const ProjectTree& tree, const QString& text) {
  for (QTreeWidgetItemIterator it(const_cast<ProjectTree*>(&tree)); *it != nullptr; ++it)
    if ((*it)->text(0) == text) return true;
  return false;
}

// The mast and hull (docs/bodies.md): added from the Rig item, listed under it in the
// tree, their table's fields in the property editor, every change one undo step.
TEST(EditorsTest, TheMastIsAddedEditedAndUndoneFromTheTree) {
  qt_app();
  Document doc;
  ProjectTree tree(&doc);
  PropertyEditor props(&doc);
  QObject::connect(&tree, &ProjectTree::item_selected, &props, &PropertyEditor::set_item);
  props.show();
  EXPECT_FALSE(tree_has(tree, QStringLiteral("Mast")));
  tree.select({ItemRef::Kind::kRig});
  QPushButton* add = button(props, QStringLiteral("Add mast"));
  ASSERT_NE(add, nullptr);
  add->click();
  ASSERT_TRUE(doc.project().analysis.mast);
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  {
    // The mast stands ahead of the main's luff (coupling/mast_placement.h), so the
    // case runs: the library's default mast at the origin stood round the luff, and the
    // lattice refuses a sail's vortex segment through a body.
    const bodies::MastSpec& m = *doc.project().analysis.mast;
    const auto& plan = doc.project().analysis.sails.front().plan;
    EXPECT_NEAR(m.foot_gff_m.x() + 0.5 * m.chord_m + coupling::kMastLuffGap_m,
                std::min(plan.tack_gff_m.x(), plan.head_point_gff_m().x()), 1e-12);  // rounding of the sum
    EXPECT_DOUBLE_EQ(m.height_m, plan.head_point_gff_m().z() + coupling::kMastTopAboveHead_m);
    coupling::Runner runner(doc.project().analysis);
    EXPECT_NO_THROW(runner.advance());
  }
  EXPECT_TRUE(tree_has(tree, QStringLiteral("Mast")));
  EXPECT_EQ(button(props, QStringLiteral("Add mast")), nullptr);  // one mast
  EXPECT_NE(button(props, QStringLiteral("Add hull")), nullptr);

  tree.select({ItemRef::Kind::kMast});
  EXPECT_EQ(props.item().kind, ItemRef::Kind::kMast);
  auto* chord = qobject_cast<QDoubleSpinBox*>(props.editor_for(QStringLiteral("mast.chord_m")));
  ASSERT_NE(chord, nullptr);
  EXPECT_EQ(chord->suffix(), QStringLiteral(" m"));
  EXPECT_DOUBLE_EQ(chord->value(), bodies::MastSpec{}.chord_m);
  ASSERT_NE(props.editor_for(QStringLiteral("mast.foot_gff_m.x")), nullptr);  // [x, y, z] by component
  type_into(chord, QStringLiteral("0.25"));
  EXPECT_DOUBLE_EQ(doc.project().analysis.mast->chord_m, 0.25);
  EXPECT_EQ(doc.undo_stack()->count(), 2);
  // The table's limit, as the file reader's (bodies/options_table.h: 1e-3 .. 10 m).
  type_into(chord, QStringLiteral("12"));
  EXPECT_DOUBLE_EQ(doc.project().analysis.mast->chord_m, 0.25);
  EXPECT_TRUE(props.message().contains(QStringLiteral("mast.chord_m"))) << props.message().toStdString();

  doc.undo_stack()->undo();
  EXPECT_DOUBLE_EQ(doc.project().analysis.mast->chord_m, bodies::MastSpec{}.chord_m);
  doc.undo_stack()->undo();
  EXPECT_FALSE(doc.project().analysis.mast);
  EXPECT_FALSE(tree_has(tree, QStringLiteral("Mast")));
}

TEST(EditorsTest, AnOutOfRangeValueTypedInIsRefusedWithTheLimitShown) {
  qt_app();
  Document doc;
  PropertyEditor props(&doc);
  props.set_item({ItemRef::Kind::kSail, 0});
  props.show();
  auto* foot = qobject_cast<QDoubleSpinBox*>(props.editor_for(QStringLiteral("sails[0].plan.foot_chord_m")));
  ASSERT_NE(foot, nullptr);
  type_into(foot, QStringLiteral("-3"));
  EXPECT_TRUE(props.message().contains(QStringLiteral("foot_chord_m"))) << props.message().toStdString();
  EXPECT_TRUE(props.message().contains(QStringLiteral("0.01 m <= ")))
      << props.message().toStdString();  // sail.h limit
  EXPECT_DOUBLE_EQ(foot->value(), 5.0);  // put back
  EXPECT_DOUBLE_EQ(doc.project().analysis.sails[0].plan.foot_chord_m, 5.0);
  EXPECT_EQ(doc.undo_stack()->count(), 0);
}

// Requirement: a refusal names the field as the user sees it (its label, the value in the unit
// it is shown in), its JSON path, and the limit it breaks, in the field's display unit.
TEST(EditorsTest, ARefusalNamesTheFieldsLabelPathValueAndLimitInTheShownUnit) {
  qt_app();
  set_speed_unit_preference(SpeedUnit::kKnots);
  Document doc;
  PropertyEditor props(&doc);
  props.set_item({ItemRef::Kind::kSail, 0});
  props.show();
  auto* foot = qobject_cast<QDoubleSpinBox*>(props.editor_for(QStringLiteral("sails[0].plan.foot_chord_m")));
  ASSERT_NE(foot, nullptr);
  type_into(foot, QStringLiteral("-3"));
  EXPECT_TRUE(props.message().startsWith(
      QStringLiteral("Refused: Foot chord = -3 m (sails[0].plan.foot_chord_m), violated limit: "
                     "0.01 m <= Foot chord <= 100 m")))  // geometry/sail_table.cpp's limits
      << props.message().toStdString();

  props.set_item({ItemRef::Kind::kWind});
  auto* tws = qobject_cast<QDoubleSpinBox*>(props.editor_for(QStringLiteral("wind.true_wind_speed_mps")));
  ASSERT_NE(tws, nullptr);
  // The table's 0 .. 60 m/s is shown in knots, in the tooltip and in the refusal.
  EXPECT_TRUE(tws->toolTip().contains(QStringLiteral("0 kn .. 116.631 kn"))) << tws->toolTip().toStdString();
  type_into(tws, QStringLiteral("150"));
  EXPECT_TRUE(props.message().startsWith(
      QStringLiteral("Refused: True wind speed = 150 kn (wind.true_wind_speed_mps), violated limit: "
                     "0 kn <= True wind speed <= 116.631 kn")))
      << props.message().toStdString();
  EXPECT_DOUBLE_EQ(doc.project().analysis.wind.true_wind_speed_mps, 6.0);  // refused: unchanged

  // The other editors (plan drag, mould, trim, fibres, gradient) word the validator's lines alike.
  QString error;
  ASSERT_FALSE(doc.edit(
      QStringLiteral("drag"), [](io::Project& p) { p.analysis.sails[0].plan.foot_chord_m = -3.0; }, {},
      &error));
  const QString readable = readable_refusal(doc.project(), error);
  EXPECT_TRUE(
      readable.startsWith(QStringLiteral("Foot chord = -3 m (sails[0].plan.foot_chord_m), violated limit")))
      << readable.toStdString();
  set_speed_unit_preference(SpeedUnit::kMetresPerSecond);
  EXPECT_TRUE(
      readable_refusal(doc.project(),
                       QStringLiteral("wind.true_wind_speed_mps = 77 m/s, violated "
                                      "constraint: 0 m/s <= wind.true_wind_speed_mps <= 60 m/s"))
          .startsWith(QStringLiteral("True wind speed = 77 m/s (wind.true_wind_speed_mps), violated limit: "
                                     "0 m/s <= True wind speed <= 60 m/s")));
  set_speed_unit_preference(SpeedUnit::kKnots);  // the default, for the tests after
}

// The mast's rotation is kept in radians in the file and edited in degrees: the spin box, its
// range and a refusal all say degrees (180 deg = pi rad, the table's +-3.14159 rad limit).
TEST(EditorsTest, AnAngleKeptInRadiansIsEditedAndRefusedInDegrees) {
  qt_app();
  Document doc;
  QString error;
  ASSERT_TRUE(doc.edit(
      QStringLiteral("mast"), [](io::Project& p) { p.analysis.mast.emplace(); }, {}, &error))
      << error.toStdString();
  PropertyEditor props(&doc);
  props.set_item({ItemRef::Kind::kMast});
  props.show();
  auto* rotation = qobject_cast<QDoubleSpinBox*>(props.editor_for(QStringLiteral("mast.rotation_rad")));
  ASSERT_NE(rotation, nullptr);
  EXPECT_EQ(rotation->suffix(), QStringLiteral(" deg"));
  type_into(rotation, QStringLiteral("10"));
  EXPECT_NEAR(doc.project().analysis.mast->rotation_rad, 10.0 * M_PI / 180.0, 1e-15);
  type_into(rotation, QStringLiteral("200"));
  EXPECT_EQ(props.message(),
            QStringLiteral("Refused: Rotation = 200 deg (mast.rotation_rad), violated limit: "
                           "-180 deg <= Rotation <= 180 deg"))
      << props.message().toStdString();
  EXPECT_NEAR(doc.project().analysis.mast->rotation_rad, 10.0 * M_PI / 180.0, 1e-15);  // refused: kept
}

TEST(EditorsTest, SpeedsAreShownInTheChosenUnitAndStoredInSi) {
  qt_app();
  set_speed_unit_preference(SpeedUnit::kKnots);
  Document doc;
  PropertyEditor props(&doc);
  props.set_item({ItemRef::Kind::kWind});
  props.show();
  auto* tws = qobject_cast<QDoubleSpinBox*>(props.editor_for(QStringLiteral("wind.true_wind_speed_mps")));
  ASSERT_NE(tws, nullptr);
  EXPECT_EQ(tws->suffix(), QStringLiteral(" kn"));
  EXPECT_NEAR(tws->value(), 6.0 * 3600.0 / 1852.0, 1e-3);  // 6 m/s default; spin box shows 3 decimals
  type_into(tws, QStringLiteral("10"));
  EXPECT_NEAR(doc.project().analysis.wind.true_wind_speed_mps, 10.0 * 1852.0 / 3600.0,
              1e-12);  // exact kn definition
}

TEST(EditorsTest, DraggingTheClewChangesTheFootChordInOneUndoStep) {
  qt_app();
  Document doc;
  SailPlanEditor plan(&doc);
  plan.resize(500, 500);
  plan.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&plan));
  const auto clew = plan.handle_position(0, SailPlanEditor::Handle::kClew);
  const auto tack = plan.handle_position(0, SailPlanEditor::Handle::kTack);
  ASSERT_TRUE(clew && tack);
  const double px_per_m = (clew->x() - tack->x()) / 5.0;  // the foot chord is 5 m (validation A3)
  const QPoint start = clew->toPoint();
  QTest::mousePress(&plan, Qt::LeftButton, {}, start);
  for (int dx = 4; dx <= 40; dx += 4) QTest::mouseMove(&plan, start + QPoint(dx, 0));
  QTest::mouseRelease(&plan, Qt::LeftButton, {}, start + QPoint(40, 0));
  // 40 px to the right; the handle was grabbed at its rounded pixel (0.5 px error).
  EXPECT_NEAR(doc.project().analysis.sails[0].plan.foot_chord_m, 5.0 + 40.0 / px_per_m, 0.6 / px_per_m);
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  doc.undo_stack()->undo();
  EXPECT_DOUBLE_EQ(doc.project().analysis.sails[0].plan.foot_chord_m, 5.0);
}

TEST(EditorsTest, TheTrimSliderEditsTheSailsTrimAndMergesTheDrag) {
  qt_app();
  Document doc;
  TrimEditor trim(&doc);
  QSlider* sheeting = trim.slider(QStringLiteral("sheeting"));
  ASSERT_NE(sheeting, nullptr);
  for (int ticks = 5; ticks <= 30; ticks += 5) sheeting->setValue(ticks);  // 0.1 deg a tick
  emit sheeting->sliderReleased();
  EXPECT_NEAR(trim_of(doc.project(), 0).sheeting_delta_deg, 3.0, 1e-12);
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  trim.slider(QStringLiteral("heel"))->setValue(150);
  EXPECT_NEAR(doc.project().analysis.attitude.heel_deg, 15.0, 1e-12);
  EXPECT_EQ(doc.undo_stack()->count(), 2);
}

TEST(EditorsTest, AMouldStationOutOfRangeIsRefused) {
  qt_app();
  Document doc;
  MouldEditor mould(&doc);
  QTableWidget* t = mould.table();
  ASSERT_EQ(t->rowCount(), 3);  // paper Test 2: stations at 0, 0.5, 1
  // Camber is edited in % of the chord, kept as the ratio f/c.
  EXPECT_EQ(t->horizontalHeaderItem(1)->text(), QStringLiteral("Camber [%]"));
  EXPECT_EQ(t->item(1, 1)->text(), QStringLiteral("12.50"));  // paper Test 2: f/c = 0.125
  t->item(1, 1)->setText(QStringLiteral("15"));
  EXPECT_NEAR(doc.project().analysis.sails[0].plan.stations[1].camber_ratio, 0.15, 1e-15);  // 15 / 100
  t->item(1, 1)->setText(QStringLiteral("50"));  // camber.h: kMaxCamberRatio = 0.3
  EXPECT_TRUE(mould.message().contains(QStringLiteral("camber_ratio"))) << mould.message().toStdString();
  EXPECT_NEAR(doc.project().analysis.sails[0].plan.stations[1].camber_ratio, 0.15, 1e-15);
  EXPECT_EQ(t->item(1, 1)->text(), QStringLiteral("15.00"));
}

// A mould station's refusal and a rule across fields name the fields as the user sees them
// (label, value in the shown unit), not only by the validator's JSON path and SI value.
TEST(EditorsTest, MouldStationAndCrossFieldRefusalsUseTheFieldsLabelsAndUnits) {
  qt_app();
  Document doc;
  MouldEditor mould(&doc);
  QTableWidget* t = mould.table();
  // Camber 50 %: the ratio 0.5 over its 0.3 limit, said in the % the column is edited in.
  t->item(1, 1)->setText(QStringLiteral("50"));
  EXPECT_EQ(
      mould.message(),
      QStringLiteral("Refused: Station 2 camber = 50 % (sails[0].plan.stations[1].camber_ratio), violated "
                     "limit: 0 % <= Station 2 camber <= 30 %"))
      << mould.message().toStdString();
  // Draft in % too (geometry/camber.h's draft limits, x 100).
  t->item(1, 2)->setText(QStringLiteral("99"));
  EXPECT_TRUE(mould.message().startsWith(QStringLiteral(
      "Refused: Station 2 draft = 99 % (sails[0].plan.stations[1].draft_fraction), violated limit: ")))
      << mould.message().toStdString();
  EXPECT_TRUE(mould.message().endsWith(QStringLiteral(" %"))) << mould.message().toStdString();
  // A rule across stations (heights increase), as typed in the table: by the fields' labels.
  t->item(1, 0)->setText(QStringLiteral("0"));
  EXPECT_TRUE(mould.message().startsWith(QStringLiteral(
      "Refused: Station 2 height = 0 (sails[0].plan.stations[1].height_fraction): violated constraint: > "
      "Station 1 height = 0")))
      << mould.message().toStdString();
  EXPECT_FALSE(mould.message().contains(QStringLiteral("stations[0].height_fraction")))
      << mould.message().toStdString();
  // Heights must increase: the rule names the neighbour by its label too.
  t->item(1, 0)->setText(QStringLiteral("-0.1"));
  QString error;
  ASSERT_FALSE(doc.edit(
      QStringLiteral("station"),
      [](io::Project& p) { p.analysis.sails[0].plan.stations[1].height_fraction = 0.0; }, {}, &error));
  const QString stations = readable_refusal(doc.project(), error);
  EXPECT_FALSE(stations.contains(QStringLiteral("stations[0].height_fraction"))) << stations.toStdString();
  EXPECT_TRUE(stations.contains(QStringLiteral("(sails[0].plan.stations[1].height_fraction)")))
      << stations.toStdString();
  // The wind's reference height must lie above the log law's roughness length (wind.cpp):
  // both in metres, by their labels.
  ASSERT_FALSE(doc.edit(
      QStringLiteral("log law"),
      [](io::Project& p) {
        p.analysis.wind.gradient.kind = wind::GradientKind::kLogLaw;
        p.analysis.wind.gradient.roughness_z0_m = 0.8;
        p.analysis.wind.reference_height_m = 0.5;
      },
      {}, &error));
  const QString cross = readable_refusal(doc.project(), error);
  EXPECT_TRUE(cross.contains(
      QStringLiteral("Reference height = 0.5 m (wind.reference_height_m): violated constraint: > ")))
      << cross.toStdString();
  EXPECT_FALSE(cross.contains(QStringLiteral("gradient.roughness_z0_m = "))) << cross.toStdString();
  EXPECT_TRUE(cross.contains(QStringLiteral("violated constraint: > Roughness z0 = 0.8 m")))
      << cross.toStdString();
}

// The mould table carries Sailcut's two profile factors, and the section preview draws the
// sailcut family with them (before, the preview built the line without the factors: a
// plain parabola whatever the factors were).
TEST(EditorsTest, TheMouldTableEditsSailcutsFactorsAndThePreviewDrawsThem) {
  qt_app();
  Document doc;
  QString error;
  ASSERT_TRUE(doc.edit(
      QStringLiteral("sailcut family"),
      [](io::Project& p) { p.analysis.sails[0].plan.camber_family = geometry::CamberFamily::kSailcut; }, {},
      &error))
      << error.toStdString();
  MouldEditor mould(&doc);
  QTableWidget* t = mould.table();
  ASSERT_EQ(t->columnCount(), 6);
  EXPECT_FALSE(t->isColumnHidden(4));  // shown for the sailcut family (hidden for the others)
  t->setCurrentCell(1, 0);
  t->item(1, 4)->setText(QStringLiteral("0.4"));  // leech factor
  t->item(1, 5)->setText(QStringLiteral("0.2"));  // luff factor
  const auto& st = doc.project().analysis.sails[0].plan.stations[1];
  EXPECT_DOUBLE_EQ(st.leech_factor, 0.4);
  EXPECT_DOUBLE_EQ(st.luff_factor, 0.2);
  const auto drawn = mould.section()->line();
  const auto with = geometry::make_camber_line(geometry::CamberFamily::kSailcut, st.camber_ratio,
                                               st.draft_fraction, {0.4, 0.2});
  const auto without =
      geometry::make_camber_line(geometry::CamberFamily::kSailcut, st.camber_ratio, st.draft_fraction, {});
  double diff_plain = 0.0;
  for (double x = 0.05; x < 1.0; x += 0.05) {
    EXPECT_EQ(drawn->z(x), with->z(x)) << x;  // the same function of the same inputs
    diff_plain = std::max(diff_plain, std::abs(drawn->z(x) - without->z(x)));
  }
  // The factors change the shape by much more than rounding (same depth, other draft).
  EXPECT_GT(diff_plain, 1e-3 * st.camber_ratio);
}

// The sail choosers follow the sails' names, not only their count: a project opened with as
// many sails as the last one but other names showed the old names (an imported Sailcut jib
// was listed as the built-in project's "main").
TEST(EditorsTest, TheSailChoosersShowTheSailsNamesAfterARename) {
  qt_app();
  Document doc;
  MouldEditor mould(&doc);
  TrimEditor trim(&doc);
  auto* mould_box = mould.findChild<QComboBox*>(QStringLiteral("mould.sail"));
  auto* trim_box = trim.findChild<QComboBox*>(QStringLiteral("trim.sail"));
  ASSERT_NE(mould_box, nullptr);
  ASSERT_NE(trim_box, nullptr);
  ASSERT_EQ(mould_box->count(), 1);
  const QString before = mould_box->itemText(0);
  QString error;
  ASSERT_TRUE(doc.edit(
      QStringLiteral("rename"), [](io::Project& p) { p.analysis.sails[0].plan.name = "jib"; }, {}, &error))
      << error.toStdString();
  EXPECT_NE(before, QStringLiteral("jib"));
  EXPECT_EQ(mould_box->count(), 1);
  EXPECT_EQ(mould_box->itemText(0), QStringLiteral("jib"));
  EXPECT_EQ(trim_box->itemText(0), QStringLiteral("jib"));
}

TEST(EditorsTest, TheWindPlotShowsTheApparentWindTwistingWithHeight) {
  qt_app();
  Document doc;
  WindEditor wind(&doc);
  const ApparentProfile& p = wind.profile();
  ASSERT_GE(p.z_m.size(), 2u);
  // wind.h: V_A = V_W(z) (cos g, sin g, 0) + V_B (1, 0, 0). With the 1/7 power law the
  // true wind grows with height, so the apparent angle and speed grow too (twisted flow).
  EXPECT_GT(p.awa_deg.back(), p.awa_deg.front());
  EXPECT_GT(p.aws_mps.back(), p.aws_mps.front());
  // At the reference height (10 m) V_W = 6 m/s, gamma = 40 deg, V_B = 3 m/s (defaults):
  const double g = 40.0 * M_PI / 180.0;
  const double beta_ref = std::atan2(6.0 * std::sin(g), 6.0 * std::cos(g) + 3.0) * 180.0 / M_PI;
  const auto flow_at_10 = apparent_profile(doc.project().analysis.wind, 10.0, 2);  // samples 0.5 m and 10 m
  EXPECT_NEAR(flow_at_10.awa_deg.back(), beta_ref, 1e-9);  // same formula, rounding only
}

// The wind editor's apparent wind is the lattice's onset flow: the Runner of the same
// project is built and its solver's onset flow evaluated at every height the editor shows.
// 1e-6 (deg and m/s): both evaluate the same function, so only rounding may differ.
TEST(EditorsTest, TheWindEditorShowsTheSolversOnsetFlowAtEveryHeight) {
  qt_app();
  Document doc;
  QString error;
  ASSERT_TRUE(doc.open(
      QString::fromUtf8(TELLTALE_SOURCE_DIR) + QStringLiteral("/resources/examples/default-sloop.json"),
      &error))
      << error.toStdString();
  ASSERT_EQ(doc.project().analysis.wind.mode, wind::WindMode::kTrueWind);
  WindEditor editor(&doc);
  const coupling::Runner runner(doc.project().analysis);
  ASSERT_NE(runner.aero_solver(), nullptr);
  const wind::OnsetFlow& flow = runner.aero_solver()->onset_flow();
  for (const ApparentProfile* p : {&editor.profile(), &editor.readout()}) {
    ASSERT_FALSE(p->z_m.empty());
    for (std::size_t k = 0; k < p->z_m.size(); ++k) {
      const Vec3 v = flow.apparent_velocity_gff_mps(p->z_m[k]);
      EXPECT_NEAR(p->awa_deg[k], std::atan2(v.y(), v.x()) * 180.0 / M_PI, 1e-6) << "z = " << p->z_m[k];
      EXPECT_NEAR(p->aws_mps[k], v.norm(), 1e-6) << "z = " << p->z_m[k];
    }
  }
  // The readout names the lowest tack, H_W = 10 m and the masthead, and the twist is there:
  // the angle grows with height (1/7 power law, docs/theory.md §1).
  const ApparentProfile& r = editor.readout();
  ASSERT_EQ(r.z_m.size(), 3u);
  EXPECT_DOUBLE_EQ(r.z_m[1], doc.project().analysis.wind.reference_height_m);
  EXPECT_GT(r.awa_deg[2], r.awa_deg[0]);
  EXPECT_TRUE(editor.readout_text().contains(QStringLiteral("at 10.0 m")))
      << editor.readout_text().toStdString();
  // In true-wind mode the apparent-wind inputs (25 deg, 10 m/s by default) are not used: shown
  // disabled, so that they are never read as the apparent wind.
  for (const char* path : {"wind.apparent_angle_deg", "wind.apparent_speed_mps"}) {
    QWidget* field = editor.fields()->editor_for(QString::fromLatin1(path));
    ASSERT_NE(field, nullptr) << path;
    EXPECT_FALSE(field->isEnabled()) << path;
  }
  QWidget* true_speed = editor.fields()->editor_for(QStringLiteral("wind.true_wind_speed_mps"));
  ASSERT_NE(true_speed, nullptr);
  EXPECT_TRUE(true_speed->isEnabled());
}

TEST(EditorsTest, InstallPanelsAddsTheDocksAndAnEditMenu) {
  qt_app();
  QMainWindow window;
  Document doc(&window);
  const Panels p = install_panels(&window, &doc);
  EXPECT_NE(p.tree, nullptr);
  EXPECT_NE(p.plots, nullptr);
  EXPECT_EQ(p.editors->count(), 5);  // sail plan, mould, trim, wind, fibres
  EXPECT_NE(p.tree_dock, nullptr);
  EXPECT_EQ(window.findChild<QDockWidget*>(QStringLiteral("dock.project")), p.tree_dock);  // saveState's name
  EXPECT_EQ(window.findChild<QDockWidget*>(QStringLiteral("dock.plots")), p.plots_dock);
  EXPECT_EQ(p.plots_dock->widget(), static_cast<QWidget*>(p.plots));
  ASSERT_NE(p.edit_menu, nullptr);
  EXPECT_EQ(window.menuBar()->actions().back(), p.edit_menu->menuAction());
}

}  // namespace
}  // namespace telltale::gui

namespace telltale::gui {
namespace {

// Requirement: what a property field accepts, the saved file reopens with. The sheeting
// angle once was accepted up to 90 deg by the GUI (validate) and refused beyond 60 deg by
// the reader: 70 deg was saved into a file that did not open again.
TEST(PropertyFieldsTest, EveryValueAFieldAcceptsSavesAndReopens) {
  qt_app();
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("limits.json"));
  Document doc;
  doc.edit(QStringLiteral("add"), [](io::Project& p) {
    p.analysis.sails[0].fibre_layouts.push_back({});
    p.analysis.sails[0].battens.push_back({});
    p.analysis.mast.emplace();
    p.analysis.hull.emplace();
  });
  using K = ItemRef::Kind;
  int accepted = 0, refused = 0;
  for (const ItemRef item :
       {ItemRef{K::kSail, 0}, ItemRef{K::kTrim, 0}, ItemRef{K::kWind}, ItemRef{K::kSolver}, ItemRef{K::kRig},
        ItemRef{K::kFibreLayout, 0, 0}, ItemRef{K::kBatten, 0, 0}, ItemRef{K::kMast}, ItemRef{K::kHull}}) {
    for (const Field& f : fields_for(item, doc.project())) {
      EXPECT_TRUE(f.tooltip.contains(f.path)) << f.tooltip.toStdString();
      const double margin = f.choices.isEmpty() ? 0.01 * (f.hi - f.lo) : 0.0;
      for (double x : {f.lo, f.hi, f.hi + margin, f.lo - margin}) {
        const io::Project before = doc.project();
        QString error;
        if (!doc.edit(
                QStringLiteral("probe"), [&](io::Project& p) { f.set(p, x); }, {}, &error)) {
          ++refused;
          continue;
        }
        ++accepted;
        ASSERT_TRUE(doc.save_as(path, &error)) << error.toStdString();
        Document reopened;
        EXPECT_TRUE(reopened.open(path, &error))
            << f.path.toStdString() << " = " << x
            << " was accepted but does not reopen: " << error.toStdString();
        doc.reset(before);
      }
    }
  }
  EXPECT_GT(accepted, 50);  // the limits themselves are accepted
  EXPECT_GT(refused, 30);   // beyond them they are refused
}

// Requirement (found on the new-user tour): choosing Trim > genoa in the project tree brings
// the Trim editor forward on the genoa, Wind the Wind editor, a sail the Sail plan; before,
// the Editors dock stayed on whatever tab it showed (the Sail plan), beside the trim's fields.
TEST(EditorsTest, TheTreesItemBringsItsEditorForward) {
  qt_app();
  QMainWindow window;
  Document doc(&window);
  io::Project two = doc.project();
  two.analysis.sails.push_back(two.analysis.sails[0]);
  two.analysis.sails[1].plan.name = "second";
  doc.reset(two);
  const Panels p = install_panels(&window, &doc);
  auto* trim = window.findChild<TrimEditor*>();
  ASSERT_NE(trim, nullptr);
  auto current_editor = [&] {
    auto* area = qobject_cast<QScrollArea*>(p.editors->currentWidget());
    return area != nullptr ? area->widget() : nullptr;
  };
  p.tree->select({ItemRef::Kind::kTrim, 1});
  EXPECT_EQ(current_editor(), trim);
  EXPECT_EQ(trim->current_sail(), 1);
  p.tree->select({ItemRef::Kind::kWind});
  EXPECT_EQ(current_editor(), window.findChild<WindEditor*>());
  p.tree->select({ItemRef::Kind::kSail, 0});
  EXPECT_EQ(current_editor(), window.findChild<SailPlanEditor*>());
}

TEST(PropertyFieldsTest, ASheetingAngleOf70DegIsRefusedWithTheTablesLimit) {
  qt_app();
  Document doc;
  for (const Field& f : fields_for({ItemRef::Kind::kSail, 0}, doc.project())) {
    if (f.path != QStringLiteral("sails[0].plan.sheeting_angle_deg")) continue;
    EXPECT_DOUBLE_EQ(f.hi, 60.0);
    EXPECT_TRUE(f.tooltip.contains(QStringLiteral("-45 deg .. 60 deg"))) << f.tooltip.toStdString();
    QString error;
    EXPECT_FALSE(doc.edit(
        QStringLiteral("sheet"), [&](io::Project& p) { f.set(p, 70.0); }, {}, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("<= 60 deg"))) << error.toStdString();
    return;
  }
  FAIL() << "no sheeting-angle field";
}

TEST(PropertyFieldsTest, TheSolverNoLongerOffersAeroMaxSteps) {
  qt_app();
  Document doc;
  for (const Field& f : fields_for({ItemRef::Kind::kSolver}, doc.project()))
    EXPECT_NE(f.path, QStringLiteral("aero.max_steps"));
}

}  // namespace
}  // namespace telltale::gui
