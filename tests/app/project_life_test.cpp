// SPDX-License-Identifier: GPL-3.0-or-later
// The project's life cycle in the main window (app/gui/main_window_project.cpp) and crash
// recovery (app/gui/document): Open and New with unsaved edits ask first; opening a
// project ends and clears the old run, so nothing of it is shown or exported under the new
// name; an export names its step and whether it converged; a file named on the command line
// that cannot be read gives a dialog; Esc cancels a run only from the 3-D view or the run
// dock, and asks; an edit after a run keeps the result with a "stale" banner; and after a
// kill -9 with unsaved edits, the edits come back (saved file, untitled, file damaged since).
#include <gtest/gtest.h>
#include <signal.h>
#include <vtkCoordinate.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>

#include <QAbstractButton>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <functional>
#include <memory>
#include <ostream>

#include "app/gui/document/autosave.h"
#include "app/gui/document/document.h"
#include "app/gui/editors/property_editor.h"
#include "app/gui/main_window.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_panel.h"
#include "tests/app/view_boxes.h"
#include "tests/common/qt_scratch.h"
#include "viz/overlays.h"
#include "viz/scene.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {
namespace {

using test::bar_box;
using test::Box;
using test::text_box;

// The crash child (a second run of this executable, killed by SIGKILL) must share the
// parent's per-user folders (the untitled autosave lives there): it keeps the inherited ones.
constexpr const char* kChildVariable = "TELLTALE_CRASH_CHILD";

QApplication& app() {
  static int argc = 1;
  static char name[] = "telltale-test";
  static char* argv[] = {name, nullptr};
  static QApplication* a = [] {
    if (!qEnvironmentVariableIsSet(kChildVariable)) tests::use_scratch_user_folders();
    viz::install_vtk_surface_format();
    QApplication::setAttribute(Qt::AA_DontUseNativeDialogs);  // the test finds and answers them
    return new QApplication(argc, argv);
  }();
  return *a;
}

template <typename F>
void wait_until(F condition) {
  while (!QTest::qWaitFor(condition)) {  // no time limit of our own: qWaitFor's bound is a poll
  }
}

/// Watches for the dialogs an action may show and answers them: the unsaved-changes
/// question with `answer`, a file dialog (shown without asking first) by rejecting it.
struct DialogWatch {
  QMessageBox::StandardButton answer = QMessageBox::Cancel;
  QString file_to_open;  ///< a file dialog is answered with this file when not empty
  bool asked = false;
  bool file_dialog = false;
  QTimer timer;
  explicit DialogWatch(QMessageBox::StandardButton a, QString open = {}) : answer(a), file_to_open(open) {
    timer.setInterval(30);
    QObject::connect(&timer, &QTimer::timeout, [this] { poll(); });
    timer.start();
  }
  void poll() {
    for (QWidget* w : QApplication::topLevelWidgets()) {
      if (!w->isVisible()) continue;
      if (auto* box = qobject_cast<QMessageBox*>(w); box && box->objectName() == "dialog.unsaved") {
        asked = true;
        box->button(answer)->click();
        return;
      }
      if (auto* files = qobject_cast<QFileDialog*>(w)) {
        file_dialog = true;
        if (file_to_open.isEmpty()) {
          files->reject();
        } else {
          files->selectFile(file_to_open);
          static_cast<QDialog*>(files)->accept();  // QFileDialog::accept reads the selection
        }
        return;
      }
    }
  }
};

QAction* action(MainWindow& w, const char* name) {
  auto* a = w.findChild<QAction*>(QLatin1String(name));
  EXPECT_NE(a, nullptr) << name;
  return a;
}

bool edit_sheeting(MainWindow& w, double deg) {
  return w.document()->edit(QStringLiteral("Sheeting"),
                            [deg](io::Project& p) { p.analysis.sails[0].plan.sheeting_angle_deg = deg; });
}

double sheeting(const MainWindow& w) {
  return w.document()->project().analysis.sails[0].plan.sheeting_angle_deg;
}

QString copy_example(const QDir& dir, const char* name) {
  const QString copy = dir.filePath(QLatin1String(name));
  QFile::remove(copy);
  EXPECT_TRUE(QFile::copy(
      QString::fromUtf8(TELLTALE_SOURCE_DIR) + QStringLiteral("/resources/examples/") + QLatin1String(name),
      copy));
  QFile::setPermissions(copy, QFile::ReadOwner | QFile::WriteOwner);
  return copy;
}

struct Window {
  QApplication& a = app();
  QDir dir = tests::scratch_qdir("project");
  MainWindow w;
  Window() {
    w.show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(&w));
  }
  ~Window() { w.document()->undo_stack()->clear(); }  // no question at the end of a test
};

