// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: the run strip and what a run shows (frames into the 3-D view and plots).
#include <time.h>
#include <QAction>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLabel>
#include <QMessageBox>
#include <QShortcut>
#include <QStatusBar>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <initializer_list>
#include <utility>

#include "app/gui/document/document.h"
#include "app/gui/document/edit_command.h"
#include "app/gui/main_window.h"
#include "app/gui/plots/plots_panel.h"
#include "app/gui/plots/results_panel.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_guard.h"
#include "app/gui/run/run_panel.h"
#include "coupling/runner.h"
#include "viz/overlays.h"
#include "viz/scene.h"
#include "viz/snapshot_scene.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {

namespace {

// Pacing of a run's pictures on the GUI thread (the GUI stays responsive during a run;
// TELLTALE_PROFILE_FRAMES=1 prints the costs, bench/gui_run_bench.sh the whole run's). A
// presentation (progress, 3-D render, the window's repaint) costs about 20-40 ms of CPU on
// llvmpipe: the GUI thread's render and as much again in llvmpipe's rasteriser threads (the
// 3-D view is a native window: no composition of the whole window any more). Its period is
// paced by that CPU time, not by the wall time, which grows with whatever else loads the
// machine: 0.25 s (4 a second, so that a run shows at least 3 a second once its first frame is
// up, while its steps come faster than that) while a presentation costs under 62.5 ms of
// CPU, longer when it costs more, at most 1 s (the newest frame wins). The Cp plot redraws at
// most every 0.4 s and the force history every 0.5 s; the end of a run presents the last of
// each.
constexpr qint64 kMinPeriod_ms = 250;
constexpr qint64 kMaxPeriod_ms = 1000;
constexpr qint64 kPlotPeriod_ms = 400;
constexpr qint64 kHistoryPlotPeriod_ms = 500;

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

bool due(const QElapsedTimer& clock, qint64 period_ms) {
  return !clock.isValid() || clock.elapsed() >= period_ms;
}

}  // namespace

void MainWindow::build_run_dock() {
  run_panel_ = new RunPanel;
  auto* dock = new QDockWidget(tr("Run"), this);
  dock->setObjectName(QStringLiteral("dock.run"));
  dock->setWidget(run_panel_);
  addDockWidget(Qt::BottomDockWidgetArea, dock);
  // Esc cancels a run only from the 3-D view or the run dock, and asks first: an Esc in a
  // field of the editors (leaving a spin box) must never end a run.
  for (QWidget* w : std::initializer_list<QWidget*>{view_, dock}) {
    auto* esc = new QShortcut(QKeySequence(Qt::Key_Escape), w);
    esc->setContext(Qt::WidgetWithChildrenShortcut);
    esc->setObjectName(QStringLiteral("shortcut.cancel_run"));
    connect(esc, &QShortcut::activated, this, &MainWindow::ask_and_cancel_run);
  }
  // Before a run the strip gives the project's step budget, kept up to date with its edits.
  auto planned = [this] { run_panel_->set_planned_steps(coupling::step_budget(doc_->project().analysis)); };
  connect(doc_, &gui::Document::project_changed, run_panel_, planned);
  planned();
  connect(run_panel_, &RunPanel::run_requested, this, &MainWindow::start_run);
  connect(run_panel_, &RunPanel::cancel_requested, this, &MainWindow::cancel_run);
  connect(run_panel_, &RunPanel::frame_selected, this, &MainWindow::show_frame);
  connect(run_, &RunController::frame_ready, this, &MainWindow::on_frame_ready);
  draw_timer_ = new QTimer(this);
  draw_timer_->setSingleShot(true);
  connect(draw_timer_, &QTimer::timeout, this, &MainWindow::draw_pending_frame);
  connect(run_, &RunController::finished, this, [this](coupling::Termination t, const QString& message) {
    draw_pending_frame();  // the last step, and the plots of the frame shown
    if (panels_.plots != nullptr) panels_.plots->sync_all();  // the tabs not shown during the run
    if (unplotted_ && panels_.plots != nullptr)
      panels_.plots->set_snapshot(std::exchange(unplotted_, nullptr));
    run_panel_->set_running(false, run_->max_steps());
    run_termination_ = t;
    if (shown_frame_ && panels_.plots != nullptr)
      panels_.plots->results()->set_status(frame_note(*shown_frame_));
    const QString text =
        tr("Run ended (%1): %2").arg(QString::fromStdString(coupling::to_string(t)), message);
    run_panel_->set_message(text);
    statusBar()->showMessage(text);
    if (panels_.plots != nullptr) panels_.plots->set_history(run_->records());
  });
  connect_run_control();  // pause / continue, apply trim & continue (main_window_run_control.cpp)
}

