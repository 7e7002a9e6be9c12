// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: the run strip and what a run shows (frames into the 3-D view and plots).
#include <QDockWidget>
#include <QElapsedTimer>
#include <cstdio>
#include <QMessageBox>
#include <QStatusBar>
#include <algorithm>

#include "app/gui/document/document.h"
#include "app/gui/main_window.h"
#include "app/gui/plots/plots_panel.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_panel.h"
#include "viz/scene.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {

void MainWindow::build_run_dock() {
  run_panel_ = new RunPanel;
  auto* dock = new QDockWidget(tr("Run"), this);
  dock->setObjectName(QStringLiteral("dock.run"));
  dock->setWidget(run_panel_);
  addDockWidget(Qt::BottomDockWidgetArea, dock);
  connect(run_panel_, &RunPanel::run_requested, this, &MainWindow::start_run);
  connect(run_panel_, &RunPanel::cancel_requested, this, &MainWindow::cancel_run);
  connect(run_panel_, &RunPanel::frame_selected, this, &MainWindow::show_frame);
  connect(run_, &RunController::frame_ready, this, &MainWindow::on_frame_ready);
  connect(run_, &RunController::finished, this, [this](coupling::Termination t, const QString& message) {
    run_panel_->set_running(false, run_->max_steps());
    const QString text = tr("Run ended (%1): %2").arg(QString::fromStdString(coupling::to_string(t)), message);
    run_panel_->set_message(text);
    statusBar()->showMessage(text);
    if (panels_.plots != nullptr) panels_.plots->set_history(run_->records());
  });
}

bool MainWindow::start_run() {
  QString error;
  if (!run_->start(doc_->project().analysis, &error)) {
    run_panel_->set_message(error);
    statusBar()->showMessage(tr("Cannot run: %1").arg(error));
    return false;
  }
  run_range_.reset();
  history_plot_clock_.invalidate();
  if (panels_.plots != nullptr) panels_.plots->clear();
  run_panel_->set_running(true, run_->max_steps());
  statusBar()->showMessage(tr("Running %1…").arg(doc_->display_name()));
  return true;
}

void MainWindow::cancel_run() {
  if (!run_->running()) return;
  run_->cancel();
  statusBar()->showMessage(tr("Cancelling at the end of the current step…"));
}

namespace {

QString forces_text(const coupling::StepRecord& r) {
  return QObject::tr("thrust %1 N, side force %2 N, heeling moment %3 N m")
      .arg(r.total.thrust_N, 0, 'f', 1)
      .arg(r.total.side_force_N, 0, 'f', 1)
      .arg(r.total.heeling_moment_Nm, 0, 'f', 0);
}

// Grows `range` to cover the sails' data (a fixed scale while the run develops).
void grow(std::optional<viz::ScalarRange>& range, const viz::SceneContent& scene) {
  const auto r = viz::data_range(scene.sails);
  if (!r) return;
  if (!range) range = r;
  range->min = std::min(range->min, r->min);
  range->max = std::max(range->max, r->max);
}

}  // namespace

void MainWindow::on_frame_ready(const std::shared_ptr<const RunFrame>& frame) {
  // TELLTALE_PROFILE_FRAMES=1 prints where the GUI thread spends a frame (responsiveness work).
  static const bool profile = qEnvironmentVariableIsSet("TELLTALE_PROFILE_FRAMES");
  QElapsedTimer t;
  t.start();
  const auto& record = frame->snapshot->record;
  grow(run_range_, frame->scene);
  run_panel_->set_progress(record.step, QString::fromStdString(coupling::to_string(record.phase)), run_->frame_count(),
                           forces_text(record));
  // The chart costs 25-75 ms a redraw on this machine (TELLTALE_PROFILE_FRAMES): throttle
  // it so the event loop stays free; the finished() handler draws the complete history.
  constexpr qint64 kHistoryPlotPeriod_ms = 500;
  if (panels_.plots != nullptr &&
      (!history_plot_clock_.isValid() || history_plot_clock_.elapsed() >= kHistoryPlotPeriod_ms)) {
    panels_.plots->set_history(run_->records());
    history_plot_clock_.restart();
  }
  const double plots_ms = t.nsecsElapsed() * 1e-6;
  if (run_panel_->follow_latest()) draw_frame(*frame);
  if (profile) {
    std::fprintf(stderr, "frame %d: progress+history plot %.1f ms, scene+Cp plot %.1f ms\n", record.step, plots_ms,
                 t.nsecsElapsed() * 1e-6 - plots_ms);
  }
}

void MainWindow::show_frame(int index) {
  if (auto frame = run_->frame(index)) draw_frame(*frame);
}

void MainWindow::draw_frame(const RunFrame& frame) {
  viz::SceneContent scene = frame.scene;
  if (run_range_) scene.sail_range = run_range_;
  const bool first = !showing_run_;
  show_content(scene, false);
  show_overlays(frame);
  showing_run_ = true;
  if (first) scene_->apply_view(viz::ViewPreset::kReset);  // the wakes extend the picture
  if (panels_.plots != nullptr) panels_.plots->set_snapshot(frame.snapshot);
}

}  // namespace telltale::app