TEST(ProjectLife, OpenWithUnsavedEditsAsksAndCancelKeepsThem) {
  Window t;
  const QString sloop = copy_example(t.dir, "default-sloop.json");
  ASSERT_TRUE(t.w.open_project(sloop));
  ASSERT_TRUE(edit_sheeting(t.w, 7.0));
  {
    DialogWatch watch(QMessageBox::Cancel);
    action(t.w, "action.open")->trigger();
    EXPECT_TRUE(watch.asked) << "Open with unsaved edits did not ask";
    EXPECT_FALSE(watch.file_dialog) << "Cancel must not go on to the file dialog";
  }
  EXPECT_TRUE(t.w.document()->is_dirty());
  EXPECT_DOUBLE_EQ(sheeting(t.w), 7.0);
  EXPECT_EQ(t.w.document()->file_path(), QFileInfo(sloop).absoluteFilePath());

  // Discard goes on to the file dialog and opens the chosen file.
  const QString other = copy_example(t.dir, "test2-trapezoid.json");
  {
    DialogWatch watch(QMessageBox::Discard, other);
    action(t.w, "action.open")->trigger();
    EXPECT_TRUE(watch.asked);
    EXPECT_TRUE(watch.file_dialog);
  }
  EXPECT_EQ(t.w.document()->file_path(), QFileInfo(other).absoluteFilePath());
  EXPECT_FALSE(t.w.document()->is_dirty());
}

TEST(ProjectLife, NewWithUnsavedEditsAsksAndRecentListsTheOpenedFile) {
  Window t;
  const QString sloop = copy_example(t.dir, "default-sloop.json");
  ASSERT_TRUE(t.w.open_project(sloop));
  ASSERT_TRUE(edit_sheeting(t.w, 7.0));
  {
    DialogWatch watch(QMessageBox::Cancel);
    action(t.w, "action.new")->trigger();
    EXPECT_TRUE(watch.asked);
  }
  EXPECT_EQ(t.w.document()->file_path(), QFileInfo(sloop).absoluteFilePath());
  {
    DialogWatch watch(QMessageBox::Discard);
    action(t.w, "action.new")->trigger();
    EXPECT_TRUE(watch.asked);
  }
  EXPECT_TRUE(t.w.document()->file_path().isEmpty());
  EXPECT_FALSE(t.w.document()->is_dirty());
  EXPECT_EQ(t.w.document()->project().analysis.sails.size(), 1u);  // the default project's one sail

  auto* recent = t.w.findChild<QMenu*>(QStringLiteral("menu.recent"));
  ASSERT_NE(recent, nullptr);
  emit recent->aboutToShow();
  ASSERT_FALSE(recent->actions().isEmpty());
  EXPECT_EQ(recent->actions().front()->toolTip(), QFileInfo(sloop).absoluteFilePath());
  recent->actions().front()->trigger();  // clean document: opens without asking
  EXPECT_EQ(t.w.document()->file_path(), QFileInfo(sloop).absoluteFilePath());
}

TEST(ProjectLife, OpeningAnotherProjectEndsAndClearsTheRun) {
  Window t;
  ASSERT_TRUE(t.w.open_project(copy_example(t.dir, "default-sloop.json")));
  RunController* run = t.w.run_controller();
  ASSERT_TRUE(t.w.start_run());
  wait_until([&] { return run->frame_count() >= 3; });
  const QString membrane = copy_example(t.dir, "test1-membrane.json");
  ASSERT_TRUE(t.w.open_project(membrane));
  EXPECT_FALSE(run->running());
  EXPECT_EQ(run->frame_count(), 0);
  EXPECT_TRUE(run->records().empty());
  EXPECT_FALSE(t.w.run_panel()->slider()->isEnabled());
  EXPECT_FALSE(t.w.run_panel()->apply_trim_button()->isEnabled());
  // The 3-D view shows the new project's one sail, not the sloop's main and genoa.
  ASSERT_EQ(t.w.scene().content().sails.size(), 1u);
  QTest::qWait(300);  // a frame of the old run queued before the open must not come back
  ASSERT_EQ(t.w.scene().content().sails.size(), 1u);
  // And an export refuses: there is no step of this project yet.
  QString error;
  EXPECT_FALSE(t.w.export_flying_shape(t.dir.filePath(QStringLiteral("shape.obj")), &error));
  EXPECT_TRUE(error.contains(QStringLiteral("no run step"))) << error.toStdString();
  EXPECT_FALSE(QFile::exists(t.dir.filePath(QStringLiteral("shape.obj"))));
}

