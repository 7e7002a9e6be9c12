// SPDX-License-Identifier: GPL-3.0-or-later
// The VPP polar view (app/gui/plots/vpp_polar.cpp) on a VPP output folder written by the
// solver itself: the ORC-table polar of the example boat (vpp::compute_polar, as
// `telltale-cli vpp` writes it) and a two-row best-trim table. It must show one curve per
// true wind speed holding exactly polar.csv's found points, the VMG points of vmg.csv,
// and the table's rows and columns beside it.
#include <gtest/gtest.h>

#include <QApplication>
#include <QChart>
#include <QLineSeries>
#include <QPolarChart>
#include <QScatterSeries>
#include <QTableWidget>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "app/gui/plots/vpp_polar.h"
#include "document_test_support.h"
#include "tests/common/scratch.h"
#include "vpp/best_trim.h"
#include "vpp/boat_reader.h"
#include "vpp/orc_sails.h"
#include "vpp/polar.h"

namespace telltale::gui {
namespace {

namespace fs = std::filesystem;

TEST(VppPolar, ShowsOneCurvePerWindSpeedTheVmgPointsAndTheSailTable) {
  test::qt_app();
  const fs::path dir = tests::scratch_dir("vpp_polar");
  const vpp::Boat boat =
      vpp::read_boat(fs::path(TELLTALE_SOURCE_DIR) / "resources" / "examples" / "yd40-boat.json").boat;
  const vpp::OrcSailModel sails(boat.rig);
  const vpp::Polar polar = vpp::compute_polar(boat, sails);
  vpp::write_polar(dir, polar);
  vpp::BestTrimTable table;
  table.sail_names = {"main", "genoa"};
  table.reference_area_m2 = 80.0;
  for (double awa : {30.0, 40.0}) {
    vpp::BestTrimRow r;
    r.aws_mps = 8.0;
    r.awa_deg = awa;
    r.status = "converged";
    r.cl = 1.5;
    r.trims.resize(2);
    r.sail_cl = {1.0, 2.0};
    r.sail_cd = {0.1, 0.2};
    r.sail_cd_viscous = {0.01, 0.02};  // the wall shear's part: the parasitic drag
    table.rows.push_back(r);
  }
  vpp::write_best_trim(dir, table);

  VppPolarView view;
  QString error;
  ASSERT_TRUE(view.load(QString::fromStdString(dir.string()), &error)) << error.toStdString();
  std::map<double, size_t> found;  // per TWS, the points polar.csv has
  for (const auto& p : polar.points) found[p.tws_kn] += p.point.found ? 1 : 0;
  size_t vmg_found = 0;
  for (const auto& v : polar.vmg) vmg_found += v.found ? 1 : 0;
  const auto series = view.chart()->series();
  ASSERT_EQ(static_cast<size_t>(series.size()), found.size() + 1);  // the curves, then the VMG points
  size_t k = 0;
  for (const auto& [tws, n] : found) {
    auto* s = qobject_cast<QLineSeries*>(series[static_cast<int>(k++)]);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->name(), QString("%1 kn").arg(tws));
    EXPECT_EQ(static_cast<size_t>(s->count()), n) << tws;
  }
  auto* vmg = qobject_cast<QScatterSeries*>(series.back());
  ASSERT_NE(vmg, nullptr);
  ASSERT_EQ(static_cast<size_t>(vmg->count()), vmg_found);
  // The VMG point of the first wind speed, to vmg.csv's 10 digits.
  EXPECT_NEAR(vmg->at(0).x(), polar.vmg[0].twa_deg, 1e-8 * polar.vmg[0].twa_deg);
  EXPECT_NEAR(vmg->at(0).y(), polar.vmg[0].boat_speed_kn, 1e-8 * polar.vmg[0].boat_speed_kn);
  EXPECT_EQ(view.sail_table()->rowCount(), 2);
  EXPECT_EQ(view.sail_table()->columnCount(), static_cast<int>(vpp::best_trim_csv(table).header.size()));
  EXPECT_EQ(view.sail_table()->item(1, 1)->text(), "40");  // awa_deg of the second row

