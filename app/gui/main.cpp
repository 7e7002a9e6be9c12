// SPDX-License-Identifier: GPL-3.0-or-later
// telltale: the desktop application.
#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QTimer>

#include "app/gui/first_frame_capture.h"
#include "app/gui/main_window.h"
#include "core/thread_policy.h"
#include "telltale/version.h"
#include "viz/vtk_view_widget.h"

TELLTALE_PASSIVE_OMP_WAIT_POLICY();

int main(int argc, char** argv) {
  telltale::viz::install_vtk_surface_format();  // must precede QApplication (docs/qt6-vtk.md)
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("Telltale"));
  QApplication::setApplicationVersion(QString::fromLatin1(telltale::kVersion));
  QApplication::setOrganizationName(QStringLiteral("Telltale"));
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/telltale.png")));

  QCommandLineParser cli;
  cli.setApplicationDescription(QStringLiteral("Upwind sail aerodynamics and flying-shape prediction"));
  cli.addHelpOption();
  cli.addVersionOption();
  cli.addPositionalArgument(QStringLiteral("project"), QStringLiteral("Project file to open (optional)."));
  const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                      QStringLiteral("Save the 3-D view's first frame as a PNG."),
                                      QStringLiteral("png"));
  const QCommandLineOption quit_after(QStringLiteral("quit-after-first-frame"),
                                      QStringLiteral("Quit once the first frame is painted (and saved)."));
  cli.addOption(screenshot);
  cli.addOption(quit_after);
  cli.process(app);

  telltale::app::MainWindow window;
  // A file that cannot be read: a dialog and stderr, never the built-in project in its place
  // unannounced (its autosave copy, when newer, is offered first: gui::Document::open).
  if (!cli.positionalArguments().isEmpty())
    window.open_from_command_line(cli.positionalArguments().front());
  else  // the untitled project's autosave left by a crash, asked over the shown window
    QTimer::singleShot(0, &window, [&window] { window.offer_startup_recovery(); });
  // Connect before show(): the first paint can happen inside show() (docs/qt6-vtk.md).
  std::unique_ptr<telltale::app::FirstFrameCapture> capture;
  if (cli.isSet(screenshot) || cli.isSet(quit_after)) {
    constexpr int kWatchdog_ms = 120000;  // a first llvmpipe frame takes 0.6-1.7 s; this only catches hangs
    capture = std::make_unique<telltale::app::FirstFrameCapture>(window.view(), cli.value(screenshot),
                                                                 cli.isSet(quit_after), kWatchdog_ms);
  }
  window.show();
  return QApplication::exec();
}