TEST(ProjectLife, AnExportNamesItsStepAndWhetherItConverged) {
  Window t;
  ASSERT_TRUE(t.w.open_project(copy_example(t.dir, "default-sloop.json")));
  RunController* run = t.w.run_controller();
  QSignalSpy finished(run, &RunController::finished);
  ASSERT_TRUE(t.w.start_run());
  wait_until([&] { return run->frame_count() >= 2; });
  ASSERT_TRUE(t.w.export_flying_shape(t.dir.filePath(QStringLiteral("a.obj"))));
  EXPECT_TRUE(
      t.w.statusBar()->currentMessage().contains(QStringLiteral("not converged (the run is going on)")))
      << t.w.statusBar()->currentMessage().toStdString();
  t.w.cancel_run();
  wait_until([&] { return finished.count() == 1; });
  t.w.run_panel()->set_slider_index(run->frame_count() - 1);
  ASSERT_TRUE(t.w.export_flying_shape(t.dir.filePath(QStringLiteral("b.obj"))));
  const QString last = t.w.statusBar()->currentMessage();
  EXPECT_TRUE(last.contains(QStringLiteral("default-sloop.json"))) << last.toStdString();
  EXPECT_TRUE(last.contains(QStringLiteral("step %1, not converged (the run ended: cancelled)")
                                .arg(run->frame(run->frame_count() - 1)->snapshot->record.step)))
      << last.toStdString();
}

TEST(ProjectLife, AMissingFileOnTheCommandLineGivesADialog) {
  Window t;
  const QString missing = t.dir.filePath(QStringLiteral("no-such-boat.json"));
  EXPECT_FALSE(t.w.open_from_command_line(missing));
  QMessageBox* box = nullptr;
  wait_until(
      [&] { return (box = t.w.findChild<QMessageBox*>(QStringLiteral("dialog.open_error"))) != nullptr; });
  EXPECT_TRUE(box->isVisible());
  EXPECT_TRUE(box->text().contains(missing)) << box->text().toStdString();
  EXPECT_TRUE(t.w.windowTitle().contains(QStringLiteral("not opened"))) << t.w.windowTitle().toStdString();
  box->close();
}

TEST(ProjectLife, ABrokenFileNamesTheLineInTheDialog) {
  Window t;
  const QString broken = t.dir.filePath(QStringLiteral("broken.json"));
  {
    QFile f(broken);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("{\n  \"version\": 3,\n  \"sails\": [ oops ]\n}\n");
  }
  EXPECT_FALSE(t.w.open_from_command_line(broken));
  QMessageBox* box = nullptr;
  wait_until(
      [&] { return (box = t.w.findChild<QMessageBox*>(QStringLiteral("dialog.open_error"))) != nullptr; });
  EXPECT_TRUE(box->text().contains(broken)) << box->text().toStdString();
  EXPECT_TRUE(box->text().contains(QStringLiteral("broken.json:3:")))
      << box->text().toStdString();  // file:line:column
  box->close();
  delete box;

  // A value out of range: the dialog names the field.
  const QString wrong = copy_example(t.dir, "test2-trapezoid.json");
  {
    QFile f(wrong);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    QString text = QString::fromUtf8(f.readAll());
    f.close();
    ASSERT_TRUE(text.contains(QStringLiteral("\"sheeting_angle_deg\": 13.5")));
    text.replace(QStringLiteral("\"sheeting_angle_deg\": 13.5"),
                 QStringLiteral("\"sheeting_angle_deg\": 999.0"));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text.toUtf8());
  }
  EXPECT_FALSE(t.w.open_from_command_line(wrong));
  wait_until(
      [&] { return (box = t.w.findChild<QMessageBox*>(QStringLiteral("dialog.open_error"))) != nullptr; });
  EXPECT_TRUE(box->text().contains(QStringLiteral("sheeting_angle_deg"))) << box->text().toStdString();
  EXPECT_TRUE(box->text().contains(QStringLiteral("999"))) << box->text().toStdString();
  box->close();
}

