// SPDX-License-Identifier: GPL-3.0-or-later
// "Apply trim & continue" with a trim the runner refuses (Runner::apply_trim: the genoa laid
// on the main, aero/sail_gap.h) in the window under Xvfb: the refusal is shown in the GUI's
// wording (field, value, limit), the run waits with its last trim and its steps, the shown
// result stays, and the run goes on afterwards, by Continue (its last trim) and by a valid
// "Apply trim & continue". The trim is the one the best-trim table's optimiser once tried
// at 30 deg AWA on the VPP example (tests/vpp/sail_gap_test.cpp, tests/cli/
// cli_touching_sails_test.cpp); the Trim editor accepts it (every field is in range, the
// sails' gap needs their grids), so the refusal comes from the worker's apply_trim.
#include <gtest/gtest.h>

#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QUndoStack>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/gui/document/document.h"
#include "app/gui/main_window.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_panel.h"
#include "io/atomic_file.h"
#include "tests/app/qt_test_app.h"
#include "tests/app/running_window.h"
#include "tests/common/qt_scratch.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {
namespace {

using test::wait_until;

const std::vector<coupling::SailTrim> kTouching = {{6.948, 6.516, 0.981}, {-3.315, -4.0, 0.690}};

// sloop-vpp.json on a coarse 12 x 5 grid per sail (a step in a fraction of a second), in a
// uniform apparent wind of 8 m/s at 30 deg: the case of the refused trim.
QString coarse_vpp_project(const QDir& dir) {
  auto doc = nlohmann::json::parse(
      io::read_file(std::filesystem::path(TELLTALE_SOURCE_DIR) / "resources/examples/sloop-vpp.json"));
  for (auto& s : doc["sails"]) {
    s["grids"]["aero_chord_panels"] = 12;
    s["grids"]["aero_span_panels"] = 5;
  }
  doc["coupling"]["relaxation_start_step"] = 20;
  // A run that cannot end on its own while the test pauses, continues and refuses (it ends by
  // the test's cancel): with a 60-step budget, a busy machine let the worker run the budget out
  // before the starved GUI thread clicked Pause, and the wait for "paused" never ended. The
  // values are the coupling table's own limits (most steps, smallest tolerances).
  doc["coupling"]["max_steps"] = 100000;
  doc["coupling"]["force_tolerance_rel"] = 1e-9;
  doc["coupling"]["shape_tolerance_rel"] = 1e-9;
  doc["wind"] = {{"mode", "apparent"}, {"apparent_angle_deg", 30.0}, {"apparent_speed_mps", 8.0}};
  const QString path = dir.filePath(QStringLiteral("coarse-vpp.json"));
  io::write_file_atomic(path.toStdString(), doc.dump(2));
  return path;
}

int pause(RunController* run, RunPanel* panel) {
  QSignalSpy paused(run, &RunController::paused);
  EXPECT_EQ(panel->pause_button()->text(), QStringLiteral("&Pause"));
  panel->pause_button()->click();
  wait_until([&] { return paused.count() >= 1; });
  return paused.at(0).at(0).toInt();
}

void set_trims(gui::Document* doc, const std::vector<coupling::SailTrim>& trims) {
  QString error;
  ASSERT_TRUE(doc->edit(
      QStringLiteral("trims"), [&](io::Project& p) { p.analysis.trims = trims; }, {}, &error))
      << error.toStdString();
}

// Applies `kTouching` to the paused run; checks the refusal is shown and nothing of the run
// changed. Returns the frame count (unchanged by the refusal).
int refuse(MainWindow& w, RunController* run, RunPanel* panel, const QString& screenshot = {}) {
  const int held = run->frame_count();
  const auto marks = run->trim_marks().size();
  QSignalSpy refused(run, &RunController::trim_refused);
  QSignalSpy paused(run, &RunController::paused);
  set_trims(w.document(), kTouching);
  EXPECT_TRUE(panel->apply_trim_button()->isEnabled());
  panel->apply_trim_button()->click();
  wait_until([&] { return refused.count() == 1 && paused.count() == 1; });
  QTest::qWait(200);  // the queued GUI updates after the signals
  // The run panel's message: the GUI's refusal wording, both sails, the gap, the limit.
  const QString message = panel->notice_text();
  auto* notice = panel->findChild<QLabel*>(QStringLiteral("run.notice"));
  EXPECT_TRUE(notice != nullptr && notice->isVisible());
  std::cout << "shown: " << message.toStdString() << "\n";
  EXPECT_TRUE(message.startsWith(QStringLiteral("The trim was not applied. Refused: ")))
      << message.toStdString();
  EXPECT_TRUE(message.contains(QStringLiteral("sails[0] ('main') and sails[1] ('genoa') come within")))
      << message.toStdString();
  EXPECT_TRUE(message.contains(QStringLiteral(" = 0.1 panel"))) << message.toStdString();  // the limit
  EXPECT_TRUE(message.contains(QStringLiteral("Continue runs it on"))) << message.toStdString();
  // The run waits, paused, with its steps, its trim marks and its step budget.
  EXPECT_TRUE(run->running());
  EXPECT_TRUE(run->can_continue());
  EXPECT_EQ(run->frame_count(), held);
  EXPECT_EQ(run->trim_marks().size(), marks);
  EXPECT_TRUE(run->applied_case().trims.empty());  // the drawn trim: none applied yet
  EXPECT_EQ(panel->pause_button()->text(), QStringLiteral("C&ontinue"));
  EXPECT_TRUE(panel->apply_trim_button()->isEnabled());
  EXPECT_TRUE(panel->cancel_button()->isEnabled());
  // The shown result stays: the slider at the last kept step, and the result is stale
  // against the edited (refused) trim.
  wait_until([&] { return panel->slider()->maximum() == held - 1; });  // drawn (throttled) by now
  EXPECT_EQ(panel->slider_index(), held - 1);
  EXPECT_TRUE(w.result_is_stale());
  EXPECT_EQ(panel->notice_text(), message);  // the late frames' force lines did not hide it
  if (!screenshot.isEmpty()) {
    EXPECT_TRUE(viz::grab_window(&w).save(screenshot));
  }
  return held;
}

TEST(TrimRefusal, ARefusedTrimLeavesTheRunContinuable) {
  QApplication& app = test::qt_app();
  (void)app;
  const QDir dir = tests::scratch_qdir("trim-refusal");
  MainWindow w;
  w.resize(1400, 1000);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(w.open_project(coarse_vpp_project(dir)));
  RunController* run = w.run_controller();
  RunPanel* panel = w.run_panel();
  QSignalSpy finished(run, &RunController::finished);
  QSignalSpy applied(run, &RunController::trim_applied);

  panel->run_button()->click();
  wait_until([&] { return run->frame_count() >= 3; });
  const int step = pause(run, panel);
  const int budget = run->max_steps();

  // 1. Refused, then Continue: the run goes on from the same state with its last trim.
  // The refusal state's screenshot: into TELLTALE_SCREENSHOT_DIR when set (to look at), else
  // into the scratch folder (removed after a passing test).
  const QString shots = qEnvironmentVariable("TELLTALE_SCREENSHOT_DIR", dir.path());
  const int held = refuse(w, run, panel, QDir(shots).filePath(QStringLiteral("trim-refused.png")));
  EXPECT_EQ(run->max_steps(), budget);
  panel->pause_button()->click();  // "Continue"
  wait_until([&] { return run->frame_count() >= held + 2; });
  EXPECT_TRUE(panel->notice_text().isEmpty());                   // the run went on: the notice is over
  EXPECT_EQ(run->frame(held)->snapshot->record.step, step + 1);  // the next step of the same run
  EXPECT_EQ(run->frame(held)->case_index, 0);                    // with its last (drawn) trim
  EXPECT_EQ(applied.count(), 0);
  const int step2 = pause(run, panel);

  // 2. Refused again, then a valid Apply trim & continue: the main eased 2 deg.
  const int held2 = refuse(w, run, panel);
  set_trims(w.document(), {{2.0, 0.0, 1.0}, {0.0, 0.0, 1.0}});
  panel->apply_trim_button()->click();
  wait_until([&] { return applied.count() == 1 && run->frame_count() >= held2 + 2; });
  const auto marks = run->trim_marks();
  ASSERT_EQ(marks.size(), 1u);
  EXPECT_EQ(marks[0].after_step, step2);
  EXPECT_EQ(marks[0].first_frame, held2);
  EXPECT_EQ(run->frame(held2)->snapshot->record.step, step2 + 1);
  EXPECT_EQ(run->frame(held2)->case_index, 1);
  EXPECT_EQ(run->applied_case().trims.at(0).sheeting_delta_deg, 2.0);
  EXPECT_GT(run->max_steps(), budget);               // the applied trim's fresh budget
  wait_until([&] { return !w.result_is_stale(); });  // the shown result follows the applied trim
  panel->cancel_button()->click();
  wait_until([&] { return finished.count() == 1; });
  EXPECT_EQ(finished.at(0).at(0).value<coupling::Termination>(), coupling::Termination::kCancelled);
  EXPECT_TRUE(panel->apply_trim_button()->isEnabled());  // the runner is kept
  std::cout << "paused at step " << step << ", refused (held " << held << " frames), continued, paused at "
            << step2 << ", refused, applied a valid trim, " << run->frame_count()
            << " frames at the cancel\n";
  w.document()->undo_stack()->clear();  // leave the stack clean (tests/app/running_window.h)
}

}  // namespace
}  // namespace telltale::app
