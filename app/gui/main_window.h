// SPDX-License-Identifier: GPL-3.0-or-later
// The main window: the 3-D view in the centre, the document's docks (project tree,
// properties, editors, plots: telltale_gui_panels), the run strip, File / Edit / View /
// Run / Help menus and a status bar.
#pragma once
#include <QElapsedTimer>
#include <QMainWindow>
#include <memory>
#include <optional>
#include <vector>

#include "app/gui/editors/panels.h"
#include "coupling/runner.h"
#include "io/project.h"
#include "viz/colour_range.h"
#include "viz/scene_content.h"
#include "viz/view_presets.h"

class QAction;
class QActionGroup;
class QLabel;
class QMenu;
class QTimer;

namespace telltale::viz {
enum class SailField;  // viz/snapshot_scene.h
class VtkViewWidget;
class Scene;
class Overlays;
}  // namespace telltale::viz

namespace telltale::gui {
class Document;
}

namespace telltale::app {

class FlowSliceControls;
class RunController;
class RunPanel;
class SeriesExport;
struct RunFrame;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  viz::VtkViewWidget* view() const { return view_; }
  viz::Scene& scene() const { return *scene_; }
  viz::Overlays& overlays() const { return *overlays_; }  ///< streamlines, ghost, cords, forces, section
  const gui::Panels& panels() const { return panels_; }   ///< the docks, their widgets and the Edit menu
  gui::Document* document() const { return doc_; }
  RunController* run_controller() const { return run_; }
  RunPanel* run_panel() const { return run_panel_; }
  FlowSliceControls* flow_slice_controls() const { return flow_slice_; }
  /// The shader warm-up (app/gui/warm_up.h) ran: the view's first frame was shown and the
  /// run's kinds of content were drawn once, unshown.
  bool shaders_warmed() const { return shaders_warmed_; }

  /// Opens a project file (main_window_project.cpp) without asking: a run going on is
  /// ended and the old run's frames, slider and plots are cleared. Returns false (and
  /// leaves the current document and run as they are) with "Could not open <file>: <the
  /// loader's reason>" in the status bar and in `error` when it cannot.
  bool open_project(const QString& path, QString* error = nullptr);
  /// The project named on the command line: on failure a dialog ("dialog.open_error") and
  /// the same message on stderr; the window title says the file was not opened.
  bool open_from_command_line(const QString& path);
  /// At start-up without a file: offers the untitled project's autosave left by a crash.
  void offer_startup_recovery();
  /// File > New: asks about unsaved edits and a run going on, then the default project.
  void new_project();
  /// File > Import > Sailcut sail without its dialogs: the sail of `path` (a .saildef) added
  /// to the project as one undoable edit (renamed "name 2", ... if its name is taken), or,
  /// when !add_to_project, a new untitled project of it (asking first about unsaved edits
  /// and a run). False with `error` set when the file is refused (field, value, limit).
  bool import_sailcut(const QString& path, bool add_to_project, QString* error = nullptr);
  /// The banner over the 3-D view that says the shown result is not the edited project's.
  bool result_is_stale() const;
  /// Shows new content in the 3-D view (keeps the camera unless `reset_view`).
  void show_content(const viz::SceneContent& content, bool reset_view);

 public slots:
  void apply_view(telltale::viz::ViewPreset preset);
  /// View > Fit to view (Ctrl+0): the sails fill the view from the current direction.
  void fit_view();
  /// The 3-D view as a PNG, written atomically (temporary + rename: no half-written image);
  /// false with the file and the reason in the status bar and `error` (main_window_export.cpp).
  bool export_screenshot(const QString& png_path, QString* error = nullptr);
  /// Runs the document's case in the background; false (message shown) if it cannot start.
  bool start_run();
  void cancel_run();
  /// Pause / continue: the worker waits at the end of the current step (main_window_run_control.cpp).
  void pause_run();
  void continue_run();
  /// "Apply trim & continue": the document's trims, attitude and wind on the current state.
  bool apply_trim_and_continue();
  /// Flying shape of the shown frame; the format from the suffix (.obj .stl .vtp .step/.stp
  /// .iges/.igs). False with the file and the reason in `error` (main_window_export.cpp).
  bool export_flying_shape(const QString& path, QString* error = nullptr);
  /// ParaView series of every kept frame: `pvd_path` plus one .vtp per step and part beside it.
  /// Written on the calling thread (the menu uses start_series_export).
  bool export_series(const QString& pvd_path, QString* error = nullptr);
  /// The same series written in the background with a progress dialog (Cancel) and the
  /// status bar; an error opens a message box. False (nothing started) with the reason in
  /// `error` when another export is going on, no step is kept or the folder is not writable.
  bool start_series_export(const QString& pvd_path, QString* error = nullptr);
  SeriesExport* series_export() const { return series_export_; }
  /// View > Colour scale > ΔCp limit: the symmetric ΔCp scale runs from -limit to +limit
  /// (0.1 .. 100), chosen and redrawn; kept in the app settings for every project
  /// (main_window_colour.cpp says why). False, with the limit in the status bar, outside it.
  bool set_delta_cp_limit(double limit);
  double delta_cp_limit() const;
  /// Shows kept step `index` (time slider).
  void show_frame(int index);

