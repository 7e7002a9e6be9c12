// SPDX-License-Identifier: GPL-3.0-or-later
// A project whose hull comes from an offset table (docs/project-format.md
// `hull.offsets_csv`) runs: resources/examples/sloop-mast-hull.json on coarse bodies, its
// hull replaced by the table of its own parametric sections (without rake: a table's
// stations are planes x = const), written next to the project in the test's own folder
// and loaded through the project reader; the transom's base flow on; a few coupled steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bodies/hull.h"
#include "coupling/runner.h"
#include "test_cases.h"
#include "tests/common/scratch.h"

namespace telltale::coupling {
namespace {

namespace fs = std::filesystem;

TEST(HullOffsetsRun, TheSloopWithAnOffsetTableHullRunsCoupledStepsWithoutNaN) {
  const fs::path dir = tests::scratch_dir("project");
  Case coarse = testing::sloop_mast_hull_coarse_bodies();
  ASSERT_TRUE(coarse.hull);
  bodies::HullSpec h = *coarse.hull;
  h.stem_rake_m = 0.0;
  h.transom_rake_m = 0.0;
  {
    std::ofstream f(dir / "lines.csv");
    f << "x_m,z_m,y_m\n";
    char row[128];
    for (const bodies::Station& s : bodies::parametric_hull_stations(h))
      for (const Vec3& p : s) {
        std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g\n", p.x() - h.stem_head_gff_m.x(), p.z(), p.y());
        f << row;
      }
  }
  io::LoadedProject ex =
      io::load_project(fs::path(TELLTALE_SOURCE_DIR) / "resources" / "examples" / "sloop-mast-hull.json");
  nlohmann::ordered_json doc = io::project_to_json(ex.project);
  doc["mast"]["n_around"] = coarse.mast->n_around;
  doc["mast"]["n_height"] = coarse.mast->n_height;
  doc["hull"]["n_side"] = h.n_side;
  doc["hull"]["n_deck"] = h.n_deck;
  doc["hull"]["offsets_csv"] = "lines.csv";
  doc["hull"]["base_flow"] = true;
  { std::ofstream(dir / "p.json") << doc.dump(2); }
  Case c = io::load_project(dir / "p.json").project.analysis;
  ASSERT_TRUE(c.hull);
  ASSERT_EQ(c.hull->offsets_csv, "lines.csv");
  // The table's hull is the unraked parametric one (tests/bodies/hull_offsets_test.cpp).
  EXPECT_EQ(bodies::hull_mesh(*c.hull).panel_count(), bodies::parametric_hull_mesh(h).panel_count());
  c.coupling.max_steps = 6;
  c.coupling.relaxation_start_step = 3;  // steps 3-6 coupled: the structure moves the sails
  Runner r(c);
  const RunSummary s = r.run();
  EXPECT_NE(s.termination, Termination::kDiverged) << s.message;
  ASSERT_EQ(s.history.size(), 6u);
  for (const auto& row : s.history) EXPECT_TRUE(row.total.force_gff_N.allFinite()) << "step " << row.step;
  const Snapshot snap = r.snapshot();
  ASSERT_TRUE(snap.aero);
  const aero::BodySnapshot* hull = nullptr;
  for (const aero::BodySnapshot& b : snap.aero->bodies) {
    for (double cp : b.cp) ASSERT_TRUE(std::isfinite(cp)) << b.name;
    EXPECT_TRUE(b.loads.force_gff_N.allFinite()) << b.name;
    if (b.name == "hull") hull = &b;
  }
  ASSERT_NE(hull, nullptr);
  ASSERT_TRUE(hull->separated.has_value());  // the table's transom found (normals within 25 deg of +X)
  EXPECT_EQ(int(hull->separated->panels.size()), h.n_side * h.n_deck);
  double cp_min = 0.0;
  for (double cp : hull->cp) cp_min = std::min(cp_min, cp);
  std::printf(
      "offsets hull, %zu steps (coupled from 3): %s; hull %zu panels, Cp min %.2f, base Cp %.3f, "
      "force (%.1f, %.1f, %.1f) N\n",
      s.history.size(), s.message.c_str(), hull->cp.size(), cp_min, hull->separated->cp,
      hull->loads.force_gff_N.x(), hull->loads.force_gff_N.y(), hull->loads.force_gff_N.z());
}

}  // namespace
}  // namespace telltale::coupling
