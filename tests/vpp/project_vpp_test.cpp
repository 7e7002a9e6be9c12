// SPDX-License-Identifier: GPL-3.0-or-later
// The project file's "vpp" section (vpp/project_vpp.h, docs/project-format.md `vpp`).
#include "vpp/project_vpp.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic_file.h"
#include "io/project_fields.h"
#include "vpp/righting.h"
#include "yd40.h"

namespace telltale::vpp {
namespace {

std::filesystem::path source(const std::string& rel) {
  return std::filesystem::path(TELLTALE_SOURCE_DIR) / rel;
}

nlohmann::json example_doc() {
  return nlohmann::json::parse(io::read_file(source("resources/examples/sloop-vpp.json")));
}

// The example's boat is the YD-40 example's hull, keel, rudder and GZ (copied), so the
// heeling-moment limit is that boat's righting moment at its 25 deg heel limit.
TEST(ProjectVpp, TheExampleReadsWithTheBoatAndTheLimitFromItsRightingMoment) {
  const io::LoadedProject lp = io::load_project(source("resources/examples/sloop-vpp.json"));
  for (const auto& w : lp.warnings) ADD_FAILURE() << "warning: " << w;  // "vpp" is no unknown key
  const auto v = read_project_vpp(lp.project);
  ASSERT_TRUE(v.has_value());
  const Boat ref = test::yd40();
  EXPECT_EQ(v->boat.hull.lwl_m, ref.hull.lwl_m);
  EXPECT_EQ(v->boat.stability.gz_deg_m, ref.stability.gz_deg_m);
  EXPECT_EQ(v->settings.sail_forces, SailForceKind::kTelltale);
  const BestTrimOptions o = best_trim_options(*v);
  EXPECT_EQ(o.awa_deg, (std::vector<double>{20, 25, 30, 35, 40, 45, 50, 55, 60}));
  EXPECT_DOUBLE_EQ(o.heeling_moment_limit_Nm, RightingMoment(ref).at_Nm(25.0 * M_PI / 180.0));
  EXPECT_DOUBLE_EQ(o.clr_depth_m, 0.45 * ref.total_draught_m());  // the equilibrium's lever
}

TEST(ProjectVpp, AProjectWithoutTheSectionHasNone) {
  const io::LoadedProject lp = io::load_project(source("resources/examples/default-sloop.json"));
  EXPECT_FALSE(read_project_vpp(lp.project).has_value());
}

// Saved and reloaded, the section is the same document (io keeps it as written).
TEST(ProjectVpp, SaveAndReloadKeepTheSection) {
  const io::LoadedProject lp = io::load_project(source("resources/examples/sloop-vpp.json"));
  const auto doc = io::project_to_json(lp.project);
  const io::LoadedProject again = io::project_from_json_text(doc.dump(), "saved.json");
  EXPECT_EQ(again.project.vpp_section, example_doc()["vpp"]);
}

// Bad input: the message names the JSON path, the value and the limit.
TEST(ProjectVpp, BadValuesNameTheirJsonPath) {
  auto doc = example_doc();
  doc["vpp"]["awa_max_deg"] = 95.0;
  doc["vpp"]["boat"]["hull"]["lwl_m"] = -1.0;
  doc["vpp"]["sail_forces"] = "wind_tunnel";
  const io::LoadedProject lp = io::project_from_json_text(doc.dump(), "bad.json");
  try {
    read_project_vpp(lp.project, "bad.json");
    FAIL() << "accepted";
  } catch (const ValidationError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("vpp.awa_max_deg"), std::string::npos) << m;
    EXPECT_NE(m.find("95"), std::string::npos) << m;
    EXPECT_NE(m.find("vpp.boat.hull.lwl_m"), std::string::npos) << m;
    EXPECT_NE(m.find("vpp.sail_forces"), std::string::npos) << m;
  }
  doc = example_doc();
  doc["vpp"]["reef_sail"] = 2;  // the project has two sails: 0 and 1
  try {
    read_project_vpp(io::project_from_json_text(doc.dump(), "bad.json").project, "bad.json");
    FAIL() << "accepted reef_sail 2";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("vpp.reef_sail = 2"), std::string::npos) << e.what();
  }
}