  // The ORC comparison: each sail's C_l of orc_coefficients.csv (one curve per sail and
  // AWS), then the ORC 2013 main and jib curves over the table's AWAs, 1 deg apart.
  const auto orc = view.orc_chart()->series();
  ASSERT_EQ(orc.size(), 4);
  const vpp::OrcSailModel model(boat.rig);  // the example's rig: the "high" curves
  ASSERT_TRUE(boat.rig.high_curves);
  for (int k = 0; k < 2; ++k) {
    auto* s = qobject_cast<QLineSeries*>(orc[k]);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->name(), QString("%1, AWS 8 m/s").arg(k == 0 ? "main" : "genoa"));
    ASSERT_EQ(s->count(), 2);
    EXPECT_EQ(s->at(1), QPointF(40.0, k == 0 ? 1.0 : 2.0));
  }
  for (int k = 2; k < 4; ++k) {
    auto* s = qobject_cast<QLineSeries*>(orc[k]);
    ASSERT_NE(s, nullptr);
    ASSERT_EQ(s->count(), 11);  // 30 .. 40 deg
    EXPECT_EQ(s->at(5).x(), 35.0);
    EXPECT_EQ(s->at(5).y(), k == 2 ? model.main_cl(35.0) : model.jib_cl(35.0));
  }
  // The same for the parasitic C_d: each sail's viscous C_d, then the ORC 2013 main and
  // jib C_d curves (not the "orc_..._cd_parasitic" columns read as a sail: drawn once).
  const auto cd = view.orc_cd_chart()->series();
  ASSERT_EQ(cd.size(), 4);
  for (int k = 0; k < 2; ++k) {
    auto* s = qobject_cast<QLineSeries*>(cd[k]);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->name(), QString("%1, AWS 8 m/s").arg(k == 0 ? "main" : "genoa"));
    ASSERT_EQ(s->count(), 2);
    EXPECT_EQ(s->at(1), QPointF(40.0, k == 0 ? 0.01 : 0.02));
  }
  for (int k = 2; k < 4; ++k) {
    auto* s = qobject_cast<QLineSeries*>(cd[k]);
    ASSERT_NE(s, nullptr);
    ASSERT_EQ(s->count(), 11);  // 30 .. 40 deg
    EXPECT_EQ(s->at(5).y(), k == 2 ? model.main_cd(35.0) : model.jib_cd(35.0));
  }
  // A folder of the ORC tables' polar (no orc_coefficients.csv): no comparison.
  {
    const fs::path orc_only = tests::scratch_dir("vpp_polar_orc");
    vpp::write_polar(orc_only, polar);
    VppPolarView v2;
    ASSERT_TRUE(v2.load(QString::fromStdString(orc_only.string()), &error)) << error.toStdString();
    EXPECT_TRUE(v2.orc_chart()->series().isEmpty());
    EXPECT_TRUE(v2.orc_cd_chart()->series().isEmpty());
  }

  // A folder without polar.csv is refused with the file named, and the view keeps its content.
  EXPECT_FALSE(view.load(QString::fromStdString((dir / "none").string()), &error));
  EXPECT_TRUE(error.contains("polar.csv")) << error.toStdString();
  EXPECT_EQ(view.chart()->series().size(), series.size());

  // For looking at: TELLTALE_SCREENSHOT_DIR set, the view is saved as vpp-polar.png there.
  if (const char* shots = std::getenv("TELLTALE_SCREENSHOT_DIR")) {
    view.resize(1100, 800);
    view.show();
    QApplication::processEvents();
    view.grab().save(QString::fromStdString((fs::path(shots) / "vpp-polar.png").string()));
  }
}

}  // namespace
}  // namespace telltale::gui