// Answers the cancel question with `answer` when it shows; counts how often it did.
struct CancelWatch {
  QMessageBox::StandardButton answer;
  int asked = 0;
  QTimer timer;
  explicit CancelWatch(QMessageBox::StandardButton a) : answer(a) {
    timer.setInterval(30);
    QObject::connect(&timer, &QTimer::timeout, [this] {
      for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w);
            box && box->isVisible() && box->objectName() == "dialog.cancel_run") {
          ++asked;
          box->button(answer)->click();
        }
    });
    timer.start();
  }
};

TEST(RunKeys, EscInASpinBoxDoesNotCancelAndInTheViewItAsksFirst) {
  Window t;
  ASSERT_TRUE(t.w.open_project(copy_example(t.dir, "default-sloop.json")));
  RunController* run = t.w.run_controller();
  QSignalSpy finished(run, &RunController::finished);
  ASSERT_TRUE(t.w.start_run());
  wait_until([&] { return run->frame_count() >= 1; });
  run->pause();          // the run stays "going on" while the keys are tried
  t.w.activateWindow();  // keys and focus as a person's (no window manager under Xvfb to do it)
  ASSERT_TRUE(QTest::qWaitForWindowActive(&t.w));

  auto* spin = t.w.findChild<QDoubleSpinBox*>();
  ASSERT_NE(spin, nullptr);
  spin->setFocus();
  ASSERT_TRUE(QTest::qWaitFor([&] { return spin->hasFocus(); }));
  CancelWatch no(QMessageBox::No);
  QTest::keyClick(spin, Qt::Key_Escape);
  QTest::qWait(200);
  EXPECT_EQ(no.asked, 0) << "Esc in a spin box asked to cancel the run";
  EXPECT_TRUE(run->running());
  EXPECT_EQ(finished.count(), 0);

  t.w.view()->setFocus();
  ASSERT_TRUE(QTest::qWaitFor([&] { return t.w.view()->hasFocus(); }));
  QTest::keyClick(t.w.view(), Qt::Key_Escape);
  EXPECT_EQ(no.asked, 1) << "Esc in the 3-D view did not ask";
  QTest::qWait(200);
  EXPECT_TRUE(run->running());  // answered No

  CancelWatch yes(QMessageBox::Yes);
  no.timer.stop();
  // The question box took the activation and, with no window manager, nothing gives it
  // back: activate the window again, or the slider cannot take the focus.
  t.w.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&t.w));
  t.w.run_panel()->slider()->setFocus();  // the run dock
  ASSERT_TRUE(QTest::qWaitFor([&] { return t.w.run_panel()->slider()->hasFocus(); }));
  QTest::keyClick(t.w.run_panel()->slider(), Qt::Key_Escape);
  ASSERT_EQ(yes.asked, 1);
  wait_until([&] { return finished.count() == 1; });
  EXPECT_EQ(finished.at(0).at(0).value<coupling::Termination>(), coupling::Termination::kCancelled);
}

// The default sloop opened, run for three steps and cancelled: a result on the screen.
void run_sloop_three_steps(Window& t) {
  ASSERT_TRUE(t.w.open_project(copy_example(t.dir, "default-sloop.json")));
  RunController* run = t.w.run_controller();
  QSignalSpy finished(run, &RunController::finished);
  ASSERT_TRUE(t.w.start_run());
  wait_until([&] { return run->frame_count() >= 3; });
  t.w.cancel_run();
  wait_until([&] { return finished.count() == 1; });
}