// The reef search reads from the section into the best-trim options; a searched and a
// fixed reef together are refused, by name.
TEST(ProjectVpp, TheReefSearchReadsAndExcludesAFixedReef) {
  auto doc = example_doc();
  doc["vpp"]["reef_search"] = "luff";
  doc["vpp"]["reef_luff_tolerance"] = 0.1;
  const auto v = read_project_vpp(io::project_from_json_text(doc.dump(), "luff.json").project, "luff.json");
  ASSERT_TRUE(v.has_value());
  const BestTrimOptions o = best_trim_options(*v);
  EXPECT_EQ(o.reef_search, ReefSearch::kLuff);
  EXPECT_EQ(o.reef_luff_tolerance, 0.1);
  EXPECT_EQ(
      best_trim_options(*read_project_vpp(io::project_from_json_text(example_doc().dump(), "e.json").project))
          .reef_search,
      ReefSearch::kScale);  // the default
  doc["vpp"]["reef_luff"] = 0.8;
  try {
    read_project_vpp(io::project_from_json_text(doc.dump(), "bad.json").project, "bad.json");
    FAIL() << "accepted a searched and a fixed reef";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("vpp.reef_search = luff with vpp.reef_luff = 0.8"),
              std::string::npos)
        << e.what();
  }
}

// The table's run convergence (vpp.run_force_tolerance_rel, docs/vpp.md §5.1c) reads into
// the best-trim options, defaults to 2e-4 (the best_trim.h default: one definition), and a
// value over its 1e-2 bound is refused by name, value and limit.
TEST(ProjectVpp, TheRunForceToleranceReadsAndIsBounded) {
  auto doc = example_doc();
  EXPECT_EQ(best_trim_options(*read_project_vpp(io::project_from_json_text(doc.dump(), "e.json").project))
                .run_force_tolerance_rel,
            BestTrimOptions{}.run_force_tolerance_rel);
  EXPECT_EQ(BestTrimOptions{}.run_force_tolerance_rel, 2e-4);
  doc["vpp"]["run_force_tolerance_rel"] = 5e-4;
  EXPECT_EQ(best_trim_options(*read_project_vpp(io::project_from_json_text(doc.dump(), "t.json").project))
                .run_force_tolerance_rel,
            5e-4);
  doc["vpp"]["run_force_tolerance_rel"] = 0.05;
  try {
    read_project_vpp(io::project_from_json_text(doc.dump(), "bad.json").project, "bad.json");
    FAIL() << "accepted run_force_tolerance_rel 0.05";
  } catch (const ValidationError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("vpp.run_force_tolerance_rel"), std::string::npos) << m;
    EXPECT_NE(m.find("0.05"), std::string::npos) << m;
    EXPECT_NE(m.find("0.01"), std::string::npos) << m;
  }
}

// The joint reef (the luff factor inside COBYLA) reads, and excludes a fixed reef as the
// golden-section search does, by name.
TEST(ProjectVpp, TheJointReefReadsAndExcludesAFixedReef) {
  auto doc = example_doc();
  doc["vpp"]["reef_search"] = "joint";
  const auto v = read_project_vpp(io::project_from_json_text(doc.dump(), "j.json").project, "j.json");
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(best_trim_options(*v).reef_search, ReefSearch::kJoint);
  doc["vpp"]["reef_luff"] = 0.8;
  try {
    read_project_vpp(io::project_from_json_text(doc.dump(), "bad.json").project, "bad.json");
    FAIL() << "accepted a joint and a fixed reef";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("vpp.reef_search = joint with vpp.reef_luff = 0.8"),
              std::string::npos)
        << e.what();
  }
}

TEST(ProjectVpp, AwaListIncludesBothEnds) {
  VppSettings s;
  s.awa_min_deg = 20;
  s.awa_max_deg = 90;
  s.awa_step_deg = 10;
  EXPECT_EQ(awa_list(s), (std::vector<double>{20, 30, 40, 50, 60, 70, 80, 90}));
}

// docs/project-format.md's `vpp` table is the option table, row for row.
TEST(ProjectVpp, TheDocsTableIsTheOptionTable) {
  const std::string doc = io::read_file(source("docs/project-format.md"));
  const auto start = doc.find("## `vpp`");
  ASSERT_NE(start, std::string::npos);
  const std::string sec = doc.substr(start, doc.find("\n## ", start + 1) - start);
  std::istringstream rows(io::markdown_rows(vpp_settings_table()));
  std::string row;
  while (std::getline(rows, row))
    EXPECT_NE(sec.find(row + "\n"), std::string::npos) << "missing row:\n" << row;
}

}  // namespace
}  // namespace telltale::vpp