bool MainWindow::start_run() {
  QString error = run_->running() ? QString() : memory_refusal(doc_->project().analysis);
  if (!error.isEmpty()) {  // before anything is allocated (app/gui/run/run_guard.h)
    run_panel_->set_message(error);
    statusBar()->showMessage(tr("Cannot run: %1").arg(error));
    show_refusal(this, QStringLiteral("dialog.memory"), tr("Run refused: not enough memory"), error,
                 tr("Nothing was started. Use at most the grid named above (Mould: aero panels), or set %1 "
                    "to the memory the run may use [GB].")
                     .arg(QLatin1String(kMemoryBudgetVariable)));
    return false;
  }
  if (!run_->start(doc_->project().analysis, &error)) {
    run_panel_->set_message(error);
    statusBar()->showMessage(tr("Cannot run: %1").arg(error));
    return false;
  }
  run_project_ = doc_->project();  // what the result is of (the stale banner compares with it)
  run_termination_.reset();
  update_stale_banner();
  colour_range_.reset();
  history_plot_clock_.invalidate();
  draw_timer_->stop();
  pending_frame_.reset();
  unplotted_.reset();
  arrived_frame_.reset();
  scene_clock_.invalidate();
  plot_clock_.invalidate();
  draw_period_ms_ = kMinPeriod_ms;
  earlier_render_cpu_ms_ = 0.0;
  if (panels_.plots != nullptr) panels_.plots->clear();
  run_panel_->set_running(true, run_->max_steps());
  statusBar()->showMessage(tr("Running %1…").arg(doc_->display_name()));
  return true;
}

bool MainWindow::result_is_stale() const {
  return showing_run_ && run_project_.has_value() && !gui::same_project(*run_project_, doc_->project());
}

void MainWindow::update_stale_banner() {
  if (stale_banner_ == nullptr) return;
  if (!result_is_stale()) {
    stale_banner_->hide();
    set_view_top_inset(0.0);
    return;
  }
  stale_banner_->setText(
      tr("Stale: the project was edited after this result was computed. Run again "
         "(F5), or Apply trim & continue (F7), to update it."));
  stale_banner_->setWordWrap(true);
  stale_banner_->setFixedWidth(std::max(200, view_->width() - 16));  // never wider than the view
  stale_banner_->adjustSize();
  stale_banner_->show();
  stale_banner_->raise();
  // The legend, the field's definition and the colour bar start under the banner (and an
  // untouched camera keeps the sails clear of it): 4 px under its lower edge, in the
  // renderer's device pixels.
  set_view_top_inset((stale_banner_->geometry().bottom() + 1 + 4) * view_->devicePixelRatioF());
}

void MainWindow::set_view_top_inset(double px) {
  if (scene_->top_inset_px() == px) return;
  scene_->set_top_inset_px(px);
  overlays_->set_top_inset_px(px);
  view_->request_render();
}

void MainWindow::ask_and_cancel_run() {
  if (!run_->running()) return;
  QMessageBox box(QMessageBox::Question, tr("Cancel the run?"),
                  tr("Cancel the run of %1 at the end of the current step?").arg(doc_->display_name()),
                  QMessageBox::Yes | QMessageBox::No, this);
  box.setObjectName(QStringLiteral("dialog.cancel_run"));
  box.setDefaultButton(QMessageBox::No);
  if (box.exec() == QMessageBox::Yes) cancel_run();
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

}  // namespace

void MainWindow::on_frame_ready(const std::shared_ptr<const RunFrame>& frame) {
  colour_range_.observe(frame->scene);  // every frame, drawn or not
  arrived_frame_ = frame;
  if (run_panel_->follow_latest()) pending_frame_ = frame;
  // One presentation per period: a frame arriving sooner waits for the timer (and may be replaced).
  if (!draw_timer_->isActive()) {
    const qint64 since = scene_clock_.isValid() ? scene_clock_.elapsed() : draw_period_ms_;
    draw_timer_->start(static_cast<int>(std::max<qint64>(0, draw_period_ms_ - since)));
  }
}

