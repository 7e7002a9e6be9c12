// SPDX-License-Identifier: GPL-3.0-or-later
// The mast and hull in the 3-D view (viz/scene.cpp, viz/snapshot_scene.cpp): a run of the
// example with both bodies streams them to the view like the sails, each an actor with
// one cell per panel, coloured by the body's Cp on its own scale.
#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include "app/gui/document/document.h"
#include "app/gui/main_window.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_panel.h"
#include "tests/app/qt_test_app.h"
#include "tests/app/view_boxes.h"
#include "tests/common/qt_scratch.h"
#include "viz/overlays.h"
#include "viz/scene.h"
#include "viz/snapshot_scene.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {
namespace {

// No time limit of our own (common.md): qWaitFor's bound is only a poll interval.
template <typename F>
void wait_until(F condition) {
  while (!QTest::qWaitFor(condition)) {
  }
}

TEST(BodiesInTheView, MastAndHullActorsAfterARun) {
  test::qt_app();
  const QDir dir = tests::scratch_qdir("files");
  const QString copy = dir.filePath(QStringLiteral("sloop-mast-hull.json"));
  ASSERT_TRUE(QFile::copy(
      QString::fromUtf8(TELLTALE_SOURCE_DIR) + QStringLiteral("/resources/examples/sloop-mast-hull.json"),
      copy));
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(w.open_project(copy));
  EXPECT_TRUE(w.scene().body_actors().empty());  // nothing solved yet: no bodies drawn
  RunController* run = w.run_controller();
  QSignalSpy finished(run, &RunController::finished);
  w.run_panel()->run_button()->click();
  wait_until([&] { return run->frame_count() >= 2; });
  w.run_panel()->cancel_button()->click();
  wait_until([&] { return finished.count() == 1; });
  wait_until([&] { return w.scene().content().bodies.size() == 2; });

  const auto& bodies = w.scene().content().bodies;
  EXPECT_EQ(bodies[0].label, "mast");
  EXPECT_EQ(bodies[1].label, "hull");
  const std::vector<vtkActor*> actors = w.scene().body_actors();
  ASSERT_EQ(actors.size(), 2u);
  for (size_t k = 0; k < actors.size(); ++k) {
    EXPECT_EQ(bodies[k].scalar.title, viz::kBodyCpTitle);
    ASSERT_EQ(bodies[k].scalar.values.size(), bodies[k].panels.size());
    EXPECT_TRUE(actors[k]->GetVisibility());
    vtkMapper* m = actors[k]->GetMapper();
    ASSERT_NE(m, nullptr);
    EXPECT_TRUE(m->GetScalarVisibility());  // coloured by Cp, not the uniform grey
    m->Update();
    auto* poly = vtkPolyData::SafeDownCast(m->GetInput());
    ASSERT_NE(poly, nullptr);
    // The normals filter splits points at creases but keeps one cell per panel.
    EXPECT_EQ(poly->GetNumberOfCells(), static_cast<vtkIdType>(bodies[k].panels.size()));
    vtkDataArray* cp = poly->GetCellData()->GetScalars();
    ASSERT_NE(cp, nullptr);
    // The drawn values are the run's Cp, panel by panel (the view never recomputes them),
    // with a stagnation region (Cp > 0.5) and suction (Cp < 0) on each body.
    ASSERT_EQ(cp->GetNumberOfTuples(), static_cast<vtkIdType>(bodies[k].scalar.values.size()));
    for (vtkIdType c = 0; c < cp->GetNumberOfTuples(); ++c)
      ASSERT_EQ(cp->GetTuple1(c), bodies[k].scalar.values[static_cast<size_t>(c)])
          << bodies[k].label << " " << c;
    EXPECT_LT(cp->GetRange()[0], 0.0) << bodies[k].label;
    EXPECT_GT(cp->GetRange()[1], 0.5) << bodies[k].label;
  }

  // The bodies' bar (left) starts under the legend (upper left): it covered the bar's title
  // and top label once, the legend having grown by the boundary layer's and the mast's lines.
  viz::VtkViewWidget* view = w.view();
  const long painted = view->frames_painted();
  view->request_render();
  wait_until([&] { return view->frames_painted() > painted; });
  vtkRenderer* renderer = view->renderer();
  vtkScalarBarActor* body_bar = w.scene().body_bar_actor();
  vtkTextActor* legend = w.overlays().legend_actor();
  ASSERT_TRUE(body_bar->GetVisibility() && legend->GetVisibility());
  const test::Box bar = test::bar_box(body_bar, renderer), text = test::text_box(legend, renderer);
  EXPECT_FALSE(bar.overlaps(text)) << "bodies' bar " << bar << ", legend " << text;
  EXPECT_GT(bar.y0, 0.0) << bar;  // still inside the view
  w.document()->undo_stack()->clear();
}

}  // namespace
}  // namespace telltale::app
