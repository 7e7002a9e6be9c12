// SPDX-License-Identifier: GPL-3.0-or-later
// The first main window: the 3-D view in the centre, File / View / Help menus, a
// status bar, and the dock layout the editors will fill.
#pragma once
#include <QMainWindow>
#include <memory>

#include "app/gui/dock_placeholders.h"
#include "viz/view_presets.h"

namespace telltale::viz {
class VtkViewWidget;
class Scene;
struct SceneContent;
}  // namespace telltale::viz

namespace telltale::app {

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  viz::VtkViewWidget* view() const { return view_; }
  viz::Scene& scene() const { return *scene_; }
  const DockLayout& docks() const { return docks_; }

  /// Opens a project file. Returns false (and leaves the current document as it is)
  /// with the reason shown in the status bar and in `error` when it cannot.
  bool open_project(const QString& path, QString* error = nullptr);
  /// Shows new content in the 3-D view (keeps the camera unless `reset_view`).
  void show_content(const viz::SceneContent& content, bool reset_view);

 public slots:
  void apply_view(telltale::viz::ViewPreset preset);
  bool export_screenshot(const QString& png_path);

 private:
  void build_menus();
  void on_open();
  void on_export_screenshot();
  void on_about();

  viz::VtkViewWidget* view_ = nullptr;
  std::unique_ptr<viz::Scene> scene_;
  DockLayout docks_;
};

}  // namespace telltale::app
