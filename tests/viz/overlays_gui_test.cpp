// SPDX-License-Identifier: GPL-3.0-or-later
// The overlays in the window (Xvfb): a run of the default sloop with the structural
// relaxation brought forward to step 3 (so a flying shape exists after a few steps)
// delivers overlays for both sails, and the View menu toggles each layer. Screenshots of
// each layer go to tests/viz/renders/ in the build tree (and to $TELLTALE_SCREENSHOT_DIR).
#include <gtest/gtest.h>

#include <QAction>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QSignalSpy>
#include <QTest>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/gui/main_window.h"
#include "app/gui/run/run_controller.h"
#include "tests/app/qt_test_app.h"
#include "tests/common/scratch.h"
#include "viz/overlays.h"
#include "viz/scene.h"
#include "viz/snapshot_scene.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {
namespace {

template <typename F>
void wait_until(F condition) {  // no time limit of our own (common.md)
  while (!QTest::qWaitFor(condition)) {
  }
}

// The default sloop with relaxation from step 3 and 16 steps in all, written to this test's
// scratch folder (an autosave beside a shared copy would stop another run with its dialog).
QString short_sloop() {
  std::ifstream in(std::string(TELLTALE_SOURCE_DIR) + "/resources/examples/default-sloop.json");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  auto replace = [&](const std::string& a, const std::string& b) {
    const auto at = text.find(a);
    EXPECT_NE(at, std::string::npos) << a;
    if (at != std::string::npos) text.replace(at, a.size(), b);
  };
  replace("\"relaxation_start_step\": 40", "\"relaxation_start_step\": 3");
  replace("\"max_steps\": 120", "\"max_steps\": 16");
  const std::string path = (tests::scratch_dir("project") / "short-sloop.json").string();
  std::ofstream(path) << text;
  return QString::fromStdString(path);
}

void screenshot(MainWindow& w, const QString& name) {
  const long before = w.view()->frames_painted();
  w.view()->request_render();
  wait_until([&] { return w.view()->frames_painted() > before; });
  QDir().mkpath(QString::fromUtf8(TELLTALE_BINARY_DIR) + QStringLiteral("/tests/viz/renders"));
  EXPECT_TRUE(w.export_screenshot(QString::fromUtf8(TELLTALE_BINARY_DIR) +
                                  QStringLiteral("/tests/viz/renders/") + name + ".png"));
  const QString extra = qEnvironmentVariable("TELLTALE_SCREENSHOT_DIR");
  if (!extra.isEmpty()) w.export_screenshot(extra + "/view3d-" + name + ".png");
}

QAction* action(MainWindow& w, const char* name) {
  auto* a = w.findChild<QAction*>(QString::fromLatin1(name));
  EXPECT_NE(a, nullptr) << name;
  return a;
}

TEST(OverlaysInWindow, RunDeliversOverlaysAndTheViewMenuTogglesThem) {
  test::qt_app();
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  const QString project = short_sloop();
  ASSERT_TRUE(w.open_project(project));
  QSignalSpy finished(w.run_controller(), &RunController::finished);
  ASSERT_TRUE(w.start_run());
  wait_until([&] { return finished.count() == 1; });
  w.show_frame(w.run_controller()->frame_count() - 1);  // the last step, whatever the pacing drew

  const viz::OverlayContent& o = w.overlays().content();
  const auto last = w.run_controller()->frame(w.run_controller()->frame_count() - 1);
  for (const auto& s : last->snapshot->sails) {
    double d = 0.0;
    for (std::size_t k = 0; k < s.flying_aero.points_gff_m.size(); ++k)
      d = std::max(d, (s.flying_aero.points_gff_m[k] - s.mould_aero.points_gff_m[k]).norm());
    std::cout << s.name << ": flying shape up to " << d << " m off the mould\n";
  }
  EXPECT_EQ(o.forces.size(), 2u);  // main and genoa
  EXPECT_EQ(o.ghosts.size(), 2u);  // both moved off their moulds after 14 relaxation steps
  // 9 luff seeds per face and sail; a seed in a collapsed head panel may give no line.
  EXPECT_GE(o.streamlines_windward.line_count(), 16);
  EXPECT_GE(o.streamlines_leeward.line_count(), 16);
  std::cout << "streamlines: " << o.streamlines_windward.line_count() << " windward, "
            << o.streamlines_leeward.line_count() << " leeward; legend:\n"
            << w.overlays().legend_text() << "\n";
  EXPECT_FALSE(o.cords.empty());

  // What a frame's overlays cost the GUI thread (measured, not a limit: common.md).
  QElapsedTimer clock;
  clock.start();
  constexpr int kRepeats = 20;
  for (int k = 0; k < kRepeats; ++k) w.overlays().set_content(last->overlays);
  std::cout << "Overlays::set_content: " << clock.nsecsElapsed() * 1e-6 / kRepeats << " ms a frame ("
            << o.cords.line_count() << " cords, "
            << o.streamlines_windward.points_gff_m.size() + o.streamlines_leeward.points_gff_m.size()
            << " streamline points)\n";

  // Defaults: ghost, streamlines and forces on; cords and section off.
  QAction* streamlines = action(w, "action.view.streamlines");
  QAction* ghost = action(w, "action.view.ghost");
  QAction* forces = action(w, "action.view.forces");
  QAction* cords = action(w, "action.view.cords");
  QAction* section = action(w, "action.view.section");
  ASSERT_TRUE(streamlines && ghost && forces && cords && section);
  EXPECT_TRUE(streamlines->isChecked() && ghost->isChecked() && forces->isChecked());
  EXPECT_FALSE(cords->isChecked() || section->isChecked());
  w.apply_view(viz::ViewPreset::kReset);
  screenshot(w, "default-layers");
  w.apply_view(viz::ViewPreset::kFromLeeward);
  screenshot(w, "default-layers-leeward");

  streamlines->setChecked(false);
  forces->setChecked(false);
  EXPECT_FALSE(w.overlays().visibility().streamlines);
  EXPECT_FALSE(w.overlays().visibility().forces);
  EXPECT_TRUE(w.overlays().visibility().ghost);
  // From above the wake sheets cover the sails: View > Wake sheets leaves them out, so the
  // mould's section shows beside the flying one; the sails stay as they were.
  QAction* wakes = action(w, "action.view.wakes");
  ASSERT_TRUE(wakes != nullptr && wakes->isChecked());
  const std::size_t wake_count = w.scene().content().wakes.size(),
                    sail_count = w.scene().content().sails.size();
  EXPECT_EQ(wake_count, 2u);
  wakes->setChecked(false);
  EXPECT_TRUE(w.scene().content().wakes.empty());
  EXPECT_EQ(w.scene().content().sails.size(), sail_count);
  w.apply_view(viz::ViewPreset::kFromAbove);
  screenshot(w, "ghost-above");
  w.apply_view(viz::ViewPreset::kFromLeeward);
  screenshot(w, "ghost-leeward");

  ghost->setChecked(false);
  cords->setChecked(true);
  EXPECT_TRUE(w.overlays().visibility().cords);
  w.apply_view(viz::ViewPreset::kReset);
  screenshot(w, "cords");

  cords->setChecked(false);
  section->setChecked(true);
  action(w, "action.view.section_25")->trigger();
  EXPECT_DOUBLE_EQ(w.overlays().section_fraction(), 0.25);
  EXPECT_NE(w.overlays().legend_text().find("Section at 25% of the luff"), std::string::npos);
  screenshot(w, "section-25");

  streamlines->setChecked(true);
  forces->setChecked(true);
  w.apply_view(viz::ViewPreset::kFromAstern);
  screenshot(w, "streamlines-forces-astern");
  w.apply_view(viz::ViewPreset::kFromWindward);  // the white windward streamlines face the camera
  screenshot(w, "streamlines-windward");

  // View > Colour sails by: the structural fields are drawn on the deflected structures grid.
  QAction* tension = action(w, "action.field.tension");
  ASSERT_TRUE(tension != nullptr);
  tension->trigger();
  const auto& shown = w.scene().content().sails;
  ASSERT_EQ(shown.size(), last->snapshot->sails.size());
  EXPECT_EQ(shown[0].scalar.title, viz::field_title(viz::SailField::kTension));
  EXPECT_EQ(shown[0].grid.points_gff_m, last->snapshot->sails[0].structure.positions.points_gff_m);
  EXPECT_EQ(shown[0].scalar.values, last->snapshot->sails[0].node_tension_N);
  w.apply_view(viz::ViewPreset::kFromLeeward);
  screenshot(w, "field-tension");
  action(w, "action.field.cp_leeward")->trigger();
  EXPECT_EQ(w.scene().content().sails[0].scalar.title, viz::field_title(viz::SailField::kCpLeeward));
  EXPECT_EQ(w.scene().content().sails[0].scalar.values, last->snapshot->aero->surfaces[0].cp_leeward);
  action(w, "action.field.delta_cp")->trigger();
  EXPECT_EQ(w.scene().content().sails[0].scalar.values, last->snapshot->aero->surfaces[0].delta_cp);
  wakes->setChecked(true);
  EXPECT_EQ(w.scene().content().wakes.size(), wake_count);

  // Opening the project again draws its mould with no run overlays.
  ASSERT_TRUE(w.open_project(project));
  EXPECT_TRUE(w.overlays().content().forces.empty());
}

}  // namespace
}  // namespace telltale::app
