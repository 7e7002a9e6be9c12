// SPDX-License-Identifier: GPL-3.0-or-later
// What the new user's tour (docs/new-user.md) found rough, each checked in the window under
// Xvfb: the run strip before any run, the 3-D legend and the scalar bar clear of the sails in
// a small view, the Properties dock showing a trim's fields whole at the default window size,
// and the mast readable beside the main's luff, which stays visible.
#include <gtest/gtest.h>

#include <vtkCoordinate.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <QDockWidget>
#include <QFile>
#include <QProgressBar>
#include <QScrollArea>
#include <QScrollBar>
#include <QTest>
#include <algorithm>
#include <array>

#include "app/gui/document/document.h"
#include "app/gui/editors/item_ref.h"
#include "app/gui/editors/project_tree.h"
#include "app/gui/main_window.h"
#include "app/gui/run/run_panel.h"
#include "tests/app/qt_test_app.h"
#include "tests/common/qt_scratch.h"
#include "viz/overlays.h"
#include "viz/scene.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {
namespace {

// A copy of the default example (an autosave beside the bundled one would stop the test
// with its recovery dialog).
QString sloop_copy(const char* folder) {
  const QDir dir = tests::scratch_qdir(folder);
  const QString copy = dir.filePath(QStringLiteral("default-sloop.json"));
  QFile::remove(copy);
  QFile::copy(
      QString::fromUtf8(TELLTALE_SOURCE_DIR) + QStringLiteral("/resources/examples/default-sloop.json"),
      copy);
  return copy;
}

// Paints the 3-D view once more and grabs it (no time limit of our own: qWaitFor's bound
// is only a poll interval).
QImage painted(MainWindow& w) {
  const long before = w.view()->frames_painted();
  w.view()->request_render();
  while (!QTest::qWaitFor([&] { return w.view()->frames_painted() > before; })) {
  }
  return w.view()->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
}

// `p` in the view's pixels (x right, y down, as in the grabbed image).
QPointF on_screen(vtkRenderer* r, const Vec3& p) {
  r->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  r->WorldToDisplay();
  const double* d = r->GetDisplayPoint();
  return {d[0], r->GetSize()[1] - 1 - d[1]};
}

int luminance(const QImage& img, int x, int y) {
  const QRgb c = img.pixel(std::clamp(x, 0, img.width() - 1), std::clamp(y, 0, img.height() - 1));
  return (299 * qRed(c) + 587 * qGreen(c) + 114 * qBlue(c)) / 1000;
}

TEST(TourItems, TheRunStripSaysNoRunYetBeforeAnyRun) {
  test::qt_app();
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  // It read "step 0 / 1": a step count of a run that never was. Before a run it says so,
  // with the budget a run would start with (coupling.max_steps of a coupled case).
  const int untitled = w.document()->project().analysis.coupling.max_steps;
  EXPECT_EQ(w.run_panel()->progress()->text(), QStringLiteral("not run (up to %1 steps)").arg(untitled));
  ASSERT_TRUE(w.open_project(sloop_copy("tour-items-strip")));
  // default-sloop.json: "analysis": "coupled", "max_steps": 120.
  EXPECT_EQ(w.run_panel()->progress()->text(), QStringLiteral("not run (up to 120 steps)"));
  // An edit of the budget is followed before a run.
  QString error;
  ASSERT_TRUE(w.document()->edit(
      QStringLiteral("steps"), [](io::Project& p) { p.analysis.coupling.max_steps = 60; }, {}, &error))
      << error.toStdString();
  EXPECT_EQ(w.run_panel()->progress()->text(), QStringLiteral("not run (up to 60 steps)"));
}

TEST(TourItems, TheLegendStaysInTheUpperLeftClearOfTheSailsInASmallView) {
  test::qt_app();
  MainWindow w;
  w.resize(1000, 640);  // a small 3-D view (about 500 x 300 pixels between the docks)
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(w.open_project(sloop_copy("tour-items-legend")));
  w.fit_view();
  const QImage shot = painted(w);
  if (qEnvironmentVariableIsSet("TELLTALE_TOUR_ITEMS_DIR"))  // for a look at the small view
    shot.save(qEnvironmentVariable("TELLTALE_TOUR_ITEMS_DIR") + QStringLiteral("/legend-small-view.png"));
  vtkRenderer* r = w.view()->renderer();
  vtkTextActor* legend = w.overlays().legend_actor();
  ASSERT_TRUE(legend->GetVisibility());
  double box[4];                   // display pixels, y up: x0, x1, y0, y1
  legend->GetBoundingBox(r, box);  // about its anchor
  const int* anchor = legend->GetPositionCoordinate()->GetComputedDisplayValue(r);
  for (int k = 0; k < 4; ++k) box[k] += anchor[k / 2];
  const int height = r->GetSize()[1];
  EXPECT_GT(box[3] - box[2], 10.0);       // a drawn text, some lines high
  EXPECT_NEAR(box[3], height - 30, 4.0);  // its top under the definition's line
  EXPECT_GT(box[2], 0.5 * height);        // in the upper half
  // No vertex of either sail is under it (at the lower left it covered the genoa's foot).
  int covered = 0, seen = 0;
  for (const viz::SurfaceLayer& s : w.scene().content().sails) {
    for (const Vec3& p : s.grid.points_gff_m) {
      const QPointF q = on_screen(r, p);
      const double y_up = height - 1 - q.y();
      ++seen;
      if (q.x() >= box[0] && q.x() <= box[1] && y_up >= box[2] && y_up <= box[3]) ++covered;
    }
  }
  EXPECT_GT(seen, 100);
  EXPECT_EQ(covered, 0) << covered << " of " << seen << " sail vertices under the legend";
}

// Sail vertices (projected) inside the scalar bar's frame, in a view of the window's size.
int sail_vertices_under_the_bar(MainWindow& w, int* seen) {
  vtkRenderer* r = w.view()->renderer();
  vtkScalarBarActor* bar = w.scene().scalar_bar_actor();
  const int* lo = bar->GetPositionCoordinate()->GetComputedDisplayValue(r);  // px, y up
  const int* hi = bar->GetPosition2Coordinate()->GetComputedDisplayValue(r);
  const int height = r->GetSize()[1];
  int covered = 0;
  *seen = 0;
  for (const viz::SurfaceLayer& s : w.scene().content().sails) {
    for (const Vec3& p : s.grid.points_gff_m) {
      const QPointF q = on_screen(r, p);
      const double y_up = height - 1 - q.y();
      ++*seen;
      if (q.x() >= lo[0] && q.x() <= hi[0] && y_up >= lo[1] && y_up <= hi[1]) ++covered;
    }
  }
  return covered;
}

// The scalar bar's frame is laid out in pixels (as wide as its title, which VTK would let
// overflow a narrower frame) and the default camera keeps the sails clear of it, in a small
// view and a large one, and again after the view is resized while the camera is untouched.
TEST(TourItems, TheScalarBarNeverCoversTheSailsAtTheDefaultCamera) {
  test::qt_app();
  MainWindow w;
  w.resize(1000, 640);  // a small 3-D view (about 500 x 300 pixels between the docks)
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(w.open_project(sloop_copy("tour-items-bar")));
  for (QSize size : {QSize(1000, 640), QSize(1400, 950), QSize(900, 600)}) {
    w.resize(size);
    QTest::qWait(50);  // the layout settles in the event loop
    painted(w);
    painted(w);  // the first paint at a new size may fit the untouched camera again
    ASSERT_TRUE(w.scene().scalar_bar_actor()->GetVisibility());
    int seen = 0;
    const int covered = sail_vertices_under_the_bar(w, &seen);
    EXPECT_GT(seen, 100);
    EXPECT_EQ(covered, 0) << covered << " of " << seen << " sail vertices under the bar, window "
                          << size.width() << " x " << size.height() << ", view "
                          << w.view()->renderer()->GetSize()[0] << " x "
                          << w.view()->renderer()->GetSize()[1];
  }
  // Fit to view keeps it clear too.
  w.fit_view();
  painted(w);
  int seen = 0;
  EXPECT_EQ(sail_vertices_under_the_bar(w, &seen), 0);
}

TEST(TourItems, ThePropertiesDockShowsATrimsFieldsWholeAtTheDefaultSize) {
  test::qt_app();
  MainWindow w;  // 1280 x 860, the default size
  ASSERT_EQ(w.size(), QSize(1280, 860));
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(w.open_project(sloop_copy("tour-items-properties")));
  w.panels().tree->select({gui::ItemRef::Kind::kTrim, 0});
  QTest::qWait(50);  // the layout settles in the event loop
  auto* scroll = qobject_cast<QScrollArea*>(w.panels().properties_dock->widget());
  ASSERT_NE(scroll, nullptr);
  // All of the trim's rows in view: nothing to scroll (it showed one or two rows).
  EXPECT_EQ(scroll->verticalScrollBar()->maximum(), 0)
      << "Properties dock " << w.panels().properties_dock->height() << " px high, content "
      << scroll->widget()->sizeHint().height() << " px";
  EXPECT_EQ(scroll->horizontalScrollBar()->maximum(), 0) << w.panels().properties_dock->width() << " px wide";
  EXPECT_GE(w.panels().editors_dock->height(), 250);  // the editor beside it keeps its room
  EXPECT_GE(w.panels().editors_dock->width(), 400);
  EXPECT_GE(w.panels().plots_dock->height(), 300);  // the plots below keep their axis labels
}

TEST(TourItems, TheMastIsDrawnForwardOfTheMainsLuffWhichStaysVisible) {
  test::qt_app();
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(w.open_project(sloop_copy("tour-items-mast")));
  const auto& luff = w.overlays().content().mast.points_gff_m;  // water, then the main's luff
  ASSERT_GE(luff.size(), 3u);
  // A tube of radius 0.8 % of the luff (viz/overlays_from_snapshot.cpp) round the line moved
  // forward by its radius: 0.1 m on the sloop's 12 m luff.
  const double r = w.overlays().content().mast_tube_radius_m;
  EXPECT_GT(r, 0.03);
  EXPECT_LT(r, 0.15);
  vtkRenderer* ren = w.view()->renderer();
  // The tube's forward face, from the default view (which sees the main's luff through the genoa) and from
  // windward: the darkest pixel within 2 px of it is near-black (the face is drawn over the
  // sails; the old dark grey line in the picture's depth, luminance 64, was lost there).
  for (viz::ViewPreset view : {viz::ViewPreset::kReset, viz::ViewPreset::kFromWindward}) {
    w.apply_view(view);
    const QImage img = painted(w);
    for (std::size_t k = 1; k + 1 < luff.size(); ++k) {
      const QPointF q = on_screen(ren, luff[k] - 2.0 * r * Vec3::UnitX());  // the tube's forward face
      int darkest = 255;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx)
          darkest = std::min(darkest, luminance(img, qRound(q.x()) + dx, qRound(q.y()) + dy));
      EXPECT_LT(darkest, 40) << "mast point " << k << ", view " << static_cast<int>(view);
    }
  }
  // The luff itself is no longer under a black line: from the default view, the pixel on
  // each luff point is the sail's (its panel edges are luminance 77, the camber map's darkest
  // purple about 30, the genoa in front of it lighter still) or the tube's grey, not the
  // line's near-black (0). The old line on the luff covered every one of these points.
  w.apply_view(viz::ViewPreset::kReset);
  const QImage img = painted(w);
  int seen = 0, total = 0;
  for (std::size_t k = 1; k < luff.size(); ++k) {  // [0] is the water, below the tack
    ++total;
    const QPointF q = on_screen(ren, luff[k]);
    if (luminance(img, qRound(q.x()), qRound(q.y())) >= 20) ++seen;
  }
  EXPECT_GE(seen, (4 * total) / 5) << seen << " of " << total << " luff points show the sail";
}

}  // namespace
}  // namespace telltale::app