TEST(RunKeys, AnEditAfterARunKeepsTheResultWithAStaleBanner) {
  Window t;
  ASSERT_NO_FATAL_FAILURE(run_sloop_three_steps(t));
  auto* banner = t.w.findChild<QLabel*>(QStringLiteral("banner.stale"));
  ASSERT_NE(banner, nullptr);
  EXPECT_FALSE(banner->isVisible());
  const auto shown = t.w.scene().content().sails.at(0).grid.points_gff_m;  // the flying shape
  ASSERT_EQ(t.w.scene().content().wakes.empty(), false);

  ASSERT_TRUE(edit_sheeting(t.w, sheeting(t.w) + 3.0));
  EXPECT_EQ(t.w.scene().content().sails.at(0).grid.points_gff_m, shown) << "the edit swapped in the mould";
  EXPECT_TRUE(banner->isVisible());
  EXPECT_TRUE(t.w.result_is_stale());
  EXPECT_TRUE(banner->text().contains(QStringLiteral("Stale"))) << banner->text().toStdString();
  t.w.document()->undo_stack()->undo();  // back to the project the result is of
  EXPECT_FALSE(banner->isVisible());
}

TEST(RunKeys, TheStaleBannerCoversNeitherTheLegendNorTheDefinitionNorTheColourBar) {
  Window t;
  ASSERT_NO_FATAL_FAILURE(run_sloop_three_steps(t));
  ASSERT_TRUE(edit_sheeting(t.w, sheeting(t.w) + 3.0));
  auto* banner = t.w.findChild<QLabel*>(QStringLiteral("banner.stale"));
  ASSERT_NE(banner, nullptr);
  ASSERT_TRUE(banner->isVisible());
  viz::VtkViewWidget* view = t.w.view();
  const long painted = view->frames_painted();
  view->request_render();
  wait_until([&] { return view->frames_painted() > painted; });  // laid out for the banner

  vtkRenderer* renderer = view->renderer();
  const double h = renderer->GetSize()[1], dpr = view->devicePixelRatioF();
  const QRect g = banner->geometry();  // in the view's logical pixels, y down
  const Box banner_box{g.left() * dpr, h - (g.bottom() + 1) * dpr, (g.right() + 1) * dpr, h - g.top() * dpr};
  vtkTextActor* legend = t.w.overlays().legend_actor();
  vtkTextActor* definition = t.w.scene().definition_actor();
  vtkScalarBarActor* bar = t.w.scene().scalar_bar_actor();
  ASSERT_TRUE(legend->GetVisibility() && definition->GetVisibility() && bar->GetVisibility());
  const Box legend_box = text_box(legend, renderer), definition_box = text_box(definition, renderer);
  const Box bar_frame = bar_box(bar, renderer);  // its title included
  EXPECT_FALSE(banner_box.overlaps(legend_box)) << "banner " << banner_box << ", legend " << legend_box;
  EXPECT_FALSE(banner_box.overlaps(definition_box))
      << "banner " << banner_box << ", definition " << definition_box;
  EXPECT_FALSE(banner_box.overlaps(bar_frame)) << "banner " << banner_box << ", bar " << bar_frame;
  EXPECT_FALSE(definition_box.overlaps(legend_box))
      << "definition " << definition_box << ", legend " << legend_box;
  // Under the banner, not pushed out of the view: the legend's top is below the banner's lower edge.
  EXPECT_LT(legend_box.y1, banner_box.y0);
  EXPECT_GT(legend_box.y0, 0.0);

  t.w.document()->undo_stack()->undo();  // the banner goes: the legend comes back up
  ASSERT_FALSE(banner->isVisible());
  const long again = view->frames_painted();
  view->request_render();
  wait_until([&] { return view->frames_painted() > again; });
  EXPECT_GT(text_box(legend, renderer).y1, banner_box.y0) << "the legend stayed down without the banner";
}

// ---- kill -9 with unsaved edits, then start again ----

/// The child: opens TELLTALE_CRASH_PROJECT (untitled when empty), sets the sheeting,
/// lets the autosave write its copy and dies by SIGKILL (no destructor runs).
TEST(DISABLED_CrashChild, EditAutosaveAndDie) {
  if (!qEnvironmentVariableIsSet(kChildVariable)) GTEST_SKIP();
  app();
  auto* w = new MainWindow;  // never deleted: the process is killed
  w->show();
  const QString project = qEnvironmentVariable("TELLTALE_CRASH_PROJECT");
  if (!project.isEmpty()) {
    ASSERT_TRUE(w->open_project(project));
  }
  ASSERT_TRUE(edit_sheeting(*w, qEnvironmentVariable("TELLTALE_CRASH_SHEETING").toDouble()));
  w->document()->autosaver().save_now();
  ASSERT_TRUE(w->document()->autosaver().wait(-1));
  ::raise(SIGKILL);
}

