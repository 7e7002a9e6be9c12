// SPDX-License-Identifier: GPL-3.0-or-later
// Image baselines of the 2-D views: each widget is shown under Xvfb at a fixed size with
// fixed data, grabbed (QWidget::grab) and compared with tests/app/baselines/<name>.png
// by the 3-D baselines' metric (viz/image.h: mean SSIM on luminance and RMS). Every
// render is written to <build>/tests/app/renders/; a missing baseline fails and says
// where the render is, to be looked at and copied.
#include <gtest/gtest.h>

#include <QImage>
#include <QTest>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/gui/document/document.h"
#include "app/gui/editors/fibre_editor.h"
#include "app/gui/editors/mould_editor.h"
#include "app/gui/editors/sail_plan_editor.h"
#include "app/gui/plots/cp_plot.h"
#include "app/gui/plots/force_history_plot.h"
#include "app/gui/plots/stripe_table_view.h"
#include "coupling/runner.h"
#include "document_test_support.h"
#include "viz/image.h"

namespace telltale::gui {
namespace {

using test::qt_app;

// Thresholds of the 3-D baselines (tests/viz/baseline.h: measured there between a repeat
// render and a 2 deg camera turn). For these QPainter / Qt Charts views a repeat render
// is bit-identical and a 0.3 m longer foot (6 %) gives the SSIM / RMS printed by
// ThresholdsSeparateASmallChange, which must fail them.
constexpr double kMinSsim = 0.97;
constexpr double kMaxRms = 6.0;

viz::Image grab_widget(QWidget& w, QSize size) {
  w.resize(size);
  w.show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(&w));
  QApplication::processEvents();
  const QImage q = w.grab().toImage().convertToFormat(QImage::Format_RGB888);
  viz::Image img;
  img.width = q.width();
  img.height = q.height();
  img.rgb.resize(static_cast<size_t>(3 * img.width * img.height));
  for (int y = 0; y < img.height; ++y)
    std::copy_n(q.constScanLine(y), 3 * img.width, img.rgb.data() + static_cast<size_t>(3 * img.width * y));
  return img;
}

void expect_matches_baseline(const viz::Image& render, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(TELLTALE_BINARY_DIR) / "tests" / "app" / "renders";
  fs::create_directories(dir);
  const fs::path out = dir / (name + ".png");
  ASSERT_TRUE(viz::write_png(render, out.string())) << "could not write " << out;
  const fs::path base = fs::path(TELLTALE_SOURCE_DIR) / "tests" / "app" / "baselines" / (name + ".png");
  const auto baseline = viz::read_png(base.string());
  ASSERT_TRUE(baseline.has_value()) << "no baseline " << base << ". This render was written to " << out
                                    << ": look at it and, if it is right, copy it to " << base;
  const viz::ImageComparison cmp = viz::compare_images(render, *baseline);
  ASSERT_TRUE(cmp.same_size) << name << ": render " << render.width << "x" << render.height << ", baseline "
                             << baseline->width << "x" << baseline->height;
  EXPECT_GE(cmp.mean_ssim, kMinSsim) << name << ": render " << out << " differs from " << base;
  EXPECT_LE(cmp.rms_difference, kMaxRms) << name << ": render " << out << " differs from " << base;
  std::cout << name << ": SSIM " << cmp.mean_ssim << ", RMS " << cmp.rms_difference << "\n";
}

/// Two aero steps of the default project (paper Test 2 sail): the Cp and stripe views' data.
std::shared_ptr<const coupling::Snapshot> short_run() {
  static const auto snap = [] {
    coupling::Runner runner(default_project().analysis);
    runner.advance();
    runner.advance();
    return std::make_shared<const coupling::Snapshot>(runner.snapshot());
  }();
  return snap;
}

TEST(Baseline2d, SailPlanEditor) {
  qt_app();
  Document doc;
  SailPlanEditor w(&doc);
  expect_matches_baseline(grab_widget(w, {480, 480}), "sail_plan_editor");
}

TEST(Baseline2d, MouldEditor) {
  qt_app();
  Document doc;
  MouldEditor w(&doc);
  expect_matches_baseline(grab_widget(w, {520, 520}), "mould_editor");
}

TEST(Baseline2d, FibreEditor) {
  qt_app();
  Document doc;
  io::Project p = doc.project();
  auto& s = p.analysis.sails[0];
  coupling::FibreLayout string;  // a clew string fan over the default tri-radial preset
  string.kind = coupling::FibreLayoutKind::kString;
  string.count = 8;
  string.strength_N_each = 4e4;
  s.fibre_layouts.push_back(string);
  s.membrane.fibres.push_back(
      {{structure::Vec2(0.1, 0.15), structure::Vec2(0.5, 0.5), structure::Vec2(0.9, 0.55)}, {}, 2.5e4});
  doc.reset(p);
  FibreEditor w(&doc);
  w.select_row(1);
  expect_matches_baseline(grab_widget(w, {900, 560}), "fibre_editor");
}

TEST(Baseline2d, ForceHistoryPlot) {
  qt_app();
  // Fixed, made-up history (first-order rises): the picture, not the solver, is tested.
  std::vector<coupling::StepRecord> history;
  for (int k = 1; k <= 30; ++k) {
    coupling::StepRecord r;
    r.step = k;
    r.total.thrust_N = 120.0 * (1.0 - std::exp(-k / 5.0));
    r.total.side_force_N = 340.0 * (1.0 - std::exp(-k / 4.0));
    r.total.heeling_moment_Nm =
        1500.0 * (1.0 - std::exp(-k / 8.0));  // slower: its curve is not hidden under the side force's
    history.push_back(r);
  }
  ForceHistoryPlot w;
  w.set_history(history);
  expect_matches_baseline(grab_widget(w, {640, 400}), "force_history_plot");
}

TEST(Baseline2d, CpPlot) {
  qt_app();
  CpPlot w;
  w.set_snapshot(short_run());
  w.set_height_fraction(0.5);
  expect_matches_baseline(grab_widget(w, {640, 420}), "cp_plot");
}

TEST(Baseline2d, StripeTable) {
  qt_app();
  StripeTableView w;
  w.set_snapshot(short_run());
  expect_matches_baseline(grab_widget(w, {760, 300}), "stripe_table");
}

TEST(Baseline2d, ThresholdsSeparateASmallChange) {
  qt_app();
  Document doc;
  SailPlanEditor a(&doc);
  const viz::Image first = grab_widget(a, {480, 480});
  const viz::Image again = grab_widget(a, {480, 480});
  const auto repeat = viz::compare_images(first, again);
  EXPECT_DOUBLE_EQ(repeat.mean_ssim, 1.0);  // QPainter raster output is deterministic
  EXPECT_DOUBLE_EQ(repeat.rms_difference, 0.0);
  doc.edit(QStringLiteral("foot"), [](io::Project& p) { p.analysis.sails[0].plan.foot_chord_m = 5.3; });
  const auto changed = viz::compare_images(first, grab_widget(a, {480, 480}));
  std::cout << "foot 5.0 -> 5.3 m: SSIM " << changed.mean_ssim << ", RMS " << changed.rms_difference << "\n";
  EXPECT_TRUE(changed.mean_ssim < kMinSsim || changed.rms_difference > kMaxRms);
}

}  // namespace
}  // namespace telltale::gui
