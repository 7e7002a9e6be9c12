// SPDX-License-Identifier: GPL-3.0-or-later
// The results panel (app/gui/plots/results_panel.h) shows the numbers the CLI writes: the
// same project run by `telltale-cli run` and by the window gives, to the digits the panel
// prints, summary.json's final loads (total and per sail, centre of effort, C_L, C_D, the
// largest deflection and strain) at the final step, and history.csv's row at a step chosen
// on the time slider. The convergence plot has the residuals on a log axis; "Copy as
// table" puts the shown table on the clipboard.
#include <gtest/gtest.h>

#include <QClipboard>
#include <QFile>
#include <QLabel>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/gui/document/document.h"
#include "app/gui/main_window.h"
#include "app/gui/plots/plots_panel.h"
#include "app/gui/plots/results_data.h"
#include "app/gui/plots/results_panel.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_panel.h"
#include "tests/app/qt_test_app.h"
#include "tests/common/qt_scratch.h"

namespace telltale::app {
namespace {

template <typename F>
void wait_until(F condition) {
  while (!QTest::qWaitFor(condition)) {  // no time limit of our own: qWaitFor's bound is a poll
  }
}

/// test2-trapezoid (coupled, 30 x 10 panels) with the relaxation from step 6 and 12 steps in
/// all: short, and with a flying shape (deflection, strain) at the end.
QString short_coupled_project(const QDir& dir) {
  QFile in(QString::fromUtf8(TELLTALE_SOURCE_DIR) +
           QStringLiteral("/resources/examples/test2-trapezoid.json"));
  EXPECT_TRUE(in.open(QIODevice::ReadOnly));
  QString text = QString::fromUtf8(in.readAll());
  EXPECT_TRUE(text.contains(QStringLiteral("\"relaxation_start_step\": 40")));
  EXPECT_TRUE(text.contains(QStringLiteral("\"max_steps\": 80")));
  text.replace(QStringLiteral("\"relaxation_start_step\": 40"),
               QStringLiteral("\"relaxation_start_step\": 6"));
  text.replace(QStringLiteral("\"max_steps\": 80"), QStringLiteral("\"max_steps\": 12"));
  const QString path = dir.filePath(QStringLiteral("short.json"));
  QFile out(path);
  EXPECT_TRUE(out.open(QIODevice::WriteOnly));
  out.write(text.toUtf8());
  return path;
}

nlohmann::json read_json(const QString& path) {
  std::ifstream in(path.toStdString());
  return nlohmann::json::parse(in);
}

/// history.csv as step -> column -> value.
std::map<int, std::map<std::string, double>> read_history(const QString& path) {
  std::ifstream in(path.toStdString());
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) header.push_back(line);
  std::map<int, std::map<std::string, double>> out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::map<std::string, double> row;
    std::string cell;
    for (size_t k = 0; k < header.size() && std::getline(ss, cell, ','); ++k)
      if (header[k] != "phase") row[header[k]] = std::stod(cell);
    out[static_cast<int>(row["step"])] = row;
  }
  return out;
}

QString cell(const QTableWidget* t, const QString& row, int column) {
  for (int i = 0; i < t->rowCount(); ++i)
    if (t->verticalHeaderItem(i)->text() == row) return t->item(i, column)->text();
  ADD_FAILURE() << "no row " << row.toStdString();
  return {};
}

QString printed(double value, int decimals) {
  return QString::fromStdString(gui::format_result(value, decimals));
}

/// Every row of the panel against summary.json's loads (`l`) and the extras of column `column`.
void expect_loads(const QTableWidget* t, int column, const nlohmann::json& l, double max_deflection_m,
                  double max_strain) {
  const std::pair<const char*, double> rows[] = {
      {"Thrust", l["thrust_N"]},
      {"Side force", l["side_force_N"]},
      {"Lift", l["lift_N"]},
      {"Drag (induced)", l["drag_N"]},
      {"Force X", l["force_gff_N"][0]},
      {"Force Y", l["force_gff_N"][1]},
      {"Force Z", l["force_gff_N"][2]},
      {"Heeling moment", l["heeling_moment_Nm"]},
      {"Yawing moment", l["yawing_moment_Nm"]},
      {"Moment X", l["moment_gff_Nm"][0]},
      {"Moment Y", l["moment_gff_Nm"][1]},
      {"Moment Z", l["moment_gff_Nm"][2]},
  };
  for (const auto& [name, value] : rows) EXPECT_EQ(cell(t, name, column), printed(value, 1)) << name;
  EXPECT_EQ(cell(t, "C_L", column), printed(l["CL"], 4));
  EXPECT_EQ(cell(t, "C_D (induced)", column), printed(l["CD"], 4));
  const char* ce[] = {"Centre of effort X", "Centre of effort Y", "Centre of effort Z"};
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(cell(t, ce[k], column), printed(l["centre_of_effort_gff_m"][k], 3)) << ce[k];
  const double arm = l["heeling_moment_Nm"].get<double>() / l["side_force_N"].get<double>();
  EXPECT_EQ(cell(t, "Heeling arm", column), printed(arm, 3));
  EXPECT_EQ(cell(t, "Max deflection", column), printed(max_deflection_m, 4));
  EXPECT_EQ(cell(t, "Max strain", column), printed(100.0 * max_strain, 3));  // shown in %
}

