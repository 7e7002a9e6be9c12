// SPDX-License-Identifier: GPL-3.0-or-later
// File > Export in the background (app/gui/run/series_export.*): the ParaView series is
// written on a worker thread while the window's event loop keeps turning, byte for byte
// the same files as the GUI-thread export; a second export is refused, a cancel leaves a
// .pvd listing complete steps only, a write error opens a message box naming the file;
// screenshots are written atomically (no temporary left, nothing on failure).
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QMessageBox>
#include <QPointer>
#include <QProgressDialog>
#include <QRegularExpression>
#include <QTimer>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/gui/run/series_export.h"
#include "io/run_output.h"
#include "tests/app/running_window.h"
#include "tests/common/qt_scratch.h"

namespace telltale::app {
namespace {
using test::wait_until;

std::string slurp(const QString& path) {
  std::ifstream in(path.toStdString(), std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The files a .pvd lists (relative to its folder), in order.
QStringList listed_files(const QString& pvd) {
  QStringList files;
  const QRegularExpression re(QStringLiteral("file=\"([^\"]+)\""));
  for (auto it = re.globalMatch(QString::fromStdString(slurp(pvd))); it.hasNext();)
    files << it.next().captured(1);
  return files;
}

// Runs the sloop until `frames` steps are kept, then cancels.
void run_steps(test::RunningWindow& r, int frames) {
  QSignalSpy finished(r.run, &RunController::finished);
  r.panel->run_button()->click();
  wait_until([&] { return r.run->frame_count() >= frames; });
  r.panel->cancel_button()->click();
  wait_until([&] { return finished.count() == 1; });
}

TEST(Export, SeriesInTheBackgroundKeepsTheEventLoopTurningAndWritesTheSameFiles) {
  test::RunningWindow r;
  run_steps(r, 40);
  const int count = r.run->frame_count();
  const QDir dir = tests::scratch_qdir("files");
  ASSERT_TRUE(dir.exists());

  // Reference: the same series written on the GUI thread (the window is frozen meanwhile).
  QElapsedTimer clock;
  clock.start();
  QString error;
  ASSERT_TRUE(r.w.export_series(dir.filePath("sync.pvd"), &error)) << error.toStdString();
  const qint64 sync_ms = clock.elapsed();

  // A 10 ms timer measures how the event loop turns while the worker writes.
  int ticks = 0;
  qint64 last = 0, worst_gap = 0;
  QTimer timer;
  timer.setInterval(10);
  QObject::connect(&timer, &QTimer::timeout, [&] {
    ++ticks;
    worst_gap = std::max(worst_gap, clock.elapsed() - last);
    last = clock.elapsed();
  });
  SeriesExport* exporter = r.w.series_export();
  QSignalSpy progress(exporter, &SeriesExport::progress);
  QSignalSpy finished(exporter, &SeriesExport::finished);
  clock.restart();
  timer.start();
  ASSERT_TRUE(r.w.start_series_export(dir.filePath("run.pvd"), &error)) << error.toStdString();
  const qint64 start_ms = clock.elapsed();
  EXPECT_TRUE(exporter->busy());  // start returned before the files are written
  EXPECT_NE(r.w.findChild<QProgressDialog*>(QStringLiteral("dialog.export_series")), nullptr);

  // A second export while one runs is refused with the reason, and writes nothing.
  EXPECT_FALSE(r.w.start_series_export(dir.filePath("other.pvd"), &error));
  EXPECT_TRUE(error.contains(QStringLiteral("other.pvd")) &&
              error.contains(QStringLiteral("still being written")))
      << error.toStdString();
  std::cout << "refused: " << error.toStdString() << "\n";

  last = clock.elapsed();
  wait_until([&] { return finished.count() == 1; });
  const qint64 async_ms = clock.elapsed();
  timer.stop();
  EXPECT_FALSE(QFile::exists(dir.filePath("other.pvd")));
  EXPECT_FALSE(QDir(dir.filePath("other_vtp")).exists());
  EXPECT_TRUE(finished.at(0).at(0).toBool()) << finished.at(0).at(4).toString().toStdString();
  EXPECT_FALSE(finished.at(0).at(1).toBool());
  EXPECT_EQ(finished.at(0).at(2).toInt(), count);
  EXPECT_GE(progress.count(), 1);
  // The event loop served the timer while the worker wrote (on the GUI thread it could not).
  EXPECT_GE(ticks, 1);
  QTest::qWait(0);  // the dialog is deleted later
  QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
  EXPECT_EQ(r.w.findChild<QProgressDialog*>(QStringLiteral("dialog.export_series")), nullptr);

  // Every step, every part: complete .vtp files, the same bytes as the GUI-thread export.
  const QStringList sync = listed_files(dir.filePath("sync.pvd"));
  const QStringList async = listed_files(dir.filePath("run.pvd"));
  ASSERT_EQ(async.size(), sync.size());
  EXPECT_EQ(async.size() % count, 0);  // the same parts at every step
  for (int k = 0; k < async.size(); ++k) {
    EXPECT_EQ(async[k], QString(sync[k]).replace(QStringLiteral("sync_vtp/"), QStringLiteral("run_vtp/")));
    const std::string bytes = slurp(dir.filePath(async[k]));
    EXPECT_NE(bytes.find("</VTKFile>"), std::string::npos) << async[k].toStdString();
    EXPECT_EQ(bytes, slurp(dir.filePath(sync[k]))) << async[k].toStdString();
  }
  // No temporaries left by the atomic writers.
  EXPECT_TRUE(QDir(dir.filePath("run_vtp"))
                  .entryList({QStringLiteral(".*tmp*")}, QDir::Files | QDir::Hidden)
                  .isEmpty());
  std::cout << count << " steps, " << async.size() << " .vtp files: GUI-thread export " << sync_ms
            << " ms (window frozen); background export " << async_ms
            << " ms, start_series_export returned after " << start_ms << " ms, timer ticked " << ticks
            << " times (10 ms interval), longest gap between ticks " << worst_gap << " ms, "
            << progress.count() << " progress updates\n";
}

TEST(Export, CancelKeepsOnlyCompleteStepsAndAWriteErrorNamesTheFile) {
  test::RunningWindow r;
  QString error;
  const QDir dir = tests::scratch_qdir("files");
  ASSERT_TRUE(dir.exists());
  EXPECT_FALSE(r.w.start_series_export(dir.filePath("never.pvd"), &error));  // no run yet
  EXPECT_TRUE(error.contains(QStringLiteral("no run steps"))) << error.toStdString();
  EXPECT_FALSE(QFile::exists(dir.filePath("never.pvd")));
  run_steps(r, 12);
  SeriesExport* exporter = r.w.series_export();
  QSignalSpy finished(exporter, &SeriesExport::finished);

  // Cancel (the progress dialog's button) once the first step is written.
  QSignalSpy progress(exporter, &SeriesExport::progress);
  ASSERT_TRUE(r.w.start_series_export(dir.filePath("cut.pvd"), &error)) << error.toStdString();
  // The dialog is deleted when the export ends, which on an idle machine may come in the
  // same event-loop turn as the first progress report.
  const QPointer<QProgressDialog> dialog =
      r.w.findChild<QProgressDialog*>(QStringLiteral("dialog.export_series"));
  ASSERT_FALSE(dialog.isNull());
  wait_until([&] { return progress.count() >= 1 || finished.count() == 1; });
  if (!dialog.isNull() && finished.count() == 0) {
    auto* cancel = dialog->findChild<QPushButton*>();
    ASSERT_NE(cancel, nullptr);
    cancel->click();
  }
  wait_until([&] { return finished.count() == 1; });
  const int done = finished.at(0).at(2).toInt();
  EXPECT_TRUE(finished.at(0).at(0).toBool());
  // The worker may have finished before it saw the cancel; either way the .pvd lists exactly
  // the steps written, each complete.
  EXPECT_EQ(finished.at(0).at(1).toBool(), done < r.run->frame_count());
  const QStringList cut = listed_files(dir.filePath("cut.pvd"));
  const int parts = static_cast<int>(io::snapshot_parts(*r.run->frame(0)->snapshot).size());
  EXPECT_EQ(cut.size(), done * parts);
  for (const QString& f : cut) EXPECT_NE(slurp(dir.filePath(f)).find("</VTKFile>"), std::string::npos);
  std::cout << "cancelled after " << done << " of " << r.run->frame_count() << " steps, " << cut.size()
            << " files listed\n";

  // A write error on the worker (a folder sits where the first .vtp goes): message box.
  const auto& snap = *r.run->frame(0)->snapshot;
  char name[64];
  std::snprintf(name, sizeof name, "step_%05d_%s.vtp", snap.record.step,
                io::snapshot_parts(snap).front().first.c_str());
  ASSERT_TRUE(QDir(dir.path()).mkpath(QStringLiteral("bad_vtp/") + name));
  ASSERT_TRUE(r.w.start_series_export(dir.filePath("bad.pvd"), &error)) << error.toStdString();
  wait_until([&] { return finished.count() == 2; });
  EXPECT_FALSE(finished.at(1).at(0).toBool());
  const QString message = finished.at(1).at(4).toString();
  EXPECT_TRUE(message.contains(QString::fromLatin1(name))) << message.toStdString();
  EXPECT_FALSE(QFile::exists(dir.filePath("bad.pvd")));  // nothing listed, no half-written .pvd
  auto* box = r.w.findChild<QMessageBox*>(QStringLiteral("dialog.export_error"));
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->isVisible());
  EXPECT_TRUE(box->text().contains(QStringLiteral("bad.pvd")) &&
              box->text().contains(QString::fromLatin1(name)))
      << box->text().toStdString();
  std::cout << "error box: " << box->text().toStdString() << "\n";
  box->close();
  EXPECT_FALSE(exporter->busy());  // another export may start now
}

TEST(Export, ScreenshotIsWrittenAtomically) {
  test::RunningWindow r;
  const QDir dir = tests::scratch_qdir("files");
  ASSERT_TRUE(dir.exists());
  QTest::qWait(200);  // a painted view
  const QString png = dir.filePath(QStringLiteral("view.png"));
  QString error;
  ASSERT_TRUE(r.w.export_screenshot(png, &error)) << error.toStdString();
  EXPECT_EQ(slurp(png).substr(1, 3), "PNG");
  // Only the image in the folder: the temporary was renamed onto it.
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("view.png")});
  const QString missing = dir.filePath(QStringLiteral("no/such/folder/view.png"));
  EXPECT_FALSE(r.w.export_screenshot(missing, &error));
  EXPECT_TRUE(error.contains(missing)) << error.toStdString();
  EXPECT_FALSE(QFile::exists(missing));
  std::cout << "refused: " << error.toStdString() << "\n";
}

}  // namespace
}  // namespace telltale::app
