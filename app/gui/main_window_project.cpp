// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: the project's life cycle. File > New, Open, Open recent, Save, Save as and
// Quit; every New, Open and Quit with unsaved edits asks first (Save / Discard / Cancel),
// and opening or starting another project ends the old run and clears what it showed
// (slider, 3-D frames, plots, force history), so nothing of one project is shown or
// exported under another's name. A project named on the command line that cannot be
// read gives a dialog naming the file and the loader's reason (the line or the JSON
// path of the field) and the same on stderr.
#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QStatusBar>
#include <QTimer>
#include <cstdio>

#include "app/gui/document/default_project.h"
#include "app/gui/document/document.h"
#include "app/gui/main_window.h"
#include "app/gui/plots/plots_panel.h"
#include "app/gui/plots/sweep_plot.h"
#include "app/gui/plots/vpp_polar.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_panel.h"
#include "coupling/runner.h"

namespace telltale::app {

void MainWindow::build_file_menu(QMenu* file) {
  QAction* fresh = file->addAction(tr("&New"), QKeySequence::New, this, &MainWindow::new_project);
  fresh->setObjectName(QStringLiteral("action.new"));
  QAction* open = file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::on_open);
  open->setObjectName(QStringLiteral("action.open"));
  recent_menu_ = file->addMenu(tr("Open &recent"));
  recent_menu_->setObjectName(QStringLiteral("menu.recent"));
  connect(recent_menu_, &QMenu::aboutToShow, this, &MainWindow::fill_recent_menu);
  fill_recent_menu();
  QAction* save = file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::on_save);
  save->setObjectName(QStringLiteral("action.save"));
  QAction* save_as = file->addAction(tr("Save &as…"), QKeySequence::SaveAs, this, &MainWindow::on_save_as);
  save_as->setObjectName(QStringLiteral("action.save_as"));
  build_import_menu(file);  // Sailcut sail (main_window_import.cpp)
  build_export_menu(file);  // flying shape, screenshot, ParaView series (main_window_export.cpp)
  file->addAction(tr("Open s&weep table…"), this, [this] { gui::open_sweep_table(this); })
      ->setObjectName(QStringLiteral("action.open_sweep_table"));
  file->addAction(tr("Open &VPP results…"), this, [this] { gui::open_vpp_results(this); })
      ->setObjectName(QStringLiteral("action.open_vpp_results"));
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, qApp, &QApplication::closeAllWindows);
}

void MainWindow::fill_recent_menu() {
  recent_menu_->clear();
  const QStringList files = gui::Document::recent_files();
  for (const QString& path : files) {
    QAction* a = recent_menu_->addAction(QFileInfo(path).fileName(), this, [this, path] {
      if (!ask_to_leave_project(tr("Open %1").arg(QFileInfo(path).fileName()))) return;
      QString error;
      if (!open_project(path, &error)) show_open_error(path, error);
    });
    a->setToolTip(path);
    a->setStatusTip(path);
  }
  recent_menu_->setEnabled(!files.isEmpty());
}

bool MainWindow::ask_to_save_changes(const QString& action) {
  if (!doc_->is_dirty()) return true;
  QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                  tr("%1 has unsaved changes.")
                      .arg(doc_->file_path().isEmpty() ? tr("The untitled project") : doc_->file_path()),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setObjectName(QStringLiteral("dialog.unsaved"));
  box.setInformativeText(tr("Save them before you %1?").arg(action));
  box.setDefaultButton(QMessageBox::Save);
  const int answer = box.exec();
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) {
    on_save();
    return !doc_->is_dirty();  // the save failed or was cancelled: stay
  }
  return true;
}

bool MainWindow::ask_to_leave_project(const QString& action) {
  if (run_->running()) {
    QMessageBox box(
        QMessageBox::Question, tr("End the run?"),
        tr("A run of %1 is going on. %2 ends it and clears its results.").arg(doc_->display_name(), action),
        QMessageBox::Ok | QMessageBox::Cancel, this);
    box.setObjectName(QStringLiteral("dialog.end_run"));
    if (box.exec() != QMessageBox::Ok) return false;
  }
  return ask_to_save_changes(action.toLower());
}