TEST(ResultsPanel, EqualsTheCliSummaryAtTheFinalStepAndHistoryAtASliderStep) {
  test::qt_app();
  const QDir dir = tests::scratch_qdir("results");
  const QString project = short_coupled_project(dir);
  const QString out = dir.filePath(QStringLiteral("cli"));
  QProcess cli;
  cli.setProcessChannelMode(QProcess::ForwardedChannels);
  cli.start(QStringLiteral(TELLTALE_CLI_BINARY),
            {QStringLiteral("run"), project, QStringLiteral("--out"), out, QStringLiteral("--quiet")});
  ASSERT_TRUE(cli.waitForStarted());
  ASSERT_TRUE(cli.waitForFinished(-1));
  ASSERT_EQ(cli.exitCode(), 3);  // README: 3 = ran to the step limit without converging (12 steps)
  const nlohmann::json summary = read_json(out + QStringLiteral("/summary.json"));
  const auto history = read_history(out + QStringLiteral("/history.csv"));

  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(w.open_project(project));
  QSignalSpy finished(w.run_controller(), &RunController::finished);
  ASSERT_TRUE(w.start_run());
  wait_until([&] { return finished.count() == 1; });
  QTest::qWait(50);  // the end-of-run redraw
  gui::ResultsPanel* panel = w.panels().plots->results();
  const QTableWidget* t = panel->table();
  ASSERT_EQ(t->columnCount(), 2 + static_cast<int>(summary["sails"].size()));  // unit, total, sails

  // The final step: summary.json, total and each sail.
  const int steps = summary["steps"];
  EXPECT_TRUE(panel->header()->text().startsWith(QStringLiteral("Step %1").arg(steps)))
      << panel->header()->text().toStdString();
  const auto& fin = summary["final"];
  expect_loads(t, 1, fin, fin["max_deflection_m"], fin["max_strain"]);
  for (size_t k = 0; k < summary["sails"].size(); ++k) {
    const auto& s = summary["sails"][k];
    EXPECT_EQ(t->horizontalHeaderItem(2 + static_cast<int>(k))->text().toStdString(), s["name"]);
    expect_loads(t, 2 + static_cast<int>(k), s["loads"], s["max_deflection_m"], s["max_strain"]);
  }
  EXPECT_TRUE(panel->note()->text().contains(QStringLiteral("no separation")));

  // A step chosen on the slider (step 8: relaxing): history.csv's row of that step.
  const int chosen = 8;
  w.run_panel()->set_slider_index(chosen - 1);
  EXPECT_TRUE(panel->header()->text().startsWith(QStringLiteral("Step %1 ").arg(chosen)))
      << panel->header()->text().toStdString();
  const auto& row = history.at(chosen);
  EXPECT_EQ(cell(t, "Force X", 1), printed(row.at("Fx_N"), 1));
  EXPECT_EQ(cell(t, "Force Y", 1), printed(row.at("Fy_N"), 1));
  EXPECT_EQ(cell(t, "Force Z", 1), printed(row.at("Fz_N"), 1));
  EXPECT_EQ(cell(t, "Moment X", 1), printed(row.at("Mx_Nm"), 1));
  EXPECT_EQ(cell(t, "Moment Y", 1), printed(row.at("My_Nm"), 1));
  EXPECT_EQ(cell(t, "Moment Z", 1), printed(row.at("Mz_Nm"), 1));
  EXPECT_EQ(cell(t, "C_L", 1), printed(row.at("CL"), 4));
  EXPECT_EQ(cell(t, "C_D (induced)", 1), printed(row.at("CD"), 4));
  EXPECT_EQ(cell(t, "Max deflection", 1), printed(row.at("max_deflection_m"), 4));
  EXPECT_EQ(cell(t, "Max strain", 1), printed(100.0 * row.at("max_strain"), 3));

  // Convergence: both residuals on a log axis, one point per step with a positive value.
  EXPECT_EQ(panel->force_residual()->count() > 0, true);
  EXPECT_GT(panel->shape_residual()->count(), 0);  // from the relaxation on
  int positive = 0;
  for (const auto& [step, r] : history) positive += r.at("force_change_rel") > 0 ? 1 : 0;
  EXPECT_EQ(panel->force_residual()->count(), positive);

  // Copy as table: the shown step's table, tab-separated.
  panel->copy_button()->click();
  const QString copied = QApplication::clipboard()->text();
  EXPECT_TRUE(copied.startsWith(QStringLiteral("step %1\t").arg(chosen))) << copied.toStdString();
  EXPECT_TRUE(
      copied.contains(QStringLiteral("\nForce X\tN\t") + printed(row.at("Fx_N"), 1) + QLatin1Char('\t')))
      << copied.toStdString();
  w.document()->undo_stack()->clear();
}

}  // namespace
}  // namespace telltale::app