 private:
  bool docks_sized_ = false;
  bool shaders_warmed_ = false;
  void warm_shaders();  ///< main_window_view.cpp

 protected:
  /// Unsaved edits: asks Save / Discard / Cancel (main_window.cpp); a run is cancelled first.
  void closeEvent(QCloseEvent* event) override;
  /// The first show sizes the right-hand docks for the window's size then.
  void showEvent(QShowEvent* event) override;
  /// The 3-D view's resize lays the stale banner out again for the new width.
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void build_menus();
  void build_file_menu(QMenu* file);    ///< main_window_project.cpp
  void build_import_menu(QMenu* file);  ///< File > Import (main_window_import.cpp)
  void fill_recent_menu();
  /// Unsaved edits: Save / Discard / Cancel; true to go on with `action` ("close", ...).
  bool ask_to_save_changes(const QString& action);
  /// A run going on (ends it? OK / Cancel), then ask_to_save_changes.
  bool ask_to_leave_project(const QString& action);
  void end_and_clear_run();
  void show_open_error(const QString& path, const QString& error);
  void update_stale_banner();          ///< main_window_run.cpp
  void set_view_top_inset(double px);  ///< the band the banner holds, for the scene and overlays
  /// Esc in the 3-D view or the run dock: asks, then cancels (main_window_run_control.cpp).
  void ask_and_cancel_run();
  void build_view_menu_overlays(QMenu* view);  ///< main_window_view.cpp
  void build_field_menu(QMenu* view);          ///< main_window_colour.cpp: View > Colour sails by
  viz::SailField sail_field() const;           ///< the field chosen there (ΔCp by default)
  void build_flow_slice_dock(QMenu* view);     ///< View > Off-body slice plane (main_window_view.cpp)
  void show_overlays(const RunFrame& frame);   ///< main_window_view.cpp
  void build_run_dock();
  void connect_run_control();
  void build_export_menu(QMenu* file);
  std::vector<std::shared_ptr<const RunFrame>> kept_frames() const;  ///< main_window_export.cpp
  /// "step 42, converged", "step 12, not converged (the run is going on)", ... for exports.
  QString frame_note(const RunFrame& frame) const;
  /// Run / Pause-Continue / Cancel / Apply trim & continue, in step with the run strip.
  void build_run_menu(QMenu* run);
  void on_open();
  void on_save();
  void on_save_as();
  void on_about();
  void share_right_docks();
  void show_document_mould(bool reset_view);
  void on_frame_ready(const std::shared_ptr<const RunFrame>& frame);
  /// Draws a frame now; the plots only if `force_plots` or 0.4 s passed since they last redrew.
  void draw_frame(const RunFrame& frame, bool force_plots = true);
  void draw_pending_frame();  ///< the newest frame not drawn yet (draws are paced, main_window_run.cpp)
  void build_colour_menu(QMenu* view);  ///< View > Colour scale (main_window_colour.cpp)
  void redraw_shown_frame();

  viz::VtkViewWidget* view_ = nullptr;
  std::unique_ptr<viz::Scene> scene_;
  std::unique_ptr<viz::Overlays> overlays_;
  FlowSliceControls* flow_slice_ = nullptr;  ///< the off-body slice plane's controls (its dock)
  gui::Document* doc_ = nullptr;
  gui::Panels panels_;
  RunController* run_ = nullptr;
  RunPanel* run_panel_ = nullptr;
  SeriesExport* series_export_ = nullptr;     ///< File > Export > ParaView series in the background
  QActionGroup* sail_field_group_ = nullptr;  ///< View > Colour sails by (main_window_colour.cpp)
  QAction* symmetric_action_ = nullptr;   ///< View > Colour scale > Fixed, symmetric (main_window_colour.cpp)
  QAction* wakes_action_ = nullptr;       ///< View > Wake sheets (main_window_view.cpp)
  QAction* whole_wake_action_ = nullptr;  ///< View > Whole wake (main_window_view.cpp)
  viz::RunColourRange colour_range_;      ///< clipped (default), growing over a run, or fixed
  bool showing_run_ = false;
  QMenu* recent_menu_ = nullptr;    ///< File > Open recent (main_window_project.cpp)
  QLabel* stale_banner_ = nullptr;  ///< over the 3-D view: the shown result is not the edited project's
  std::optional<io::Project> run_project_;  ///< the project the shown run was started (or trimmed) from
  std::optional<coupling::Termination> run_termination_;  ///< how the shown run ended (none: going on)
  QElapsedTimer history_plot_clock_;  ///< the force-history chart redraws at most every 0.5 s
  // Pacing (the GUI stays responsive during a run): at most one 3-D draw every 0.2 s and one Cp/stripe redraw
  // every 0.4 s.
  std::shared_ptr<const RunFrame> pending_frame_, shown_frame_, arrived_frame_;
  qint64 draw_period_ms_ = 200;         ///< adapts to what a draw costs (main_window_run.cpp)
  double earlier_render_cpu_ms_ = 0.0;  ///< the 3-D render before the last (main_window_run.cpp)
  std::shared_ptr<const coupling::Snapshot> unplotted_;  ///< drawn in 3-D, not yet in the plots
  QTimer* draw_timer_ = nullptr;
  QElapsedTimer scene_clock_, plot_clock_;
};

}  // namespace telltale::app
