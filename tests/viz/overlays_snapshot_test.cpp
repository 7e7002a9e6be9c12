// SPDX-License-Identifier: GPL-3.0-or-later
// Overlays built from a real short coupled run of the Test 2 example (tests/viz/short_run.h):
// what a sail designer checks on the picture, in numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>

#include "tests/viz/short_run.h"
#include "viz/legend_text.h"
#include "viz/overlays.h"
#include "viz/overlays_from_snapshot.h"
#include "viz/section.h"

#include <Eigen/Geometry>

namespace telltale::viz {
namespace {

TEST(OverlaysFromSnapshot, ShortCoupledRunOfTest2) {
  const coupling::Snapshot& snap = test::short_coupled_run();
  ASSERT_TRUE(snap.aero.has_value());
  ASSERT_EQ(snap.sails.size(), 1u);
  const auto t0 = std::chrono::steady_clock::now();
  const OverlayContent o = overlays_from_snapshot(snap);
  std::cout << "overlays_from_snapshot (worker thread): "
            << std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count()
            << " ms\n";
  EXPECT_TRUE(validate(o).ok()) << validate(o).message();
  const StructuredGrid& flying = snap.sails[0].flying_aero;

  // Two relaxation steps moved the membrane off its mould: the mould is drawn as a ghost.
  ASSERT_EQ(o.ghosts.size(), 1u);
  EXPECT_EQ(o.ghosts[0].grid.points_gff_m, snap.sails[0].mould_aero.points_gff_m);

  // Streamlines on both faces, one per luff seed, leaving the sail at the leech, head or foot
  // and going aft (+X is downwind; the sail is sheeted 13.5 deg off the X axis; the lowest
  // windward line reaches the foot 0.65 m aft of the luff).
  EXPECT_EQ(o.streamlines_windward.line_count(), 9);
  EXPECT_EQ(o.streamlines_leeward.line_count(), 9);
  double zmin = 1e9, zmax = -1e9;
  for (const Vec3& p : flying.points_gff_m) {
    zmin = std::min(zmin, p.z());
    zmax = std::max(zmax, p.z());
  }
  for (const PolylineSet* s : {&o.streamlines_windward, &o.streamlines_leeward}) {
    for (int k = 0; k < s->line_count(); ++k) {
      const Vec3 first =
          s->points_gff_m[static_cast<std::size_t>(s->line_starts[static_cast<std::size_t>(k)])];
      const std::size_t end = k + 1 < s->line_count()
                                  ? static_cast<std::size_t>(s->line_starts[static_cast<std::size_t>(k + 1)])
                                  : s->points_gff_m.size();
      const Vec3 last = s->points_gff_m[end - 1];
      // 0.3 m is 0.15 of the shortest (2 m head) chord of the Test 2 sail: any line that
      // runs aft over the sail covers more.
      EXPECT_GT(last.x(), first.x() + 0.3) << "line " << k << " does not run aft";
      // The tip flows of a finite wing: on the windward (pressure) face the flow spills
      // out towards the foot and the head, on the leeward (suction) face it turns in
      // from them, so the lowest and highest lines move apart / together in Z.
      const bool windward = s == &o.streamlines_windward;
      if (k == 0) {
        EXPECT_EQ(last.z() < first.z(), windward) << "lowest line, windward " << windward;
      }
      if (k == s->line_count() - 1) {
        EXPECT_EQ(last.z() > first.z(), windward) << "highest line, windward " << windward;
      }
      // Within the sail's height, plus the 3 cm offset and a panel's sagitta.
      EXPECT_GE(last.z(), zmin - 0.05);
      EXPECT_LE(last.z(), zmax + 0.05);
    }
  }
  // The leeward face is the fast one (suction side): its mean speed exceeds the windward's.
  auto mean = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  EXPECT_GT(mean(o.streamlines_leeward.values), mean(o.streamlines_windward.values));
  std::cout << "mean streamline speed: windward " << mean(o.streamlines_windward.values) << " m/s, leeward "
            << mean(o.streamlines_leeward.values) << " m/s\n";

  // Force arrow: the sail's total force from a CE on the force line, inside the sail's span.
  ASSERT_EQ(o.forces.size(), 1u);
  const aero::Loads& a = snap.aero->surface(snap.sails[0].component)->loads;
  EXPECT_EQ(o.forces[0].force_gff_N, a.force_gff_N);
  const Vec3 ce = o.forces[0].centre_of_effort_gff_m;
  const Vec3 residual = a.moment_gff_Nm - ce.cross(a.force_gff_N);  // parallel to F on the axis
  EXPECT_LT(residual.cross(a.force_gff_N.normalized()).norm(), 1e-9 * a.moment_gff_Nm.norm());
  // Near the sail: in the plane of its mean Y, inside the camber, so within a panel
  // (about 0.17 m x 1 m) of a grid node.
  double nearest_node_m = 1e9;
  for (const Vec3& p : flying.points_gff_m) nearest_node_m = std::min(nearest_node_m, (p - ce).norm());
  EXPECT_LT(nearest_node_m, 0.6);
  EXPECT_GT(ce.z(), zmin);
  EXPECT_LT(ce.z(), zmax);
  // Below half the luff: the trapezoid carries more area and load low down.
  EXPECT_LT(ce.z(), 0.5 * (zmin + zmax));
  std::cout << "force " << a.force_gff_N.transpose() << " N, CE " << ce.transpose() << " m, scale "
            << o.force_scale_m_per_N * 1e3 << " m per kN\n";

  // Cords: every cord of the structure, tensions >= 0, some loaded after the relaxation steps.
  EXPECT_EQ(o.cords.line_count(), static_cast<int>(snap.sails[0].structure.cords.size()));
  ASSERT_TRUE(o.cord_range.has_value());
  EXPECT_GT(o.cord_range->max, 0.0);
  EXPECT_LE(o.cord_range->max, *std::max_element(o.cords.values.begin(), o.cords.values.end()));
  const auto above = std::count_if(o.cords.values.begin(), o.cords.values.end(),
                                   [&](double t) { return t > o.cord_range->max; });
  EXPECT_LE(above, static_cast<long>(0.02 * o.cords.values.size()) + 2);  // both ends of a cord count
  std::cout << "cords " << o.cords.line_count() << ", largest tension " << o.cord_range->max << " N\n";
  ASSERT_EQ(o.section_grids.size(), 1u);
  EXPECT_EQ(o.section_grids[0].grid.points_gff_m, flying.points_gff_m);
}

// The GUI and the run's files show one centre of effort and one section: the drawn
// marker is summary.json's centre of effort of the sail, and the drawn section at 50 %
// is the sections.csv curve at 50 % (both exact: the same numbers, not recomputed).
TEST(OverlaysFromSnapshot, DrawsSummaryJsonsCentreOfEffortAndTheSectionsCsvCurve) {
  const coupling::Snapshot& snap = test::short_coupled_run();
  const OverlayContent o = overlays_from_snapshot(snap);
  ASSERT_EQ(o.forces.size(), 1u);
  const auto& json_ce = test::short_run().summary.at("sails").at(0).at("loads").at("centre_of_effort_gff_m");
  ASSERT_TRUE(json_ce.is_array());
  for (int k = 0; k < 3; ++k) EXPECT_EQ(o.forces[0].centre_of_effort_gff_m[k], json_ce.at(k).get<double>());

  ASSERT_EQ(o.section_grids.size(), 1u);
  const SectionDrawing drawn = section_drawing(o.section_grids[0].grid, 0.5);
  const io::CsvTable csv = io::sections_table(snap, {0.5});
  ASSERT_EQ(csv.rows.size(), drawn.curve_gff_m.size());
  for (std::size_t k = 0; k < csv.rows.size(); ++k)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(drawn.curve_gff_m[k][c], std::get<double>(csv.rows[k][static_cast<std::size_t>(3 + c)]))
          << "point " << k;
}

TEST(OverlaysFromSnapshot, BeforeAnyStepThereIsNothingButTheSectionGrid) {
  coupling::Snapshot snap = test::short_coupled_run();
  snap.aero.reset();
  snap.sails[0].flying_aero = snap.sails[0].mould_aero;
  for (auto& c : snap.sails[0].structure.cords) c.tension_N = 0.0;
  const OverlayContent o = overlays_from_snapshot(snap);
  EXPECT_TRUE(o.ghosts.empty());  // no flying shape yet
  EXPECT_TRUE(o.streamlines_windward.empty());
  EXPECT_TRUE(o.forces.empty());
  EXPECT_EQ(o.section_grids.size(), 1u);
  EXPECT_TRUE(validate(o).ok());
}

// The off-body flow survey of a snapshot (aero/flow_survey.h) drawn as it was computed: its
// lines and slice, coloured by V / V_R of the survey's own reference speed, its step in the
// legend, and nothing of it without a survey.
TEST(OverlaysFromSnapshot, TheFlowSurveysLinesAndSliceAsSpeedRatios) {
  coupling::Snapshot snap = test::short_coupled_run();
  EXPECT_TRUE(overlays_from_snapshot(snap).flow_lines.empty());
  EXPECT_FALSE(overlays_from_snapshot(snap).flow_slice);
  auto f = std::make_shared<aero::FlowSurvey>();
  f->step = 4;
  f->reference_speed_mps = 8.0;
  f->lines.push_back({{Vec3(-5, 0, 2), Vec3(-4, 0, 2), Vec3(-3, 0.1, 2)}, {8.0, 6.0, 10.0}, "upstream"});
  f->lines.push_back({{Vec3(1, 1, 3), Vec3(2, 1, 3)}, {12.0, 4.0}, "slot"});
  f->slice.nx = 3;
  f->slice.ny = 2;
  f->slice.height_m = 4.0;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) {
      f->slice.points_gff_m.emplace_back(i, j, 4.0);
      f->slice.velocity_gff_mps.emplace_back(8.0 + i, 0.0, 0.0);
    }
  snap.flow_survey = f;
  const OverlayContent o = overlays_from_snapshot(snap);
  EXPECT_TRUE(validate(o).ok()) << validate(o).message();
  ASSERT_EQ(o.flow_lines.line_count(), 2);
  EXPECT_EQ(o.flow_lines.line_starts, (std::vector<int>{0, 3}));
  EXPECT_EQ(o.flow_lines.values, (std::vector<double>{1.0, 0.75, 1.25, 1.5, 0.5}));
  ASSERT_TRUE(o.flow_slice);
  EXPECT_EQ(o.flow_slice->grid.ni, 3);
  EXPECT_EQ(o.flow_slice->grid.nj, 2);
  EXPECT_EQ(o.flow_slice->scalar.values, (std::vector<double>{1.0, 1.125, 1.25, 1.0, 1.125, 1.25}));
  EXPECT_EQ(o.flow_step, 4);
  OverlayVisibility vis;
  EXPECT_NE(legend_text(o, vis, -1.0).find("Off-body flow (step 4)"), std::string::npos)
      << legend_text(o, vis, -1.0);
  vis.flow = false;
  EXPECT_EQ(legend_text(o, vis, -1.0).find("Off-body"), std::string::npos);
}

}  // namespace
}  // namespace telltale::viz
