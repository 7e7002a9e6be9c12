// SPDX-License-Identifier: GPL-3.0-or-later
// The GUI checks what the command line checks before a run and before it writes
// (app/gui/run/run_guard.h, docs/bad-input.md): a case too large for the memory budget is
// refused before the run starts, in a dialog with the estimate and the largest grid that
// fits; an export into a folder a telltale-cli run holds (its lock, io/output_folder.h) is
// refused naming the folder, and writes nothing there.
#include <QDir>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>
#include <string>

#include "app/gui/plots/plot_csv.h"
#include "app/gui/run/run_guard.h"
#include "app/gui/run/series_export.h"
#include "io/output_folder.h"
#include "tests/app/running_window.h"

namespace telltale::app {
namespace {
using test::wait_until;

// The sloop's two sails at 200 x 200 aero panels (the loader's maximum): 80,000 unknowns, a
// dense matrix and its LU of 51 GB each. With TELLTALE_MEMORY_BUDGET_GB = 8 (a budget, so that
// the test does not depend on this machine's memory) the run is refused before it starts,
// with the check's own text (coupling::check_memory, as the CLI prints it): the estimate, the
// limit and where it came from, and the largest grid per sail that fits.
TEST(RunGuard, ACaseTooLargeForTheBudgetIsRefusedBeforeTheRunInADialog) {
  test::RunningWindow r;
  qputenv(kMemoryBudgetVariable, "8");
  io::Project p = r.w.document()->project();
  for (auto& s : p.analysis.sails) {
    s.aero_chord_panels = 200;
    s.aero_span_panels = 200;
  }
  // The dense system kept at every size (matrix-free, above the default 8000 unknowns, the
  // two sails need about 0.4 GB and fit: tests/coupling/memory_test.cpp).
  p.analysis.aero.matrix_free_above_unknowns = 10000000;
  r.w.document()->reset(p);
  const QString expected = memory_refusal(p.analysis);
  ASSERT_FALSE(expected.isEmpty());
  EXPECT_FALSE(r.w.start_run());
  EXPECT_FALSE(r.run->running());
  EXPECT_EQ(r.run->frame_count(), 0);
  QMessageBox* box = nullptr;
  wait_until([&] { return (box = r.w.findChild<QMessageBox*>(QStringLiteral("dialog.memory"))) != nullptr; });
  EXPECT_TRUE(box->isVisible());
  const std::string text = box->text().toStdString();
  EXPECT_EQ(box->text(), expected);
  EXPECT_NE(text.find("memory: the case needs an estimated "), std::string::npos) << text;
  EXPECT_NE(text.find("80000 panels"), std::string::npos) << text;  // two sails of 200 x 200
  EXPECT_NE(text.find("<= 8.0 GB (TELLTALE_MEMORY_BUDGET_GB)"), std::string::npos) << text;
  EXPECT_NE(text.find("the largest grid that fits: "), std::string::npos) << text;
  EXPECT_TRUE(r.w.statusBar()->currentMessage().startsWith(QStringLiteral("Cannot run: memory:")));
  box->close();

  // Small grids fit the same budget and run.
  io::Project small = p;
  for (size_t k = 0; k < small.analysis.sails.size(); ++k) {
    small.analysis.sails[k].aero_chord_panels = 12;
    small.analysis.sails[k].aero_span_panels = 8;
  }
  r.w.document()->reset(small);
  EXPECT_TRUE(memory_refusal(small.analysis).isEmpty());
  QSignalSpy finished(r.run, &RunController::finished);
  ASSERT_TRUE(r.w.start_run());
  r.panel->cancel_button()->click();
  wait_until([&] { return finished.count() == 1; });
  qunsetenv(kMemoryBudgetVariable);
}

// A telltale-cli run holds the folder (io::OutputFolder, as `run --out` takes it): every
// export into it is refused with the folder's name, and nothing is written there; once the
// run has ended the same exports are written.
TEST(RunGuard, ExportsIntoAFolderACliRunHoldsAreRefused) {
  test::RunningWindow r;
  QSignalSpy finished(r.run, &RunController::finished);
  r.panel->run_button()->click();
  wait_until([&] { return r.run->frame_count() >= 3; });
  r.panel->cancel_button()->click();
  wait_until([&] { return finished.count() == 1; });

  const QDir dir = tests::scratch_qdir("held");
  const std::filesystem::path folder(dir.path().toStdString());
  const QString shape = dir.filePath(QStringLiteral("flying_shape.obj"));
  const QString png = dir.filePath(QStringLiteral("view.png"));
  const QString pvd = dir.filePath(QStringLiteral("series.pvd"));
  const QString csv = dir.filePath(QStringLiteral("history.csv"));
  io::CsvTable table;
  table.header = {"step"};
  table.rows = {{io::CsvCell(1.0)}};
  {
    const io::OutputFolder cli_run(folder);
    ASSERT_FALSE(io::folder_in_use(folder).empty());
    QString error;
    EXPECT_FALSE(r.w.export_flying_shape(shape, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("is in use by another run (its lock is held")))
        << error.toStdString();
    EXPECT_TRUE(error.contains(dir.path())) << error.toStdString();
    error.clear();
    EXPECT_FALSE(r.w.export_screenshot(png, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("in use by another run"))) << error.toStdString();
    error.clear();
    EXPECT_FALSE(r.w.export_series(pvd, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("in use by another run"))) << error.toStdString();
    error.clear();
    EXPECT_FALSE(r.w.start_series_export(pvd, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("in use by another run"))) << error.toStdString();
    EXPECT_FALSE(r.w.series_export()->busy());
    error.clear();
    EXPECT_FALSE(gui::export_csv(table, csv, &error));
    EXPECT_TRUE(error.contains(QStringLiteral("in use by another run"))) << error.toStdString();
    // Nothing of the GUI's in the run's folder (only the run's lock).
    EXPECT_EQ(dir.entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
              QStringList{QString::fromLatin1(io::kLockFile)});
  }
  EXPECT_TRUE(io::folder_in_use(folder).empty());  // the run ended: its lock is free
  QString error;
  EXPECT_TRUE(r.w.export_flying_shape(shape, &error)) << error.toStdString();
  EXPECT_TRUE(r.w.export_screenshot(png, &error)) << error.toStdString();
  EXPECT_TRUE(gui::export_csv(table, csv, &error)) << error.toStdString();
  QSignalSpy exported(r.w.series_export(), &SeriesExport::finished);
  ASSERT_TRUE(r.w.start_series_export(pvd, &error)) << error.toStdString();
  wait_until([&] { return exported.count() == 1; });
  EXPECT_TRUE(exported.at(0).at(0).toBool()) << exported.at(0).at(4).toString().toStdString();
  EXPECT_TRUE(QFileInfo::exists(pvd));
  EXPECT_TRUE(QFileInfo::exists(shape));
}

}  // namespace
}  // namespace telltale::app
