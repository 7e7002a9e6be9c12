// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: the 3-D view's overlay layers (View menu toggles, the section height) and
// drawing a run frame's overlays (viz/overlays.h).
#include <QAction>
#include <QActionGroup>
#include <QMenu>
#include <QStatusBar>
#include <functional>

#include "app/gui/main_window.h"
#include "app/gui/run/run_controller.h"
#include "viz/overlays.h"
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

void MainWindow::show_overlays(const RunFrame& frame) {
  try {
    overlays_->set_content(frame.overlays);
  } catch (const std::exception& e) {  // inconsistent overlays: the sails stay drawn
    statusBar()->showMessage(tr("Cannot draw the overlays: %1").arg(QString::fromStdString(e.what())));
  }
}

}  // namespace telltale::app
