// SPDX-License-Identifier: GPL-3.0-or-later
// The main window in-process (under Xvfb): layout, first frame, presets, mouse
// rotation through the bridge widget, and a refused project file.
#include <gtest/gtest.h>

#include <QAction>
#include <QDockWidget>
#include <QFile>
#include <QMenuBar>
#include <QMessageBox>
#include <QMouseEvent>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cstdio>

#include "app/gui/document/document.h"
#include "app/gui/main_window.h"
#include "tests/app/qt_test_app.h"
#include "tests/common/qt_scratch.h"
#include "viz/image.h"
#include "viz/overlays.h"
#include "viz/scene.h"
#include "viz/vtk_view_widget.h"
#include "wind/wind.h"

namespace telltale::app {
namespace {

viz::Image to_image(const QImage& frame) {
  const QImage rgb = frame.convertToFormat(QImage::Format_RGB888);
  viz::Image img{rgb.width(), rgb.height(),
                 std::vector<std::uint8_t>(static_cast<size_t>(3 * rgb.width() * rgb.height()))};
  for (int y = 0; y < rgb.height(); ++y) {
    std::copy_n(rgb.constScanLine(y), 3 * rgb.width(),
                img.rgb.data() + static_cast<size_t>(3 * rgb.width() * y));
  }
  return img;
}

// Paints (waits for a frame after the request) and grabs the 3-D view.
viz::Image painted_view(MainWindow& w) {
  const long before = w.view()->frames_painted();
  w.view()->request_render();
  // No time limit of our own (common.md): qWaitFor's 5 s default is only a poll bound,
  // repeated until the frame arrives or the ctest timeout ends the run.
  while (!QTest::qWaitFor([&] { return w.view()->frames_painted() > before; })) {
  }
  return to_image(w.view()->grabFramebuffer());
}

class MainWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test::qt_app();
    window_ = std::make_unique<MainWindow>();
    window_->resize(1000, 700);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
  }
  void TearDown() override { window_.reset(); }
  std::unique_ptr<MainWindow> window_;
};

TEST_F(MainWindowTest, HasMenusDocksAndStatusBar) {
  QStringList menus;
  for (QAction* a : window_->menuBar()->actions()) menus << a->text().remove('&');
  EXPECT_EQ(menus, (QStringList{"File", "Edit", "View", "Run", "Help"}));
  EXPECT_EQ(window_->panels().tree_dock->windowTitle(), "Project");
  EXPECT_EQ(window_->panels().properties_dock->windowTitle(), "Properties");
  EXPECT_EQ(window_->panels().plots_dock->windowTitle(), "Plots");
  EXPECT_EQ(window_->dockWidgetArea(window_->panels().tree_dock), Qt::LeftDockWidgetArea);
  EXPECT_EQ(window_->dockWidgetArea(window_->panels().plots_dock), Qt::BottomDockWidgetArea);
  EXPECT_EQ(window_->centralWidget(), window_->view());
}

TEST_F(MainWindowTest, FirstFrameShowsTheColouredSail) {
  const viz::Image img = painted_view(*window_);
  EXPECT_TRUE(window_->view()->gl_problem().isEmpty()) << window_->view()->gl_problem().toStdString();
  EXPECT_GT(viz::luminance_stddev(img), 10.0);  // a blank view has ~0
  ASSERT_EQ(window_->scene().content().sails.size(), 1U);
  EXPECT_EQ(window_->scene().content().sails[0].grid.panel_count(), 300);  // Test 2 aero grid 30 x 10
  // Viridis' yellow end (camber depth maximum): strong red+green, weak blue.
  size_t yellow = 0;
  for (size_t k = 0; k + 2 < img.rgb.size(); k += 3)
    yellow += (img.rgb[k] > 180 && img.rgb[k + 1] > 170 && img.rgb[k + 2] < 110) ? 1 : 0;
  EXPECT_GT(yellow, 50U) << "no yellow (maximum-camber) pixels in the view";
}

TEST_F(MainWindowTest, PresetsChangeTheView) {
  window_->apply_view(viz::ViewPreset::kFromLeeward);
  const viz::Image lee = painted_view(*window_);
  window_->apply_view(viz::ViewPreset::kFromAbove);
  const viz::Image above = painted_view(*window_);
  window_->apply_view(viz::ViewPreset::kFromLeeward);
  const viz::Image lee_again = painted_view(*window_);
  // Same preset twice renders the same picture; another preset a clearly different
  // one (0.9: far below the repeat's 1.0, far above the ~0.5 of unrelated views).
  EXPECT_GT(viz::compare_images(lee, lee_again).mean_ssim, 0.99);
  EXPECT_LT(viz::compare_images(lee, above).mean_ssim, 0.9);
}

