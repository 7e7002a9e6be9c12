// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QTimer>
#include <algorithm>

#include "app/gui/default_scene.h"
#include "app/gui/document/document.h"
#include "app/gui/run/run_controller.h"
#include "telltale/version.h"
#include "viz/overlays.h"
#include "viz/overlays_from_snapshot.h"
#include "viz/scene.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(QStringLiteral("Telltale"));
  setObjectName(QStringLiteral("telltale.main"));
  view_ = new viz::VtkViewWidget(this);
  setCentralWidget(view_);
  scene_ = std::make_unique<viz::Scene>(view_->renderer());
  overlays_ = std::make_unique<viz::Overlays>(view_->renderer());
  // The default view keeps the sails clear of the legend (upper left), not behind it, and
  // the arrows and the mould ghost in the picture.
  scene_->set_overlay_extent([this] { return overlays_->extent(); });
  doc_ = new gui::Document(this);
  panels_ = gui::install_panels(this, doc_);  // the docks, and Edit in the menu bar
  run_ = new RunController(this);
  build_run_dock();
  build_menus();
  // A child of the 3-D view, drawn over the picture: a native window of its own, or the view's
  // native GL window would cover it (viz/vtk_view_widget.h); its ancestors stay plain widgets.
  stale_banner_ = new QLabel(view_);
  stale_banner_->setAttribute(Qt::WA_DontCreateNativeAncestors);
  stale_banner_->setAttribute(Qt::WA_NativeWindow);
  stale_banner_->setObjectName(QStringLiteral("banner.stale"));
  stale_banner_->setStyleSheet(
      QStringLiteral("QLabel { background: rgba(255, 214, 102, 230); color: black; padding: 4px 8px; "
                     "border-radius: 3px; }"));
  stale_banner_->move(8, 8);
  stale_banner_->hide();
  view_->installEventFilter(this);
  show_document_mould(true);
  // The shader warm-up once the view's first frame is shown (app/gui/warm_up.h), queued so
  // that it runs after the swap, not inside the paint.
  connect(view_, &viz::VtkViewWidget::frame_swapped, this, [this] {
    if (!shaders_warmed_) QTimer::singleShot(0, this, &MainWindow::warm_shaders);
  });
  // Edits, undo and redo redraw the mould; a run's result, while one is shown, stays with
  // a "stale" banner when the project no longer is the one it was computed for.
  connect(doc_, &gui::Document::project_changed, this, [this] {
    if (!showing_run_ && !run_->running()) show_document_mould(false);
    update_stale_banner();
  });
  connect(doc_, &gui::Document::file_path_changed, this,
          [this] { setWindowTitle(doc_->display_name() + " - Telltale"); });
  connect(doc_, &gui::Document::dirty_changed, this,
          [this] { setWindowTitle(doc_->display_name() + " - Telltale"); });
  setWindowTitle(doc_->display_name() + " - Telltale");
  // The loader's warnings (unknown keys, migrations, recovery): a non-modal box and the
  // status bar, so that a key the file format dropped is never dropped silently.
  connect(doc_, &gui::Document::load_warnings, this, [this](const QStringList& warnings) {
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Opened with warnings"), warnings.join('\n'),
                                QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("load.warnings"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
    QTimer::singleShot(0, this, [this, n = warnings.size(), first = warnings.front()] {
      statusBar()->showMessage(tr("Opened with %1 warning(s): %2").arg(n).arg(first));
    });  // after open_project's own "Opened" message
  });
  statusBar()->showMessage(
      tr("Paper Test 2 mould (validation A3): 30 x 10 aero panels, coloured by camber depth."));
  resize(1280, 860);
}

void MainWindow::show_document_mould(bool reset_view) {
  try {
    // A run's overlays do not belong to the edited mould; the mast line and the apparent
    // wind at the masthead do, before any run (viz::overlays_for_moulds).
    const coupling::Case& c = doc_->project().analysis;
    viz::SceneContent content = mould_scene(c);
    std::vector<StructuredGrid> moulds;
    for (const viz::SurfaceLayer& s : content.sails) moulds.push_back(s.grid);
    overlays_->set_content(mould_overlays(c, moulds));
    show_content(content, reset_view);
    showing_run_ = false;
  } catch (const std::exception& e) {
    statusBar()->showMessage(tr("Cannot draw the mould: %1").arg(QString::fromStdString(e.what())));
  }
}

