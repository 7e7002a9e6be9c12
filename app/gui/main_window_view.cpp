// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: the 3-D view's overlay layers (View menu toggles, the section height) and
// drawing a run frame's overlays (viz/overlays.h).
#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QMenu>
#include <QStatusBar>
#include <cstdio>
#include <ctime>
#include <functional>

#include "app/gui/document/document.h"
#include "app/gui/main_window.h"
#include "app/gui/run/flow_slice_controls.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/warm_up.h"
#include "viz/overlays.h"
#include "viz/overlays_from_snapshot.h"
#include "viz/scene.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {

namespace {

using Flag = bool viz::OverlayVisibility::*;

struct LayerAction {
  const char* name;
  const char* object_name;
  Flag flag;
};

}  // namespace

void MainWindow::build_view_menu_overlays(QMenu* view) {
  view->addSeparator();
  // Defaults (viz::OverlayVisibility): ghost, streamlines and forces on; cords and section off;
  // the legend compact (viz/legend_text.h).
  const LayerAction layers[] = {
      {"Surface &streamlines", "action.view.streamlines", &viz::OverlayVisibility::streamlines},
      {"&Mould ghost", "action.view.ghost", &viz::OverlayVisibility::ghost},
      {"&Force arrows and centre of effort", "action.view.forces", &viz::OverlayVisibility::forces},
      {"Cords by &tension", "action.view.cords", &viz::OverlayVisibility::cords},
      {"Section &plane", "action.view.section", &viz::OverlayVisibility::section},
      {"Apparent &wind at the masthead", "action.view.wind", &viz::OverlayVisibility::wind},
      {"Mast &line", "action.view.mast", &viz::OverlayVisibility::mast},
      {"&Off-body flow (streamlines and speed slice)", "action.view.flow", &viz::OverlayVisibility::flow},
      {"&Legend", "action.view.legend", &viz::OverlayVisibility::legend},
      {"Full legend (every line spelled out)", "action.view.full_legend",
       &viz::OverlayVisibility::full_legend},
  };
  const viz::OverlayVisibility initial = overlays_->visibility();
  for (const LayerAction& l : layers) {
    QAction* a = view->addAction(tr(l.name));
    a->setObjectName(QString::fromLatin1(l.object_name));
    a->setCheckable(true);
    a->setChecked(initial.*(l.flag));
    const Flag flag = l.flag;
    connect(a, &QAction::toggled, this, [this, flag](bool on) {
      viz::OverlayVisibility v = overlays_->visibility();
      v.*flag = on;
      overlays_->set_visibility(v);
      view_->request_render();
    });
  }
  build_flow_slice_dock(view);
  // The wake sheets belong to the scene, not the overlays: draw_frame drops them when off
  // (from above and astern they hide the ghost and the windward streamlines).
  QAction* wakes = view->addAction(tr("&Wake sheets"));
  wakes->setObjectName(QStringLiteral("action.view.wakes"));
  wakes->setCheckable(true);
  wakes->setChecked(true);
  wakes_action_ = wakes;  // read by draw_frame (main_window_run.cpp)
  connect(wakes, &QAction::toggled, this, [this] { redraw_shown_frame(); });
  // By default only the near wake is drawn (viz::WakeExtent), faded: the whole sheet of a
  // converged run reaches far downstream and covers half the view.
  QAction* whole = view->addAction(tr("Whole wake (not only the near wake)"));
  whole->setObjectName(QStringLiteral("action.view.whole_wake"));
  whole->setCheckable(true);
  whole->setChecked(false);
  whole_wake_action_ = whole;
  connect(whole, &QAction::toggled, this, [this] { redraw_shown_frame(); });
  QAction* triad = view->addAction(tr("Axis &triad"));
  triad->setObjectName(QStringLiteral("action.view.triad"));
  triad->setCheckable(true);
  triad->setChecked(scene_->triad_visible());
  connect(triad, &QAction::toggled, this, [this](bool on) {
    scene_->set_triad_visible(on);
    view_->request_render();
  });
  QMenu* height = view->addMenu(tr("Section &height"));
  auto* group = new QActionGroup(height);
  for (int percent : {10, 25, 50, 75, 90}) {
    QAction* a = height->addAction(tr("%1% of the luff").arg(percent));
    a->setObjectName(QStringLiteral("action.view.section_%1").arg(percent));
    a->setCheckable(true);
    a->setChecked(percent == 50);
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, percent] {
      overlays_->set_section_fraction(percent / 100.0);
      view_->request_render();
      statusBar()->showMessage(tr("Section plane at %1% of each sail's luff").arg(percent), 3000);
    });
  }
}