void crash_child(const QString& project, double deg) {
  QProcess child;
  auto env = QProcessEnvironment::systemEnvironment();  // with the parent's per-user folders
  env.insert(QLatin1String(kChildVariable), QStringLiteral("1"));
  env.insert(QStringLiteral("TELLTALE_CRASH_PROJECT"), project);
  env.insert(QStringLiteral("TELLTALE_CRASH_SHEETING"), QString::number(deg));
  child.setProcessEnvironment(env);
  child.setProcessChannelMode(QProcess::ForwardedChannels);
  child.start(QCoreApplication::applicationFilePath(),
              {QStringLiteral("--gtest_also_run_disabled_tests"),
               QStringLiteral("--gtest_filter=DISABLED_CrashChild.EditAutosaveAndDie")});
  ASSERT_TRUE(child.waitForStarted());
  ASSERT_TRUE(child.waitForFinished(-1));
  ASSERT_EQ(child.exitStatus(), QProcess::CrashExit) << "the child was to die by SIGKILL";
}

void accept_recovery(MainWindow& w, int* asked) {
  w.document()->set_recovery_prompt([asked](const QString&, const QString&) { return ++*asked, true; });
}

TEST(CrashRecovery, TheEditsToASavedFileComeBack) {
  app();
  const QDir dir = tests::scratch_qdir("crash");  // not "project": Window empties that one
  const QString sloop = copy_example(dir, "default-sloop.json");
  crash_child(sloop, 11.25);
  ASSERT_TRUE(QFile::exists(sloop + QStringLiteral(".autosave")));
  Window t;
  int asked = 0;
  accept_recovery(t.w, &asked);
  ASSERT_TRUE(t.w.open_project(sloop));
  EXPECT_EQ(asked, 1);
  EXPECT_DOUBLE_EQ(sheeting(t.w), 11.25);
  EXPECT_TRUE(t.w.document()->is_dirty());
}

TEST(CrashRecovery, TheEditsToAFileDamagedSinceComeBack) {
  app();
  const QDir dir = tests::scratch_qdir("crash");  // not "project": Window empties that one
  const QString sloop = copy_example(dir, "default-sloop.json");
  crash_child(sloop, 11.25);
  {
    QFile f(sloop);  // damaged after the crash: newer than the copy, and unreadable
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write("{\"version\": 3, \"sails\": [");
  }
  Window t;
  int asked = 0;
  accept_recovery(t.w, &asked);
  QString error;
  ASSERT_TRUE(t.w.open_project(sloop, &error)) << error.toStdString();
  EXPECT_EQ(asked, 1);
  EXPECT_DOUBLE_EQ(sheeting(t.w), 11.25);
  EXPECT_TRUE(t.w.document()->is_dirty());
  EXPECT_EQ(t.w.document()->file_path(), QFileInfo(sloop).absoluteFilePath());
}

TEST(CrashRecovery, TheEditsToAnUntitledProjectComeBackAndANormalQuitKeepsThem) {
  app();
  const QString copy = gui::Document::untitled_autosave_path();
  QFile::remove(copy);
  crash_child(QString(), 11.25);
  ASSERT_TRUE(QFile::exists(copy)) << copy.toStdString();
  {
    Window t;  // started and quit normally, without the copy being offered (a test, a file opened)
    ASSERT_TRUE(t.w.open_project(copy_example(t.dir, "test2-trapezoid.json")));
  }
  EXPECT_TRUE(QFile::exists(copy)) << "a normal quit deleted the crash's untitled copy";
  Window t;
  int asked = 0;
  accept_recovery(t.w, &asked);
  t.w.offer_startup_recovery();
  EXPECT_EQ(asked, 1);
  EXPECT_DOUBLE_EQ(sheeting(t.w), 11.25);
  EXPECT_TRUE(t.w.document()->is_dirty());
  EXPECT_TRUE(t.w.document()->file_path().isEmpty());
}

}  // namespace
}  // namespace telltale::app
