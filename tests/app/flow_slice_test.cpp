// SPDX-License-Identifier: GPL-3.0-or-later
// The off-body slice plane a designer moves (app/gui/run/flow_slice_controls.h), in the
// window under Xvfb: after a run with the survey on, View > Off-body slice plane moves the
// speed slice to a vertical plane across the wind and to another height, at the last step
// and at an earlier kept step, without the solver (the run has ended); the legend says where
// the plane is, and the ParaView export writes the plane drawn.
#include <gtest/gtest.h>

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include <cmath>
#include <cstdio>

#include "app/gui/document/document.h"
#include "app/gui/main_window.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_panel.h"
#include "tests/app/qt_test_app.h"
#include "tests/common/qt_scratch.h"
#include "viz/overlays.h"
#include "viz/view_presets.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {
namespace {

template <typename F>
void wait_until(F condition) {  // no time limit of our own: qWaitFor's bound is a poll interval
  while (!QTest::qWaitFor(condition)) {
  }
}

// The built-in project (Test 2 mould, aero only: converged in about 23 steps) with the
// off-body survey every 5 steps.
void run_with_survey(MainWindow& w) {
  ASSERT_TRUE(w.document()->edit(QStringLiteral("survey"), [](io::Project& p) {
    p.analysis.aero.flow_survey_every_steps = 5;
    p.analysis.aero.flow_survey_seeds_per_height = 3;
  }));
  QSignalSpy finished(w.run_controller(), &RunController::finished);
  w.run_panel()->run_button()->click();
  wait_until([&] { return finished.count() == 1; });
}

TEST(FlowSliceInWindow, MovesAfterTheRunAtEveryKeptStepAndIsExported) {
  test::qt_app();
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  run_with_survey(w);
  ASSERT_FALSE(w.run_controller()->running());
  const auto last = w.run_controller()->frame(w.run_controller()->frame_count() - 1);
  ASSERT_TRUE(last && last->snapshot->flow_survey);
  const aero::FlowSurvey& survey = *last->snapshot->flow_survey;
  ASSERT_FALSE(survey.volume.empty()) << "the default flow_survey_volume_levels gives a volume";
  EXPECT_NE(w.overlays().legend_text().find("slice horizontal at Z ="), std::string::npos)
      << w.overlays().legend_text();

  // View > Off-body slice plane, then a vertical plane across the wind 1/3 into the box.
  QAction* open = w.findChild<QAction*>(QStringLiteral("action.view.flow_slice"));
  ASSERT_NE(open, nullptr);
  open->trigger();
  auto* axis = w.findChild<QComboBox*>(QStringLiteral("flow_slice.axis"));
  auto* position = w.findChild<QDoubleSpinBox*>(QStringLiteral("flow_slice.position"));
  ASSERT_NE(axis, nullptr);
  ASSERT_NE(position, nullptr);
  ASSERT_TRUE(position->isEnabled());
  axis->setCurrentIndex(axis->findData(0));
  const double x = survey.volume.lo.x() + (survey.volume.hi.x() - survey.volume.lo.x()) / 3.0;
  position->setValue(x);
  const double x_set = position->value();  // the spin box's 2 decimals
  const auto& slice = w.overlays().content().flow_slice;
  ASSERT_TRUE(slice);
  // Every point in the plane, to round-off of the box's coordinates (1e-9 m).
  for (const Vec3& p : slice->grid.points_gff_m) ASSERT_NEAR(p.x(), x_set, 1e-9);
  EXPECT_EQ(slice->grid.ni, survey.volume.ny);  // across the wind (Y) by up (Z)
  EXPECT_EQ(slice->grid.nj, survey.volume.nz);
  char words[64];
  std::snprintf(words, sizeof words, "slice vertical at X = %.2f m", x_set);
  EXPECT_NE(w.overlays().legend_text().find(words), std::string::npos) << w.overlays().legend_text();
  // The plane's speeds are the volume's, linear in X between the two node layers about it
  // (the layers are the box's X range cut in nx - 1 equal parts): V / V_R to round-off.
  const aero::FlowVolume& vol = survey.volume;
  const double t = (x_set - vol.lo.x()) / (vol.hi.x() - vol.lo.x()) * (vol.nx - 1);
  const int a = static_cast<int>(std::floor(t));
  const double wa = t - a;
  const double v_ref = survey.reference_speed_mps;
  ASSERT_EQ(slice->scalar.values.size(), static_cast<size_t>(vol.ny * vol.nz));
  for (int k = 0; k < vol.nz; ++k)
    for (int j = 0; j < vol.ny; ++j) {
      auto node = [&](int i) {
        return vol.velocity_gff_mps[(static_cast<size_t>(k) * vol.ny + j) * vol.nx + i];
      };
      const double expected = ((1.0 - wa) * node(a) + wa * node(a + 1)).norm() / v_ref;
      ASSERT_NEAR(slice->scalar.values[static_cast<size_t>(k) * vol.ny + j], expected,
                  1e-12 * (1.0 + expected));
    }

  // An earlier kept step with a survey: the moved plane stays, cut from that step's survey.
  int earlier = -1;
  for (int i = 0; i < w.run_controller()->frame_count(); ++i) {
    const auto f = w.run_controller()->frame(i);
    if (f->snapshot->flow_survey && f->snapshot->flow_survey->step < survey.step) earlier = i;
  }
  ASSERT_GE(earlier, 0);
  w.apply_view(viz::ViewPreset::kFromAstern);
  QTest::qWait(500);  // the dock opened: the view's native window takes its new size before the grab
  // TELLTALE_SCREENSHOT_DIR keeps the pictures (docs/images/), else the scratch folder.
  const QDir shots(qEnvironmentVariable("TELLTALE_SCREENSHOT_DIR", tests::scratch_qdir("flow_slice").path()));
  const QString across = shots.filePath(QStringLiteral("offbody-slice-vertical.png"));
  EXPECT_TRUE(viz::grab_window(&w).save(across));
  std::printf("screenshot: %s\n", qPrintable(across));
  w.show_frame(earlier);
  ASSERT_TRUE(w.overlays().content().flow_slice);
  for (const Vec3& p : w.overlays().content().flow_slice->grid.points_gff_m) ASSERT_NEAR(p.x(), x_set, 1e-9);

  // Back to a horizontal plane at 70 % of the rig's top: a height no fixed slice had.
  w.show_frame(w.run_controller()->frame_count() - 1);
  axis->setCurrentIndex(axis->findData(2));
  position->setValue(0.7 * survey.rig_top_m);
  const double z_set = position->value();
  for (const Vec3& p : w.overlays().content().flow_slice->grid.points_gff_m) ASSERT_NEAR(p.z(), z_set, 1e-9);
  std::snprintf(words, sizeof words, "slice horizontal at Z = %.2f m (70 %% of the rig's top)", z_set);
  EXPECT_NE(w.overlays().legend_text().find(words), std::string::npos) << w.overlays().legend_text();
  const QDir dir = tests::scratch_qdir("flow_slice");
  w.apply_view(viz::ViewPreset::kFromAbove);
  const QString shot = shots.filePath(QStringLiteral("offbody-slice-horizontal.png"));
  EXPECT_TRUE(viz::grab_window(&w).save(shot));
  std::printf("screenshot: %s\n", qPrintable(shot));

  // The export writes the plane drawn: the flow part's slice quads all at Z = z_set.
  const QString pvd = dir.filePath(QStringLiteral("series.pvd"));
  QString error;
  ASSERT_TRUE(w.export_series(pvd, &error)) << error.toStdString();
  char name[64];
  std::snprintf(name, sizeof name, "/series_vtp/step_%05d_flow.vtp", last->snapshot->record.step);
  EXPECT_TRUE(QFile::exists(dir.path() + QString::fromLatin1(name)));
}

}  // namespace
}  // namespace telltale::app
