// SPDX-License-Identifier: GPL-3.0-or-later
// The bodies in a run's output folder (docs/bodies.md, io/run_bodies.cpp): each written
// step's "bodies" part, bodies.csv and summary.json's "bodies", all from the same
// per-panel results as the solver's BodySnapshot.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "bodies/shapes.h"
#include "coupling/runner.h"
#include "io/run_output.h"
#include "tests/common/scratch.h"
#include "tests/coupling/test_cases.h"

namespace telltale::io {
namespace {

// The Test 2 sail (luff from (0, 0, 1) up), aero only, with a coarse round mast standing
// on the water 1.5 m ahead of the tack: 8 x 6 panels + 1 cap ring (56 panels).
coupling::Case sail_with_mast() {
  coupling::Case c = coupling::testing::small_test2(10, 3);
  c.kind = coupling::AnalysisKind::kAero;
  bodies::MastSpec m;
  m.chord_m = m.thickness_m = 0.3;
  m.foot_gff_m = Vec3(-1.5, 0.0, 0.0);
  m.height_m = 11.0;
  m.n_around = 8;
  m.n_height = 6;
  m.n_cap = 1;
  c.mast = m;
  return c;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Runs `runner` with a writer into `dir` (ASCII VTP, no shape files) and returns summary.json.
nlohmann::ordered_json run_writing(coupling::Runner& runner, const std::filesystem::path& dir) {
  OutputRequest req;
  req.shape_formats = {};
  req.binary_vtp = false;
  RunOutputWriter out(dir, req);
  const coupling::RunSummary sum = runner.run([&](const coupling::StepRecord& r, const coupling::Runner& ru) {
    out.on_step(r, ru);
    return CallbackResult::kContinue;
  });
  return out.finish(sum, runner, RunContext{});
}

TEST(BodyOutput, StepPartsCsvAndSummaryCarryThePanels) {
  coupling::Runner runner(sail_with_mast());
  const auto dir = tests::scratch_dir("run");
  const nlohmann::ordered_json doc = run_writing(runner, dir);
  const coupling::Snapshot snap = runner.snapshot();
  ASSERT_TRUE(snap.aero);
  ASSERT_EQ(snap.aero->bodies.size(), 1u);
  const aero::BodySnapshot& mast = snap.aero->bodies[0];
  ASSERT_TRUE(mast.mesh);
  const size_t n = mast.cp.size();
  EXPECT_EQ(n, mast.mesh->panels.size());
  EXPECT_EQ(mast.name, "mast");

  // The step's parts: the four of a sails-only run, then "bodies" with one cell per panel.
  const auto parts = snapshot_parts(snap);
  ASSERT_EQ(parts.size(), 5u);
  EXPECT_EQ(parts[4].first, "bodies");
  const PolyData& d = parts[4].second;
  EXPECT_EQ(d.polys.size(), n);
  EXPECT_EQ(d.points.size(), mast.mesh->vertices_gff_m.size());
  ASSERT_EQ(d.cell_data.size(), 5u);
  EXPECT_EQ(d.cell_data[0].name, "cp");
  for (size_t k = 0; k < n; ++k) {
    EXPECT_EQ(d.cell_data[0].values[k], mast.cp[k]);
    EXPECT_EQ(d.cell_data[1].values[k], mast.source_mps[k]);
    EXPECT_EQ(d.cell_data[2].values[k], mast.doublet_m2ps[k]);
  }
  const std::string vtp = read(dir / "vtp" / "step_00003_bodies.vtp");
  EXPECT_NE(vtp.find("NumberOfPolys=\"" + std::to_string(n) + "\""), std::string::npos);
  EXPECT_NE(read(dir / "series.pvd").find("step_00003_bodies.vtp"), std::string::npos);

  // bodies.csv: a row per panel; its pressure forces add up to the body's force (the one
  // sum of bodies/loads.h), to the 10 significant digits the CSV keeps.
  const CsvTable t = bodies_table(snap);
  ASSERT_EQ(t.rows.size(), n);
  Vec3 f = Vec3::Zero();
  for (const auto& row : t.rows)
    f += Vec3(std::get<double>(row[15]), std::get<double>(row[16]), std::get<double>(row[17]));
  EXPECT_LT((f - mast.loads.force_gff_N).norm(), 1e-12 * (1.0 + mast.loads.force_gff_N.norm()));
  const std::string csv = read(dir / "bodies.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), static_cast<long>(n + 1));

  // summary.json names the body and its loads, which are inside the final total.
  ASSERT_TRUE(doc.contains("bodies"));
  EXPECT_EQ(doc["bodies"][0]["name"], "mast");
  EXPECT_EQ(doc["bodies"][0]["panels"], n);
  EXPECT_DOUBLE_EQ(doc["bodies"][0]["loads"]["force_gff_N"][1].get<double>(), mast.loads.force_gff_N.y());
  // ... and which wake velocity evaluator ran (docs/theory.md §3): the default auto, and on
  // this small case the direct sum at every evaluation, so no sampled tree error.
  ASSERT_TRUE(doc.contains("wake_velocity"));
  EXPECT_EQ(doc["wake_velocity"]["option"], "auto");
  EXPECT_EQ(doc["wake_velocity"]["evaluators"], "direct");
  EXPECT_GT(doc["wake_velocity"]["direct_evaluations"].get<int>(), 0);
  EXPECT_EQ(doc["wake_velocity"]["treecode_evaluations"], 0);
  EXPECT_EQ(doc["wake_velocity"]["treecode_max_sampled_error"], 0.0);
}

TEST(BodyOutput, ASailsOnlyRunHasNoBodiesPart) {
  coupling::Case c = sail_with_mast();
  c.mast.reset();
  coupling::Runner runner(c);
  runner.advance();
  const coupling::Snapshot snap = runner.snapshot();
  EXPECT_EQ(snapshot_parts(snap).size(), 4u);
  EXPECT_FALSE(has_bodies(snap));
  EXPECT_TRUE(bodies_table(snap).rows.empty());
}

// The off-body flow survey in the output folder: a survey's "flow" part is written once,
// named by the step it is of, and listed at every later step that shows it; its points
// carry the speed and V / V_R, as many as the survey's lines and slice; summary.json names
// the survey's step and size.
TEST(FlowOutput, EachSurveyIsWrittenOnceAndListedAtTheStepsThatShowIt) {
  coupling::Case c = coupling::testing::small_test2(10, 5);
  c.kind = coupling::AnalysisKind::kAero;
  c.aero.force_tolerance = 1e-12;  // all 5 steps
  c.aero.flow_survey_every_steps = 2;
  c.aero.flow_survey_seeds_per_height = 3;
  coupling::Runner runner(c);
  const auto dir = tests::scratch_dir("flow");
  const nlohmann::ordered_json doc = run_writing(runner, dir);
  const std::string pvd = read(dir / "series.pvd");
  for (const char* written : {"step_00002_flow.vtp", "step_00004_flow.vtp", "step_00005_flow.vtp"})
    EXPECT_TRUE(std::filesystem::exists(dir / "vtp" / written)) << written;
  for (const char* absent : {"step_00001_flow.vtp", "step_00003_flow.vtp"})
    EXPECT_FALSE(std::filesystem::exists(dir / "vtp" / absent)) << absent;
  auto count = [&](const std::string& s) {
    size_t n = 0;
    for (size_t at = pvd.find(s); at != std::string::npos; at = pvd.find(s, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("step_00002_flow.vtp"), 2u) << "steps 2 and 3 show the survey of step 2\n" << pvd;
  EXPECT_EQ(count("step_00004_flow.vtp"), 1u);
  EXPECT_EQ(count("step_00005_flow.vtp"), 1u) << "the last step's own survey";
  const coupling::Snapshot snap = runner.snapshot();
  ASSERT_TRUE(snap.flow_survey);
  size_t points = snap.flow_survey->slice.points_gff_m.size();
  for (const aero::FlowLine& l : snap.flow_survey->lines) points += l.points_gff_m.size();
  const std::string vtp = read(dir / "vtp" / "step_00005_flow.vtp");
  EXPECT_NE(vtp.find("NumberOfPoints=\"" + std::to_string(points) + "\""), std::string::npos);
  EXPECT_NE(vtp.find("Name=\"speed_ratio\""), std::string::npos);
  ASSERT_TRUE(doc.contains("flow_survey"));
  EXPECT_EQ(doc["flow_survey"]["step"], 5);
  EXPECT_EQ(doc["flow_survey"]["lines"], snap.flow_survey->lines.size());
}

}  // namespace
}  // namespace telltale::io