void MainWindow::end_and_clear_run() {
  run_->clear();  // waits for the step in progress; nothing of the old run is kept
  draw_timer_->stop();
  pending_frame_.reset();
  shown_frame_.reset();
  arrived_frame_.reset();
  unplotted_.reset();
  run_project_.reset();
  run_termination_.reset();
  colour_range_.reset();
  run_panel_->reset();
  run_panel_->set_planned_steps(coupling::step_budget(doc_->project().analysis));
  if (panels_.plots != nullptr) panels_.plots->clear();
  showing_run_ = false;
  update_stale_banner();
}

bool MainWindow::open_project(const QString& path, QString* error) {
  QString reason;
  const bool was_showing_run = showing_run_ || run_->running() || run_->frame_count() > 0;
  if (doc_->open(path, &reason)) {  // false leaves the document untouched
    if (was_showing_run) end_and_clear_run();
    show_document_mould(true);
    statusBar()->showMessage(tr("Opened %1").arg(path));
    return true;
  }
  reason = tr("Could not open %1: %2").arg(path, reason);
  statusBar()->showMessage(reason);
  if (error != nullptr) *error = reason;
  return false;
}

void MainWindow::new_project() {
  if (!ask_to_leave_project(tr("Start a new project"))) return;
  end_and_clear_run();
  doc_->reset(gui::default_project());
  show_document_mould(true);
  statusBar()->showMessage(tr("New untitled project (the paper's Test 2 sail)."), 5000);
}

void MainWindow::show_open_error(const QString& path, const QString& error) {
  auto* box = new QMessageBox(QMessageBox::Critical, tr("Open project"), error, QMessageBox::Ok, this);
  box->setObjectName(QStringLiteral("dialog.open_error"));
  box->setInformativeText(tr("The file %1 was not opened; the window keeps what it showed.").arg(path));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // window-modal, not exec(): callers (and the start-up) go on
}

bool MainWindow::open_from_command_line(const QString& path) {
  QString error;
  if (open_project(path, &error)) return true;
  std::fprintf(stderr, "telltale: %s\n", error.toLocal8Bit().constData());
  show_open_error(path, error);
  setWindowTitle(tr("%1 not opened - Telltale").arg(QFileInfo(path).fileName()));
  return false;
}

void MainWindow::offer_startup_recovery() {
  if (doc_->file_path().isEmpty() && doc_->recover_untitled()) show_document_mould(true);
}

void MainWindow::on_save() {
  if (doc_->file_path().isEmpty()) {
    on_save_as();
    return;
  }
  QString error;
  if (!doc_->save(&error))
    QMessageBox::warning(this, tr("Save project"), error);
  else
    statusBar()->showMessage(tr("Saved %1").arg(doc_->file_path()), 3000);
}

void MainWindow::on_save_as() {
  const QString start = doc_->file_path().isEmpty() ? QStringLiteral("project.json") : doc_->file_path();
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save project as"), start, tr("Telltale projects (*.json)"));
  if (path.isEmpty()) return;
  QString error;
  if (!doc_->save_as(path, &error))
    QMessageBox::warning(this, tr("Save project"), error);
  else
    statusBar()->showMessage(tr("Saved %1").arg(doc_->file_path()), 3000);
}

void MainWindow::on_open() {
  if (!ask_to_leave_project(tr("Open another project"))) return;
  const QString path = QFileDialog::getOpenFileName(this, tr("Open project"), QString(),
                                                    tr("Telltale projects (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  QString error;
  if (!open_project(path, &error)) show_open_error(path, error);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!ask_to_save_changes(tr("close"))) {
    event->ignore();
    return;
  }
  if (run_->running()) run_->cancel();  // the controller's destructor waits for the worker
  event->accept();
}

}  // namespace telltale::app
