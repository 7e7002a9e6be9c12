// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/project.h"

#include <gtest/gtest.h>

#include "io/atomic_file.h"
#include "tests/common/scratch.h"

namespace telltale::io {
namespace {

std::filesystem::path example(const std::string& name) {
  return std::filesystem::path(TELLTALE_SOURCE_DIR) / "resources" / "examples" / name;
}

std::string text_of(const std::filesystem::path& p) {
  return read_file(p);
}

// Loads `name`, applies `edit` to its JSON and returns the error text of loading it.
std::string load_error(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  auto doc = nlohmann::json::parse(text_of(example(name)));
  edit(doc);
  try {
    project_from_json_text(doc.dump(2), name);
  } catch (const ProjectError& e) {
    return e.what();
  }
  return "";
}

class ExampleRoundTrip : public ::testing::TestWithParam<const char*> {};

// Requirement: "A saved project re-loads to an identical document".
TEST_P(ExampleRoundTrip, SavedProjectReloadsToAnIdenticalDocument) {
  const auto dir = tests::scratch_dir("rt");
  const LoadedProject a = load_project(example(GetParam()));
  EXPECT_TRUE(a.warnings.empty()) << a.warnings.front();
  save_project(dir / "a.json", a.project);
  const LoadedProject b = load_project(dir / "a.json");
  EXPECT_TRUE(b.warnings.empty());
  save_project(dir / "b.json", b.project);
  EXPECT_EQ(text_of(dir / "a.json"), text_of(dir / "b.json"));
  EXPECT_EQ(project_to_json(a.project), project_to_json(b.project));
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleRoundTrip,
                         ::testing::Values("test1-membrane.json", "test2-trapezoid.json",
                                           "default-sloop.json"));

TEST(Project, Test2ExampleHoldsThePaperInputs) {
  // validation A3: foot 5 m, head 2 m, luff 10 m, f/c 0.125, beta 25 deg, sheeting 13.5 deg, step 40.
  const Project p = load_project(example("test2-trapezoid.json")).project;
  ASSERT_EQ(p.analysis.sails.size(), 1u);
  const auto& s = p.analysis.sails[0];
  EXPECT_DOUBLE_EQ(s.plan.foot_chord_m, 5.0);
  EXPECT_DOUBLE_EQ(s.plan.head_chord_m, 2.0);
  EXPECT_DOUBLE_EQ((s.plan.head_point_gff_m() - s.plan.tack_gff_m).norm(), 10.0);
  EXPECT_DOUBLE_EQ(s.plan.stations[0].camber_ratio, 0.125);
  EXPECT_DOUBLE_EQ(s.plan.sheeting_angle_deg, 13.5);
  EXPECT_DOUBLE_EQ(p.analysis.wind.apparent_angle_deg, 25.0);
  EXPECT_DOUBLE_EQ(p.analysis.wind.apparent_speed_mps, 10.0);
  EXPECT_EQ(p.analysis.coupling.relaxation_start_step, 40);
  EXPECT_DOUBLE_EQ(s.membrane.poisson_ratio, 0.3);
  EXPECT_NE(p.notes.find("NOT stated in the paper"), std::string::npos);
}

// Requirement: the leech by points and the sailcut family are optional fields of the
// version-3 format: read, written back, and a bad value named by its JSON path.
TEST(Project, LeechOffsetsAndSailcutFamilyRoundTrip) {
  auto doc = nlohmann::json::parse(text_of(example("test2-trapezoid.json")));
  doc["sails"][0]["plan"]["camber_family"] = "sailcut";
  doc["sails"][0]["plan"]["stations"][0]["leech_factor"] = 0.04;
  doc["sails"][0]["plan"]["stations"][0]["luff_factor"] = 3;
  doc["sails"][0]["plan"]["leech_offsets"] = {{{"height_fraction", 0.0}, {"offset_m", 0.0}},
                                              {{"height_fraction", 0.5}, {"offset_m", -0.2}}};
  const LoadedProject p = project_from_json_text(doc.dump(), "x.json");
  EXPECT_TRUE(p.warnings.empty());
  const geometry::SailPlan& plan = p.project.analysis.sails[0].plan;
  EXPECT_EQ(plan.camber_family, geometry::CamberFamily::kSailcut);
  EXPECT_EQ(plan.stations[0].leech_factor, 0.04);
  EXPECT_EQ(plan.stations[0].luff_factor, 3.0);
  ASSERT_EQ(plan.leech_offsets.size(), 2u);
  EXPECT_EQ(plan.leech_offsets[1].offset_m, -0.2);
  const nlohmann::ordered_json out = project_to_json(p.project);
  EXPECT_EQ(out["sails"][0]["plan"]["leech_offsets"][1]["height_fraction"], 0.5);
  EXPECT_EQ(project_to_json(project_from_json_text(out.dump(), "y.json").project), out);
  // No points: the key is not written (older readers see the same document as before).
  EXPECT_FALSE(
      project_to_json(load_project(example("test2-trapezoid.json")).project)["sails"][0]["plan"].contains(
          "leech_offsets"));
  const std::string e = load_error("test2-trapezoid.json", [](auto& d) {
    d["sails"][0]["plan"]["leech_offsets"] = {{{"height_fraction", 1.5}, {"offset_m", 0.0}}};
  });
  EXPECT_NE(e.find("sails[0].plan.leech_offsets[0].height_fraction"), std::string::npos) << e;
}

TEST(Project, UnknownKeysAreReportedNotDropped) {
  auto doc = nlohmann::json::parse(text_of(example("test2-trapezoid.json")));
  doc["sails"][0]["plan"]["colour"] = "red";
  doc["extras"] = {{"a", 1}};
  const LoadedProject p = project_from_json_text(doc.dump(), "x.json");
  ASSERT_EQ(p.warnings.size(), 2u);
  EXPECT_NE(p.warnings[0].find("sails[0].plan.colour"), std::string::npos) << p.warnings[0];
  EXPECT_NE(p.warnings[1].find("extras"), std::string::npos) << p.warnings[1];
}

TEST(Project, OutOfRangeFieldNamesPathValueAndLimit) {
  const std::string e =
      load_error("test2-trapezoid.json", [](auto& d) { d["sails"][0]["plan"]["foot_chord_m"] = -1; });
  EXPECT_NE(e.find("sails[0].plan.foot_chord_m = -1 m, violated constraint: 0.01 m <= "
                   "sails[0].plan.foot_chord_m <= 100 m"),
            std::string::npos)
      << e;
  const std::string w =
      load_error("test2-trapezoid.json", [](auto& d) { d["wind"]["apparent_speed_mps"] = 500; });
  EXPECT_NE(w.find("wind.apparent_speed_mps = 500 m/s"), std::string::npos) << w;
  EXPECT_NE(w.find("<= 80 m/s"), std::string::npos) << w;
  const std::string k = load_error("test2-trapezoid.json", [](auto& d) { d["coupling"]["max_steps"] = 0; });
  EXPECT_NE(k.find("coupling.max_steps = 0, violated constraint: 1 <= coupling.max_steps <= 100000"),
            std::string::npos)
      << k;
}

// The camber scale times the deepest station's camber is held to the camber limit when a
// project loads (test2's stations are at 0.125: 2.5 x 0.125 = 31.25 % > 30 %).
TEST(Project, ATrimOverTheCamberLimitIsRefusedOnLoad) {
  const std::string e = load_error("test2-trapezoid.json", [](auto& d) {
    d["trim"] = {{"sails", {{{"camber_scale", 2.5}}}}};
  });
  EXPECT_NE(
      e.find("trim.sails[0].camber_scale = 2.5, violated constraint: trim.sails[0].camber_scale <= 2.4"),
      std::string::npos)
      << e;
  EXPECT_NE(e.find("over the 30 % camber limit"), std::string::npos) << e;
}

TEST(Project, WrongTypesAndEnumsAreNamed) {
  const std::string e = load_error("test2-trapezoid.json",
                                   [](auto& d) { d["sails"][0]["grids"]["aero_chord_panels"] = "thirty"; });
  EXPECT_NE(e.find("sails[0].grids.aero_chord_panels: expected an integer, found string"), std::string::npos)
      << e;
  const std::string f = load_error("test2-trapezoid.json",
                                   [](auto& d) { d["sails"][0]["structure"]["fixed_edges"][0] = "mast"; });
  EXPECT_NE(f.find("sails[0].structure.fixed_edges[0]"), std::string::npos) << f;
  const std::string g = load_error("test2-trapezoid.json", [](auto& d) { d["analysis"] = "dynamic"; });
  EXPECT_NE(g.find("analysis = \"dynamic\", violated constraint: one of"), std::string::npos) << g;
  const std::string h =
      load_error("test2-trapezoid.json", [](auto& d) { d["aero"]["velocity_evaluator"] = "fast"; });
  EXPECT_NE(
      h.find("aero.velocity_evaluator = \"fast\", violated constraint: one of \"direct\", \"treecode\", "
             "\"auto\""),
      std::string::npos)
      << h;
}

TEST(Project, TruncatedFileGivesLineAndColumn) {
  const std::string full = text_of(example("test2-trapezoid.json"));
  try {
    project_from_json_text(full.substr(0, full.size() / 2), "cut.json");
    FAIL();
  } catch (const ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.json:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(Project, CorruptByteGivesItsLine) {
  std::string text = text_of(example("test2-trapezoid.json"));
  const size_t line5 = [&] {
    size_t p = 0;
    for (int k = 0; k < 4; ++k) p = text.find('\n', p) + 1;
    return p;
  }();
  text.insert(line5 + 2, "@");  // line 5, column 3
  try {
    project_from_json_text(text, "bad.json");
    FAIL();
  } catch (const ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json:5:"), std::string::npos) << e.what();
  }
}

TEST(Project, NewerVersionIsRefusedOlderIsMigrated) {
  const std::string e =
      load_error("test2-trapezoid.json", [](auto& d) { d["version"] = kProjectFormatVersion + 1; });
  EXPECT_NE(e.find("newer Telltale"), std::string::npos) << e;
  const std::string f = load_error("test2-trapezoid.json", [](auto& d) { d["format"] = "something-else"; });
  EXPECT_NE(f.find("format: expected \"telltale-project\""), std::string::npos) << f;

  auto doc = nlohmann::json::parse(text_of(example("test2-trapezoid.json")));
  doc["version"] = 1;
  doc["wind"]["beta_deg"] = 30.0;
  doc["wind"].erase("apparent_angle_deg");
  doc["coupling"]["relax_at_step"] = 35;
  doc["coupling"].erase("relaxation_start_step");
  const LoadedProject p = project_from_json_text(doc.dump(), "old.json");
  EXPECT_EQ(p.file_version, 1);
  EXPECT_DOUBLE_EQ(p.project.analysis.wind.apparent_angle_deg, 30.0);
  EXPECT_EQ(p.project.analysis.coupling.relaxation_start_step, 35);
  EXPECT_EQ(p.warnings.size(), 2u);
  EXPECT_EQ(project_to_json(p.project)["version"], kProjectFormatVersion);
}

TEST(Project, MissingFileNamesThePath) {
  try {
    load_project("/nonexistent/dir/p.json");
    FAIL();
  } catch (const ProjectError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/p.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace telltale::io
