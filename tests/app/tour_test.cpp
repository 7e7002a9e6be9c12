// SPDX-License-Identifier: GPL-3.0-or-later
// The new user's story of docs/new-user.md, in the window under Xvfb: open the bundled
// default sloop, edit the main's trim, run, read the results panel, compare two trims
// (apply trim & continue, the slider back to the first trim's last step), export. Each
// step checks what the user would look at. With TELLTALE_TOUR_DIR set, the window is also
// grabbed at each step into that folder (the pictures of docs/new-user.md).
#include <gtest/gtest.h>

#include <QClipboard>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGuiApplication>
#include <QLabel>
#include <QPixmap>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <fstream>
#include <string>

#include "app/gui/document/document.h"
#include "app/gui/editors/panels.h"
#include "app/gui/editors/project_tree.h"
#include "app/gui/main_window.h"
#include "app/gui/plots/plots_panel.h"
#include "app/gui/plots/results_panel.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_panel.h"
#include "tests/app/qt_test_app.h"
#include "tests/common/qt_scratch.h"
#include "viz/overlays.h"
#include "viz/scene.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {
namespace {

// No time limit of our own: qWaitFor's bound is only a poll interval.
template <typename F>
void wait_until(F condition) {
  while (!QTest::qWaitFor(condition)) {
  }
}

// The window as the user sees it (docks, 3-D view), into TELLTALE_TOUR_DIR/<name>.png.
void grab(MainWindow& w, const char* name) {
  const QString dir = qEnvironmentVariable("TELLTALE_TOUR_DIR");
  if (dir.isEmpty()) return;
  QTest::qWait(300);  // let the paced draw and the plots catch up
  ASSERT_TRUE(
      viz::grab_window(&w).save(dir + QLatin1Char('/') + QString::fromLatin1(name) + QStringLiteral(".png")));
}

// The results table's value in the row `quantity`, column `column` (0 the unit, 1 the total).
QString results_cell(const gui::ResultsPanel& r, const QString& quantity, int column) {
  const QTableWidget* t = r.table();
  for (int row = 0; row < t->rowCount(); ++row)
    if (t->verticalHeaderItem(row) != nullptr && t->verticalHeaderItem(row)->text() == quantity)
      return t->item(row, column) != nullptr ? t->item(row, column)->text() : QString();
  return {};
}

TEST(NewUserTour, OpenEditTrimRunReadResultsCompareTwoTrimsExport) {
  test::qt_app();
  const QDir dir = tests::scratch_qdir("tour");
  const QString project = dir.filePath(QStringLiteral("default-sloop.json"));
  QFile::remove(project);
  ASSERT_TRUE(QFile::copy(
      QString::fromUtf8(TELLTALE_SOURCE_DIR) + QStringLiteral("/resources/examples/default-sloop.json"),
      project));
  MainWindow w;
  w.resize(1280, 860);
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  const gui::Panels& p = w.panels();

  // 1. Open: the two sails' moulds, the mast line and the apparent wind, before any run.
  ASSERT_TRUE(w.open_project(project));
  EXPECT_EQ(w.scene().content().sails.size(), 2u);
  EXPECT_TRUE(w.overlays().content().wind.has_value());
  EXPECT_FALSE(w.overlays().content().mast.empty());
  w.fit_view();
  grab(w, "new-user-1-open");

  // 2. Edit the main's trim: the project tree's Trim item, the Trim editor's sheeting
  // change typed in (+2 deg: eased), one undoable edit.
  p.tree->select({gui::ItemRef::Kind::kTrim, 0});
  auto* trim_editor = w.findChild<QWidget*>(QStringLiteral("editor.trim"));
  ASSERT_NE(trim_editor, nullptr);
  EXPECT_TRUE(trim_editor->isVisible());  // the tree's Trim item brought the Trim editor forward
  auto* sheeting = trim_editor->findChild<QDoubleSpinBox*>();  // the first row: the sheeting change
  ASSERT_NE(sheeting, nullptr);
  sheeting->setFocus();
  sheeting->selectAll();
  QTest::keyClicks(sheeting, QStringLiteral("2"));
  QTest::keyClick(sheeting, Qt::Key_Return);
  ASSERT_EQ(w.document()->project().analysis.trims.size(), 2u);
  EXPECT_DOUBLE_EQ(w.document()->project().analysis.trims[0].sheeting_delta_deg, 2.0);
  EXPECT_EQ(w.document()->undo_stack()->count(), 1);
  grab(w, "new-user-2-trim");

  // 3. Run (F5) to its end: the view shows the flying shape coloured by ΔCp.
  RunController* run = w.run_controller();
  QSignalSpy finished(run, &RunController::finished);
  w.run_panel()->run_button()->click();  // Run (F5)
  ASSERT_TRUE(run->running());
  wait_until([&] { return finished.count() == 1; });
  EXPECT_EQ(finished.at(0).at(0).value<coupling::Termination>(), coupling::Termination::kConverged)
      << finished.at(0).at(1).toString().toStdString();
  const int first_trim_frames = run->frame_count();
  wait_until([&] { return w.run_panel()->slider()->maximum() == first_trim_frames - 1; });
  EXPECT_EQ(w.scene().content().sails.at(0).scalar.title, "Delta Cp [-]");
  grab(w, "new-user-3-run");

  // 4. The results panel: the shown (last) step's numbers, said to be converged.
  gui::ResultsPanel* results = p.plots->results();
  p.plots->tabs()->setCurrentWidget(results);
  const int a_step = run->frame(first_trim_frames - 1)->snapshot->record.step;
  EXPECT_TRUE(results->header()->text().contains(QStringLiteral("step %1").arg(a_step), Qt::CaseInsensitive))
      << results->header()->text().toStdString();
  EXPECT_TRUE(results->header()->text().contains(QStringLiteral("converged")));
  const QString thrust_a = results_cell(*results, QStringLiteral("Thrust"), 1);
  ASSERT_FALSE(thrust_a.isEmpty()) << "no thrust row in the results table";
  grab(w, "new-user-4-results");

  // 5. A second trim: sheeting +6 deg, applied to the ended run (F7), which continues from
  // its flying shape and wake; the slider then compares the two trims' last steps.
  sheeting->setFocus();
  sheeting->selectAll();
  QTest::keyClicks(sheeting, QStringLiteral("6"));
  QTest::keyClick(sheeting, Qt::Key_Return);
  EXPECT_TRUE(w.result_is_stale());  // the shown result is the first trim's: a banner says so
  ASSERT_TRUE(w.run_panel()->apply_trim_button()->isEnabled());
  w.run_panel()->apply_trim_button()->click();  // Apply trim & continue (F7)
  wait_until([&] { return finished.count() == 2; });
  EXPECT_EQ(finished.at(1).at(0).value<coupling::Termination>(), coupling::Termination::kConverged)
      << finished.at(1).at(1).toString().toStdString();
  EXPECT_FALSE(w.result_is_stale());
  ASSERT_EQ(run->trim_marks().size(), 1u);
  EXPECT_TRUE(w.run_panel()->trim_marks_text().contains(QStringLiteral("after step %1").arg(a_step)))
      << w.run_panel()->trim_marks_text().toStdString();
  const int frames = run->frame_count();
  wait_until([&] { return w.run_panel()->slider()->maximum() == frames - 1; });
  const QString thrust_b = results_cell(*results, QStringLiteral("Thrust"), 1);
  w.run_panel()->slider()->setValue(first_trim_frames - 1);  // back to the first trim's last step
  EXPECT_TRUE(results->header()->text().contains(QStringLiteral("step %1").arg(a_step), Qt::CaseInsensitive))
      << results->header()->text().toStdString();
  EXPECT_EQ(results_cell(*results, QStringLiteral("Thrust"), 1), thrust_a);  // the slider replays it
  EXPECT_NE(thrust_a, thrust_b);
  std::cout << "thrust: trim A (sheeting +2 deg) " << thrust_a.toStdString() << ", trim B (+6 deg) "
            << thrust_b.toStdString() << "\n";
  p.plots->tabs()->setCurrentIndex(0);  // the force history, with the trim's step marked
  grab(w, "new-user-5-compare");
  w.run_panel()->slider()->setValue(frames - 1);

  // 6. Export: the shown step's flying shape (OBJ) and the results as a table.
  const QString obj = dir.filePath(QStringLiteral("sloop-trim-b.obj"));
  QString error;
  ASSERT_TRUE(w.export_flying_shape(obj, &error)) << error.toStdString();
  std::ifstream in(obj.toStdString());
  std::string first_line;
  std::getline(in, first_line);
  EXPECT_EQ(first_line.rfind('#', 0), 0u) << first_line;  // a comment naming the step
  p.plots->tabs()->setCurrentWidget(results);
  results->copy_button()->click();
  EXPECT_TRUE(QGuiApplication::clipboard()->text().contains(thrust_b));
  grab(w, "new-user-6-export");
  w.document()->undo_stack()->clear();  // leave the document clean (see running_window.h)
}

}  // namespace
}  // namespace telltale::app