// The off-body slice plane (run/flow_slice_controls.h): a dock beside the Run dock, hidden
// until View > Off-body slice plane opens it; moving the plane redraws the shown step's
// overlays with the plane cut from its survey's volume.
void MainWindow::build_flow_slice_dock(QMenu* view) {
  auto* dock = new QDockWidget(tr("Off-body slice"), this);
  dock->setObjectName(QStringLiteral("dock.flow_slice"));
  flow_slice_ = new FlowSliceControls(dock);
  dock->setWidget(flow_slice_);
  addDockWidget(Qt::BottomDockWidgetArea, dock);
  dock->hide();
  QAction* open = dock->toggleViewAction();
  open->setText(tr("Off-body slice &plane (move it)"));
  open->setObjectName(QStringLiteral("action.view.flow_slice"));
  view->addAction(open);
  connect(flow_slice_, &FlowSliceControls::plane_changed, this, [this] {
    if (!showing_run_ || !shown_frame_) return;
    show_overlays(*shown_frame_);
    view_->request_render();
  });
}

// Once, after the view's first frame is on the screen: draw a run frame's kinds of content
// unshown (app/gui/warm_up.h) with the layers shown, then the mould again. The programs VTK
// compiles for them stay with the context, so a run's first frames compile none.
void MainWindow::warm_shaders() {
  if (shaders_warmed_ || showing_run_) return;
  // TELLTALE_NO_SHADER_WARMUP: main's behaviour, to measure what the warm-up saves
  // (tests/app/first_frame_test.cpp, bench/gui_run_bench.sh).
  static const bool off = qEnvironmentVariableIsSet("TELLTALE_NO_SHADER_WARMUP");
  if (off) return;
  static const bool profile = qEnvironmentVariableIsSet("TELLTALE_PROFILE_FRAMES");
  QElapsedTimer t;
  t.start();
  auto cpu_ms = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
  };
  const double cpu0 = cpu_ms();
  const int before = profile ? view_->shader_programs() : 0;
  const viz::OverlayVisibility shown = overlays_->visibility();
  try {
    auto [scene, over] = warm_up_content(doc_->project().analysis);
    // The layers shown now, the ones a run will draw (plus the off-body flow, drawn once a
    // survey arrives): every layer on also compiled the programs of cords and the section
    // plane, which a run does not draw unless asked, and doubled the warm-up's time.
    viz::OverlayVisibility all = shown;
    all.flow = true;
    scene_->set_content(scene);
    overlays_->set_content(over);
    overlays_->set_visibility(all);
    if (!view_->render_unshown()) return;  // no context yet: the next frame tries again
  } catch (const std::exception&) {
    // An invalid project draws no mould either; the warm-up waits for the next frame.
    overlays_->set_visibility(shown);
    show_document_mould(false);
    return;
  }
  shaders_warmed_ = true;
  overlays_->set_visibility(shown);
  show_document_mould(false);
  if (profile)
    std::fprintf(stderr, "shader warm-up: %d -> %d GL programs, %.1f ms (%.1f ms GUI-thread CPU)\n", before,
                 view_->shader_programs(), t.nsecsElapsed() * 1e-6, cpu_ms() - cpu0);
}

// The frame's overlays, with the designer's slice plane cut from its survey's volume once
// they moved it (a survey without a volume keeps its own slice).
void MainWindow::show_overlays(const RunFrame& frame) {
  const aero::FlowSurvey* survey = frame.snapshot ? frame.snapshot->flow_survey.get() : nullptr;
  if (flow_slice_ != nullptr) flow_slice_->set_survey(survey);
  const SlicePlane plane = flow_slice_ != nullptr ? flow_slice_->plane() : SlicePlane{};
  try {
    if (plane.moved && survey != nullptr && !survey->volume.empty()) {
      viz::OverlayContent content = frame.overlays;
      viz::set_flow_slice(content, *survey,
                          aero::cut_slice(survey->volume, plane.normal_axis, plane.position_m));
      overlays_->set_content(content);
    } else {
      overlays_->set_content(frame.overlays);
    }
  } catch (const std::exception& e) {  // inconsistent overlays: the sails stay drawn
    statusBar()->showMessage(tr("Cannot draw the overlays: %1").arg(QString::fromStdString(e.what())));
  }
}

}  // namespace telltale::app
