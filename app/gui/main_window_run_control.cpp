// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: pause / continue and "apply trim & continue" (paper Figure 6, "more
// cases") on the run strip. The trim editor edits the document's trims, attitude and
// wind; the button hands them to the worker, which applies them between two steps.
#include <QAction>
#include <QMenu>
#include <QPushButton>
#include <QStatusBar>

#include "app/gui/document/document.h"
#include "app/gui/editors/property_fields.h"
#include "app/gui/main_window.h"
#include "app/gui/plots/force_history_plot.h"
#include "app/gui/plots/plots_panel.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_panel.h"

namespace telltale::app {
namespace {

QString marks_text(const std::vector<TrimMark>& marks) {
  QStringList parts;
  for (const TrimMark& m : marks)  // the slider counts frames from 1
    parts << QObject::tr("trim %1 applied after step %2 (slider %3 on)")
                 .arg(m.case_index)
                 .arg(m.after_step)
                 .arg(m.first_frame + 1);
  return parts.join(QStringLiteral("; "));
}

// A trim refused (by the validator, or by the runner: sails that touch) in the one wording of
// the GUI's refusals, and what the run does meanwhile.
QString trim_refusal_text(const io::Project& project, const QString& problems, const QString& then) {
  return QObject::tr("The trim was not applied. %1\n%2").arg(gui::refusal_message(project, problems), then);
}

}  // namespace

void MainWindow::connect_run_control() {
  connect(run_panel_, &RunPanel::pause_toggled, this, [this](bool pause) {
    if (pause)
      pause_run();
    else
      continue_run();
  });
  connect(run_panel_, &RunPanel::apply_trim_requested, this, &MainWindow::apply_trim_and_continue);
  connect(run_, &RunController::paused, this, [this](int step) {
    run_panel_->set_paused(true, step);
    statusBar()->showMessage(
        tr("Paused at step %1: the time slider replays the kept steps; Continue, Cancel or "
           "Apply trim & continue.")
            .arg(step));
  });
  connect(run_, &RunController::resumed, this, [this] {
    if (run_->running()) run_panel_->set_paused(false);
  });
  connect(run_, &RunController::trim_applied, this, [this](const TrimMark& mark, int max_steps) {
    run_termination_.reset();
    if (run_project_) {  // the shown result now follows the trims, attitude and wind applied
      const coupling::Case& applied = run_->applied_case();
      run_project_->analysis.trims = applied.trims;
      run_project_->analysis.attitude = applied.attitude;
      run_project_->analysis.wind = applied.wind;
    }
    update_stale_banner();
    run_panel_->set_continued(max_steps);
    run_panel_->set_trim_marks(marks_text(run_->trim_marks()));
    if (panels_.plots != nullptr) {  // a dashed line in the force history where the trim was applied
      std::vector<int> steps;
      for (const TrimMark& m : run_->trim_marks()) steps.push_back(m.after_step);
      panels_.plots->force_history()->set_trim_steps(steps);
    }
    statusBar()->showMessage(tr("Trim %1 applied after step %2; continuing up to step %3.")
                                 .arg(mark.case_index)
                                 .arg(mark.after_step)
                                 .arg(max_steps));
  });
  // The runner refused the trim (sails that touch, say) and is as it was; the worker waits,
  // paused, at its last step. The shown result and its stale banner stay as they were.
  connect(run_, &RunController::trim_refused, this, [this](const QString& problems) {
    const QString text = trim_refusal_text(
        doc_->project(), problems,
        tr("The run waits with its last trim: Continue runs it on, or apply another trim."));
    run_panel_->set_notice(text);  // a late-drawn step's force line does not hide it
    statusBar()->showMessage(text);
  });
  connect(run_, &RunController::finished, this,
          [this] { run_panel_->set_can_continue(run_->can_continue()); });
  // Another project: the kept runner belongs to the old one and cannot be continued.
  connect(doc_, &gui::Document::file_path_changed, this, [this] {
    if (run_->running()) return;
    run_->release_runner();
    run_panel_->set_can_continue(false);
  });
}

void MainWindow::build_run_menu(QMenu* menu) {
  // Each action clicks its run-strip button, so the menu does exactly what the strip does,
  // and copies the button's enabled state and text whenever the strip changes them.
  struct Item {
    QPushButton* button;
    QKeySequence key;
    const char* name;
  };
  const Item items[] = {{run_panel_->run_button(), QKeySequence(Qt::Key_F5), "action.run"},
                        {run_panel_->pause_button(), QKeySequence(Qt::Key_F6), "action.pause"},
                        // Esc: only from the 3-D view and the run dock, and asked (build_run_dock)
                        {run_panel_->cancel_button(), QKeySequence(), "action.cancel"},
                        {run_panel_->apply_trim_button(), QKeySequence(Qt::Key_F7), "action.apply_trim"}};
  for (const Item& item : items) {
    QAction* a = menu->addAction(item.button->text(), item.button, &QPushButton::click);
    a->setShortcut(item.key);
    a->setObjectName(QLatin1String(item.name));
    a->setToolTip(item.button->toolTip());
    auto sync = [a, b = item.button] {
      a->setEnabled(b->isEnabled());
      a->setText(b->text());  // "&Pause" / "C&ontinue"
    };
    sync();
    connect(run_panel_, &RunPanel::controls_changed, a, sync);
  }
  menu->insertSeparator(menu->actions().at(3));  // before "Apply trim & continue"
}

void MainWindow::pause_run() {
  if (!run_->running()) return;
  run_->pause();
  run_panel_->set_pause_pending();
  statusBar()->showMessage(tr("Pausing at the end of the current step…"));
}

void MainWindow::continue_run() {
  run_->resume();
  run_panel_->set_paused(false);
  statusBar()->showMessage(tr("Continuing…"));
}

bool MainWindow::apply_trim_and_continue() {
  const coupling::Case& a = doc_->project().analysis;
  const bool was_running = run_->running();
  QString error;
  if (!run_->apply_trim(a.trims, a.attitude, a.wind, &error)) {  // nothing changed: the run is as it was
    const QString text = run_->can_continue()
                             ? trim_refusal_text(doc_->project(), error, tr("The run is as it was."))
                             : tr("Cannot apply the trim: %1").arg(error);
    run_panel_->set_notice(text);
    statusBar()->showMessage(text);
    return false;
  }
  run_panel_->set_continued(run_->max_steps());  // the shown result follows once trim_applied says so
  statusBar()->showMessage(was_running ? tr("The trim is applied at the end of the step in progress…")
                                       : tr("Continuing the ended run with the new trim…"));
  return true;
}

}  // namespace telltale::app