MainWindow::~MainWindow() = default;

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (watched == view_ && event->type() == QEvent::Resize && stale_banner_ != nullptr &&
      stale_banner_->isVisible())
    update_stale_banner();
  return QMainWindow::eventFilter(watched, event);
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (docks_sized_) return;
  docks_sized_ = true;
  // From the default width on, the right-hand docks 460 px wide (the Trim editor's sliders
  // and spin boxes); a smaller window keeps Qt's widths, or the 3-D view would be left too
  // narrow for its legend.
  if (width() >= 1200) resizeDocks({panels_.properties_dock}, {460}, Qt::Horizontal);
  QTimer::singleShot(0, this, &MainWindow::share_right_docks);  // once the docks have their heights
}

// The right-hand docks' heights: Properties about 45 % of the column (a trim's seven fields
// whole, a sail's first six), the editor of the same item the rest but at least 250 px.
// Left to itself the layout gave Properties one or two rows; sized in the constructor, before
// the window had its size, the request was lost.
void MainWindow::share_right_docks() {
  const int column = panels_.properties_dock->height() + panels_.editors_dock->height();
  if (column <= 0) return;
  const int editors = std::max(250, column - std::max(300, (45 * column) / 100));
  resizeDocks({panels_.properties_dock, panels_.editors_dock}, {column - editors, editors}, Qt::Vertical);
}

void MainWindow::build_menus() {
  // install_panels appended Edit; File goes before it: File, Edit, View, Run, Help.
  auto* file = new QMenu(tr("&File"), this);
  menuBar()->insertMenu(panels_.edit_menu->menuAction(), file);
  build_file_menu(file);  // New, Open, Open recent, Save, Save as, Export, Quit (main_window_project.cpp)

  QMenu* view = menuBar()->addMenu(tr("&View"));
  int key = Qt::Key_1;
  for (viz::ViewPreset preset : viz::kAllPresets) {
    const QString name =
        QString::fromUtf8(viz::preset_name(preset).data(), static_cast<int>(viz::preset_name(preset).size()));
    QAction* a = view->addAction(name, this, [this, preset] { apply_view(preset); });
    a->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(key++)));
  }
  QAction* fit = view->addAction(tr("&Fit to view"), this, &MainWindow::fit_view);
  fit->setObjectName(QStringLiteral("action.view.fit"));
  fit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
  build_view_menu_overlays(view);
  view->addSeparator();
  build_field_menu(view);
  build_colour_menu(view);
  for (QDockWidget* dock : {panels_.tree_dock, panels_.properties_dock, panels_.plots_dock})
    view->addAction(dock->toggleViewAction());

  build_run_menu(menuBar()->addMenu(tr("&Run")));  // the run strip's buttons (main_window_run_control.cpp)

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Telltale"), this, &MainWindow::on_about);
}

void MainWindow::show_content(const viz::SceneContent& content, bool reset_view) {
  scene_->set_content(content);
  if (reset_view) scene_->apply_view(viz::ViewPreset::kReset);
  view_->request_render();
}

void MainWindow::apply_view(viz::ViewPreset preset) {
  scene_->apply_view(preset);
  view_->request_render();
  statusBar()->showMessage(tr("View: %1").arg(QString::fromUtf8(viz::preset_name(preset).data())), 3000);
}

void MainWindow::fit_view() {
  scene_->fit_view();
  view_->request_render();
  statusBar()->showMessage(tr("View: fitted to the sails"), 3000);
}

void MainWindow::on_about() {
  QMessageBox::about(
      this, tr("About Telltale"),
      tr("<b>Telltale %1</b><p>Upwind sail performance and flying-shape prediction by the method of "
         "Maskew &amp; DeBord (2009).</p><p>Licence: GPL-3.0-or-later. Qt %2, VTK 9.</p>")
          .arg(QString::fromLatin1(telltale::kVersion), QString::fromLatin1(qVersion())));
}

}  // namespace telltale::app