void send_mouse(QWidget* w, QEvent::Type type, QPoint pos, Qt::MouseButton button, Qt::MouseButtons buttons) {
  QMouseEvent e(type, QPointF(pos), w->mapToGlobal(QPointF(pos)), button, buttons, Qt::NoModifier);
  QCoreApplication::sendEvent(w, &e);
}

TEST_F(MainWindowTest, LeftDragRotatesTheCamera) {
  window_->apply_view(viz::ViewPreset::kReset);
  const viz::Image before = painted_view(*window_);
  QWidget* v = window_->view();
  const QPoint c = v->rect().center();
  send_mouse(v, QEvent::MouseButtonPress, c, Qt::LeftButton, Qt::LeftButton);
  for (int k = 1; k <= 10; ++k) {
    send_mouse(v, QEvent::MouseMove, c + QPoint(15 * k, 0), Qt::NoButton, Qt::LeftButton);
  }
  send_mouse(v, QEvent::MouseButtonRelease, c + QPoint(150, 0), Qt::LeftButton, Qt::NoButton);
  const viz::Image after = painted_view(*window_);
  EXPECT_LT(viz::compare_images(before, after).mean_ssim, 0.9) << "a 150 px drag did not change the view";
}

TEST_F(MainWindowTest, MissingProjectIsRefusedAndTheSceneKept) {
  const auto before = window_->scene().content().sails.at(0).grid.points_gff_m;
  QString error;
  EXPECT_FALSE(window_->open_project(QStringLiteral("/nonexistent/boat.json"), &error));
  EXPECT_TRUE(error.contains("/nonexistent/boat.json")) << error.toStdString();
  EXPECT_EQ(window_->scene().content().sails.at(0).grid.points_gff_m, before);
}

// Requirement: the loader's warnings are shown, not dropped: a version-2 file with the
// removed "aero.max_steps" and an unknown key opens with both in a non-modal box and
// the status bar.
TEST_F(MainWindowTest, OpeningAVersion2FileShowsTheLoadersWarnings) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("v2.json"));
  {
    QFile f(QString::fromUtf8(TELLTALE_SOURCE_DIR) +
            QStringLiteral("/resources/examples/test2-trapezoid.json"));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    QString text = QString::fromUtf8(f.readAll());
    text.replace(QStringLiteral("\"coupling\": {"),
                 QStringLiteral("\"aero\": {\"max_steps\": 80, \"colour\": \"red\"},\n  \"coupling\": {"));
    QFile out(path);
    ASSERT_TRUE(out.open(QIODevice::WriteOnly));
    out.write(text.toUtf8());
  }
  QString error;
  ASSERT_TRUE(window_->open_project(path, &error)) << error.toStdString();
  auto* box = window_->findChild<QMessageBox*>(QStringLiteral("load.warnings"));
  ASSERT_NE(box, nullptr);
  EXPECT_FALSE(box->isModal());
  EXPECT_TRUE(box->text().contains(QStringLiteral("aero.max_steps"))) << box->text().toStdString();
  EXPECT_TRUE(box->text().contains(QStringLiteral("aero.colour"))) << box->text().toStdString();
  // The status message is posted after open_project's own "Opened ...".
  EXPECT_TRUE(QTest::qWaitFor([&] { return window_->statusBar()->currentMessage().contains("warning"); }));
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains(QStringLiteral("2 warning")))
      << window_->statusBar()->currentMessage().toStdString();
}

