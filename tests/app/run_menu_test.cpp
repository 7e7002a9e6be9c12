// SPDX-License-Identifier: GPL-3.0-or-later
// The Run menu drives a run through its actions alone (Run, Pause / Continue, Apply trim &
// continue, Cancel) and every action is enabled, disabled and named in step with its
// run-strip button at each stage.
#include <QAction>
#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QSlider>
#include <QValueAxis>
#include <iostream>

#include "app/gui/plots/force_history_plot.h"
#include "tests/app/running_window.h"

namespace telltale::app {
namespace {
using test::wait_until;

struct Menu {
  QAction* run;
  QAction* pause;
  QAction* cancel;
  QAction* apply_trim;
};

Menu menu_of(MainWindow& w) {
  return {w.findChild<QAction*>(QStringLiteral("action.run")),
          w.findChild<QAction*>(QStringLiteral("action.pause")),
          w.findChild<QAction*>(QStringLiteral("action.cancel")),
          w.findChild<QAction*>(QStringLiteral("action.apply_trim"))};
}

// Every action shows what its button shows (enabled state and text, "&Pause" / "C&ontinue").
void expect_in_step(const Menu& m, const RunPanel& p, const char* stage) {
  const std::pair<QAction*, QPushButton*> pairs[] = {{m.run, p.run_button()},
                                                     {m.pause, p.pause_button()},
                                                     {m.cancel, p.cancel_button()},
                                                     {m.apply_trim, p.apply_trim_button()}};
  for (const auto& [a, b] : pairs) {
    EXPECT_EQ(a->isEnabled(), b->isEnabled()) << stage << ": " << b->text().toStdString();
    EXPECT_EQ(a->text(), b->text()) << stage;
  }
}

TEST(RunMenu, DrivesPauseContinueTrimAndCancelInStepWithTheStrip) {
  test::RunningWindow r;
  const Menu m = menu_of(r.w);
  ASSERT_TRUE(m.run && m.pause && m.cancel && m.apply_trim);
  EXPECT_EQ(m.run->shortcut(), QKeySequence(Qt::Key_F5));
  EXPECT_EQ(m.pause->shortcut(), QKeySequence(Qt::Key_F6));
  EXPECT_TRUE(m.cancel->shortcut().isEmpty());  // Esc only from the view and the run dock (project_life_test)
  EXPECT_EQ(m.apply_trim->shortcut(), QKeySequence(Qt::Key_F7));
  expect_in_step(m, *r.panel, "idle");
  EXPECT_TRUE(m.run->isEnabled());
  EXPECT_FALSE(m.pause->isEnabled());
  EXPECT_FALSE(m.apply_trim->isEnabled());  // nothing to continue yet

  QSignalSpy finished(r.run, &RunController::finished);
  QSignalSpy paused(r.run, &RunController::paused);
  QSignalSpy trimmed(r.run, &RunController::trim_applied);
  m.run->trigger();
  EXPECT_TRUE(r.run->running());
  expect_in_step(m, *r.panel, "running");
  EXPECT_FALSE(m.run->isEnabled());
  EXPECT_TRUE(m.pause->isEnabled() && m.cancel->isEnabled() && m.apply_trim->isEnabled());

  wait_until([&] { return r.run->frame_count() >= 3; });
  m.pause->trigger();
  expect_in_step(m, *r.panel, "pause pending");
  wait_until([&] { return paused.count() == 1; });
  const int step = paused.at(0).at(0).toInt();
  const int held = r.run->frame_count();
  EXPECT_EQ(held, step);  // the worker stopped at the end of the step in progress
  EXPECT_EQ(m.pause->text(), QStringLiteral("C&ontinue"));
  expect_in_step(m, *r.panel, "paused");
  QTest::qWait(1000);  // paused: no step meanwhile
  EXPECT_EQ(r.run->frame_count(), held);

  m.pause->trigger();  // Continue
  EXPECT_EQ(m.pause->text(), QStringLiteral("&Pause"));
  expect_in_step(m, *r.panel, "continued");
  wait_until([&] { return r.run->frame_count() >= held + 2; });

  // Apply trim & continue from the menu: the trim editor's main sheeting +5 deg.
  auto* sheeting = r.w.findChild<QSlider*>(QStringLiteral("trim.sheeting"));
  ASSERT_NE(sheeting, nullptr);
  sheeting->setValue(50);
  ASSERT_TRUE(m.apply_trim->isEnabled());
  m.apply_trim->trigger();
  wait_until([&] { return trimmed.count() == 1; });
  expect_in_step(m, *r.panel, "trim applied");
  const auto marks = r.run->trim_marks();
  ASSERT_EQ(marks.size(), 1u);
  wait_until([&] { return r.run->frame_count() >= marks[0].first_frame + 2; });
  EXPECT_EQ(r.run->frame(marks[0].first_frame)->case_index, 1);  // the new case's steps follow

  m.cancel->trigger();
  wait_until([&] { return finished.count() == 1; });
  const int kept = r.run->frame_count();
  EXPECT_EQ(finished.at(0).at(0).value<coupling::Termination>(), coupling::Termination::kCancelled);
  expect_in_step(m, *r.panel, "ended");
  EXPECT_TRUE(m.run->isEnabled());
  EXPECT_FALSE(m.pause->isEnabled() || m.cancel->isEnabled());
  EXPECT_TRUE(m.apply_trim->isEnabled());  // the runner is kept: the menu can continue it

  // The force history marks the trim: a dashed vertical line half-way between the last step
  // of the old trim and the first of the new one, over the whole force axis.
  auto* plot = r.w.findChild<gui::ForceHistoryPlot*>(QStringLiteral("plot.force_history"));
  ASSERT_NE(plot, nullptr);
  EXPECT_EQ(plot->trim_steps(), std::vector<int>{marks[0].after_step});
  QChart* chart = plot->findChild<QChartView*>()->chart();
  int lines = 0;
  for (QAbstractSeries* s : chart->series()) {
    if (s->name() != QStringLiteral("Trim applied")) continue;
    ++lines;
    const auto points = static_cast<QLineSeries*>(s)->points();
    ASSERT_EQ(points.size(), 2);
    EXPECT_EQ(points[0].x(), marks[0].after_step + 0.5);
    EXPECT_EQ(points[1].x(), marks[0].after_step + 0.5);
    const auto* force = static_cast<QValueAxis*>(chart->axes(Qt::Vertical, s).at(0));
    EXPECT_EQ(points[0].y(), force->min());
    EXPECT_EQ(points[1].y(), force->max());
  }
  EXPECT_EQ(lines, 1);
  m.run->trigger();  // a new run from the start has no trim yet: the mark goes
  EXPECT_TRUE(plot->trim_steps().empty());
  m.cancel->trigger();
  wait_until([&] { return finished.count() == 2; });
  std::cout << "menu: paused at step " << step << " (" << held << " frames held 1 s), trim after step "
            << marks[0].after_step << ", cancelled with " << kept << " frames\n";
}

}  // namespace
}  // namespace telltale::app