// Everything a run shows, in one event-loop turn so that the window (composited with the
// GL view) is flushed once: progress, force history (if due), 3-D view, Cp plot (if due).
void MainWindow::draw_pending_frame() {
  static const bool profile = qEnvironmentVariableIsSet("TELLTALE_PROFILE_FRAMES");
  draw_timer_->stop();
  QElapsedTimer t;
  t.start();  // the next presentation is due a period after this one's start (below)
  const double cpu0_ms = thread_cpu_ms();
  bool history = false;
  if (auto frame = std::exchange(arrived_frame_, nullptr)) {
    const auto& record = frame->snapshot->record;
    run_panel_->set_progress(record.step, QString::fromStdString(coupling::to_string(record.phase)),
                             run_->frame_count(), forces_text(record));
    history = panels_.plots != nullptr && due(history_plot_clock_, kHistoryPlotPeriod_ms);
    if (history) {
      panels_.plots->follow_history(run_->records());
      history_plot_clock_.restart();
    }
  }
  const double progress_ms = t.nsecsElapsed() * 1e-6;
  if (auto frame = std::exchange(pending_frame_, nullptr)) {
    shown_frame_ = frame;
    draw_frame(*frame, false);
  }
  // The period runs from this presentation's start, so that its own wall time (and the paint's,
  // which follows at once) is inside the period rather than added to it: restarting the clock
  // here, after the draw, gave 1.3-2.5 presentations a second at a 0.3 s period on a loaded
  // machine (bench/gui_run_bench.sh).
  scene_clock_ = t;
  // The presentation's CPU: this handler, and the render on the GUI thread and about as much
  // in llvmpipe's threads; four times it, 0.25-1 s. The render is the smaller of the last two:
  // a run's first frames compile the shaders of their new actors (270-680 ms of CPU once, seen
  // under load), which would hold the next presentation back by the whole second for nothing.
  const double render_cpu_ms = std::min(view_->last_render_cpu_ms(), earlier_render_cpu_ms_);
  earlier_render_cpu_ms_ = view_->last_render_cpu_ms();
  const double cost_ms = (thread_cpu_ms() - cpu0_ms) + 2.0 * render_cpu_ms;
  draw_period_ms_ = std::clamp<qint64>(static_cast<qint64>(4.0 * cost_ms), kMinPeriod_ms, kMaxPeriod_ms);
  if (profile) {
    std::fprintf(stderr,
                 "present: progress%s %.1f ms, total %.1f ms, last VTK render %.1f ms (%.1f ms CPU), next in "
                 "%lld ms\n",
                 history ? "+history plot" : "", progress_ms, t.nsecsElapsed() * 1e-6,
                 view_->last_render_ms(), view_->last_render_cpu_ms(),
                 static_cast<long long>(draw_period_ms_));
  }
}

void MainWindow::show_frame(int index) {
  draw_timer_->stop();
  pending_frame_.reset();
  if (auto frame = run_->frame(index)) {
    shown_frame_ = frame;
    draw_frame(*frame);
  }
}

void MainWindow::redraw_shown_frame() {
  if (showing_run_ && shown_frame_) draw_frame(*shown_frame_, false);
}

void MainWindow::draw_frame(const RunFrame& frame, bool force_plots) {
  static const bool profile = qEnvironmentVariableIsSet("TELLTALE_PROFILE_FRAMES");
  QElapsedTimer t;
  t.start();
  // The worker drew ΔCp with the near wake; another field (View > Colour sails by) or the
  // whole wake (View > Whole wake) is rebuilt from the step.
  const viz::SailField field = sail_field();
  const bool whole_wake = whole_wake_action_ != nullptr && whole_wake_action_->isChecked();
  viz::SceneContent scene = frame.scene;
  if (field != viz::SailField::kDeltaCp || whole_wake) {
    viz::SnapshotStyle style;
    style.field = field;
    style.wake_extent = whole_wake ? viz::WakeExtent::kWhole : viz::WakeExtent::kNear;
    scene = viz::scene_from_snapshot(*frame.snapshot, style);
  }
  if (field != viz::SailField::kDeltaCp && colour_range_.settings().mode == viz::RangeMode::kGrowing) {
    // The whole-run range is grown from ΔCp; another field takes this step's own range.
    viz::RunColourRange own;
    viz::RangeSettings s = colour_range_.settings();
    s.mode = viz::RangeMode::kClipped;
    s.low_pct = 0.0;
    s.high_pct = 100.0;
    own.set_settings(s);
    own.apply(scene);
  } else {
    // The fixed symmetric range is ΔCp's; another field takes its step's clipped range.
    colour_range_.apply(scene, field == viz::SailField::kDeltaCp);
  }
  if (wakes_action_ != nullptr && !wakes_action_->isChecked())
    scene.wakes.clear();  // View > Wake sheets (main_window_view.cpp)
  const bool first = !showing_run_;
  show_content(scene, false);
  show_overlays(frame);
  showing_run_ = true;
  if (first) update_stale_banner();
  scene_clock_.restart();
  if (first) scene_->apply_view(viz::ViewPreset::kReset);  // the wakes extend the picture
  const double scene_ms = t.nsecsElapsed() * 1e-6;
  if (panels_.plots != nullptr) {
    if (force_plots) {  // the slider, a colour or view change: every tab at once
      panels_.plots->results()->set_status(frame_note(frame));
      panels_.plots->set_snapshot(frame.snapshot);
      plot_clock_.restart();
      unplotted_.reset();
    } else if (due(plot_clock_, kPlotPeriod_ms)) {  // a run's presentation: the tab shown
      panels_.plots->follow_snapshot(frame.snapshot, frame_note(frame));
      plot_clock_.restart();
      unplotted_.reset();
    } else {
      unplotted_ = frame.snapshot;
    }
  }
  if (profile) {
    std::fprintf(stderr, "draw step %d: scene %.1f ms, Cp plot + stripes %.1f ms\n",
                 frame.snapshot->record.step, scene_ms, t.nsecsElapsed() * 1e-6 - scene_ms);
  }
}

}  // namespace telltale::app