// Requirement: the apparent-wind arrow and the mast line are drawn on the mould before any
// run (they came only with a run's first step), at the solver's onset flow, and follow an
// edit of the wind.
TEST_F(MainWindowTest, TheMouldShowsTheMastLineAndTheApparentWindBeforeAnyRun) {
  QString error;
  ASSERT_TRUE(window_->open_project(
      QString::fromUtf8(TELLTALE_SOURCE_DIR) + QStringLiteral("/resources/examples/default-sloop.json"),
      &error))
      << error.toStdString();
  const viz::OverlayContent& c = window_->overlays().content();
  ASSERT_FALSE(c.mast.empty());
  ASSERT_TRUE(c.wind.has_value());
  // The mast line runs from the water (Z = 0) up the mainsail's luff; the arrow's tip is its top.
  double bottom = 1e9, top = -1e9;
  for (const Vec3& p : c.mast.points_gff_m) {
    bottom = std::min(bottom, p.z());
    top = std::max(top, p.z());
  }
  EXPECT_NEAR(bottom, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.wind->masthead_gff_m.z(), top);
  const io::Project& p = window_->document()->project();
  const auto flow = wind::make_onset_flow(p.analysis.wind);              // what the aero stage builds
  EXPECT_NEAR(c.wind->angle_deg, flow->apparent_angle_deg(top), 1e-12);  // the same function: same bits
  EXPECT_NEAR(c.wind->speed_mps, flow->apparent_speed_mps(top), 1e-12);
  // The compact legend by default (viz/legend_text.h): the wind in knots at the masthead's
  // height, the mast named; View > Full legend spells both out.
  const std::string legend = window_->overlays().legend_text();
  char wind_line[120];
  std::snprintf(wind_line, sizeof wind_line, "Apparent wind (blue) at %.1f m: %.1f kn, %.1f deg", top,
                wind::mps_to_knots(c.wind->speed_mps), c.wind->angle_deg);
  EXPECT_NE(legend.find(wind_line), std::string::npos) << legend;
  EXPECT_NE(legend.find("ark tube = mast"), std::string::npos) << legend;
  QAction* full = window_->findChild<QAction*>(QStringLiteral("action.view.full_legend"));
  ASSERT_NE(full, nullptr);
  EXPECT_FALSE(full->isChecked());
  full->setChecked(true);
  const std::string full_legend = window_->overlays().legend_text();
  EXPECT_NE(full_legend.find("Apparent wind at the masthead"), std::string::npos) << full_legend;
  EXPECT_NE(full_legend.find("Mast (dark tube forward of the mainsail's luff"), std::string::npos)
      << full_legend;
  EXPECT_LT(std::count(legend.begin(), legend.end(), '\n'),
            std::count(full_legend.begin(), full_legend.end(), '\n'));
  full->setChecked(false);
  QAction* shown = window_->findChild<QAction*>(QStringLiteral("action.view.legend"));
  ASSERT_NE(shown, nullptr);
  shown->setChecked(false);  // View > Legend off: no legend at all
  EXPECT_EQ(window_->overlays().legend_text(), "");
  EXPECT_EQ(window_->overlays().legend_bottom_px(), 0.0);
  shown->setChecked(true);

  // The arrow is drawn (its blue: 0.1, 0.35, 0.9) and goes when View > Apparent wind is off.
  auto blue_pixels = [](const viz::Image& img) {
    size_t n = 0;
    for (size_t k = 0; k + 2 < img.rgb.size(); k += 3)
      n += (img.rgb[k] < 90 && img.rgb[k + 1] > 50 && img.rgb[k + 1] < 140 && img.rgb[k + 2] > 170) ? 1 : 0;
    return n;
  };
  window_->fit_view();
  const size_t with_arrow = blue_pixels(painted_view(*window_));
  viz::OverlayVisibility v = window_->overlays().visibility();
  v.wind = false;
  window_->overlays().set_visibility(v);
  const size_t without_arrow = blue_pixels(painted_view(*window_));
  // The arrow (a quarter of the tallest luff, its shaft 1-2 px wide) covers about 30 px in
  // this 1000 x 700 window since the default fit keeps the sails under the legend and clear of
  // the colour bar (it covered about 60 when the sails filled the view); none remain without it.
  EXPECT_GT(with_arrow, without_arrow + 20)
      << with_arrow << " blue pixels with the arrow, " << without_arrow << " without";

  // An edit of the wind moves the arrow with it, still before any run.
  const double before = c.wind->angle_deg;
  ASSERT_TRUE(window_->document()->edit(QStringLiteral("twa"),
                                        [](io::Project& q) { q.analysis.wind.true_wind_angle_deg += 10.0; }));
  const viz::OverlayContent& after = window_->overlays().content();
  ASSERT_TRUE(after.wind.has_value());
  const auto flow2 = wind::make_onset_flow(window_->document()->project().analysis.wind);
  EXPECT_NEAR(after.wind->angle_deg, flow2->apparent_angle_deg(after.wind->masthead_gff_m.z()), 1e-12);
  EXPECT_GT(after.wind->angle_deg, before + 1.0);
}

TEST_F(MainWindowTest, ScreenshotExport) {
  painted_view(*window_);
  const QString path = tests::scratch_qdir("files").filePath(QStringLiteral("export_screenshot.png"));
  ASSERT_TRUE(window_->export_screenshot(path));
  const auto img = viz::read_png(path.toStdString());
  ASSERT_TRUE(img.has_value());
  EXPECT_EQ(img->width, static_cast<int>(window_->view()->width() * window_->view()->devicePixelRatioF()));
}

}  // namespace
}  // namespace telltale::app
